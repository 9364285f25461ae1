//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_SURFACE_H
#define FAR_POLAR_SURFACE_H

#include <opensubdiv/bfr/parameterization.h>
#include <opensubdiv/bfr/surface.h>

#include <memory>

namespace far_polar {

namespace Bfr = OpenSubdiv::Bfr;

namespace internal {
struct PolarFaceSurface;
}  // namespace internal

/// \brief The limit surface of one face of a PolarRefiner's control mesh, with
/// the interface of Bfr::Surface<REAL> (same nested types, same methods, same
/// meaning of their arguments), so that Bfr client code changes its types and
/// nothing else; Bfr::Tessellation takes GetParameterization() unchanged.
///
/// Made by PolarSurfaceFactory. On faces away from the polar configurations
/// the surface is Bfr's own (Bfr::RefinerSurfaceFactory on the control mesh's
/// Far refiner: identical results). On the faces of links 0-2 of a pole it is
/// the C^2PS limit (PolarPatchTable's exact ring patches and its end cap),
/// parameterized by the Bfr::Parameterization Bfr gives that face under
/// Catmark, derivatives with respect to that parameterization (on the
/// sub-faces of a non-quad, with respect to Bfr's sub-face tile coordinate,
/// which is Far's convention for ptex derivatives: twice the normalized
/// sub-face coordinate).
///
/// \note In a fan triangle's pole corner the parameterization (ptex u, v of
///       the corner -> polar r = max(u, v)/2) has a kink on the diagonal u = v
///       (derivatives jump there, the normal does not) and is singular at the
///       pole: there Evaluate gives the limit point, Du and Dv as the one-sided
///       derivatives along the corner's two edges (their cross product has the
///       direction of the pole's normal, eq. 32), Duu and Dvv one-sided along
///       the same edges, and Duv as its one-sided limit along the edge v = 0
///       (u -> 0+, the edge of Du and Duu): eq. (32)'s
///       pi/(2n) (p5 cos 2 theta - p4 sin 2 theta) in the normalized corner
///       coordinates, theta the edge's polar angle, n the valence (up to the
///       end cap's O((2 pi/N)^2), N = n 2^D). Inside the corner Duv grows as
///       1/r towards the pole (the map to polar coordinates is not C^2 there);
///       along the edge u = 0 its limit is -pi/(2n) (p5 cos 2 theta' - p4 sin 2 theta').
template <typename REAL>
class Surface {
public:
    /// \brief Size and stride of the points passed in and out (Bfr's).
    using PointDescriptor = typename Bfr::Surface<REAL>::PointDescriptor;
    /// \brief Integer type of mesh point indices.
    typedef int Index;

    /// \brief An invalid surface (a factory initializes it).
    Surface() = default;
    /// \brief Surfaces are values (as Bfr's); a polar one shares its face's data.
    Surface(Surface const&) = default;
    /// \brief Assignment, as Bfr's.
    Surface& operator=(Surface const&) = default;
    ~Surface() = default;

    /// \brief True once a factory has initialized it.
    bool IsValid() const { return _polar ? true : _bfr.IsValid(); }
    /// \brief Back to the invalid, default-constructed state.
    void Clear();
    /// \brief The C^2PS limit of a polar face (false: Bfr's surface, or
    /// Far's patches where OpenSubdiv 3.5.0's Bfr cannot make it).
    bool IsPolar() const;

    /// \brief The face's parameterization: Bfr's for that face under Catmark.
    Bfr::Parameterization GetParameterization() const;
    /// \brief Number of vertices of the face.
    int GetFaceSize() const { return GetParameterization().GetFaceSize(); }
    /// \brief One regular B-spline patch (false on every polar face).
    bool IsRegular() const { return _polar ? false : _bfr.IsRegular(); }
    /// \brief A linear surface (false on every polar face).
    bool IsLinear() const { return _polar ? false : _bfr.IsLinear(); }

    /// \brief Number of control points (mesh points the surface depends on).
    int GetNumControlPoints() const;
    /// \brief Writes the mesh indices of the control points; returns their number.
    int GetControlPointIndices(Index meshPointIndices[]) const;

    /// \brief Copies the control points out of the mesh's points (as Bfr).
    template <typename REAL_MESH>
    void GatherControlPoints(REAL_MESH const meshPoints[], PointDescriptor const& meshPointDesc,
                             REAL controlPoints[], PointDescriptor const& controlPointDesc) const;

    /// \brief Bounding box of the control points (as Bfr).
    void BoundControlPoints(REAL const controlPoints[], PointDescriptor const& controlPointDesc,
                            REAL minExtent[], REAL maxExtent[]) const;
    /// \brief Bounding box of the control points, read from the mesh's points.
    void BoundControlPointsFromMesh(REAL const meshPoints[], PointDescriptor const& meshPointDesc,
                                    REAL minExtent[], REAL maxExtent[]) const;

    /// \brief Number of patch points (control points first, then computed ones).
    int GetNumPatchPoints() const;
    /// \brief Gathers the control points and computes the other patch points.
    void PreparePatchPoints(REAL const meshPoints[], PointDescriptor const& meshPointDesc,
                            REAL patchPoints[], PointDescriptor const& patchPointDesc) const {
        GatherControlPoints(meshPoints, meshPointDesc, patchPoints, patchPointDesc);
        ComputePatchPoints(patchPoints, patchPointDesc);
    }
    /// \brief Computes the patch points after the control points.
    void ComputePatchPoints(REAL patchPoints[], PointDescriptor const& patchPointDesc) const;

    /// \brief Position at \p uv (in GetParameterization()).
    void Evaluate(REAL const uv[2], REAL const patchPoints[], PointDescriptor const& pointDesc,
                  REAL P[]) const;
    /// \brief Position and first derivatives at \p uv.
    void Evaluate(REAL const uv[2], REAL const patchPoints[], PointDescriptor const& pointDesc,
                  REAL P[], REAL Du[], REAL Dv[]) const;
    /// \brief Position, first and second derivatives at \p uv.
    void Evaluate(REAL const uv[2], REAL const patchPoints[], PointDescriptor const& pointDesc,
                  REAL P[], REAL Du[], REAL Dv[], REAL Duu[], REAL Duv[], REAL Dvv[]) const;

    /// \brief The weights of the position at \p uv on the control points
    /// (GetNumControlPoints() of them); returns their number.
    int EvaluateStencil(REAL const uv[2], REAL sP[]) const;
    /// \brief The same with the weights of the first derivatives.
    int EvaluateStencil(REAL const uv[2], REAL sP[], REAL sDu[], REAL sDv[]) const;
    /// \brief The same with the weights of the second derivatives.
    int EvaluateStencil(REAL const uv[2], REAL sP[], REAL sDu[], REAL sDv[], REAL sDuu[],
                        REAL sDuv[], REAL sDvv[]) const;

    /// \brief Applies a stencil to the control points (as Bfr).
    void ApplyStencil(REAL const stencil[], REAL const controlPoints[],
                      PointDescriptor const& pointDesc, REAL result[]) const;
    /// \brief Applies a stencil to the control points read from the mesh's points.
    void ApplyStencilFromMesh(REAL const stencil[], REAL const meshPoints[],
                              PointDescriptor const& pointDesc, REAL result[]) const;

    /// \brief (Internal) Bfr's surface of a non-polar face.
    Bfr::Surface<REAL> const& GetBfrSurface() const { return _bfr; }

private:
    friend class PolarSurfaceFactory;
    void evaluate(REAL const uv[2], REAL const patchPoints[], PointDescriptor const& pointDesc,
                  int numDerivs, REAL* out[6]) const;
    int evaluateStencil(REAL const uv[2], int numDerivs, REAL* out[6]) const;
    int const* controlIndices() const;

    Bfr::Surface<REAL> _bfr;
    std::shared_ptr<internal::PolarFaceSurface const> _polar;
};

template <typename REAL>
template <typename REAL_MESH>
void Surface<REAL>::GatherControlPoints(REAL_MESH const meshPoints[],
                                        PointDescriptor const& meshPointDesc, REAL controlPoints[],
                                        PointDescriptor const& controlPointDesc) const {
    if (!_polar) {
        _bfr.GatherControlPoints(meshPoints, meshPointDesc, controlPoints, controlPointDesc);
        return;
    }
    int const* idx = controlIndices();
    int n = GetNumControlPoints();
    for (int i = 0; i < n; ++i) {
        REAL_MESH const* src = meshPoints + (size_t)idx[i] * meshPointDesc.stride;
        REAL* dst = controlPoints + (size_t)i * controlPointDesc.stride;
        for (int c = 0; c < controlPointDesc.size; ++c)
            dst[c] = (REAL)src[c];
    }
}

}  // namespace far_polar

#endif  // FAR_POLAR_SURFACE_H
