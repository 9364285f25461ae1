//
// app IN.obj LEVEL -- uses the installed far_polar package: refines IN.obj,
// builds the composed stencil chain, evaluates it with Far and compares it with
// the double-precision refinement. Prints "vertices N faces F poles P maxdiff D".
//
#include <far_polar/error.h>
#include <far_polar/objIO.h>
#include <far_polar/polarRefiner.h>
#include <far_polar/primvarRefiner.h>
#include <far_polar/stencilIO.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: app IN.obj LEVEL\n");
        return 2;
    }
    try {
        int level = std::atoi(argv[2]);
        far_polar::ControlMesh mesh = far_polar::ReadObj(argv[1]);
        far_polar::PolarRefiner refiner(mesh);
        refiner.RefineUniform(level);
        far_polar::StencilFileReal<double> file =
            far_polar::CreateStencilFile<double>(refiner, level);
        std::vector<double> buffer = far_polar::EvaluateStencilFile(file, mesh.positions);
        std::vector<double> ref = far_polar::RefinePositions(refiner, mesh.positions, level);
        double d = 0.0;
        for (size_t i = 0; i < ref.size(); ++i)
            d = std::fmax(d, std::fabs(ref[i] - buffer[3 * (size_t)file.chain.outputOffset + i]));
        std::printf("vertices %d faces %d poles %d maxdiff %.3g\n", file.chain.numOutputVertices,
                    (int)file.faceSizes.size(), refiner.GetNumPoles(), d);
    } catch (far_polar::Error const& e) {
        std::fprintf(stderr, "app: %s\n", e.what());
        return 2;
    }
    return 0;
}
