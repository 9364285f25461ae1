//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far. (private header)
//
// Polar detection on Far's topology of the control mesh.
//
#ifndef FAR_POLAR_SRC_POLAR_DETECTION_H
#define FAR_POLAR_SRC_POLAR_DETECTION_H

#include "farLevel.h"
#include "far_polar/polarRefiner.h"

#include <vector>

namespace far_polar {
namespace internal {

/// Every vertex examined, and the accepted configurations.
struct DetectionResult {
    std::vector<PoleCandidate> candidates;
    std::vector<PolarConfig> poles;  ///< empty unless keepConfigurations
};

/// Examines every vertex of \p L whose faces are all triangles: a pole when it
/// is interior, its fan closes, its 1-link vertices are 4-valent with two fan
/// triangles and two quads, its 2-link closes into a loop of quads, no crease
/// or corner tag touches links 0-1, and its links do not overlap an accepted
/// configuration. With \p keepConfigurations false (Scheme::Catmark) the
/// verdicts are reported but no configuration is kept.
DetectionResult DetectPoles(Far::TopologyLevel const& L, int minValence, bool keepConfigurations);

}  // namespace internal
}  // namespace far_polar

#endif  // FAR_POLAR_SRC_POLAR_DETECTION_H
