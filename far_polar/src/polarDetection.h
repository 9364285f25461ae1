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
/// or corner tag touches links 0-1, links 0-2 are manifold (Far's
/// IsVertexNonManifold) and no hole face touches links 0-1, and its links do not overlap an
/// accepted configuration. With \p keepConfigurations false (Scheme::Catmark) the verdicts are
/// reported but no configuration is kept.
DetectionResult DetectPoles(Far::TopologyLevel const& L, int minValence, bool keepConfigurations);

/// The checks of the pole and its fan alone (interior, valence, no corner
/// or hole, the fan closes, the 1-link is simple, no crease on a fan edge):
/// fills \p cfg's pole, link1 and fanFaces and returns "" when they pass,
/// else the reason. What fails after them (the 1-link, the 2-link, an
/// overlap) a new link between the pole and its 1-link can fix.
std::string ExamineFan(Far::TopologyLevel const& L, int v, int minValence, PolarConfig& cfg);

/// The non-manifold edges and vertices of \p L in one line (empty when none).
std::string DescribeNonManifold(Far::TopologyLevel const& L);

}  // namespace internal
}  // namespace far_polar

#endif  // FAR_POLAR_SRC_POLAR_DETECTION_H
