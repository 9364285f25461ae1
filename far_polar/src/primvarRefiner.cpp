//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// Primvar refinement in double through the refiner's operators (moved here
// from polarRefiner.cpp).
//
#include "far_polar/primvarRefiner.h"

#include "far_polar/error.h"

#include <algorithm>

namespace far_polar {

std::vector<double> RefineExtended(PolarRefiner const& refiner, std::vector<double> const& control,
                                   int level) {
    PolarLevel const& base = refiner.GetLevel(0);
    FAR_POLAR_CHECK(control.size() == 3 * (size_t)base.numVertices,
                    "RefinePositions: expected 3 coordinates per control vertex");
    FAR_POLAR_CHECK(level >= 0 && level <= refiner.GetMaxLevel(),
                    "RefinePositions: refine to the level first");
    std::vector<double> cur(3 * (size_t)base.GetExtendedSize());
    std::copy(control.begin(), control.end(), cur.begin());
    refiner.GetFourierOperator().Apply(control.data(), cur.data() + control.size());
    for (int m = 0; m < level; ++m) {
        SparseRows const& op = refiner.GetLevelOperator(m);
        std::vector<double> nxt(3 * (size_t)op.GetNumRows());
        op.Apply(cur.data(), nxt.data());
        cur.swap(nxt);
    }
    return cur;
}

std::vector<double> RefinePositions(PolarRefiner const& refiner, std::vector<double> const& control,
                                    int level) {
    std::vector<double> ext = RefineExtended(refiner, control, level);
    ext.resize(3 * (size_t)refiner.GetLevel(level).numVertices);
    return ext;
}

}  // namespace far_polar
