//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#include "far_polar/polarStencilTableFactory.h"

#include "farTables.h"
#include "far_polar/error.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarScheme.h"

#include <algorithm>
#include <string>

namespace far_polar {

namespace {

namespace Far = OpenSubdiv::Far;

}  // namespace

PolarBufferLayout::PolarBufferLayout(PolarRefiner const& refiner, int level) {
    if (level < 0)
        level = refiner.GetMaxLevel();
    FAR_POLAR_CHECK(level <= refiner.GetMaxLevel(), "PolarBufferLayout: refine first");
    int offset = 0;
    for (int m = 0; m <= level; ++m) {
        internal::PolarLevel const& L = refiner.GetLevelData(m);
        levelOffset.push_back(offset);
        numVertices.push_back(L.numVertices);
        numMoments.push_back(L.GetNumMoments());
        offset += L.GetExtendedSize();
    }
    totalSize = offset;
}

namespace {

/// The operators of one kind of data (vertex, varying, one face-varying
/// channel) that the stencil chains are made of: per level the points and the
/// moments of the extended space, the Fourier rows (control points -> level-0
/// moments; none for varying data) and the level operators.
struct OperatorSource {
    std::vector<int> numPoints, numMoments;  // levels 0 .. L
    SparseRows const* fourier = nullptr;
    std::vector<SparseRows const*> ops;  // level m -> m+1, m < L
    SparseRows noFourier;                // varying data: no moments
    // Pole preparation: original control points -> level-0 points (null without one).
    SparseRows const* prep = nullptr;
    int Extended(int m) const { return numPoints[m] + numMoments[m]; }
    int NumControl() const { return prep ? prep->numColumns : numPoints[0]; }
};

OperatorSource vertexSource(PolarRefiner const& refiner, int level) {
    OperatorSource src;
    for (int m = 0; m <= level; ++m) {
        src.numPoints.push_back(refiner.GetLevelData(m).numVertices);
        src.numMoments.push_back(refiner.GetLevelData(m).GetNumMoments());
        if (m < level)
            src.ops.push_back(&refiner.GetLevelOperator(m));
    }
    src.fourier = &refiner.GetFourierOperator();
    if (PreparedCage const* p = refiner.GetPreparation())
        src.prep = &p->vertexOperator;
    return src;
}

OperatorSource faceVaryingSource(PolarRefiner const& refiner, int channel, int level) {
    if (channel < 0 || channel >= refiner.GetNumFVarChannels())
        throw Error(refiner.GetControlMesh().name, 0,
                    "PolarStencilTableFactory: face-varying channel " + std::to_string(channel) +
                        " does not exist (the mesh has " +
                        std::to_string(refiner.GetNumFVarChannels()) + ")");
    OperatorSource src;
    for (int m = 0; m <= level; ++m) {
        internal::PolarFVarLevel const& f = refiner.GetLevelData(m).fvar[channel];
        src.numPoints.push_back(f.numValues);
        src.numMoments.push_back(f.GetNumMoments());
        if (m < level)
            src.ops.push_back(&refiner.GetFVarLevelOperator(channel, m));
    }
    src.fourier = &refiner.GetFVarFourierOperator(channel);
    if (PreparedCage const* p = refiner.GetPreparation())
        src.prep = &p->fvarOperators[channel];
    return src;
}

// Returned by value: the Fourier pointer refers to the member.
std::unique_ptr<OperatorSource> varyingSource(PolarRefiner const& refiner, int level) {
    std::unique_ptr<OperatorSource> src(new OperatorSource());
    for (int m = 0; m <= level; ++m) {
        src->numPoints.push_back(refiner.GetLevelData(m).numVertices);
        src->numMoments.push_back(0);
        if (m < level)
            src->ops.push_back(&refiner.GetVaryingLevelOperator(m));
    }
    src->noFourier.numColumns = src->numPoints[0];
    src->noFourier.offsets.assign(1, 0);
    src->fourier = &src->noFourier;
    if (PreparedCage const* p = refiner.GetPreparation())
        src->prep = &p->vertexOperator;
    return src;
}

SparseRows extendedControl(OperatorSource const& src) {
    SparseRows const& F = *src.fourier;
    SparseRows E;
    int nv = src.numPoints[0];
    E.numColumns = nv;
    E.offsets.reserve(nv + F.GetNumRows() + 1);
    for (int v = 0; v < nv; ++v) {
        E.Add(v, 1.0);
        E.EndRow();
    }
    for (int r = 0; r < F.GetNumRows(); ++r) {
        for (int k = F.offsets[r]; k < F.offsets[r + 1]; ++k)
            E.Add(F.indices[k], F.weights[k]);
        E.EndRow();
    }
    // With a pole preparation: from the original control points.
    if (src.prep)
        E = Compose(E, *src.prep);
    return E;
}

SparseRows composeLevels(OperatorSource const& src, int level, double dropTolerance) {
    // Identity on S_0, then each level's operator.
    SparseRows W;
    int n0 = src.Extended(0);
    W.numColumns = n0;
    for (int i = 0; i < n0; ++i) {
        W.Add(i, 1.0);
        W.EndRow();
    }
    for (int m = 0; m < level; ++m)
        W = Compose(*src.ops[m], W, dropTolerance);
    return W;
}

}  // namespace

SparseRows ExtendedControlOperator(PolarRefiner const& refiner) {
    return extendedControl(vertexSource(refiner, 0));
}

SparseRows ComposeLevels(PolarRefiner const& refiner, int level, double dropTolerance) {
    FAR_POLAR_CHECK(level >= 0 && level <= refiner.GetMaxLevel(), "ComposeLevels: refine first");
    return composeLevels(vertexSource(refiner, level), level, dropTolerance);
}

namespace internal {

template <typename REAL>
std::unique_ptr<FarStencilTableReal<REAL> const> TableFromRows(SparseRows const& rows) {
    std::vector<int> sizes, offsets;
    FarRowLayout(rows, &sizes, &offsets);
    return std::unique_ptr<FarStencilTableReal<REAL> const>(new OwnedStencilTable<REAL>(
        rows.numColumns, std::move(sizes), std::move(offsets), std::vector<int>(rows.indices),
        internal::ToReal<REAL>(rows.weights)));
}

template <typename REAL>
std::unique_ptr<FarLimitStencilTableReal<REAL> const> LimitTableFromRows(
    SparseRows const& value, std::vector<double> const& du, std::vector<double> const& dv,
    std::vector<double> const& duu, std::vector<double> const& duv,
    std::vector<double> const& dvv) {
    size_t n = value.weights.size();
    auto fits = [n](std::vector<double> const& d) { return d.size() == n; };
    auto fitsOrEmpty = [n](std::vector<double> const& d) { return d.empty() || d.size() == n; };
    FAR_POLAR_CHECK(fits(du) && fits(dv) && fitsOrEmpty(duu) && fitsOrEmpty(duv) &&
                        fitsOrEmpty(dvv) && duu.empty() == dvv.empty() &&
                        duu.empty() == duv.empty(),
                    "LimitTableFromRows: derivative weights must match the value weights");
    std::vector<int> sizes, offsets;
    FarRowLayout(value, &sizes, &offsets);
    return std::unique_ptr<FarLimitStencilTableReal<REAL> const>(new OwnedLimitStencilTable<REAL>(
        value.numColumns, sizes, offsets, value.indices, ToReal<REAL>(value.weights),
        ToReal<REAL>(du), ToReal<REAL>(dv), ToReal<REAL>(duu), ToReal<REAL>(duv),
        ToReal<REAL>(dvv)));
}

template std::unique_ptr<FarStencilTableReal<float> const> TableFromRows<float>(SparseRows const&);
template std::unique_ptr<FarStencilTableReal<double> const> TableFromRows<double>(
    SparseRows const&);
#define FAR_POLAR_LIMIT_FROM_ROWS(REAL)                                                      \
    template std::unique_ptr<FarLimitStencilTableReal<REAL> const> LimitTableFromRows<REAL>( \
        SparseRows const&, std::vector<double> const&, std::vector<double> const&,           \
        std::vector<double> const&, std::vector<double> const&, std::vector<double> const&);
FAR_POLAR_LIMIT_FROM_ROWS(float)
FAR_POLAR_LIMIT_FROM_ROWS(double)
#undef FAR_POLAR_LIMIT_FROM_ROWS

}  // namespace internal

namespace {

/// S_0 -> level-L points (the first numPoints rows of composeLevels()), or
/// control -> level L when \p flatten.
SparseRows composedRows(OperatorSource const& src, int level, bool flatten, double drop) {
    SparseRows W = composeLevels(src, level, drop);
    // Keep the level-L point rows only.
    int nv = src.numPoints[level];
    W.offsets.resize(nv + 1);
    W.indices.resize(W.offsets.back());
    W.weights.resize(W.offsets.back());
    if (flatten)
        W = Compose(W, extendedControl(src), drop);
    return W;
}

template <typename REAL>
void appendStage(PolarStencilChainReal<REAL>& chain,
                 std::unique_ptr<FarStencilTableReal<REAL> const> table, int src, int dst) {
    if (table->GetNumStencils() == 0)
        return;
    PolarStencilStageReal<REAL> s;
    s.table = std::move(table);
    s.srcOffset = src;
    s.dstOffset = dst;
    chain.stages.push_back(std::move(s));
}

/// The stages and offsets of \p layout; returns the operator from the limit
/// table's source range to S_L (empty: the source is S_L itself).
template <typename REAL>
SparseRows buildStages(OperatorSource const& src, StencilLayout layout, int level, double drop,
                       bool limit, PolarStencilChainReal<REAL>& chain) {
    int V0 = src.numPoints[0], M0 = src.numMoments[0], VL = src.numPoints[level];
    auto fourier = [&] { return internal::TableFromRows<REAL>(*src.fourier); };
    SparseRows toLimitSource;
    switch (layout) {
        case StencilLayout::Composed:
            appendStage(chain, fourier(), 0, V0);
            appendStage(chain, internal::TableFromRows<REAL>(composedRows(src, level, false, drop)),
                        0, V0 + M0);
            chain.outputOffset = V0 + M0;
            chain.bufferSize = V0 + M0 + VL;
            chain.limitSrcOffset = 0;
            if (limit)
                toLimitSource = composeLevels(src, level, drop);
            break;
        case StencilLayout::Flattened:
            appendStage(chain, internal::TableFromRows<REAL>(composedRows(src, level, true, drop)),
                        0, src.NumControl());
            chain.outputOffset = src.NumControl();
            chain.bufferSize = src.NumControl() + VL;
            chain.limitSrcOffset = 0;
            if (limit)
                toLimitSource =
                    Compose(composeLevels(src, level, drop), extendedControl(src), drop);
            break;
        case StencilLayout::PerLevel: {
            std::vector<int> offset(level + 2, 0);
            for (int m = 0; m <= level; ++m)
                offset[m + 1] = offset[m] + src.Extended(m);
            appendStage(chain, fourier(), 0, V0);
            for (int m = 0; m < level; ++m)
                appendStage(chain, internal::TableFromRows<REAL>(*src.ops[m]), offset[m],
                            offset[m + 1]);
            chain.outputOffset = offset[level];
            chain.bufferSize = offset[level + 1];
            chain.limitSrcOffset = offset[level];
            break;
        }
        default:
            throw Error("PolarStencilTableFactory: unknown layout " +
                        std::to_string((unsigned)layout));
    }
    return toLimitSource;
}

/// A pole preparation in front of a Composed or PerLevel chain of the
/// prepared cage: the original control points first, then the chain as it
/// was, shifted behind them, with the preparation operator as its first stage.
template <typename REAL>
void prependPreparation(SparseRows const& prep, PolarStencilChainReal<REAL>& chain) {
    int shift = prep.numColumns;
    for (auto& s : chain.stages) {
        s.srcOffset += shift;
        s.dstOffset += shift;
    }
    PolarStencilStageReal<REAL> first;
    first.table = internal::TableFromRows<REAL>(prep);
    first.srcOffset = 0;
    first.dstOffset = shift;
    chain.stages.insert(chain.stages.begin(), std::move(first));
    chain.outputOffset += shift;
    chain.limitSrcOffset += shift;
    chain.bufferSize += shift;
}

/// Limit stencils of the level-L vertices over the range \p toLimitSource maps to S_L.
template <typename REAL>
std::unique_ptr<FarLimitStencilTableReal<REAL> const> limitTable(PolarRefiner const& refiner,
                                                                 int level,
                                                                 SparseRows const& toLimitSource,
                                                                 bool secondDerivatives,
                                                                 std::vector<LimitKind>* kind) {
    LimitRows rows = CreateLimitRows(refiner, level);
    *kind = rows.kind;
    int nd = secondDerivatives ? 5 : 2;
    std::vector<double> const* d[5] = {&rows.du, &rows.dv, &rows.duu, &rows.duv, &rows.dvv};
    SparseRows pos = rows.position;
    std::vector<std::vector<double>> w(5);
    for (int k = 0; k < nd; ++k) {
        SparseRows dk = rows.position;
        dk.weights = *d[k];
        // Keep explicit zeros (tolerance -1) so that all share one sparsity.
        if (toLimitSource.GetNumRows() > 0)
            dk = Compose(dk, toLimitSource, -1.0);
        w[k] = std::move(dk.weights);
    }
    if (toLimitSource.GetNumRows() > 0)
        pos = Compose(pos, toLimitSource, -1.0);
    return internal::LimitTableFromRows<REAL>(pos, w[0], w[1], w[2], w[3], w[4]);
}

}  // namespace

template <typename REAL>
typename PolarStencilTableFactoryReal<REAL>::Chain PolarStencilTableFactoryReal<REAL>::Create(
    PolarRefiner const& refiner, Options const& options) {
    int level = options.level < 0 ? refiner.GetMaxLevel() : options.level;
    if (level > refiner.GetMaxLevel())
        throw Error("PolarStencilTableFactory: level " + std::to_string(level) +
                    " is not refined (the refiner's max level is " +
                    std::to_string(refiner.GetMaxLevel()) + ")");
    Chain chain;
    chain.layout = options.layout;
    chain.level = level;
    chain.interpolationMode = options.interpolationMode;
    chain.fvarChannel = options.fvarChannel;
    std::unique_ptr<OperatorSource> varying;
    OperatorSource faceVarying, vertex;
    OperatorSource const* src = &vertex;
    switch (options.interpolationMode) {
        case Options::Mode::INTERPOLATE_VERTEX:
            vertex = vertexSource(refiner, level);
            break;
        case Options::Mode::INTERPOLATE_VARYING:
            varying = varyingSource(refiner, level);
            src = varying.get();
            break;
        case Options::Mode::INTERPOLATE_FACE_VARYING:
            faceVarying = faceVaryingSource(refiner, options.fvarChannel, level);
            src = &faceVarying;
            break;
        default:
            throw Error("PolarStencilTableFactory: unknown interpolation mode " +
                        std::to_string((int)options.interpolationMode));
    }
    if (options.limitStencils && options.interpolationMode != Options::Mode::INTERPOLATE_VERTEX)
        throw Error(refiner.GetControlMesh().name, 0,
                    "PolarStencilTableFactory: limit stencils are made for vertex data only");
    chain.numControlVertices = src->NumControl();
    chain.numOutputVertices = src->numPoints[level];
    SparseRows toLimitSource = buildStages(*src, options.layout, level, options.dropTolerance,
                                           options.limitStencils, chain);
    if (src->prep && options.layout != StencilLayout::Flattened)
        prependPreparation(*src->prep, chain);
    if (options.limitStencils)
        chain.limit = limitTable<REAL>(refiner, level, toLimitSource,
                                       options.limitSecondDerivatives, &chain.limitKind);
    return chain;
}

template <typename REAL>
std::vector<REAL> PolarStencilChainReal<REAL>::Evaluate(std::vector<REAL> const& control,
                                                        int stride) const {
    FAR_POLAR_CHECK(stride > 0 && control.size() == (size_t)stride * numControlVertices,
                    "PolarStencilChain::Evaluate: stride values per control point");
    std::vector<REAL> buffer((size_t)stride * bufferSize, REAL(0));
    std::copy(control.begin(), control.end(), buffer.begin());
    for (Stage const& s : stages) {
        Table const& t = *s.table;
        auto const& sizes = t.GetSizes();
        auto const& offsets = t.GetOffsets();
        auto const& idx = t.GetControlIndices();
        auto const& w = t.GetWeights();
        REAL const* src = buffer.data() + (size_t)stride * s.srcOffset;
        REAL* dst = buffer.data() + (size_t)stride * s.dstOffset;
        for (int r = 0; r < t.GetNumStencils(); ++r) {
            REAL* out = dst + (size_t)stride * r;
            for (int c = 0; c < stride; ++c)
                out[c] = 0;
            for (int k = offsets[r]; k < offsets[r] + sizes[r]; ++k) {
                REAL const* in = src + (size_t)stride * idx[k];
                for (int c = 0; c < stride; ++c)
                    out[c] += w[k] * in[c];
            }
        }
    }
    return buffer;
}

template <typename REAL>
std::vector<REAL> PolarStencilChainReal<REAL>::EvaluateOutput(std::vector<REAL> const& control,
                                                              int stride) const {
    std::vector<REAL> all = Evaluate(control, stride);
    auto first = all.begin() + (size_t)stride * outputOffset;
    return std::vector<REAL>(first, first + (size_t)stride * numOutputVertices);
}

template <typename REAL>
std::unique_ptr<typename PolarStencilTableFactoryReal<REAL>::LimitTable const>
PolarStencilTableFactoryReal<REAL>::CreatePoleLimitTable(PolarRefiner const& refiner) {
    // Rows over S_0 (pole + moments), then flattened onto the control vertices.
    internal::PolarLevel const& L0 = refiner.GetLevelData(0);
    int np = (int)L0.poles.size();
    std::array<std::vector<double>, 6> d;  // value, du, dv, duu, duv, dvv per entry
    SparseRows pattern;
    pattern.numColumns = L0.GetExtendedSize();
    std::array<FourierRow, 6> jet;  // value, du, dv, duu, duv, dvv of eq. (32)
    for (int w = 0; w < 6; ++w)
        jet[w] = PoleJet::DerivativeRow(w);
    for (int c = 0; c < np; ++c) {
        // entries: pole, then the five moments
        pattern.Add(L0.poles[c].pole, 0.0);
        for (int w = 0; w < 6; ++w)
            d[w].push_back(jet[w].pole);
        for (int k = 0; k < kNumMoments; ++k) {
            pattern.Add(L0.GetMomentIndex(c, k), 0.0);
            for (int w = 0; w < 6; ++w)
                d[w].push_back(jet[w].moment[k]);
        }
        pattern.EndRow();
    }
    // Flatten each derivative onto the control vertices with the same sparsity.
    SparseRows E = ExtendedControlOperator(refiner);
    std::array<SparseRows, 6> flat;
    for (int w = 0; w < 6; ++w) {
        SparseRows rows = pattern;
        rows.weights = d[w];
        flat[w] = Compose(rows, E, -1.0);  // keep zeros: one sparsity for all six
    }
    return internal::LimitTableFromRows<REAL>(flat[0], flat[1].weights, flat[2].weights,
                                              flat[3].weights, flat[4].weights, flat[5].weights);
}

template struct PolarStencilChainReal<float>;
template struct PolarStencilChainReal<double>;
template class PolarStencilTableFactoryReal<float>;
template class PolarStencilTableFactoryReal<double>;

}  // namespace far_polar
