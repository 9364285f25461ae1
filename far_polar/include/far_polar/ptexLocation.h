//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_PTEX_LOCATION_H
#define FAR_POLAR_PTEX_LOCATION_H

namespace far_polar {

/// \brief A point of the control mesh's ptex parametrization.
struct PtexLocation {
    int face = -1;   ///< ptex id (Far::PtexIndices of the control mesh)
    double u = 0.0;  ///< ptex u in [0, 1]
    double v = 0.0;  ///< ptex v in [0, 1]
};

}  // namespace far_polar

#endif  // FAR_POLAR_PTEX_LOCATION_H
