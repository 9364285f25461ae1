//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far. (private header)
//
// One refinement step of a level (DESIGN.md): Far refines Catmull-Clark, the
// rows of the new pole, 1-link and 2-link are replaced by the C^2PS rules,
// five moment rows per pole are appended, the fan-corner quads are split and
// the configurations and tags are carried to the next level:
//
//   C^2PS vertex (level m+1)      Far child vertex it replaces       rule
//   new pole                      vertex point of the pole           (1)
//   1-link j = 2h                 edge point of (pole, q_1h)         (2)
//   1-link j = 2h+1               face point of fan triangle h       (2)
//   2-link j = 2h                 vertex point of q_1h               (3)
//   2-link j = 2h+1               edge point of (q_1h, q_1,h+1)      (3)
//
// and each fan-corner quad (pole', E_h, F_h, E_h+1) is split along pole'-F_h.
//
#ifndef FAR_POLAR_SRC_POLAR_STEP_H
#define FAR_POLAR_SRC_POLAR_STEP_H

#include "farLevel.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/sparseRows.h"

#include <memory>
#include <vector>

namespace far_polar {
namespace internal {

/// How one step is taken.
struct StepOptions {
    bool uniform2Link = false;  ///< section 6: the 2-link by the uniform bi-3 rule
    bool carryTags = false;     ///< carry edge and vertex sharpness to the next level
    bool fullTopology = false;  ///< keep Far's full topology in the refined level (limit masks)
};

/// One refinement step of a level: the next level's topology and
/// configurations, the operator S_m -> S_m+1, and Far's refiner (refined once)
/// that produced the Catmull-Clark rows.
struct StepResult {
    PolarLevel next;
    SparseRows op;
    std::unique_ptr<Far::TopologyRefiner> refiner;
};

/// Refines \p cur once. \p refiner is Far's refiner over \p cur, not yet
/// refined (CreateFarRefiner()); it is refined here and returned in the result.
/// With StepOptions::carryTags the sharpness of the refined level is carried
/// into StepResult::next (derived from the parent, see polarStep.cpp); with
/// StepOptions::fullTopology Far's refined level keeps its full topology, so
/// that limit masks can be taken there.
StepResult StepLevel(PolarLevel const& cur, std::unique_ptr<Far::TopologyRefiner> refiner,
                     StepOptions const& options);

/// StepLevel() on a refiner built for \p cur.
StepResult StepLevel(PolarLevel const& cur, Sdc::Options const& sdc, std::string const& name,
                     StepOptions const& options);

}  // namespace internal
}  // namespace far_polar

#endif  // FAR_POLAR_SRC_POLAR_STEP_H
