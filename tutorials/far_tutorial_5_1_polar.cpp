//
// far_polar tutorial: OpenSubdiv's far_tutorial_5_1 on a mesh with poles.
//
//------------------------------------------------------------------------------
// Tutorial description:
//
// OpenSubdiv's patch tutorial -- the limit surface at random (ptex face, s,
// t) locations through a patch table: build the patches, compute the points
// they are over, find the patch at each location with a patch map, evaluate
// the basis and sum the weighted points into a position and two tangents --
// on a globe with two valence-6 poles. The type changes are:
//
//   Far::TopologyRefiner[Factory]      -> far_polar::PolarRefiner[Factory]
//   Far::PatchTableFactory             -> far_polar::PolarPatchTableFactory
//   Far::PatchTable                    -> far_polar::PolarPatchTable
//   Far::PatchMap                      -> far_polar::PolarPatchMap
//   PatchHandle const* = FindPatch()   -> PolarPatchCoord = FindPatch()
//   EvaluateBasis(*handle, s, t, w...) -> EvaluateBasis(coord, cvs, w...)
//     (the weights' points come back in cvs: at the pole itself they span
//     two patches, so Far's GetPatchVertices(handle) has no counterpart)
//
// The points: Far refines adaptively and appends the local points; here
// PolarPatchTable::ComputePoints() gives the control points, the pole
// moments and every local point in one array. Far's idiom with a handle and
// ptex (s, t) does not compile on these types: in the pole corners the
// patches have coordinates of their own, and PolarPatchCoord carries the
// conversion, so the tangents are d/ds, d/dt of the ptex face as in Far.
//
// The program prints Far's tutorial's MEL particle script, then checks, at
// every sample: the position and tangents against
// far_polar::PtexLimitEvaluator (the same limit through the Bfr-style
// surfaces), the tangents against central differences of the positions in
// ptex (s, t) (twice those on the sub-faces of the triangles: Far's
// convention), and, on the faces away from the poles, everything against
// OpenSubdiv's own Far::PatchTable of the same mesh (bit for bit). It exits 1
// when a check fails.
//
#include <far_polar/error.h>
#include <far_polar/polarPatchMap.h>
#include <far_polar/polarPatchTableFactory.h>
#include <far_polar/polarRefinerFactory.h>
#include <far_polar/polarSurfaceFactory.h>
#include <far_polar/ptexLimitEvaluator.h>

#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/ptexIndices.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "globeGeometry.h"

using namespace OpenSubdiv;

typedef double Real;

//------------------------------------------------------------------------------
// Vertex container implementation (as Far's tutorial's).
//
struct Vertex {
    void Clear(void* = 0) { point[0] = point[1] = point[2] = 0.0; }
    void AddWithWeight(Vertex const& src, Real weight) {
        for (int c = 0; c < 3; ++c)
            point[c] += weight * src.point[c];
    }
    Real point[3];
};

//------------------------------------------------------------------------------
// Limit frame container implementation (as Far's tutorial's).
//
struct LimitFrame {
    void Clear(void* = 0) {
        for (int c = 0; c < 3; ++c)
            point[c] = deriv1[c] = deriv2[c] = 0.0;
    }
    void AddWithWeight(Vertex const& src, Real weight, Real d1Weight, Real d2Weight) {
        for (int c = 0; c < 3; ++c) {
            point[c] += weight * src.point[c];
            deriv1[c] += d1Weight * src.point[c];
            deriv2[c] += d2Weight * src.point[c];
        }
    }
    Real point[3], deriv1[3], deriv2[3];
};

static Far::TopologyDescriptor globeDescriptor() {
    Far::TopologyDescriptor desc;
    desc.numVertices = g_nverts;
    desc.numFaces = g_nfaces;
    desc.numVertsPerFace = g_vertsperface;
    desc.vertIndicesPerFace = g_vertIndices;
    return desc;
}

static Sdc::Options sdcOptions() {
    Sdc::Options options;
    options.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
    return options;
}

// A sample and what it was evaluated to.
struct Sample {
    int face;
    Real s, t;
    LimitFrame frame;
};

// Evaluates one location the tutorial's way: find, basis, weighted sum.
static LimitFrame evaluate(far_polar::PolarPatchTable const& patchTable,
                           far_polar::PolarPatchMap const& patchmap,
                           std::vector<Vertex> const& verts, int face, Real s, Real t) {
    // Locate the patch corresponding to the face ptex idx and (s,t)
    far_polar::PolarPatchCoord coord = patchmap.FindPatch(face, s, t);

    // Evaluate the patch weights, identify the CVs and compute the limit frame:
    int cvs[far_polar::PolarPatchCoord::kMaxBasisPoints];
    Real pWeights[far_polar::PolarPatchCoord::kMaxBasisPoints],
        dsWeights[far_polar::PolarPatchCoord::kMaxBasisPoints],
        dtWeights[far_polar::PolarPatchCoord::kMaxBasisPoints];
    int ncvs = patchTable.EvaluateBasis(coord, cvs, pWeights, dsWeights, dtWeights);

    LimitFrame dst;
    dst.Clear();
    for (int cv = 0; cv < ncvs; ++cv)
        dst.AddWithWeight(verts[cvs[cv]], pWeights[cv], dsWeights[cv], dtWeights[cv]);
    return dst;
}

static void printMel(std::vector<Sample> const& samples) {
    int nsamples = (int)samples.size();
    printf("file -f -new;\n");
    for (int d = 1; d <= 2; ++d) {
        printf("particle -n deriv%d ", d);
        for (Sample const& x : samples)
            printf("-p %f %f %f\n", x.frame.point[0], x.frame.point[1], x.frame.point[2]);
        printf(";\n");
        printf("setAttr \"deriv%d.particleRenderType\" 6;\n", d);
        printf("setAttr \"deriv%d.velocity\" -type \"vectorArray\" %d ", d, nsamples);
        for (Sample const& x : samples) {
            Real const* tan = d == 1 ? x.frame.deriv1 : x.frame.deriv2;
            printf("%f %f %f\n", tan[0], tan[1], tan[2]);
        }
        printf(";\n");
    }
    printf("currentTime -edit `currentTime -q`;\n");
    printf("select deriv1Shape deriv2Shape;\n");
}

// The largest difference of position and tangents between two frames,
// relative to the tangents' size.
static double frameDiff(LimitFrame const& a, Real const P[3], Real const Du[3], Real const Dv[3]) {
    double scale = 1e-300, d = 0.0;
    for (int c = 0; c < 3; ++c) {
        scale = std::max({scale, std::fabs(Du[c]), std::fabs(Dv[c])});
        d = std::max({d, std::fabs(a.point[c] - P[c]), std::fabs(a.deriv1[c] - Du[c]),
                      std::fabs(a.deriv2[c] - Dv[c])});
    }
    return d / scale;
}

// OpenSubdiv's own patch table of the same globe, evaluated as its tutorial does.
struct FarReference {
    std::unique_ptr<Far::TopologyRefiner> refiner;
    std::unique_ptr<Far::PatchTable const> table;
    std::unique_ptr<Far::PatchMap> map;
    std::vector<Vertex> verts;

    explicit FarReference(Far::PatchTableFactory::Options const& patchOptions) {
        typedef Far::TopologyRefinerFactory<Far::TopologyDescriptor> Factory;
        refiner.reset(Factory::Create(globeDescriptor(),
                                      Factory::Options(Sdc::SCHEME_CATMARK, sdcOptions())));
        refiner->RefineAdaptive(patchOptions.GetRefineAdaptiveOptions());
        table.reset(Far::PatchTableFactory::Create(*refiner, patchOptions));
        verts.resize(refiner->GetNumVerticesTotal() + table->GetNumLocalPoints());
        for (int v = 0; v < g_nverts; ++v)
            for (int c = 0; c < 3; ++c)
                verts[v].point[c] = g_verts[v][c];
        Far::PrimvarRefinerReal<Real> primvarRefiner(*refiner);
        Vertex* src = &verts[0];
        for (int level = 1; level < refiner->GetNumLevels(); ++level) {
            Vertex* dst = src + refiner->GetLevel(level - 1).GetNumVertices();
            primvarRefiner.Interpolate(level, src, dst);
            src = dst;
        }
        if (table->GetNumLocalPoints())
            table->GetLocalPointStencilTable<Real>()->UpdateValues(
                &verts[0], &verts[refiner->GetNumVerticesTotal()]);
        map.reset(new Far::PatchMap(*table));
    }
    LimitFrame Evaluate(int face, Real s, Real t) const {
        Far::PatchTable::PatchHandle const* handle = map->FindPatch(face, s, t);
        Real w[3][20];
        table->EvaluateBasis(*handle, s, t, w[0], w[1], w[2]);
        Far::ConstIndexArray cvs = table->GetPatchVertices(*handle);
        LimitFrame dst;
        dst.Clear();
        for (int cv = 0; cv < cvs.size(); ++cv)
            dst.AddWithWeight(verts[cvs[cv]], w[0][cv], w[1][cv], w[2][cv]);
        return dst;
    }
};

// Central differences of the position in ptex (s, t) at a sample (Far's
// convention: twice the sub-face's own on the sub-faces of a non-quad);
// false where the sample is too close to an edge or the pole corner's diagonal.
static bool centralDifferences(far_polar::PolarPatchTable const& patchTable,
                               far_polar::PolarPatchMap const& patchmap,
                               std::vector<Vertex> const& verts, Sample const& x, Real scale,
                               Real Du[3], Real Dv[3]) {
    Real h = 1e-5;
    if (x.s < 2 * h || x.s > 1 - 2 * h || x.t < 2 * h || x.t > 1 - 2 * h ||
        std::fabs(x.s - x.t) < 2 * h)
        return false;
    LimitFrame a = evaluate(patchTable, patchmap, verts, x.face, x.s - h, x.t),
               b = evaluate(patchTable, patchmap, verts, x.face, x.s + h, x.t),
               c = evaluate(patchTable, patchmap, verts, x.face, x.s, x.t - h),
               d = evaluate(patchTable, patchmap, verts, x.face, x.s, x.t + h);
    for (int k = 0; k < 3; ++k) {
        Du[k] = scale * (b.point[k] - a.point[k]) / (2 * h);
        Dv[k] = scale * (d.point[k] - c.point[k]) / (2 * h);
    }
    return true;
}

// The samples against PtexLimitEvaluator, central differences and, away
// from the poles, Far's own patch table; prints the figures.
static bool check(far_polar::PolarRefiner const& refiner,
                  far_polar::PolarPatchTable const& patchTable,
                  far_polar::PolarPatchMap const& patchmap, std::vector<Vertex> const& verts,
                  std::vector<Real> const& control, std::vector<Sample> const& samples,
                  int maxPatchLevel) {
    far_polar::PolarSurfaceFactory surfaces(refiner);
    far_polar::PtexLimitEvaluator limit(surfaces, control);
    Far::PatchTableFactory::Options farOptions(maxPatchLevel);
    farOptions.SetPatchPrecision<Real>();
    farOptions.generateVaryingTables = false;
    farOptions.endCapType = Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS;
    FarReference far(farOptions);
    double vsLimit = 0.0, vsFD = 0.0, vsFar = 0.0;
    int farSamples = 0;
    for (Sample const& x : samples) {
        Real P[3], Du[3], Dv[3], uv[2];
        limit.Evaluate({x.face, x.s, x.t}, P, Du, Dv);
        vsLimit = std::max(vsLimit, frameDiff(x.frame, P, Du, Dv));
        int controlFace = limit.PtexToFaceCoord({x.face, x.s, x.t}, uv);
        if (!surfaces.IsFacePolar(controlFace)) {
            LimitFrame f = far.Evaluate(x.face, x.s, x.t);
            vsFar = std::max(vsFar, frameDiff(x.frame, f.point, f.deriv1, f.deriv2));
            ++farSamples;
        }
        Real scale = g_vertsperface[controlFace] == 4 ? 1.0 : 2.0;
        if (centralDifferences(patchTable, patchmap, verts, x, scale, Du, Dv))
            vsFD = std::max(vsFD, frameDiff(x.frame, x.frame.point, Du, Dv));
    }
    fprintf(stderr, "%zu samples (%d poles)\n", samples.size(), refiner.GetNumPoles());
    fprintf(stderr, "vs PtexLimitEvaluator: %.2e, vs central differences: %.2e (relative)\n",
            vsLimit, vsFD);
    fprintf(stderr, "away from the poles, vs Far::PatchTable: %.2e (%d samples)\n", vsFar,
            farSamples);
    bool ok = vsLimit <= 1e-12 && vsFD <= 1e-7 && vsFar == 0.0 && farSamples > 0 &&
              refiner.GetNumPoles() == 2;
    fprintf(stderr, "%s\n", ok ? "ok" : "FAILED");
    return ok;
}

//------------------------------------------------------------------------------
int main(int, char**) {
    try {
        // A PolarRefiner from Far's descriptor (see far_tutorial_1_1_polar);
        // the patch table needs no refinement of the refiner.
        std::unique_ptr<far_polar::PolarRefiner> refiner = far_polar::PolarRefinerFactory::Create(
            globeDescriptor(),
            far_polar::PolarRefinerFactory::Options(Sdc::SCHEME_CATMARK, sdcOptions()));

        // Far's patches away from the poles adaptively refined to level 3,
        // Gregory end caps, as Far's tutorial chooses them.
        int maxPatchLevel = 3;
        far_polar::PolarPatchTableFactory::Options patchOptions;
        patchOptions.isolationLevel = maxPatchLevel;
        patchOptions.endCap = far_polar::PolarPatchTableFactory::Options::EndCap::GregoryBasis;
        std::unique_ptr<far_polar::PolarPatchTable const> patchTable =
            far_polar::PolarPatchTableFactory::Create(*refiner, patchOptions);

        // Every point the patches are over: control points, pole moments,
        // refined and local points.
        std::vector<Real> control(&g_verts[0][0], &g_verts[0][0] + 3 * g_nverts);
        std::vector<Real> points = patchTable->ComputePoints(control);
        std::vector<Vertex> verts(points.size() / 3);
        for (size_t i = 0; i < verts.size(); ++i)
            for (int c = 0; c < 3; ++c)
                verts[i].point[c] = points[3 * i + c];

        // A patch map to locate patches, ptex indices of the control mesh.
        far_polar::PolarPatchMap patchmap(*patchTable);
        Far::PtexIndices ptexIndices(refiner->GetBaseFarRefiner());

        // Random samples on each ptex face, plus each face's corners (the
        // poles among them).
        int nsamples = 200, nfaces = ptexIndices.GetNumFaces();
        std::vector<Sample> samples;
        srand(static_cast<int>(2147483647));
        for (int face = 0; face < nfaces; ++face)
            for (int sample = 0; sample < nsamples + 4; ++sample) {
                Real s = sample < 4 ? (Real)(sample & 1) : (Real)rand() / (Real)RAND_MAX;
                Real t = sample < 4 ? (Real)(sample >> 1) : (Real)rand() / (Real)RAND_MAX;
                samples.push_back({face, s, t, evaluate(*patchTable, patchmap, verts, face, s, t)});
            }

        printMel(samples);

        // The checks.
        return check(*refiner, *patchTable, patchmap, verts, control, samples, maxPatchLevel) ? 0
                                                                                              : 1;
    } catch (far_polar::Error const& e) {
        fprintf(stderr, "far_tutorial_5_1_polar: %s\n", e.what());
        return 2;
    }
}
