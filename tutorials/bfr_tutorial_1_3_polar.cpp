//
// far_polar tutorial -- face-varying UVs on the limit surface, face by face,
// as OpenSubdiv's bfr_tutorial_1_3 evaluates them, on a mesh with poles.
//
//------------------------------------------------------------------------------
// Tutorial description:
//
// A Bfr client evaluates texture coordinates with a second surface per face:
// the factory is told which face-varying channel is the default
// (Options::SetDefaultFVarID), InitSurfaces() initializes the vertex surface
// and the face-varying one of that channel together, and both are evaluated
// at the same (u, v) of the face's parameterization -- the positions from the
// mesh's points, the UVs from the channel's values (2 per value).
//
// far_polar::PolarSurfaceFactory and far_polar::Surface take Bfr's place
// unchanged. On the polar faces the UV surface is the C^2PS limit of the
// channel where it is continuous at the pole (as smooth as the surface), and
// the limit of the linear fan rule where the pole is on a seam (Blender's UV
// sphere: each fan triangle has its own value at the pole).
//
// The program reads an OBJ with vt (default data/dome_uv.obj), uses
// Blender's default UV rule (Sdc FVAR_LINEAR_CORNERS_PLUS1, "keep corners"),
// tessellates every face at a uniform rate, optionally writes OBJ with v, vt
// and vn per face, and checks:
//   - every face, polar or not, has a valid UV surface;
//   - along every control edge whose two faces share the UV values of its
//     ends, the two faces' UVs agree (the texture has no crack there);
//   - at a seam pole, each fan triangle's UV at the pole is its own control
//     value (the linear fan rule keeps it); at a continuous pole, all fan
//     triangles give one UV there;
//   - away from the poles the UVs equal those of Bfr::RefinerSurfaceFactory
//     on the same mesh, bit for bit.
// It exits 1 when a check fails, 2 on bad input.
//
#include <far_polar/error.h>
#include <far_polar/farDescriptor.h>
#include <far_polar/objIO.h>
#include <far_polar/polarRefiner.h>
#include <far_polar/polarSurfaceFactory.h>

#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/bfr/tessellation.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <vector>

namespace Bfr = OpenSubdiv::Bfr;
namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

namespace {

using Factory = far_polar::PolarSurfaceFactory;
using Surface = far_polar::Surface<double>;

// The UV surface of face f with its patch points.
struct UVSurface {
    Surface s;
    std::vector<double> points;
    void Prepare(std::vector<double> const& values) {
        points.resize(2 * (size_t)s.GetNumPatchPoints());
        s.PreparePatchPoints(values.data(), 2, points.data(), 2);
    }
    void At(double const uv[2], double out[2]) const { s.Evaluate(uv, points.data(), 2, out); }
};

// What the checks found.
struct Report {
    int faces = 0, polarFaces = 0, invalid = 0, edges = 0, rimEdges = 0, poleCorners = 0;
    double edgeGap = 0.0, rimGap = 0.0, poleGap = 0.0, bfrDiff = 0.0;
    std::vector<char> seamPoleFace;  // per face: polar face of a pole on a UV seam
};

// Evaluates and (optionally) writes one face's tessellation; compares its UVs
// with Bfr's where the face is not polar.
void tessellateFace(Factory const& factory, Bfr::RefinerSurfaceFactory<> const& bfr,
                    far_polar::ControlMesh const& mesh, int f, int rate, FILE* out, int* nextId,
                    Report* R) {
    Surface pos;
    UVSurface uv;
    factory.InitSurfaces(f, &pos, &uv.s);
    if (!pos.IsValid())
        return;  // a hole
    ++R->faces;
    R->polarFaces += pos.IsPolar() ? 1 : 0;
    if (!uv.s.IsValid()) {
        ++R->invalid;
        return;
    }
    std::vector<double> points(3 * (size_t)pos.GetNumPatchPoints());
    pos.PreparePatchPoints(mesh.positions.data(), 3, points.data(), 3);
    uv.Prepare(mesh.fvarChannels[0].values);
    Bfr::Surface<double> bfrUV;
    std::vector<double> bfrPoints;
    bool withBfr = !uv.s.IsPolar() && bfr.InitFaceVaryingSurface(f, &bfrUV);
    if (withBfr) {
        bfrPoints.resize(2 * (size_t)bfrUV.GetNumPatchPoints());
        bfrUV.PreparePatchPoints(mesh.fvarChannels[0].values.data(), 2, bfrPoints.data(), 2);
    }
    Bfr::Tessellation tess(pos.GetParameterization(), rate);
    std::vector<double> coords(2 * (size_t)tess.GetNumCoords());
    tess.GetCoords(coords.data());
    for (int i = 0; i < tess.GetNumCoords(); ++i) {
        double P[3], Du[3], Dv[3], T[2];
        pos.Evaluate(&coords[2 * i], points.data(), 3, P, Du, Dv);
        uv.At(&coords[2 * i], T);
        if (withBfr) {
            double B[2];
            bfrUV.Evaluate(&coords[2 * i], bfrPoints.data(), 2, B);
            R->bfrDiff = std::max({R->bfrDiff, std::fabs(T[0] - B[0]), std::fabs(T[1] - B[1])});
        }
        if (out)
            std::fprintf(out, "v %.9g %.9g %.9g\nvt %.9g %.9g\nvn %.9g %.9g %.9g\n", P[0], P[1],
                         P[2], T[0], T[1], Du[1] * Dv[2] - Du[2] * Dv[1],
                         Du[2] * Dv[0] - Du[0] * Dv[2], Du[0] * Dv[1] - Du[1] * Dv[0]);
    }
    if (out) {
        std::vector<int> facets(3 * (size_t)tess.GetNumFacets());
        tess.GetFacets(facets.data());
        for (size_t k = 0; k < facets.size(); k += 3) {
            std::fprintf(out, "f");
            for (int c = 0; c < 3; ++c)
                std::fprintf(out, " %d/%d/%d", *nextId + facets[k + c], *nextId + facets[k + c],
                             *nextId + facets[k + c]);
            std::fprintf(out, "\n");
        }
    }
    *nextId += tess.GetNumCoords();
}

// Along every control edge whose two faces share the UV values of its ends,
// the two UV surfaces agree (at five points of the edge).
void checkEdges(Factory const& factory, far_polar::ControlMesh const& mesh, Report* R) {
    std::vector<int> const& vi = mesh.fvarChannels[0].valueIndices;
    // (a, b) -> (face, edge index, first face-vertex)
    std::map<std::pair<int, int>, std::array<int, 3>> edges;
    for (int f = 0, o = 0; f < (int)mesh.faceSizes.size(); o += mesh.faceSizes[f++])
        for (int k = 0; k < mesh.faceSizes[f]; ++k)
            edges[{mesh.faceVertices[o + k], mesh.faceVertices[o + (k + 1) % mesh.faceSizes[f]]}] =
                {f, k, o};
    for (auto const& e : edges) {
        auto it = edges.find({e.first.second, e.first.first});
        if (it == edges.end() || e.first.first > e.first.second)
            continue;
        auto value = [&](std::array<int, 3> const& E, int end) {
            int n = mesh.faceSizes[E[0]];
            return vi[E[2] + (E[1] + end) % n];
        };
        // Face 1 runs a -> b, face 2 b -> a: its end 1 is our a.
        if (value(e.second, 0) != value(it->second, 1) ||
            value(e.second, 1) != value(it->second, 0))
            continue;  // a seam
        // The 2-link of a pole on a seam: its 1-2 quads are bilinear (a known limit).
        bool rim = R->seamPoleFace[e.second[0]] != R->seamPoleFace[it->second[0]];
        UVSurface A, B;
        if (!factory.InitFaceVaryingSurface(e.second[0], &A.s) ||
            !factory.InitFaceVaryingSurface(it->second[0], &B.s))
            continue;
        A.Prepare(mesh.fvarChannels[0].values);
        B.Prepare(mesh.fvarChannels[0].values);
        for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
            double ua[2], ub[2], X[2], Y[2];
            A.s.GetParameterization().GetEdgeCoord(e.second[1], t, ua);
            B.s.GetParameterization().GetEdgeCoord(it->second[1], 1.0 - t, ub);
            A.At(ua, X);
            B.At(ub, Y);
            double gap = std::hypot(X[0] - Y[0], X[1] - Y[1]);
            if (rim)
                R->rimGap = std::max(R->rimGap, gap);
            else
                R->edgeGap = std::max(R->edgeGap, gap);
        }
        ++(rim ? R->rimEdges : R->edges);
    }
}

// Whether face f is a fan triangle of the pole or a 1-2 quad (across a rim edge).
bool isPoleFace(far_polar::TopologyLevel const& L, far_polar::PolarConfig const& pole, int f) {
    if (std::count(pole.fanFaces.begin(), pole.fanFaces.end(), f))
        return true;
    Far::ConstIndexArray fv = L.GetFaceVertices(f);
    int onRim = 0;
    for (int v : fv)
        onRim += (int)std::count(pole.link1.begin(), pole.link1.end(), v);
    return fv.size() == 4 && onRim == 2;
}

// The channel is continuous at a pole when the pole and every vertex of its
// links 1 and 2 have one value in all their faces (otherwise a seam runs
// through the pole or across links 1-2, and the linear fan rule applies).
bool continuousAt(far_polar::ControlMesh const& mesh, far_polar::PolarConfig const& pole) {
    std::map<int, std::vector<int>> seen;  // vertex -> its values
    seen[pole.pole];
    for (int v : pole.link1)
        seen[v];
    for (int v : pole.link2)
        seen[v];
    std::vector<int> const& vi = mesh.fvarChannels[0].valueIndices;
    for (size_t k = 0; k < mesh.faceVertices.size(); ++k) {
        auto it = seen.find(mesh.faceVertices[k]);
        if (it != seen.end())
            it->second.push_back(vi[k]);
    }
    for (auto const& s : seen)
        if (std::count(s.second.begin(), s.second.end(), s.second[0]) != (long)s.second.size())
            return false;
    return true;
}

// Each pole's fan triangles at the pole: a seam pole keeps each triangle's
// own value; a continuous one gives one UV for all of them. Marks the polar
// faces of the seam poles.
void checkPoles(Factory const& factory, far_polar::PolarRefiner const& refiner,
                far_polar::ControlMesh const& mesh, Report* R) {
    std::vector<int> first(mesh.faceSizes.size() + 1, 0);
    for (size_t f = 0; f < mesh.faceSizes.size(); ++f)
        first[f + 1] = first[f] + mesh.faceSizes[f];
    far_polar::TopologyLevel const& L = refiner.GetLevel(0);
    std::vector<double> const& values = mesh.fvarChannels[0].values;
    for (int p = 0; p < L.GetNumPoles(); ++p) {
        far_polar::PolarConfig const& pole = L.GetPole(p);
        std::vector<int> corner, value;  // per fan triangle: the pole's corner, its value
        for (int f : pole.fanFaces) {
            int k = 0;
            while (mesh.faceVertices[first[f] + k] != pole.pole)
                ++k;
            corner.push_back(k);
            value.push_back(mesh.fvarChannels[0].valueIndices[first[f] + k]);
        }
        bool seam = !continuousAt(mesh, pole);
        if (seam)
            for (int f = 0; f < factory.GetNumFaces(); ++f)
                R->seamPoleFace[f] |= isPoleFace(L, pole, f);
        double common[2] = {0.0, 0.0};
        for (size_t h = 0; h < pole.fanFaces.size(); ++h) {
            UVSurface S;
            if (!factory.InitFaceVaryingSurface(pole.fanFaces[h], &S.s))
                continue;
            S.Prepare(values);
            double uv[2], T[2];
            S.s.GetParameterization().GetVertexCoord(corner[h], uv);
            S.At(uv, T);
            if (h == 0)
                common[0] = T[0], common[1] = T[1];
            double const* want = seam ? &values[2 * (size_t)value[h]] : common;
            R->poleGap = std::max(R->poleGap, std::hypot(T[0] - want[0], T[1] - want[1]));
            ++R->poleCorners;
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    char const* path = argc > 1 ? argv[1] : "data/dome_uv.obj";
    char const* outPath = argc > 2 ? argv[2] : nullptr;
    int const rate = 5;
    try {
        far_polar::ControlMesh mesh = far_polar::ReadObj(path);
        if (mesh.fvarChannels.empty())
            throw far_polar::Error(path, 0, "the mesh has no texture coordinates (vt)");
        mesh.sdcOptions.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_CORNERS_PLUS1);
        far_polar::PolarRefiner refiner(mesh);  // unrefined: enough for the factory
        Factory factory(refiner, Factory::Options().SetDefaultFVarID(0));
        std::unique_ptr<Far::TopologyRefiner> far = far_polar::CreateFarTopologyRefiner(mesh);
        Bfr::RefinerSurfaceFactory<> bfr(*far, Bfr::SurfaceFactory::Options().SetDefaultFVarID(0));

        FILE* out = outPath ? std::fopen(outPath, "w") : nullptr;
        if (outPath && !out)
            throw far_polar::Error(std::string("cannot write ") + outPath);
        Report R;
        int nextId = 1;
        for (int f = 0; f < factory.GetNumFaces(); ++f)
            tessellateFace(factory, bfr, mesh, f, rate, out, &nextId, &R);
        if (out)
            std::fclose(out);
        R.seamPoleFace.assign(factory.GetNumFaces(), 0);
        checkPoles(factory, refiner, mesh, &R);
        checkEdges(factory, mesh, &R);

        std::printf("%s: %d faces (%d polar), rate %d, %d poles\n", path, R.faces, R.polarFaces,
                    rate, refiner.GetNumPoles());
        std::printf("faces without a UV surface: %d\n", R.invalid);
        std::printf("UV gap along %d shared control edges: %.2e\n", R.edges, R.edgeGap);
        std::printf(
            "  and along %d edges at the 2-link of a seam pole: %.2e (not checked: bilinear"
            " 1-2 quads there, README's known limits)\n",
            R.rimEdges, R.rimGap);
        std::printf("fan corners at the poles: %d, UV off its own / the common value: %.2e\n",
                    R.poleCorners, R.poleGap);
        std::printf("faces away from the poles: max |UV - Bfr| = %.2e\n", R.bfrDiff);
        bool ok = R.invalid == 0 && R.edges > 0 && R.edgeGap <= 1e-12 && R.poleGap <= 1e-12 &&
                  R.bfrDiff == 0.0 && (refiner.GetNumPoles() == 0 || R.polarFaces > 0);
        std::printf("%s\n", ok ? "ok" : "FAILED");
        return ok ? 0 : 1;
    } catch (far_polar::Error const& e) {
        std::fprintf(stderr, "bfr_tutorial_1_3_polar: %s\n", e.what());
        return 2;
    }
}
