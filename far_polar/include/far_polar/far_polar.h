//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// The whole public API in one include (tests/publicHeaders_test checks that
// every public header is listed here).
//
#ifndef FAR_POLAR_FAR_POLAR_H
#define FAR_POLAR_FAR_POLAR_H

#include "far_polar/controlMesh.h"
#include "far_polar/curvature.h"
#include "far_polar/error.h"
#include "far_polar/farDescriptor.h"
#include "far_polar/farErrors.h"
#include "far_polar/fvarLimits.h"
#include "far_polar/fvarTessellation.h"
#include "far_polar/levelOperators.h"
#include "far_polar/limitRows.h"
#include "far_polar/limitStencilTableFactory.h"
#include "far_polar/limitTessellation.h"
#include "far_polar/meshFile.h"
#include "far_polar/names.h"
#include "far_polar/objIO.h"
#include "far_polar/patchSampling.h"
#include "far_polar/polarConfig.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarPatchCoord.h"
#include "far_polar/polarPatchMap.h"
#include "far_polar/polarPatchTable.h"
#include "far_polar/polarPatchTableFactory.h"
#include "far_polar/polarRefineTool.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/polarRefinerFactory.h"
#include "far_polar/polarScheme.h"
#include "far_polar/polarStencilTableFactory.h"
#include "far_polar/polarSurfaceFactory.h"
#include "far_polar/poleJet.h"
#include "far_polar/polePreparation.h"
#include "far_polar/primvarRefiner.h"
#include "far_polar/ptexLimitEvaluator.h"
#include "far_polar/ptexLocation.h"
#include "far_polar/refinePrimvars.h"
#include "far_polar/report.h"
#include "far_polar/sparseRows.h"
#include "far_polar/stencilIO.h"
#include "far_polar/stencilTableFactory.h"
#include "far_polar/surface.h"
#include "far_polar/surfaceTessellation.h"
#include "far_polar/topologyLevel.h"

#endif  // FAR_POLAR_FAR_POLAR_H
