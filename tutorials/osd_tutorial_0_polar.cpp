//
// far_polar tutorial: OpenSubdiv's osd_tutorial_0 on a mesh with poles.
//
//------------------------------------------------------------------------------
// Tutorial description:
//
// OpenSubdiv's first Osd tutorial -- a stencil table of the last level
// evaluated by Osd::CpuEvaluator::EvalStencils in one Osd::CpuVertexBuffer
// that holds the control vertices followed by the refined ones, described by
// two Osd::BufferDescriptors -- on a globe with two valence-6 poles. The Osd
// part is Far's tutorial's, unchanged: far_polar::StencilTableFactory returns
// a plain Far::StencilTable. The type changes are:
//
//   Far::TopologyRefiner                   -> far_polar::PolarRefiner
//   Far::TopologyRefinerFactory<Descriptor> -> far_polar::PolarRefinerFactory
//   Far::StencilTableFactory               -> far_polar::StencilTableFactory
//
// (the refiner factory returns a std::unique_ptr: release() gives Far's raw
// pointer), and errors are far_polar::Error exceptions.
// The table owns its data, so the refiner may go before the table is used,
// as in Far's tutorial. The program prints the MEL particle script, checks
// the refined vertices against far_polar::RefinePositions() (double) and
// exits 1 when they differ by more than float rounding.
//
#include <far_polar/error.h>
#include <far_polar/polarRefinerFactory.h>
#include <far_polar/primvarRefiner.h>
#include <far_polar/stencilTableFactory.h>

#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/osd/cpuEvaluator.h>
#include <opensubdiv/osd/cpuVertexBuffer.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "globeGeometry.h"

using namespace OpenSubdiv;

static far_polar::PolarRefiner const* createTopologyRefiner(int maxlevel) {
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

    // Uniformly refine the topology up to 'maxlevel'
    refiner->RefineUniform(Far::TopologyRefiner::UniformOptions(maxlevel));
    return refiner;
}

//------------------------------------------------------------------------------
int main(int, char**) {
    int maxlevel = 2, nCoarseVerts = 0, nRefinedVerts = 0;
    std::vector<double> reference;  // for the check at the end
    try {
        //
        // Setup phase
        //
        Far::StencilTable const* stencilTable = NULL;
        {  // Setup Far::StencilTable
            far_polar::PolarRefiner const* refiner = createTopologyRefiner(maxlevel);

            // Setup a factory to create a Far::StencilTable
            far_polar::StencilTableFactory::Options options;
            options.generateOffsets = true;
            options.generateIntermediateLevels = false;

            stencilTable = far_polar::StencilTableFactory::Create(*refiner, options);

            nCoarseVerts = refiner->GetLevel(0).GetNumVertices();
            nRefinedVerts = stencilTable->GetNumStencils();
            reference = far_polar::RefinePositions(
                *refiner, std::vector<double>(&g_verts[0][0], &g_verts[0][0] + 3 * g_nverts),
                maxlevel);

            // We are done with the refiner
            delete refiner;
        }

        // Setup a buffer for vertex primvar data:
        Osd::CpuVertexBuffer* vbuffer =
            Osd::CpuVertexBuffer::Create(3, nCoarseVerts + nRefinedVerts);

        //
        // Execution phase (every frame)
        //
        {
            // Pack the control vertex data at the start of the vertex buffer
            // and update every time control data changes
            vbuffer->UpdateData(&g_verts[0][0], 0, nCoarseVerts);

            Osd::BufferDescriptor srcDesc(0, 3, 3);
            Osd::BufferDescriptor dstDesc(nCoarseVerts * 3, 3, 3);

            // Launch the computation
            Osd::CpuEvaluator::EvalStencils(vbuffer, srcDesc, vbuffer, dstDesc, stencilTable);
        }

        bool ok = true;
        {  // Visualization with Maya : print a MEL script that generates particles
           // at the location of the refined vertices

            printf("particle ");
            float const* refinedVerts = vbuffer->BindCpuBuffer() + 3 * nCoarseVerts;
            for (int i = 0; i < nRefinedVerts; ++i) {
                float const* vert = refinedVerts + 3 * i;
                printf("-p %f %f %f\n", vert[0], vert[1], vert[2]);
            }
            printf("-c 1;\n");

            // Check against the whole-array refinement in double
            double err = reference.size() == 3 * (size_t)nRefinedVerts ? 0.0 : INFINITY;
            for (int i = 0; i < 3 * nRefinedVerts && i < (int)reference.size(); ++i)
                err = std::fmax(err, std::fabs(refinedVerts[i] - reference[i]));
            ok = err <= 1e-5;
            fprintf(stderr,
                    "level %d: %d control + %d refined vertices; max |EvalStencils - "
                    "RefinePositions| = %.3g: %s\n",
                    maxlevel, nCoarseVerts, nRefinedVerts, err, ok ? "ok" : "WRONG");
        }

        delete stencilTable;
        delete vbuffer;
        return ok ? EXIT_SUCCESS : EXIT_FAILURE;
    } catch (far_polar::Error const& e) {
        fprintf(stderr, "osd_tutorial_0_polar: %s\n", e.what());
        return 2;
    }
}
