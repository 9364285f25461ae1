//
// far_polar tutorial: OpenSubdiv's far_tutorial_1_1 on a mesh with poles.
//
//------------------------------------------------------------------------------
// Tutorial description:
//
// The steps of OpenSubdiv's first Far tutorial -- describe a mesh by raw
// topology, refine it uniformly, interpolate the vertex positions level by
// level into one buffer with a PrimvarRefiner, print the last level as OBJ --
// on a globe with two valence-6 poles. The Vertex struct, the buffer and the
// Interpolate() loop are Far's, letter for letter; what changes is the type
// of the refiner, its factory and the primvar refiner:
//
//   Far::TopologyRefiner                   -> far_polar::PolarRefiner
//   Far::TopologyRefinerFactory<Descriptor> -> far_polar::PolarRefinerFactory
//   Far::PrimvarRefiner                    -> far_polar::PrimvarRefiner
//   Far::TopologyLevel                     -> far_polar::TopologyLevel
//
// (the factory returns a std::unique_ptr: release() gives Far's raw pointer
// for Far's 'delete refiner'), errors are far_polar::Error exceptions rather
// than a null refiner, and the last level has triangles (the polar fans)
// besides quads, so Far's assert on quads goes. The
// program then checks its buffer against far_polar::RefinePositions() (the
// same refinement in double through whole arrays) and exits 1 when they
// differ by more than float rounding.
//
#include <far_polar/error.h>
#include <far_polar/polarRefinerFactory.h>
#include <far_polar/primvarRefiner.h>

#include <opensubdiv/far/topologyDescriptor.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "globeGeometry.h"

using namespace OpenSubdiv;

//------------------------------------------------------------------------------
// Vertex container implementation (as Far's tutorial's).
//
struct Vertex {
    // Minimal required interface ----------------------
    Vertex() {}

    void Clear(void* = 0) { _position[0] = _position[1] = _position[2] = 0.0f; }

    void AddWithWeight(Vertex const& src, float weight) {
        _position[0] += weight * src._position[0];
        _position[1] += weight * src._position[1];
        _position[2] += weight * src._position[2];
    }

    // Public interface ------------------------------------
    void SetPosition(float x, float y, float z) {
        _position[0] = x;
        _position[1] = y;
        _position[2] = z;
    }

    const float* GetPosition() const { return _position; }

private:
    float _position[3];
};

//------------------------------------------------------------------------------
int main(int, char**) {
    // Populate a topology descriptor with our raw data
    typedef Far::TopologyDescriptor Descriptor;

    Sdc::SchemeType type = OpenSubdiv::Sdc::SCHEME_CATMARK;

    Sdc::Options options;
    options.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);

    Descriptor desc;
    desc.numVertices = g_nverts;
    desc.numFaces = g_nfaces;
    desc.numVertsPerFace = g_vertsperface;
    desc.vertIndicesPerFace = g_vertIndices;

    int maxlevel = 2;
    bool failed = false;
    try {
        // Instantiate a far_polar::PolarRefiner from the descriptor (detects the poles)
        far_polar::PolarRefiner* refiner =
            far_polar::PolarRefinerFactory::Create(
                desc, far_polar::PolarRefinerFactory::Options(type, options))
                .release();

        // Uniformly refine the topology up to 'maxlevel'
        refiner->RefineUniform(Far::TopologyRefiner::UniformOptions(maxlevel));

        // Allocate a buffer for vertex primvar data: all levels' vertices
        std::vector<Vertex> vbuffer(refiner->GetNumVerticesTotal());
        Vertex* verts = &vbuffer[0];

        // Initialize coarse mesh positions
        int nCoarseVerts = g_nverts;
        for (int i = 0; i < nCoarseVerts; ++i)
            verts[i].SetPosition(g_verts[i][0], g_verts[i][1], g_verts[i][2]);

        // Interpolate vertex primvar data
        far_polar::PrimvarRefiner primvarRefiner(*refiner);

        Vertex* src = verts;
        for (int level = 1; level <= maxlevel; ++level) {
            Vertex* dst = src + refiner->GetLevel(level - 1).GetNumVertices();
            primvarRefiner.Interpolate(level, src, dst);
            src = dst;
        }

        {  // Output OBJ of the highest level refined -----------
            far_polar::TopologyLevel const& refLastLevel = refiner->GetLevel(maxlevel);
            int nverts = refLastLevel.GetNumVertices();
            int nfaces = refLastLevel.GetNumFaces();

            // Print vertex positions
            int firstOfLastVerts = refiner->GetNumVerticesTotal() - nverts;
            for (int vert = 0; vert < nverts; ++vert) {
                float const* pos = verts[firstOfLastVerts + vert].GetPosition();
                printf("v %f %f %f\n", pos[0], pos[1], pos[2]);
            }

            // Print faces: quads, and the triangles of the polar fans
            for (int face = 0; face < nfaces; ++face) {
                if (refLastLevel.IsFaceHole(face))
                    continue;
                Far::ConstIndexArray fverts = refLastLevel.GetFaceVertices(face);
                printf("f ");
                for (int vert = 0; vert < fverts.size(); ++vert)
                    printf("%d ", fverts[vert] + 1);  // OBJ uses 1-based arrays...
                printf("\n");
            }

            // Check against the whole-array refinement in double
            std::vector<double> control(&g_verts[0][0], &g_verts[0][0] + 3 * g_nverts);
            std::vector<double> ref = far_polar::RefinePositions(*refiner, control, maxlevel);
            double err = 0.0;
            for (int vert = 0; vert < nverts; ++vert)
                for (int c = 0; c < 3; ++c)
                    err = std::fmax(err, std::fabs(verts[firstOfLastVerts + vert].GetPosition()[c] -
                                                   ref[3 * vert + c]));
            bool ok = err <= 1e-5;
            fprintf(stderr,
                    "%d poles, level %d: %d vertices, %d faces; max |buffer - "
                    "RefinePositions| = %.3g: %s\n",
                    refiner->GetNumPoles(), maxlevel, nverts, nfaces, err, ok ? "ok" : "WRONG");
            failed = !ok || refiner->GetNumPoles() != 2;
        }
        delete refiner;
    } catch (far_polar::Error const& e) {
        fprintf(stderr, "far_tutorial_1_1_polar: %s\n", e.what());
        return 2;
    }
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
