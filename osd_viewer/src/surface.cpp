//
// far_polar osd_viewer -- one scheme's refined surface, evaluated through Osd.
//
#include "surface.h"

#include <far_polar/polarLimit.h>
#include <far_polar/polarScheme.h>
#include <far_polar/polarStencilTableFactory.h>

#include <opensubdiv/osd/bufferDescriptor.h>
#include <opensubdiv/osd/cpuEvaluator.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <unordered_map>
#include <utility>

namespace far_polar {
namespace viewer {

namespace Osd = OpenSubdiv::Osd;

Surface::Surface(ControlMesh const& mesh, PolarRefiner::Scheme scheme, int level, bool withUVs,
                 bool preparePoles)
    : _level(level) {
    auto t0 = std::chrono::steady_clock::now();
    PolarRefiner::Options options;
    options.scheme = scheme;
    options.preparePoles = preparePoles;
    _refiner = std::make_unique<PolarRefiner>(mesh, options);
    _refiner->RefineUniform(level);
    _numControl = mesh.numVertices;
    internal::PolarLevel const& last = _refiner->GetLevelData(level);
    _numVertices = last.numVertices;
    _numFaces = last.GetNumFaces();

    // The chain [S_0 | ... | S_L]: control points (S_0's vertices) first, then the
    // Fourier pass fills S_0's moments, then each level table fills S_{m+1};
    // the limit stencils (with second derivatives) read S_L.
    PolarStencilTableFactory::Options chain;
    chain.layout = StencilLayout::PerLevel;
    chain.level = level;
    chain.limitStencils = true;
    chain.limitSecondDerivatives = true;
    _stencils = PolarStencilTableFactory::Create(*_refiner, chain);
    _chainSize = _stencils.bufferSize;
    _levelOffset = _stencils.outputOffset;
    _extendedSize = _stencils.limit->GetNumControlVertices();
    // A preparation is the chain's first stage: it writes S_0 behind the control points.
    _level0Offset = _refiner->GetPreparation() ? _numControl : 0;
    for (auto const& s : _stencils.stages)
        _steps.push_back({s.table.get(), s.srcOffset, s.dstOffset});

    _chain.reset(Osd::CpuVertexBuffer::Create(3, _chainSize));
    for (auto& b : _limit)
        b.reset(Osd::CpuVertexBuffer::Create(3, _numVertices));
    buildTopology();
    if (withUVs && !mesh.fvarChannels.empty())
        buildUVs(mesh);
    _buildMs = MsSince(t0);
}

void Surface::buildUVs(ControlMesh const& mesh) {
    // Channel 0's chain: the same per-level layout as the positions, over its
    // control values (two floats each: u, v), refined by Far's face-varying
    // rules and C2PS's where the channel is continuous at a pole.
    FVarChannel const& channel = mesh.fvarChannels[0];
    PolarStencilTableFactory::Options options;
    options.layout = StencilLayout::PerLevel;
    options.level = _level;
    options.interpolationMode = PolarStencilTableFactory::Options::Mode::INTERPOLATE_FACE_VARYING;
    options.fvarChannel = 0;
    PolarStencilChain chain = PolarStencilTableFactory::Create(*_refiner, options);
    _numUVValues = chain.numOutputVertices;

    auto t0 = std::chrono::steady_clock::now();
    std::unique_ptr<Osd::CpuVertexBuffer> buffer(Osd::CpuVertexBuffer::Create(2, chain.bufferSize));
    std::vector<float> control(2 * size_t(channel.numValues));
    for (int i = 0; i < channel.numValues; ++i)
        for (int c = 0; c < 2; ++c)
            control[2 * i + c] = float(channel.values[size_t(channel.width) * i + c]);
    buffer->UpdateData(control.data(), 0, channel.numValues);
    for (auto const& stage : chain.stages) {
        Osd::BufferDescriptor src(2 * stage.srcOffset, 2, 2), dst(2 * stage.dstOffset, 2, 2);
        Osd::CpuEvaluator::EvalStencils(buffer.get(), src, buffer.get(), dst, stage.table.get());
    }
    float const* values = buffer->BindCpuBuffer() + 2 * chain.outputOffset;
    _uvMs = MsSince(t0);

    // One corner per distinct (vertex, value) of the visible faces.
    internal::PolarLevel const& last = _refiner->GetLevelData(_level);
    std::vector<int> faceSizes, faceVertices, faceValues;
    GetVisibleFaces(last, faceSizes, faceVertices);
    GetVisibleFaceValues(last, 0, faceValues);
    std::unordered_map<uint64_t, uint32_t> cornerOf;
    std::vector<uint32_t> corners(faceVertices.size());
    for (size_t k = 0; k < faceVertices.size(); ++k) {
        uint64_t key = uint64_t(uint32_t(faceVertices[k])) << 32 | uint32_t(faceValues[k]);
        auto it = cornerOf.emplace(key, uint32_t(_cornerVertex.size()));
        if (it.second) {
            _cornerVertex.push_back(uint32_t(faceVertices[k]));
            _cornerUV.insert(_cornerUV.end(),
                             {values[2 * faceValues[k]], values[2 * faceValues[k] + 1]});
        }
        corners[k] = it.first->second;
    }
    int at = 0;
    for (int n : faceSizes) {  // the fans of buildTopology()
        for (int k = 1; k + 1 < n; ++k)
            _cornerTriangles.insert(_cornerTriangles.end(),
                                    {corners[at], corners[at + k], corners[at + k + 1]});
        at += n;
    }
}

Surface::~Surface() = default;

void Surface::buildTopology() {
    std::vector<int> faceSizes, faceVertices;  // hole faces left out
    GetVisibleFaces(_refiner->GetLevelData(_level), faceSizes, faceVertices);
    std::vector<std::pair<uint32_t, uint32_t>> edges;
    int at = 0;
    for (size_t f = 0; f < faceSizes.size(); ++f) {
        int n = faceSizes[f];
        int const* v = &faceVertices[at];
        for (int k = 1; k + 1 < n; ++k)
            _triangles.insert(_triangles.end(),
                              {uint32_t(v[0]), uint32_t(v[k]), uint32_t(v[k + 1])});
        for (int k = 0; k < n; ++k) {
            uint32_t a = v[k], b = v[(k + 1) % n];
            edges.emplace_back(std::min(a, b), std::max(a, b));
        }
        at += n;
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    _edges.reserve(2 * edges.size());
    for (auto const& e : edges)
        _edges.insert(_edges.end(), {e.first, e.second});
}

namespace {

double distance2(float const* a, float const* b) {
    double d2 = 0;
    for (int c = 0; c < 3; ++c)
        d2 += (double(a[c]) - b[c]) * (double(a[c]) - b[c]);
    return d2;
}

// The pole each level-L vertex \p P is re-evaluated about (-1: none): the
// nearest level-L pole of \p last within its control 2-link radius (from
// \p level0, the level-0 points, and \p base, the configurations at level 0).
std::vector<int> poleOwners(internal::PolarLevel const& base, internal::PolarLevel const& last,
                            float const* level0, float const* P, int numVertices) {
    std::vector<int> owner(numVertices, -1);
    std::vector<double> best(numVertices, 0.0);
    for (size_t j = 0; j < last.poles.size(); ++j) {
        PolarConfig const& pc = base.poles[j];
        double radius2 = 0;
        for (int v : pc.link2)
            radius2 = std::max(radius2, distance2(level0 + 3 * v, level0 + 3 * pc.pole));
        float const* pole = P + 3 * last.poles[j].pole;
        for (int i = 0; i < numVertices; ++i) {
            double const d2 = distance2(P + 3 * i, pole);
            if (d2 < radius2 && (owner[i] < 0 || d2 < best[i]))
                owner[i] = int(j), best[i] = d2;
        }
    }
    return owner;
}

}  // namespace

// The derivatives of the level-L vertices near each pole, again: the chain
// evaluated on the control points minus the level-L pole's position (so the
// level-m rings have coordinates of their own size and float keeps their
// digits), the limit stencils of those vertices summed in double. Near: within
// the pole's control 2-link radius of the level-L pole.
void Surface::refinePoleRegions(float const* control, std::vector<int>* slot,
                                std::vector<std::array<double, 15>>* derivs) {
    auto t0 = std::chrono::steady_clock::now();
    _numPoleRegionVertices = 0;
    slot->assign(_numVertices, -1);
    derivs->clear();
    internal::PolarLevel const& base = _refiner->GetLevelData(0);
    internal::PolarLevel const& last = _refiner->GetLevelData(_level);
    float const* P = _chain->BindCpuBuffer() + 3 * _levelOffset;
    float const* level0 = _chain->BindCpuBuffer() + 3 * _level0Offset;  // (prepared) S_0
    std::vector<int> owner;
    if (!last.poles.empty() && last.poles.size() == base.poles.size())
        owner = poleOwners(base, last, level0, P, _numVertices);
    auto const& L = *_stencils.limit;
    float const* W[5] = {L.GetDuWeights().data(), L.GetDvWeights().data(), L.GetDuuWeights().data(),
                         L.GetDuvWeights().data(), L.GetDvvWeights().data()};
    std::vector<float> shifted(3 * size_t(_numControl));
    for (int j = 0; j < (int)last.poles.size(); ++j) {
        if (std::find(owner.begin(), owner.end(), j) == owner.end())
            continue;
        // The chain about the level-L pole: control points minus its position.
        float const* origin = P + 3 * last.poles[j].pole;
        for (int v = 0; v < _numControl; ++v)
            for (int c = 0; c < 3; ++c)
                shifted[3 * v + c] = float(double(control[3 * v + c]) - origin[c]);
        if (!_local)
            _local.reset(Osd::CpuVertexBuffer::Create(3, _chainSize));
        _local->UpdateData(shifted.data(), 0, _numControl);
        for (EvalStep const& st : _steps) {
            Osd::BufferDescriptor src(3 * st.srcOffset, 3, 3), dst(3 * st.dstOffset, 3, 3);
            Osd::CpuEvaluator::EvalStencils(_local.get(), src, _local.get(), dst, st.table);
        }
        float const* X = _local->BindCpuBuffer() + 3 * _levelOffset;
        // The limit stencils of the pole's vertices, summed in double.
        for (int i = 0; i < _numVertices; ++i) {
            if (owner[i] != j)
                continue;
            (*slot)[i] = (int)derivs->size();
            derivs->emplace_back();
            double* o = derivs->back().data();
            std::fill(o, o + 15, 0.0);
            int const first = L.GetOffsets()[i], size = L.GetSizes()[i];
            for (int e = first; e < first + size; ++e) {
                float const* x = X + 3 * L.GetControlIndices()[e];
                for (int k = 0; k < 5; ++k)
                    for (int c = 0; c < 3; ++c)
                        o[3 * k + c] += double(W[k][e]) * double(x[c]);
            }
            ++_numPoleRegionVertices;
        }
    }
    _poleMs = MsSince(t0);
}

void Surface::Evaluate(float const* control) {
    if (IsLimit()) {
        evaluateLimit(control);
        return;
    }
    auto t0 = std::chrono::steady_clock::now();
    _chain->UpdateData(control, 0, _numControl);
    for (EvalStep const& s : _steps) {
        Osd::BufferDescriptor src(3 * s.srcOffset, 3, 3), dst(3 * s.dstOffset, 3, 3);
        Osd::CpuEvaluator::EvalStencils(_chain.get(), src, _chain.get(), dst, s.table);
    }
    _refineMs = MsSince(t0);

    t0 = std::chrono::steady_clock::now();
    Osd::BufferDescriptor src(3 * _levelOffset, 3, 3), dst(0, 3, 3);
    Osd::CpuEvaluator::EvalStencils(_chain.get(), src, _limit[0].get(), dst, _limit[1].get(), dst,
                                    _limit[2].get(), dst, _limit[3].get(), dst, _limit[4].get(),
                                    dst, _limit[5].get(), dst, _stencils.limit.get());

    int const n = _numVertices;
    float const* level = _chain->BindCpuBuffer() + 3 * _levelOffset;
    _values.positions.assign(level, level + 3 * n);
    _values.normals.assign(3 * n, 0.0f);
    _values.gaussian.assign(n, 0.0f);
    _values.mean.assign(n, 0.0f);
    _values.hasCurvature.assign(n, 0);
    float const* d[5];
    for (int k = 0; k < 5; ++k)
        d[k] = _limit[k + 1]->BindCpuBuffer();
    std::vector<int> slot;  // the vertex's derivatives about its pole, or -1
    std::vector<std::array<double, 15>> near;
    refinePoleRegions(control, &slot, &near);
    bool missingNormals = false;
    for (int i = 0; i < n; ++i) {
        std::array<double, 3> du, dv, duu, duv, dvv, nrm{0, 0, 0};
        for (int c = 0; c < 3; ++c) {
            du[c] = d[0][3 * i + c], dv[c] = d[1][3 * i + c], duu[c] = d[2][3 * i + c];
            duv[c] = d[3][3 * i + c], dvv[c] = d[4][3 * i + c];
        }
        if (slot[i] >= 0) {
            double const* o = near[slot[i]].data();
            for (int c = 0; c < 3; ++c) {
                du[c] = o[c], dv[c] = o[3 + c], duu[c] = o[6 + c];
                duv[c] = o[9 + c], dvv[c] = o[12 + c];
            }
        }
        double K = 0, H = 0;
        bool ok = CurvatureFromDerivatives(du, dv, duu, duv, dvv, &K, &H, &nrm);
        if (!ok) {
            // du x dv vanishes (or Far gave no tangents): take the mesh normal below.
            missingNormals = true;
        }
        for (int c = 0; c < 3; ++c)
            _values.normals[3 * i + c] = float(nrm[c]);
        if (ok && _stencils.limitKind[i] != LimitKind::Catmark && std::isfinite(K) &&
            std::isfinite(H)) {
            _values.gaussian[i] = float(K);
            _values.mean[i] = float(-H);  // far_polar: sphere < 0; shown convex-positive
            _values.hasCurvature[i] = 1;
        }
    }
    if (missingNormals) {
        // Area-weighted face normals of the refined mesh, only where the limit gave none.
        std::vector<float> acc(3 * n, 0.0f);
        float const* p = _values.positions.data();
        for (size_t t = 0; t < _triangles.size(); t += 3) {
            uint32_t a = _triangles[t], b = _triangles[t + 1], c = _triangles[t + 2];
            float e1[3], e2[3];
            for (int k = 0; k < 3; ++k)
                e1[k] = p[3 * b + k] - p[3 * a + k];
            for (int k = 0; k < 3; ++k)
                e2[k] = p[3 * c + k] - p[3 * a + k];
            float fn[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                           e1[0] * e2[1] - e1[1] * e2[0]};
            for (uint32_t v : {a, b, c})
                for (int k = 0; k < 3; ++k)
                    acc[3 * v + k] += fn[k];
        }
        for (int i = 0; i < n; ++i) {
            float* nn = &_values.normals[3 * i];
            if (nn[0] != 0 || nn[1] != 0 || nn[2] != 0)
                continue;
            float l = std::sqrt(acc[3 * i] * acc[3 * i] + acc[3 * i + 1] * acc[3 * i + 1] +
                                acc[3 * i + 2] * acc[3 * i + 2]);
            if (l > 0)
                for (int k = 0; k < 3; ++k)
                    nn[k] = acc[3 * i + k] / l;
        }
    }
    _limitMs = MsSince(t0);
}

}  // namespace viewer
}  // namespace far_polar
