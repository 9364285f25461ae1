//
// far_polar tutorial: OpenSubdiv's far_tutorial_4_1 on a mesh with poles.
//
//------------------------------------------------------------------------------
// Tutorial description:
//
// OpenSubdiv's stencil tutorial -- build a Far::StencilTable of the last
// level's vertices, factorized on the control vertices, and apply it to the
// control vertex data with UpdateValues() (what an application does every
// frame after moving the control points) -- on a globe with two valence-6
// poles. far_polar::StencilTableFactory::Create() takes Far's Options and
// returns a plain Far::StencilTable that the caller deletes; the type changes
// are:
//
//   Far::TopologyRefiner                   -> far_polar::PolarRefiner
//   Far::TopologyRefinerFactory<Descriptor> -> far_polar::PolarRefinerFactory
//   Far::StencilTableFactory               -> far_polar::StencilTableFactory
//
// (the refiner factory returns a std::unique_ptr: release() gives Far's raw
// pointer), and errors are far_polar::Error exceptions.
// The program prints Far's tutorial's MEL particle script, then checks the
// refined vertices against far_polar::RefinePositions() (double) and exits 1
// when they differ by more than float rounding.
//
#include <far_polar/error.h>
#include <far_polar/polarRefinerFactory.h>
#include <far_polar/primvarRefiner.h>
#include <far_polar/stencilTableFactory.h>

#include <opensubdiv/far/stencilTable.h>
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
    float const* GetPosition() const { return _position; }

private:
    float _position[3];
};

static far_polar::PolarRefiner* createTopologyRefiner() {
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

    // Instantiate a far_polar::PolarRefiner from the descriptor (Far's
    // factory returns a raw pointer; ours a std::unique_ptr)
    far_polar::PolarRefiner* refiner =
        far_polar::PolarRefinerFactory::Create(
            desc, far_polar::PolarRefinerFactory::Options(type, options))
            .release();
    return refiner;
}

//------------------------------------------------------------------------------
int main(int, char**) {
    try {
        // Generate a PolarRefiner.
        far_polar::PolarRefiner* refiner = createTopologyRefiner();

        // Uniformly refine the topology up to 'maxlevel'.
        int maxlevel = 3;
        refiner->RefineUniform(Far::TopologyRefiner::UniformOptions(maxlevel));

        // Use the stencil table factory to create a discrete stencil table
        // note: we only want stencils for the highest refinement level.
        far_polar::StencilTableFactory::Options options;
        options.generateIntermediateLevels = false;
        options.generateOffsets = true;

        Far::StencilTable const* stencilTable =
            far_polar::StencilTableFactory::Create(*refiner, options);

        // Allocate vertex primvar buffer (1 stencil for each vertex)
        int nstencils = stencilTable->GetNumStencils();
        std::vector<Vertex> vertexBuffer(nstencils);

        // Quick & dirty re-cast of the primvar data from our globe
        // (this is where you would drive shape deformations every frame)
        Vertex* controlValues = reinterpret_cast<Vertex*>(g_verts);

        {  // This section would be applied every frame after control vertices have
           // been moved.

            // Apply stencils on the control vertex data to update the primvar data
            // of the refined vertices.
            stencilTable->UpdateValues(controlValues, &vertexBuffer[0]);
        }

        {  // Visualization with Maya : print a MEL script that generates particles
           // at the location of the refined vertices

            printf("particle ");
            for (int i = 0; i < (int)vertexBuffer.size(); ++i) {
                float const* pos = vertexBuffer[i].GetPosition();
                printf("-p %f %f %f\n", pos[0], pos[1], pos[2]);
            }
            printf("-c 1;\n");
        }

        // Check against the whole-array refinement in double.
        std::vector<double> ref = far_polar::RefinePositions(
            *refiner, std::vector<double>(&g_verts[0][0], &g_verts[0][0] + 3 * g_nverts), maxlevel);
        double err = ref.size() == 3 * vertexBuffer.size() ? 0.0 : INFINITY;
        for (size_t i = 0; i < vertexBuffer.size() && 3 * i < ref.size(); ++i)
            for (int c = 0; c < 3; ++c)
                err = std::fmax(err, std::fabs(vertexBuffer[i].GetPosition()[c] - ref[3 * i + c]));
        bool ok = err <= 1e-5 && refiner->GetNumPoles() == 2;
        fprintf(stderr,
                "%d poles, level %d: %d stencils, %zu weights; max |UpdateValues - "
                "RefinePositions| = %.3g: %s\n",
                refiner->GetNumPoles(), maxlevel, nstencils, stencilTable->GetWeights().size(), err,
                ok ? "ok" : "WRONG");

        delete refiner;
        delete stencilTable;
        return ok ? EXIT_SUCCESS : EXIT_FAILURE;
    } catch (far_polar::Error const& e) {
        fprintf(stderr, "far_tutorial_4_1_polar: %s\n", e.what());
        return 2;
    }
}
