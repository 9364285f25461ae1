//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// The limits far_polar knows in closed form, in one include: the pole's jet
// (poleJet.h), the limit rows of a level's vertices (limitRows.h) and
// curvature from derivatives (curvature.h).
//
#ifndef FAR_POLAR_POLAR_LIMIT_H
#define FAR_POLAR_POLAR_LIMIT_H

#include "far_polar/curvature.h"
#include "far_polar/limitRows.h"
#include "far_polar/poleJet.h"

#endif  // FAR_POLAR_POLAR_LIMIT_H
