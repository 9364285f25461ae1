//
// far_polar tutorial 2.2 -- the limit surface at ptex locations (face, s, t)
// as limit stencils, with derivatives in Far's ptex convention.
//
//------------------------------------------------------------------------------
// Tutorial description:
//
// Far's LimitStencilTableFactory turns a list of ptex locations -- a ptex face
// and (s, t) in [0, 1]^2 -- into one limit stencil per location: weights on the
// control vertices for the position and its derivatives. Applied to any
// primvar of the control mesh, a stencil gives its limit at that location
// (particles scattered on a surface, hair roots, texture-space sampling).
//
// far_polar::LimitStencilTableFactoryReal<double> takes the same
// LocationArrays and Options and returns the same Far::LimitStencilTableReal:
// the stencils are the exact C^2PS limit, and their derivatives are with
// respect to ptex (s, t) in Far's convention everywhere -- on a quad its own
// (s, t), on a sub-face of a non-quad twice the sub-face's (s, t), and so also
// in the corners of the fan triangles at a pole, where the limit surface is
// made of polar patches with their own radial and angular coordinates (the
// factory converts; nothing is left to the caller).
//
// The program reads an OBJ (default data/globe.obj), scatters random
// locations over every ptex face, creates the stencils with first
// derivatives, applies them to the control positions, and checks
//   - the derivatives against central differences of the positions in ptex
//     (s, t), with Far's factor 2 on sub-faces (relative error <= 1e-6),
//     including the pole corners (off their diagonal s = t, where the polar
//     parametrization has a kink);
//   - at the ptex locations of the level-2 vertices, the positions against
//     the vertex limits of far_polar::CreateLimitRows (<= 1e-12 of the size).
// It exits 1 when a check fails.
//
#include <far_polar/error.h>
#include <far_polar/limitStencilTableFactory.h>
#include <far_polar/objIO.h>
#include <far_polar/polarLimit.h>
#include <far_polar/polarPatchMap.h>
#include <far_polar/polarPatchTableFactory.h>
#include <far_polar/polarRefiner.h>
#include <far_polar/primvarRefiner.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

namespace Far = OpenSubdiv::Far;
using Factory = far_polar::LimitStencilTableFactoryReal<double>;

// Position and first derivatives (9 doubles) of every stencil.
static std::vector<double> ApplyStencils(Far::LimitStencilTableReal<double> const& T,
                                         std::vector<double> const& control) {
    std::vector<double> out(9 * (size_t)T.GetNumStencils(), 0.0);
    std::vector<double> const* w[3] = {&T.GetWeights(), &T.GetDuWeights(), &T.GetDvWeights()};
    for (int i = 0; i < T.GetNumStencils(); ++i)
        for (int k = 0; k < T.GetSizes()[i]; ++k) {
            int o = T.GetOffsets()[i] + k, src = T.GetControlIndices()[o];
            for (int d = 0; d < 3; ++d)
                for (int c = 0; c < 3; ++c)
                    out[9 * (size_t)i + 3 * d + c] += (*w[d])[o] * control[3 * (size_t)src + c];
        }
    return out;
}

int main(int argc, char** argv) {
    char const* path = argc > 1 ? argv[1] : "data/globe.obj";
    try {
        far_polar::ControlMesh mesh = far_polar::ReadObj(path);
        far_polar::PolarRefiner refiner(mesh);
        double lo = 1e300, hi = -1e300;
        for (double x : mesh.positions)
            lo = std::min(lo, x), hi = std::max(hi, x);

        // Five locations per sample: (s, t) and its four neighbours at +-h.
        std::vector<int> ptexFace, faceSize;
        for (size_t f = 0; f < mesh.faceSizes.size(); ++f) {
            int n = mesh.faceSizes[f];
            ptexFace.insert(ptexFace.end(), n == 4 ? 1 : n, (int)f);
        }
        std::mt19937 rng(2026);
        std::uniform_real_distribution<double> U(0.02, 0.98);
        double h = 1e-6;
        int perFace = 4;
        std::vector<double> s, t;
        for (size_t p = 0; p < ptexFace.size(); ++p)
            for (int i = 0; i < perFace; ++i) {
                double a, b;
                do {
                    a = U(rng), b = U(rng);
                } while (std::fabs(a - b) < 0.02);
                double ds[5] = {0, h, -h, 0, 0}, dt[5] = {0, 0, 0, h, -h};
                for (int k = 0; k < 5; ++k)
                    s.push_back(a + ds[k]), t.push_back(b + dt[k]);
            }
        Factory::LocationArrayVec locations;
        for (size_t p = 0; p < ptexFace.size(); ++p) {
            Factory::LocationArray A;
            A.ptexIdx = (int)p;
            A.numLocations = 5 * perFace;
            A.s = &s[p * 5 * perFace];
            A.t = &t[p * 5 * perFace];
            locations.push_back(A);
        }
        Factory::Options options;  // first derivatives on, as Far's
        std::unique_ptr<Far::LimitStencilTableReal<double> const> table(
            Factory::Create(refiner, locations, options));
        std::vector<double> x = ApplyStencils(*table, mesh.positions);

        double worst = 0.0;
        for (size_t p = 0; p < ptexFace.size(); ++p) {
            double factor = mesh.faceSizes[ptexFace[p]] == 4 ? 1.0 : 2.0;  // Far's sub-face scale
            for (int i = 0; i < perFace; ++i) {
                double const* X = &x[9 * (5 * (p * perFace + i))];
                for (int dir = 0; dir < 2; ++dir) {
                    double const* Xp = X + 9 * (1 + 2 * dir);
                    double const* Xm = X + 9 * (2 + 2 * dir);
                    double err = 0.0, len = 0.0;
                    for (int c = 0; c < 3; ++c) {
                        double fd = factor * (Xp[c] - Xm[c]) / (2 * h), D = X[3 + 3 * dir + c];
                        err += (fd - D) * (fd - D);
                        len += D * D;
                    }
                    worst = std::max(worst, std::sqrt(err / len));
                }
            }
        }

        // The level-2 vertices' limits, at their ptex locations.
        int L = 2;
        refiner.RefineUniform(L);
        auto patches = far_polar::PolarPatchTableFactory::Create(refiner);
        std::vector<far_polar::PtexLocation> loc =
            far_polar::ComputeVertexLocations(refiner, *patches, L);
        far_polar::VertexLimits lim =
            far_polar::EvaluateLimits(far_polar::CreateLimitRows(refiner, L),
                                      far_polar::RefineExtended(refiner, mesh.positions, L));
        std::vector<double> vs, vt;
        Factory::LocationArrayVec vertexLocations;
        for (far_polar::PtexLocation const& l : loc)
            vs.push_back(l.u), vt.push_back(l.v);
        for (size_t v = 0; v < loc.size(); ++v) {
            Factory::LocationArray A;
            A.ptexIdx = loc[v].face;
            A.numLocations = 1;
            A.s = &vs[v];
            A.t = &vt[v];
            vertexLocations.push_back(A);
        }
        std::unique_ptr<Far::LimitStencilTableReal<double> const> vtable(
            Factory::Create(refiner, vertexLocations, options));
        std::vector<double> y = ApplyStencils(*vtable, mesh.positions);
        double posDiff = 0.0;
        int compared = 0;
        for (size_t v = 0; v < loc.size(); ++v) {
            if (lim.kind[v] == far_polar::LimitKind::Catmark)
                continue;  // Far's limit masks: not the exact limit at irregular vertices
            ++compared;
            for (int c = 0; c < 3; ++c)
                posDiff = std::max(posDiff, std::fabs(y[9 * v + c] - lim.position[3 * v + c]));
        }

        std::printf("%s: %zu ptex faces, %d stencils with first derivatives\n", path,
                    ptexFace.size(), table->GetNumStencils());
        std::printf("derivatives vs central differences in ptex (s, t): %.2e (relative)\n", worst);
        std::printf("level-%d vertex limits: %d compared, max |P - limit| %.2e of the size\n", L,
                    compared, posDiff / (hi - lo));
        bool ok = worst <= 1e-6 && posDiff <= 1e-12 * (hi - lo) && compared > 0;
        std::printf("%s\n", ok ? "ok" : "FAILED");
        return ok ? 0 : 1;
    } catch (far_polar::Error const& e) {
        std::fprintf(stderr, "tutorial_2_2: %s\n", e.what());
        return 2;
    }
}
