//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_POLAR_CONFIG_H
#define FAR_POLAR_POLAR_CONFIG_H

#include <vector>

namespace far_polar {

/// \brief One polar configuration at one level: the pole, its fan and two links.
///
/// link1[h] and link1[h+1] are the rim of fan triangle fanFaces[h], wound
/// (pole, link1[h], link1[h+1]); link2[h] is the radial neighbour of link1[h].
struct PolarConfig {
    int pole = -1;              ///< the polar vertex q_00
    std::vector<int> link1;     ///< q_{1h}, h = 0..n-1
    std::vector<int> link2;     ///< q_{2h}
    std::vector<int> fanFaces;  ///< triangle (pole, link1[h], link1[h+1])
    /// \brief The valence n (size of the 1-link).
    int GetValence() const { return (int)link1.size(); }
};

}  // namespace far_polar

#endif  // FAR_POLAR_POLAR_CONFIG_H
