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
    bool varying = false;       ///< record Far's varying (linear) rows as well
    /// Give the refined level Far's edges (PolarLevel::farEdges, derived from
    /// the parent level's Far topology), so that Far's refiner for it is
    /// handed its full topology instead of rebuilding it from the faces.
    bool deriveTopology = false;
};

/// One refinement step of a level: the next level's topology and
/// configurations, the operator S_m -> S_m+1, and Far's refiner (refined once)
/// that produced the Catmull-Clark rows.
struct StepResult {
    internal::PolarLevel next;
    SparseRows op;
    std::vector<SparseRows> fvarOps;  ///< per face-varying channel, extended value spaces
    SparseRows varyingOp;             ///< with StepOptions::varying: level m -> m+1 vertices
    std::unique_ptr<Far::TopologyRefiner> refiner;
};

/// The configurations of every face-varying channel of \p level over Far's
/// level \p L (the same topology, with the channels): a pole's configuration
/// in value indices where the channel's topology matches the vertex topology
/// at the pole and every vertex of links 1-2 (Far's
/// DoesVertexFVarTopologyMatch: one value, refined as vertex data), unless
/// the options interpolate face-varying data linearly everywhere.
void FindFVarConfigs(Far::TopologyLevel const& L, Sdc::Options const& sdc, internal::PolarLevel& level);

/// Refines \p cur once. \p refiner is Far's refiner over \p cur, not yet
/// refined (CreateFarRefiner()); it is refined here and returned in the result.
/// With StepOptions::carryTags the sharpness of the refined level is carried
/// into StepResult::next (derived from the parent, see polarStep.cpp); with
/// StepOptions::fullTopology Far's refined level keeps its full topology, so
/// that limit masks can be taken there.
StepResult StepLevel(internal::PolarLevel const& cur, std::unique_ptr<Far::TopologyRefiner> refiner,
                     StepOptions const& options);

/// One step of a level without configurations, read from Far's own
/// multi-level refiner (\p refiner refined past level \p m, whose level m is
/// \p cur): Far's level m+1 as it is, where a refiner rebuilt from \p cur's
/// face list could differ (Far keeps two child edges between the same two
/// vertices, e.g. under a face that repeats a vertex; a rebuild merges them).
StepResult StepFarLevel(internal::PolarLevel const& cur, Far::TopologyRefiner const& refiner, int m,
                        StepOptions const& options);

/// StepLevel() on a refiner built for \p cur.
StepResult StepLevel(internal::PolarLevel const& cur, Sdc::Options const& sdc, std::string const& name,
                     StepOptions const& options);

}  // namespace internal
}  // namespace far_polar

#endif  // FAR_POLAR_SRC_POLAR_STEP_H
