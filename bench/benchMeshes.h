//
// far_polar -- polar_bench: the meshes the benchmarks run on.
//
#ifndef FAR_POLAR_BENCH_BENCH_MESHES_H
#define FAR_POLAR_BENCH_BENCH_MESHES_H

#include "far_polar/controlMesh.h"

#include <string>
#include <vector>

namespace far_polar {
namespace bench {

/// \brief A UV sphere: two triangle-fan poles of valence \p valence, quad
/// rings between them, about \p targetFaces faces (at least two quad rings,
/// so that both poles are polar configurations).
ControlMesh MakeGlobe(int valence, int targetFaces);

/// \brief Gives a MakeGlobe() mesh the texture coordinates of Blender's UV
/// sphere: n + 1 columns per latitude ring (a u-seam at phi = 0), each pole
/// corner its own value at the u of its triangle's centroid (a seam along
/// every spoke), v the latitude. Channel 0, mode FVAR_LINEAR_CORNERS_PLUS1
/// (Blender's default "Keep Corners").
void AddGlobeUVs(ControlMesh& globe, int valence);

/// \brief One benchmark mesh: its name in case names and its control mesh.
struct BenchMesh {
    std::string name;  ///< e.g. "bishop", "globe128", or a caller's file stem
    ControlMesh mesh;
};

/// \brief Registers bench/patch_bench.cpp's BuildPatches/EvalPatches cases.
void RegisterPatchBenchmarks(bool smoke);

}  // namespace bench
}  // namespace far_polar

#endif
