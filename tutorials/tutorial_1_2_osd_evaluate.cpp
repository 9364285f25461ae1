//
// far_polar tutorial 1.2 -- a chain of stencil tables evaluated by
// Osd::CpuEvaluator in one Osd vertex buffer.
//
//------------------------------------------------------------------------------
// Tutorial description:
//
// far_polar's tables are plain Far::StencilTables: whatever evaluates Far's
// stencils evaluates them. PolarStencilTableFactory::Create() returns a
// PolarStencilChain, the tables in evaluation order with their places in one
// buffer of chain.bufferSize elements:
//
//   [ control points | moments (5 per pole) | ... | level-L vertices | ... ]
//     0                ^ dstOffset of the Fourier table   ^ outputOffset
//
// Each stage reads its table's source span at srcOffset and writes its
// stencils at dstOffset; the stages run one after the other, so later stages
// read what earlier ones wrote, as OpenSubdiv's own intermediate-level tables
// do. This tutorial reads an OBJ (default: data/globe.obj, two valence-20
// poles), builds the three layouts of the chain (Composed, PerLevel,
// Flattened), evaluates each with Osd::CpuEvaluator::EvalStencils on an
// Osd::CpuVertexBuffer, and compares the level-L vertices with
// far_polar::RefinePositions() (the same refinement in double through the
// refiner's operators). It exits 1 when a layout differs by more than float
// rounding (2e-6 of the mesh's extent).
//
#include <far_polar/error.h>
#include <far_polar/objIO.h>
#include <far_polar/polarRefiner.h>
#include <far_polar/polarStencilTableFactory.h>
#include <far_polar/primvarRefiner.h>

#include <opensubdiv/osd/bufferDescriptor.h>
#include <opensubdiv/osd/cpuEvaluator.h>
#include <opensubdiv/osd/cpuVertexBuffer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

namespace Osd = OpenSubdiv::Osd;
using Factory = far_polar::PolarStencilTableFactory;

// Runs every stage of `chain` on one Osd buffer holding the control points;
// returns the level-L vertices (3 floats each).
static std::vector<float> EvaluateWithOsd(far_polar::PolarStencilChain const& chain,
                                          std::vector<float> const& control) {
    std::unique_ptr<Osd::CpuVertexBuffer> buffer(Osd::CpuVertexBuffer::Create(3, chain.bufferSize));
    buffer->UpdateData(control.data(), 0, chain.numControlVertices);
    for (far_polar::PolarStencilChain::Stage const& stage : chain.stages) {
        Osd::BufferDescriptor src(3 * stage.srcOffset, 3, 3);  // offset, length, stride
        Osd::BufferDescriptor dst(3 * stage.dstOffset, 3, 3);
        Osd::CpuEvaluator::EvalStencils(buffer.get(), src, buffer.get(), dst, stage.table.get());
    }
    float const* out = buffer->BindCpuBuffer() + 3 * chain.outputOffset;
    return std::vector<float>(out, out + 3 * chain.numOutputVertices);
}

int main(int argc, char** argv) {
    char const* path = argc > 1 ? argv[1] : "data/globe.obj";
    int level = 3;
    try {
        far_polar::ControlMesh mesh = far_polar::ReadObj(path);
        far_polar::PolarRefiner refiner(mesh);
        refiner.RefineUniform(level);
        std::printf("%s: %d control vertices, %d poles, level %d: %d vertices\n", path,
                    mesh.numVertices, refiner.GetNumPoles(), level,
                    refiner.GetLevelData(level).numVertices);

        std::vector<double> reference = far_polar::RefinePositions(refiner, mesh.positions, level);
        std::vector<float> control(mesh.positions.begin(), mesh.positions.end());
        double lo = *std::min_element(mesh.positions.begin(), mesh.positions.end());
        double hi = *std::max_element(mesh.positions.begin(), mesh.positions.end());
        double tolerance = 2e-6 * (hi - lo);

        struct Named {
            char const* name;
            far_polar::StencilLayout layout;
        };
        int failures = 0;
        for (Named layout : {Named{"Composed", far_polar::StencilLayout::Composed},
                             Named{"PerLevel", far_polar::StencilLayout::PerLevel},
                             Named{"Flattened", far_polar::StencilLayout::Flattened}}) {
            Factory::Options options;
            options.layout = layout.layout;
            options.level = level;
            far_polar::PolarStencilChain chain = Factory::Create(refiner, options);

            std::printf("\n%s: buffer of %d elements, level %d at [%d, %d)\n", layout.name,
                        chain.bufferSize, chain.level, chain.outputOffset,
                        chain.outputOffset + chain.numOutputVertices);
            for (far_polar::PolarStencilChain::Stage const& stage : chain.stages)
                std::printf("  stage: [%d, %d) -> [%d, %d), %d stencils, %zu weights\n",
                            stage.srcOffset, stage.srcOffset + stage.table->GetNumControlVertices(),
                            stage.dstOffset, stage.dstOffset + stage.table->GetNumStencils(),
                            stage.table->GetNumStencils(), stage.table->GetWeights().size());

            std::vector<float> x = EvaluateWithOsd(chain, control);
            double error = x.size() == reference.size() ? 0.0 : INFINITY;
            for (size_t i = 0; i < x.size() && i < reference.size(); ++i)
                error = std::max(error, std::fabs(x[i] - reference[i]));
            bool ok = error <= tolerance;
            std::printf("  max |Osd - RefinePositions| = %.3g (tolerance %.3g): %s\n", error,
                        tolerance, ok ? "ok" : "WRONG");
            failures += ok ? 0 : 1;
        }
        std::printf(failures ? "\n%d layout(s) FAILED\n" : "\nall layouts agree\n", failures);
        return failures ? 1 : 0;
    } catch (far_polar::Error const& e) {
        std::fprintf(stderr, "tutorial_1_2_osd_evaluate: %s\n", e.what());
        return 2;
    }
}
