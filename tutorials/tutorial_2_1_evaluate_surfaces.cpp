//
// far_polar tutorial 2.1 -- the limit surface face by face, as Bfr evaluates
// it: PolarSurfaceFactory -> Surface<double> per face -> Evaluate at the
// coordinates of a Bfr::Tessellation.
//
//------------------------------------------------------------------------------
// Tutorial description:
//
// OpenSubdiv's Bfr evaluates the limit surface one face at a time: a surface
// factory built on a mesh initializes a Surface for a face, the surface
// gathers its control points from the mesh's points and computes its patch
// points, and Evaluate() gives the position and derivatives at any (u, v) of
// the face's Bfr::Parameterization (a quad's unit square, or the tiled
// sub-faces of any other polygon). Bfr::Tessellation lays out (u, v)
// coordinates and facets over such a parameterization.
//
// far_polar::PolarSurfaceFactory and far_polar::Surface<REAL> have the same
// interface: this program is written as a Bfr client would write it, with
// our types in place of Bfr's. Away from the poles the surfaces are Bfr's
// own; on the faces of links 0-2 of a pole they are the C^2PS limit.
//
// It reads an OBJ (default data/globe.obj, two valence-20 poles), tessellates
// every face at a uniform rate, welds the points the faces share, optionally
// writes the result as OBJ with normals, and checks:
//   - the welded surface is closed where the mesh is (Euler characteristic V -
//     E + F equal to the control mesh's): neighbouring faces, polar or not,
//     meet point for point;
//   - at each pole the tessellation's vertex is the closed-form limit point of
//     eq. (32) (far_polar::ComputePoleJets) and its normal the pole's normal;
//   - on the faces away from the poles the points equal those of
//     Bfr::RefinerSurfaceFactory evaluated on the same mesh.
// It exits 1 when any check fails.
//
#include <far_polar/error.h>
#include <far_polar/farDescriptor.h>
#include <far_polar/objIO.h>
#include <far_polar/polarLimit.h>
#include <far_polar/polarRefiner.h>
#include <far_polar/polarSurfaceFactory.h>

#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/bfr/tessellation.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <vector>

namespace Bfr = OpenSubdiv::Bfr;

namespace {

struct Welded {
    std::vector<double> P, N;             // 3 per vertex
    std::vector<std::vector<int>> faces;  // facets, welded ids
    std::map<std::array<long long, 3>, int> ids;
    double cell = 1e-9;
    int Add(double const* p, double const* n) {
        std::array<long long, 3> key;
        for (int c = 0; c < 3; ++c)
            key[c] = std::llround(p[c] / cell);
        auto it = ids.find(key);
        if (it != ids.end())
            return it->second;
        int id = (int)P.size() / 3;
        P.insert(P.end(), p, p + 3);
        N.insert(N.end(), n, n + 3);
        ids[key] = id;
        return id;
    }
};

void Cross(double const* a, double const* b, double* n) {
    n[0] = a[1] * b[2] - a[2] * b[1];
    n[1] = a[2] * b[0] - a[0] * b[2];
    n[2] = a[0] * b[1] - a[1] * b[0];
    double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int c = 0; c < 3; ++c)
        n[c] /= l;
}

}  // namespace

int main(int argc, char** argv) {
    char const* path = argc > 1 ? argv[1] : "data/globe.obj";
    char const* out = argc > 2 ? argv[2] : nullptr;
    int rate = 6;
    try {
        far_polar::ControlMesh mesh = far_polar::ReadObj(path);
        far_polar::PolarRefiner refiner(mesh);  // unrefined: enough for the factory
        far_polar::PolarSurfaceFactory factory(refiner);
        // Bfr's own factory on the same control mesh (the check away from the poles).
        auto far = far_polar::CreateFarTopologyRefiner(mesh, false);
        Bfr::RefinerSurfaceFactory<> bfr(*far);

        double lo = 1e300, hi = -1e300;
        for (double x : mesh.positions)
            lo = std::min(lo, x), hi = std::max(hi, x);
        Welded W;
        W.cell = 1e-9 * (hi - lo);
        double bfrDiff = 0.0;
        int polarFaces = 0;

        far_polar::Surface<double> surface;
        std::vector<double> patchPoints, uv, bfrPoints;
        for (int f = 0; f < factory.GetNumFaces(); ++f) {
            if (!factory.InitVertexSurface(f, &surface))
                continue;  // a hole
            polarFaces += surface.IsPolar() ? 1 : 0;
            patchPoints.resize(3 * (size_t)surface.GetNumPatchPoints());
            surface.PreparePatchPoints(mesh.positions.data(), 3, patchPoints.data(), 3);

            Bfr::Tessellation tess(surface.GetParameterization(), rate);
            uv.resize(2 * (size_t)tess.GetNumCoords());
            tess.GetCoords(uv.data());

            Bfr::Surface<double> reference;
            bool compare = !surface.IsPolar() && bfr.InitVertexSurface(f, &reference);
            if (compare) {
                bfrPoints.resize(3 * (size_t)reference.GetNumPatchPoints());
                reference.PreparePatchPoints(mesh.positions.data(), 3, bfrPoints.data(), 3);
            }
            std::vector<int> ids(tess.GetNumCoords());
            for (int i = 0; i < tess.GetNumCoords(); ++i) {
                double P[3], Du[3], Dv[3], N[3];
                surface.Evaluate(&uv[2 * i], patchPoints.data(), 3, P, Du, Dv);
                Cross(Du, Dv, N);
                ids[i] = W.Add(P, N);
                if (compare) {
                    double Q[3];
                    reference.Evaluate(&uv[2 * i], bfrPoints.data(), 3, Q);
                    for (int c = 0; c < 3; ++c)
                        bfrDiff = std::max(bfrDiff, std::fabs(P[c] - Q[c]));
                }
            }
            int fs = tess.GetFacetSize();
            std::vector<int> facets((size_t)fs * tess.GetNumFacets());
            tess.GetFacets(facets.data());
            for (int q = 0; q < tess.GetNumFacets(); ++q) {
                std::vector<int> facet;
                for (int k = 0; k < fs; ++k)
                    if (facets[(size_t)q * fs + k] >= 0)
                        facet.push_back(ids[facets[(size_t)q * fs + k]]);
                W.faces.push_back(facet);
            }
        }

        // Euler characteristic of the tessellation against the control mesh's.
        auto euler = [](int V, std::vector<std::vector<int>> const& F) {
            std::set<std::pair<int, int>> E;
            for (auto const& f : F)
                for (size_t k = 0; k < f.size(); ++k) {
                    int a = f[k], b = f[(k + 1) % f.size()];
                    E.insert({std::min(a, b), std::max(a, b)});
                }
            return V - (long long)E.size() + (long long)F.size();
        };
        std::vector<std::vector<int>> control;
        size_t o = 0;
        for (int s : mesh.faceSizes) {
            control.emplace_back(mesh.faceVertices.begin() + o, mesh.faceVertices.begin() + o + s);
            o += s;
        }
        long long chi = euler((int)W.P.size() / 3, W.faces),
                  chi0 = euler(mesh.numVertices, control);

        // The poles: the welded vertex at each pole's limit point, with its normal.
        std::vector<far_polar::PoleJet> jets = far_polar::ComputePoleJets(refiner, mesh.positions);
        double poleDiff = 0.0, normalDiff = 0.0;
        for (far_polar::PoleJet const& jet : jets) {
            int id = W.Add(jet.limit.data(), jet.normal.data());
            double dot = 0.0;
            for (int c = 0; c < 3; ++c) {
                poleDiff = std::max(poleDiff, std::fabs(W.P[3 * id + c] - jet.limit[c]));
                dot += W.N[3 * id + c] * jet.normal[c];
            }
            normalDiff = std::max(normalDiff, 1.0 - std::fabs(dot));
        }

        std::printf("%s: %d faces (%d polar), rate %d: %zu points, %zu facets\n", path,
                    factory.GetNumFaces(), polarFaces, rate, W.P.size() / 3, W.faces.size());
        std::printf("Euler characteristic %lld (control mesh %lld)\n", chi, chi0);
        std::printf("poles: %zu, |P - limit| %.2e, 1 - |n . normal| %.2e\n", jets.size(), poleDiff,
                    normalDiff);
        std::printf("faces away from the poles: max |P - Bfr| = %.2e\n", bfrDiff);
        if (out) {
            FILE* fp = std::fopen(out, "w");
            if (!fp)
                throw far_polar::Error(std::string("cannot write ") + out);
            for (size_t v = 0; v < W.P.size(); v += 3)
                std::fprintf(fp, "v %.9g %.9g %.9g\nvn %.9g %.9g %.9g\n", W.P[v], W.P[v + 1],
                             W.P[v + 2], W.N[v], W.N[v + 1], W.N[v + 2]);
            for (auto const& f : W.faces) {
                std::fprintf(fp, "f");
                for (int id : f)
                    std::fprintf(fp, " %d//%d", id + 1, id + 1);
                std::fprintf(fp, "\n");
            }
            std::fclose(fp);
        }
        double tol = 1e-12 * (hi - lo);
        bool ok = chi == chi0 && poleDiff <= tol && normalDiff <= 1e-10 && bfrDiff == 0.0 &&
                  (jets.empty() || polarFaces > 0);
        std::printf("%s\n", ok ? "ok" : "FAILED");
        return ok ? 0 : 1;
    } catch (far_polar::Error const& e) {
        std::fprintf(stderr, "tutorial_2_1: %s\n", e.what());
        return 2;
    }
}
