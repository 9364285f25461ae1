//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_SURFACE_TESSELLATION_H
#define FAR_POLAR_SURFACE_TESSELLATION_H

#include "far_polar/polarRefiner.h"

#include <vector>

namespace far_polar {

/// \brief Options of TessellateSurfaces (polar_refine --tessellate N).
struct SurfaceTessellationOptions {
    /// \brief N: segments along every edge of every face, rounded up to even
    /// (1..1024). A quad is sampled on an N x N grid, each quad sub-face of a
    /// non-quad (Bfr's parameterization) on an (N/2) x (N/2) grid: the sample
    /// counts of TessellateLimit (polarPatchMap.h) for the same N.
    int rate = 4;
    /// \brief Evaluate unit normals (normalized Du x Dv).
    bool normals = true;
    /// \brief Face-varying channel evaluated as texture coordinates (its first
    /// two components; -1: none; a channel the control mesh lacks, or one
    /// without values, is skipped).
    int uvChannel = 0;
};

/// \brief The limit surface tessellated face by face (Bfr::Tessellation on
/// PolarSurfaceFactory's surfaces), welded exactly.
struct SurfaceTessellation {
    int rate = 0;                   ///< the Bfr rate used (N rounded up to even)
    std::vector<double> positions;  ///< 3 per point
    std::vector<double> normals;    ///< 3 per point, unit (empty unless asked)
    std::vector<int> faceSizes;     ///< vertices of each facet (4; 3 where Bfr makes triangles)
    std::vector<int> faceVertices;  ///< point indices, counter-clockwise as the control faces
    std::vector<int> controlFace;   ///< the control-mesh face of each facet
    std::vector<double> uvs;        ///< 2 per texture coordinate (empty: no channel)
    std::vector<int> faceUVs;       ///< texture coordinate indices, parallel to faceVertices
    int numPatchFaces = 0;          ///< faces evaluated through Far's patches (see below)
    int numPolarUVFaces = 0;        ///< polar faces whose uvs are polar face-varying surfaces
};

/// \brief Tessellates every non-hole face of \p refiner's control mesh at
/// the uniform rate of \p options with Bfr::Tessellation, evaluating
/// PolarSurfaceFactory's Surface<double> of the face (C^2PS at the poles,
/// Bfr elsewhere) from \p controlPositions (3 per control vertex of
/// GetControlMesh(); with a pole preparation they are mapped to level 0 by
/// PrepareControlPoints, and the faces are those of the prepared cage).
///
/// Welding is exact: a point at a control vertex is evaluated once (by the
/// first face that reaches it) and keyed by the vertex; the points inside a
/// control edge are evaluated once and keyed by (edge, index along the edge
/// from its first vertex); interior points belong to their face. Texture
/// coordinates are welded the same way where the face-varying values of the
/// corners agree (a seam gets its own coordinates on each side).
///
/// Texture coordinates are the channel's face-varying limit: the factory's
/// face-varying surfaces, Bfr's away from the poles and on the polar faces
/// the face-varying patches of a PolarPatchTable (C^2PS patches of the values
/// where the channel is continuous at the pole, the limit of the linear fan
/// rule at seam poles and in mode FVAR_LINEAR_ALL: see PolarPatchTable);
/// numPolarUVFaces counts the polar faces.
///
/// Faces with a valence-2 interior vertex at a corner (away from the poles)
/// are Far's patches (PolarSurfaceFactory::IsFaceFromFarPatches: OpenSubdiv
/// 3.5.0's Bfr crashes building their surfaces); numPatchFaces counts them.
///
/// \note Throws far_polar::Error when the rate is outside 1..1024 or the
///       positions do not match the mesh.
SurfaceTessellation TessellateSurfaces(PolarRefiner const& refiner,
                                       std::vector<double> const& controlPositions,
                                       SurfaceTessellationOptions const& options);

}  // namespace far_polar

#endif  // FAR_POLAR_SURFACE_TESSELLATION_H
