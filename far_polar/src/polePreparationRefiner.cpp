//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// The pole preparation as seen through a PolarRefiner (polePreparation.h).
//
#include "far_polar/error.h"
#include "far_polar/polarRefiner.h"

namespace far_polar {

std::vector<double> PrepareControlPoints(PolarRefiner const& refiner,
                                         std::vector<double> const& control, int width) {
    FAR_POLAR_CHECK(width >= 1 && control.size() == (size_t)width * refiner.GetNumControlVertices(),
                    "PrepareControlPoints: expected width values per control vertex");
    PreparedCage const* prep = refiner.GetPreparation();
    if (!prep)
        return control;
    std::vector<double> out((size_t)width * prep->vertexOperator.GetNumRows());
    prep->vertexOperator.Apply(control.data(), out.data(), width);
    return out;
}

std::vector<PoleSpot> ReportPoleSpots(PolarRefiner const& refiner) {
    if (PreparedCage const* prep = refiner.GetPreparation())
        return prep->spots;
    PolePreparationOptions opt = refiner.GetOptions().preparation;
    opt.minValence = refiner.GetOptions().minValence;
    return FindPoleSpots(refiner.GetControlMesh(), opt);
}

}  // namespace far_polar
