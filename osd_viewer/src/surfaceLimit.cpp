//
// far_polar osd_viewer -- the limit surface from the patch table, tessellated
// on the CPU through Osd::CpuEvaluator::EvalPatches (--display limit).
//
#include "surface.h"

#include <far_polar/error.h>
#include <far_polar/internal/polarPatchData.h>
#include <far_polar/internal/polarPatchLookup.h>
#include <far_polar/limitTessellation.h>
#include <far_polar/patchSampling.h>
#include <far_polar/polarLimit.h>
#include <far_polar/polarPatchTableFactory.h>
#include <far_polar/polePreparation.h>
#include <far_polar/refinePrimvars.h>

#include <opensubdiv/osd/bufferDescriptor.h>
#include <opensubdiv/osd/cpuEvaluator.h>

#include <array>
#include <chrono>
#include <cmath>

namespace far_polar {
namespace viewer {

namespace Osd = OpenSubdiv::Osd;

std::unique_ptr<Surface> Surface::CreateLimit(ControlMesh const& mesh, PolarRefiner::Scheme scheme,
                                              int rate, bool preparePoles, bool withUVs) {
    return std::unique_ptr<Surface>(
        new Surface(LimitTag{}, mesh, scheme, rate, preparePoles, withUVs));
}

Surface::Surface(LimitTag, ControlMesh const& mesh, PolarRefiner::Scheme scheme, int rate,
                 bool preparePoles, bool withUVs)
    : _rate(rate) {
    auto t0 = std::chrono::steady_clock::now();
    if (rate < 2)
        throw Error("limit tessellation rate must be at least 2");
    PolarRefiner::Options options;
    options.scheme = scheme;
    options.preparePoles = preparePoles;
    _refiner = std::make_unique<PolarRefiner>(mesh, options);
    _numControl = mesh.numVertices;
    PolarPatchTableOptions patchOptions;
    patchOptions.generateFVarTables = withUVs && !mesh.fvarChannels.empty();
    _patches = PolarPatchTableFactory::Create(*_refiner, patchOptions);
    _momentTable = _patches->CreateMomentStencilTable<float>();
    _localTable = _patches->CreateLocalPointStencilTable<float>();
    _points.reset(Osd::CpuVertexBuffer::Create(3, _patches->GetNumPoints()));
    buildLimitSamples();
    if (patchOptions.generateFVarTables)
        buildLimitUVs();
    _buildMs = MsSince(t0);
}

// The samples: an (R+1) x (R+1) grid on every ptex face (R = rate on the ptex
// face of a quad, rate / 2 on each sub-face of a non-quad, as TessellateLimit),
// not welded (each ptex face draws its own grid; shared edges agree to float
// rounding). Triangles follow the ptex (u, v) orientation of the face.
void Surface::buildLimitSamples() {
    PolarPatchMap map(*_patches);
    int const Nq = _rate + (_rate & 1), Ns = std::max(1, Nq / 2);
    std::vector<int> rate;
    for (int s : _refiner->GetLevelData(0).faceSizes) {
        if (s == 4)
            rate.push_back(Nq);
        else
            rate.insert(rate.end(), s, Ns);
    }
    for (int face = 0; face < _patches->GetNumPtexFaces() && face < (int)rate.size(); ++face) {
        int R = rate[face];
        PolarPatchTable::PatchHandle h;
        double s, t;
        if (!internal::FindPatchST(map, face, 0.5, 0.5, &h, &s, &t) || h.patchIndex < 0)
            continue;  // no patch (a hole face)
        int first = (int)_coords.coords.size();
        _gridStart.push_back(first);
        _gridRate.push_back(R);
        for (int i = 0; i <= R; ++i)
            for (int l = 0; l <= R; ++l) {
                double u = double(l) / R, v = double(i) / R;
                internal::FindPatchST(map, face, u, v, &h, &s, &t);
                _coords.coords.emplace_back(h, float(s), float(t));
                // The polar patches' derivatives are taken in double
                // (PolarPatchTable::Evaluate on double points): the ring
                // patches of level m span 2^-m of a control face, so in float
                // their second derivatives drown in the rounding of the
                // points (measured on the globe: K 3.6 and 8.7 instead of 1
                // at r = 1/16). Where a tangent vanishes (the pole, in a pole
                // corner's own (s, t)) normal and curvature come from ptex
                // (1e-4, 1e-4) of the corner (curvature is continuous there).
                int const kind =
                    internal::PolarPatchTableAccess::GetPtexRegions(*_patches)[face].kind;
                if (kind != 0) {
                    if (kind == 2 && u == 0.0 && v == 0.0)
                        internal::FindPatchST(map, face, 1e-4, 1e-4, &h, &s, &t);
                    _nudged.push_back(first + i * (R + 1) + l);
                    _nudgedCoords.push_back({h, s, t});
                }
            }
        for (int i = 0; i < R; ++i)
            for (int l = 0; l < R; ++l) {
                uint32_t a = first + i * (R + 1) + l, b = a + 1;
                uint32_t d = first + (i + 1) * (R + 1) + l, c = d + 1;
                _triangles.insert(_triangles.end(), {a, b, c, a, c, d});
                _edges.insert(_edges.end(), {a, b, a, d});
                if (l + 1 == R)
                    _edges.insert(_edges.end(), {b, c});
                if (i + 1 == R)
                    _edges.insert(_edges.end(), {d, c});
            }
    }
    _numVertices = (int)_coords.coords.size();
    _numFaces = (int)_triangles.size() / 6;
    for (auto& b : _limit)
        b.reset(Osd::CpuVertexBuffer::Create(3, (int)_coords.coords.size()));
}

// The UV corners of a limit surface: one per sample (its own vertex), the
// UV channel 0's limit there from the table's face-varying patches at the
// sample's PatchCoord. UVs do not move with the control points: evaluated once.
void Surface::buildLimitUVs() {
    auto t0 = std::chrono::steady_clock::now();
    std::vector<double> values = _patches->ComputeFVarPoints(RefineFaceVarying(*_refiner, 0, 0), 0);
    int const width = _patches->GetFVarValueWidth(0), n = (int)_coords.coords.size();
    std::vector<float> valuesf(values.begin(), values.end());
    std::unique_ptr<Osd::CpuVertexBuffer> src(
        Osd::CpuVertexBuffer::Create(width, (int)values.size() / width));
    src->UpdateData(valuesf.data(), 0, (int)values.size() / width);
    std::unique_ptr<Osd::CpuVertexBuffer> dst(Osd::CpuVertexBuffer::Create(2, n));
    Osd::BufferDescriptor srcDesc(0, 2, width), dstDesc(0, 2, 2);
    if (!Osd::CpuEvaluator::EvalPatchesFaceVarying(src.get(), srcDesc, dst.get(), dstDesc, n,
                                                   &_coords, _patches.get(), 0))
        throw Error("the limit surface's UVs could not be evaluated");
    float const* uv = dst->BindCpuBuffer();
    _cornerUV.assign(uv, uv + 2 * n);
    _cornerVertex.resize(n);
    for (int i = 0; i < n; ++i)
        _cornerVertex[i] = (uint32_t)i;
    _cornerTriangles = _triangles;
    _numUVValues = _refiner->GetLevelData(0).fvar[0].numValues;
    _uvMs = MsSince(t0);
}

void Surface::evaluateLimit(float const* control) {
    auto t0 = std::chrono::steady_clock::now();
    int const V0 = _patches->GetNumControlVertices(), M = _patches->GetNumMoments();
    // The patch table is over level 0: with a pole preparation, the prepared
    // cage's points (the preparation operator on the original control points).
    std::vector<double> level0 =
        PrepareControlPoints(*_refiner, std::vector<double>(control, control + 3 * _numControl));
    std::vector<float> level0f(level0.begin(), level0.end());
    _points->UpdateData(level0f.data(), 0, V0);
    Osd::BufferDescriptor src(0, 3, 3), dstM(3 * V0, 3, 3), dstL(3 * (V0 + M), 3, 3);
    if (M > 0)
        Osd::CpuEvaluator::EvalStencils(_points.get(), src, _points.get(), dstM,
                                        _momentTable.get());
    if (_patches->GetNumLocalPoints() > 0)
        Osd::CpuEvaluator::EvalStencils(_points.get(), src, _points.get(), dstL, _localTable.get());
    _refineMs = MsSince(t0);

    t0 = std::chrono::steady_clock::now();
    int const total = (int)_coords.coords.size();
    Osd::BufferDescriptor d(0, 3, 3);
    Osd::CpuEvaluator::EvalPatches(_points.get(), src, _limit[0].get(), d, _limit[1].get(), d,
                                   _limit[2].get(), d, _limit[3].get(), d, _limit[4].get(), d,
                                   _limit[5].get(), d, total, &_coords, _patches.get());
    int const n = _numVertices;
    float const* P = _limit[0]->BindCpuBuffer();
    float const* D[5];
    for (int k = 0; k < 5; ++k)
        D[k] = _limit[k + 1]->BindCpuBuffer();
    // The polar samples' derivatives, in double (PolarPatchTable::Evaluate).
    std::vector<int> nudgedOf(n, -1);
    std::vector<std::array<double, 15>> nudgedD(_nudged.size());
    // The point space in double: for these derivatives and, split into high
    // and low floats, for the GLSL path.
    std::vector<double> points = _patches->ComputePoints(level0);
    _pointsHiLo.resize(2 * points.size());
    for (size_t k = 0; k < points.size(); ++k) {
        float hi = float(points[k]);
        _pointsHiLo[k] = hi;
        _pointsHiLo[points.size() + k] = float(points[k] - double(hi));
    }
    if (!_nudged.empty()) {
        for (size_t k = 0; k < _nudged.size(); ++k) {
            NudgedCoord const& c = _nudgedCoords[k];
            double* o = nudgedD[k].data();
            double Pd[3];
            _patches->EvaluateAtPatchCoord(c.handle, c.s, c.t, points, Pd, o, o + 3, o + 6, o + 9,
                                           o + 12);
            nudgedOf[_nudged[k]] = (int)k;
        }
    }

    _values.positions.assign(P, P + 3 * n);
    _values.normals.assign(3 * n, 0.0f);
    _values.gaussian.assign(n, 0.0f);
    _values.mean.assign(n, 0.0f);
    _values.hasCurvature.assign(n, 0);
    for (size_t g = 0; g < _gridStart.size(); ++g) {
        int const first = _gridStart[g], R = _gridRate[g];
        for (int i = 0; i <= R; ++i)
            for (int l = 0; l <= R; ++l) {
                int const v = first + i * (R + 1) + l;
                std::array<double, 3> du, dv, duu, duv, dvv, nrm{0, 0, 0};
                for (int c = 0; c < 3; ++c) {
                    du[c] = D[0][3 * v + c], dv[c] = D[1][3 * v + c], duu[c] = D[2][3 * v + c];
                    duv[c] = D[3][3 * v + c], dvv[c] = D[4][3 * v + c];
                }
                if (nudgedOf[v] >= 0) {
                    double const* o = nudgedD[nudgedOf[v]].data();
                    for (int c = 0; c < 3; ++c) {
                        du[c] = o[c], dv[c] = o[3 + c], duu[c] = o[6 + c];
                        duv[c] = o[9 + c], dvv[c] = o[12 + c];
                    }
                }
                double K = 0, H = 0;
                bool ok = CurvatureFromDerivatives(du, dv, duu, duv, dvv, &K, &H, &nrm);
                // Orient the normal as the grid (ptex u x v): pole-corner patches
                // run in their own (s, t), which may turn the other way.
                auto at = [&](int ii, int ll) {
                    ii = std::min(std::max(ii, 0), R), ll = std::min(std::max(ll, 0), R);
                    return P + 3 * (first + ii * (R + 1) + ll);
                };
                float const *xu0 = at(i, l - 1), *xu1 = at(i, l + 1);
                float const *xv0 = at(i - 1, l), *xv1 = at(i + 1, l);
                double a[3], b[3];
                for (int c = 0; c < 3; ++c)
                    a[c] = xu1[c] - xu0[c], b[c] = xv1[c] - xv0[c];
                double gn[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                                a[0] * b[1] - a[1] * b[0]};
                double sign = 1.0;
                if (ok && nrm[0] * gn[0] + nrm[1] * gn[1] + nrm[2] * gn[2] < 0)
                    sign = -1.0;
                if (!ok) {
                    double len = std::sqrt(gn[0] * gn[0] + gn[1] * gn[1] + gn[2] * gn[2]);
                    for (int c = 0; c < 3; ++c)
                        nrm[c] = len > 0 ? gn[c] / len : 0.0;
                }
                for (int c = 0; c < 3; ++c)
                    _values.normals[3 * v + c] = float(sign * nrm[c]);
                if (ok && std::isfinite(K) && std::isfinite(H)) {
                    _values.gaussian[v] = float(K);
                    _values.mean[v] = float(-sign * H);  // shown convex-positive, as Surface
                    _values.hasCurvature[v] = 1;
                }
            }
    }
    _limitMs = MsSince(t0);
}

}  // namespace viewer
}  // namespace far_polar
