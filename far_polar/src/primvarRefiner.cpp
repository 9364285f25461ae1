//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// The rows behind PrimvarRefinerReal (primvarRefiner.h): the refiner's level
// operators, whose polar rows read the five moments of each pole's previous
// 1-link, and the moments as Fourier rows over that 1-link. The level-m
// moments of the chain (PolarScheme::RefinedMoment) equal the Fourier moments
// of the level-m 1-link for every valence n >= 3 (the refined 1-link of rule
// (2) has exactly those moments when 2n > 4), so they are formed from the
// level-m values the caller passes.
//
#include "far_polar/primvarRefiner.h"

#include "farLevel.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarScheme.h"

#include <string>
#include <utility>

namespace far_polar {
namespace internal {

SparseRows MomentRows(int numPoints, std::vector<PolarConfig> const& configs) {
    SparseRows M;
    M.numColumns = numPoints;
    for (PolarConfig const& c : configs) {
        int n = c.GetValence();
        for (int k = 0; k < kNumMoments; ++k) {
            for (int h = 0; h < n; ++h)
                M.Add(c.link1[h], PolarScheme::MomentWeight(Moment(k), n, h));
            M.EndRow();
        }
    }
    return M;
}

SparseRows ExpandMoments(SparseRows const& rows, int numRows, SparseRows const& moments,
                         std::vector<double> const* weights, double dropTolerance) {
    int np = rows.numColumns - moments.GetNumRows();
    FAR_POLAR_CHECK(moments.GetNumRows() == 0 || moments.numColumns == np,
                    "ExpandMoments: the moments are not over the rows' points");
    // [identity on the points | moments] as rows over the points.
    SparseRows E;
    E.numColumns = np;
    E.offsets.reserve(np + moments.GetNumRows() + 1);
    for (int v = 0; v < np; ++v) {
        E.Add(v, 1.0);
        E.EndRow();
    }
    for (int r = 0; r < moments.GetNumRows(); ++r) {
        for (int k = moments.offsets[r]; k < moments.offsets[r + 1]; ++k)
            E.Add(moments.indices[k], moments.weights[k]);
        E.EndRow();
    }
    SparseRows A;
    A.numColumns = rows.numColumns;
    A.offsets.assign(rows.offsets.begin(), rows.offsets.begin() + numRows + 1);
    A.indices.assign(rows.indices.begin(), rows.indices.begin() + A.offsets.back());
    std::vector<double> const& w = weights ? *weights : rows.weights;
    A.weights.assign(w.begin(), w.begin() + A.offsets.back());
    return Compose(A, E, dropTolerance);
}

namespace {

void checkInterpolationLevel(PolarRefiner const& refiner, int level) {
    if (level < 1 || level > refiner.GetMaxLevel())
        throw Error(refiner.GetControlMesh().name, 0,
                    "PrimvarRefiner: level " + std::to_string(level) +
                        " cannot be interpolated (refined levels 1.." +
                        std::to_string(refiner.GetMaxLevel()) + ")");
}

void checkChannel(PolarRefiner const& refiner, int channel) {
    if (channel < 0 || channel >= refiner.GetNumFVarChannels())
        throw Error(refiner.GetControlMesh().name, 0,
                    "PrimvarRefiner: face-varying channel " + std::to_string(channel) +
                        " does not exist (the mesh has " +
                        std::to_string(refiner.GetNumFVarChannels()) + ")");
}

// Records the rows Far's PrimvarRefiner writes (each row: Clear, then its
// AddWithWeight calls on source elements).
struct RowsRecorder {
    std::vector<std::vector<std::pair<int, double>>> rows;
    struct Src {
        int index;
    };
    struct SrcArray {
        Src operator[](int i) const { return Src{i}; }
    };
    struct Row {
        std::vector<std::pair<int, double>>* r;
        void Clear() { r->clear(); }
        void AddWithWeight(Src const& s, double w) { r->emplace_back(s.index, w); }
    };
    struct RowArray {
        RowsRecorder* rec;
        Row operator[](int i) { return Row{&rec->rows[i]}; }
    };
};

// Channel \p channel's limit rows at level L over its extended space: Far's
// LimitFaceVarying on level L's topology, the pole values of the continuous
// configurations by eq. (32) on the pole value and the channel's moments.
SparseRows faceVaryingLimitRows(PolarRefiner const& refiner, int channel, int L) {
    PolarLevel const& lev = refiner.GetLevelData(L);
    PolarFVarLevel const& fv = lev.fvar[channel];
    ControlMesh const& mesh = refiner.GetControlMesh();
    std::unique_ptr<Far::TopologyRefiner> far = CreateFarRefiner(lev, mesh.sdcOptions, mesh.name);
    RowsRecorder rec;
    rec.rows.resize(fv.numValues);
    RowsRecorder::RowArray dst{&rec};
    Far::PrimvarRefinerReal<double>(*far).LimitFaceVarying(RowsRecorder::SrcArray{}, dst, channel);
    FourierRow jet = PoleJet::DerivativeRow(0);
    for (size_t i = 0; i < fv.configs.size(); ++i) {
        auto& row = rec.rows[fv.configs[i].pole];
        row.assign(1, {fv.configs[i].pole, jet.pole});
        for (int k = 0; k < kNumMoments; ++k)
            row.emplace_back(fv.GetMomentIndex((int)i, k), jet.moment[k]);
    }
    // Far may name a column twice in a row: merged in arrival order.
    SparseRows S;
    S.numColumns = fv.GetExtendedSize();
    std::vector<int> slot(S.numColumns, -1);
    for (auto const& row : rec.rows) {
        int first = (int)S.indices.size();
        for (auto const& e : row) {
            if (slot[e.first] >= first) {
                S.weights[slot[e.first]] += e.second;
            } else {
                slot[e.first] = (int)S.indices.size();
                S.Add(e.first, e.second);
            }
        }
        S.EndRow();
    }
    return S;
}

}  // namespace

PrimvarRows InterpolationRows(PolarRefiner const& refiner, int level, int kind, int channel) {
    checkInterpolationLevel(refiner, level);
    PolarLevel const& from = refiner.GetLevelData(level - 1);
    PolarLevel const& to = refiner.GetLevelData(level);
    PrimvarRows r;
    if (kind == 0) {
        r.shared = &refiner.GetLevelOperator(level - 1);
        r.numRows = to.numVertices;
        r.numPoints = from.numVertices;
        r.moments = MomentRows(r.numPoints, from.poles);
    } else if (kind == 1) {
        r.shared = &refiner.GetVaryingLevelOperator(level - 1);
        r.numRows = to.numVertices;
        r.numPoints = from.numVertices;
        r.moments.numColumns = r.numPoints;
    } else {
        checkChannel(refiner, channel);
        r.shared = &refiner.GetFVarLevelOperator(channel, level - 1);
        r.numRows = to.fvar[channel].numValues;
        r.numPoints = from.fvar[channel].numValues;
        r.moments = MomentRows(r.numPoints, from.fvar[channel].configs);
    }
    return r;
}

PrimvarRows LimitRowsOfLastLevel(PolarRefiner const& refiner, int channel) {
    int L = refiner.GetMaxLevel();
    PolarLevel const& lev = refiner.GetLevelData(L);
    PrimvarRows r;
    if (channel < 0) {
        LimitRows lr = CreateLimitRows(refiner, L);
        r.owned = std::move(lr.position);
        r.tan1 = std::move(lr.du);
        r.tan2 = std::move(lr.dv);
        r.numRows = r.numPoints = lev.numVertices;
        r.moments = MomentRows(r.numPoints, lev.poles);
        return r;
    }
    checkChannel(refiner, channel);
    r.owned = faceVaryingLimitRows(refiner, channel, L);
    r.numRows = r.numPoints = lev.fvar[channel].numValues;
    r.moments = MomentRows(r.numPoints, lev.fvar[channel].configs);
    return r;
}

}  // namespace internal
}  // namespace far_polar
