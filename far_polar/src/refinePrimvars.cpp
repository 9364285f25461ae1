//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// Whole-array primvar refinement in double through the refiner's operators
// (refinePrimvars.h).
//
#include "far_polar/refinePrimvars.h"

#include "far_polar/error.h"

#include <algorithm>
#include <string>

namespace far_polar {

namespace {
std::vector<double> refineExtended(PolarRefiner const& refiner, std::vector<double> const& control,
                                   int level) {
    internal::PolarLevel const& base = refiner.GetLevelData(0);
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
}  // namespace

std::vector<double> RefineExtended(PolarRefiner const& refiner, std::vector<double> const& control,
                                   int level) {
    // With a pole preparation, the original control points through its operator first.
    if (refiner.GetPreparation())
        return refineExtended(refiner, PrepareControlPoints(refiner, control, 3), level);
    return refineExtended(refiner, control, level);
}

std::vector<double> RefinePositions(PolarRefiner const& refiner, std::vector<double> const& control,
                                    int level) {
    std::vector<double> ext = RefineExtended(refiner, control, level);
    ext.resize(3 * (size_t)refiner.GetLevelData(level).numVertices);
    return ext;
}

std::vector<double> RefineFaceVaryingExtended(PolarRefiner const& refiner, int channel, int level) {
    FAR_POLAR_CHECK(channel >= 0 && channel < refiner.GetNumFVarChannels(),
                    "RefineFaceVarying: no such face-varying channel");
    FAR_POLAR_CHECK(level >= 0 && level <= refiner.GetMaxLevel(),
                    "RefineFaceVarying: refine to the level first");
    // With a pole preparation, the prepared cage's values (its operator applied).
    PreparedCage const* prep = refiner.GetPreparation();
    FVarChannel const& ch = (prep ? prep->mesh : refiner.GetControlMesh()).fvarChannels[channel];
    if (ch.values.empty() && ch.numValues > 0)
        throw Error("RefineFaceVarying: channel " + std::to_string(channel) +
                    " has no values (a topology-only mesh): PrimvarRefinerReal takes them");
    int w = ch.width;
    std::vector<double> cur(w * (size_t)refiner.GetLevelData(0).fvar[channel].GetExtendedSize());
    std::copy(ch.values.begin(), ch.values.end(), cur.begin());
    refiner.GetFVarFourierOperator(channel).Apply(ch.values.data(), cur.data() + ch.values.size(),
                                                  w);
    for (int m = 0; m < level; ++m) {
        SparseRows const& op = refiner.GetFVarLevelOperator(channel, m);
        std::vector<double> nxt(w * (size_t)op.GetNumRows());
        op.Apply(cur.data(), nxt.data(), w);
        cur.swap(nxt);
    }
    return cur;
}

std::vector<double> RefineFaceVarying(PolarRefiner const& refiner, int channel, int level) {
    std::vector<double> ext = RefineFaceVaryingExtended(refiner, channel, level);
    ext.resize((size_t)refiner.GetControlMesh().fvarChannels[channel].width *
               refiner.GetLevelData(level).fvar[channel].numValues);
    return ext;
}

std::vector<double> RefineVarying(PolarRefiner const& refiner, std::vector<double> const& control0,
                                  int width, int level) {
    std::vector<double> prepared;
    if (refiner.GetPreparation())
        prepared = PrepareControlPoints(refiner, control0, width);
    std::vector<double> const& control = refiner.GetPreparation() ? prepared : control0;
    FAR_POLAR_CHECK(
        width >= 1 && control.size() == (size_t)width * refiner.GetLevelData(0).numVertices,
        "RefineVarying: expected width values per control vertex");
    FAR_POLAR_CHECK(level >= 0 && level <= refiner.GetMaxLevel(),
                    "RefineVarying: refine to the level first");
    std::vector<double> cur(control);
    for (int m = 0; m < level; ++m) {
        SparseRows const& op = refiner.GetVaryingLevelOperator(m);
        std::vector<double> nxt(width * (size_t)op.GetNumRows());
        op.Apply(cur.data(), nxt.data(), width);
        cur.swap(nxt);
    }
    return cur;
}

}  // namespace far_polar
