//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// The patch table of the C^2PS limit surface: Far's patches outside links 0-2
// of every pole, the C^2PS ring patches of levels 1..D there, and the polar
// end cap (see polarPatchTableFactory.h for the construction; the steps are
// internal::PolarPatchTableBuilder's, polarPatchTableBuilder.cpp).
//
#include "far_polar/polarPatchTableFactory.h"

#include "polarPatchTableBuilder.h"

namespace far_polar {

std::unique_ptr<PolarPatchTable const> PolarPatchTableFactory::Create(PolarRefiner const& refiner,
                                                                      Options options) {
    internal::PolarPatchTableBuilder builder(refiner, options);
    builder.CheckOptions();
    builder.FindPoleRings();
    builder.BuildFarPatches();
    builder.BuildPolarPoints();
    builder.BuildPtexRegions();
    builder.BuildPolarPatches();
    builder.BuildFVarPatches();
    return builder.Finish();
}

}  // namespace far_polar
