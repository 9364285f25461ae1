//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_POLAR_PATCH_COORD_H
#define FAR_POLAR_POLAR_PATCH_COORD_H

#include "far_polar/ptexLocation.h"

#include <opensubdiv/far/patchTable.h>
#include <opensubdiv/osd/types.h>

namespace far_polar {

class PolarPatchMap;
namespace internal {
struct PolarPatchCoordAccess;
}  // namespace internal

/// \brief What PolarPatchMap::FindPatch finds at a ptex location: the
/// location, the patch, the patch's own coordinates (s, t) and the map from
/// ptex (u, v) to them, so that PolarPatchTable::EvaluateBasis(coord, ...) and
/// Evaluate(coord, ...) give derivatives with respect to ptex (u, v) in Far's
/// convention (what Far::PatchMap + Far::PatchTable::EvaluateBasis give a Far
/// client, far_tutorial_5_1).
///
/// Far's convention: on a quad's ptex face the derivatives are with respect to
/// its (u, v); on a sub-face of a non-quad twice those with respect to the
/// sub-face's normalized (u, v) (Far and Osd scale by 2^depth). Away from the
/// pole corners (s, t) = (u, v) and the patches are scaled that way already.
/// In the pole corner of a fan triangle (a sub-face of the triangle) (s, t) is
/// the ring cell's radial and angular coordinate (see PolarPatchMap), and the
/// chain rule through d(s, t)/d(u, v) (GetJacobian()) gives the ptex
/// derivatives; the map has a kink on the diagonal u = v (derivatives jump
/// there, the normal does not) and is singular at the pole u = v = 0, where
/// the derivatives are Surface's: one-sided along the corner's two edges, each
/// from its own patch (IsPole()).
///
/// It is deliberately not convertible to Osd::PatchCoord or to a patch handle:
/// the patch's (s, t) are not ptex (u, v) in a pole corner. For Osd's
/// evaluators use GetOsdPatchCoord() and convert what they return with
/// ConvertToPtexDerivatives().
class PolarPatchCoord {
public:
    /// \brief Far's patch handle.
    using PatchHandle = OpenSubdiv::Far::PatchTable::PatchHandle;

    /// \brief d(s, t)/d(u, v) and its second derivatives, in Far's convention
    /// for (u, v) (so that dP/du = P_s su + P_t tu, and
    /// d2P/du2 = P_ss su^2 + 2 P_st su tu + P_tt tu^2 + P_s suu + P_t tuu).
    struct Jacobian {
        double su = 1.0;   ///< ds/du
        double sv = 0.0;   ///< ds/dv
        double tu = 0.0;   ///< dt/du
        double tv = 1.0;   ///< dt/dv
        double suu = 0.0;  ///< d2s/du2
        double suv = 0.0;  ///< d2s/dudv
        double svv = 0.0;  ///< d2s/dv2
        double tuu = 0.0;  ///< d2t/du2
        double tuv = 0.0;  ///< d2t/dudv
        double tvv = 0.0;  ///< d2t/dv2
    };

    /// \brief Array sizes (an enum: usable by reference from C++14 code too).
    enum : int {
        /// The most point (or value) indices and weights
        /// PolarPatchTable::EvaluateBasis(coord, ...) gives (two patches at a pole).
        kMaxBasisPoints = 40
    };

    /// \brief An invalid coordinate (IsValid() false); PolarPatchMap::FindPatch makes valid ones.
    PolarPatchCoord() = default;

    /// \brief Whether a map made it.
    bool IsValid() const { return _handle.patchIndex >= 0; }
    /// \brief The ptex location it was found at (u, v clamped to [0, 1]).
    PtexLocation const& GetPtexLocation() const { return _location; }
    /// \brief The patch (at the pole the one along the corner's edge v = 0).
    /// \note Its basis at ptex (u, v) is not the surface's at the location in
    ///       a pole corner: evaluate through PolarPatchTable's PolarPatchCoord
    ///       overloads, or Osd at GetOsdPatchCoord().
    PatchHandle const& GetPatchHandle() const { return _handle; }
    /// \brief The patch's own s (= ptex u away from the pole corners).
    double GetPatchS() const { return _s; }
    /// \brief The patch's own t (= ptex v away from the pole corners).
    double GetPatchT() const { return _t; }
    /// \brief Whether the location is in the pole corner of a fan triangle
    /// ((s, t) are then the ring cell's polar coordinates).
    bool IsPoleCorner() const { return _corner; }
    /// \brief Whether the location is the pole itself (u = v = 0 of a pole
    /// corner): the derivatives come from two patches (GetPolePatchHandle()).
    bool IsPole() const { return _pole; }
    /// \brief At the pole, the patch along the corner's edge u = 0 (the
    /// invalid handle elsewhere).
    PatchHandle const& GetPolePatchHandle() const { return _poleHandle; }
    /// \brief d(s, t)/d(u, v) in Far's convention (identity away from the pole
    /// corners). At the pole only the u parts along the edge v = 0 are defined
    /// (su, tu, suu, tuu); the others are NaN.
    Jacobian const& GetJacobian() const { return _jacobian; }

    /// \brief The coordinate for Osd's evaluators (Osd::CpuEvaluator::EvalPatches
    /// and the GPU ones): the patch and its own (s, t) in float.
    /// \note Osd then returns derivatives with respect to (s, t), not ptex
    ///       (u, v), in the pole corners: ConvertToPtexDerivatives() makes
    ///       them Far's ptex derivatives. At the pole (IsPole()) it is the
    ///       patch along the edge v = 0 at s = 0.
    OpenSubdiv::Osd::PatchCoord GetOsdPatchCoord() const {
        return OpenSubdiv::Osd::PatchCoord(_handle, (float)_s, (float)_t);
    }

private:
    friend struct internal::PolarPatchCoordAccess;
    PtexLocation _location;
    PatchHandle _handle{-1, -1, -1}, _poleHandle{-1, -1, -1};
    double _s = 0.0, _t = 0.0, _poleT = 0.0;
    int _level = 0;  // the patch's C^2PS level in a pole corner
    bool _corner = false, _pole = false;
    Jacobian _jacobian;
};

/// \brief Turns derivatives Osd evaluated at GetOsdPatchCoord() of \p coords
/// (with respect to the patches' (s, t)) into derivatives with respect to
/// ptex (u, v) in Far's convention, in place: element i of each buffer is
/// \p length values at buffer + i * \p stride, as Osd::BufferDescriptor
/// (pass the buffer pointer plus the descriptor's offset).
///
/// du, dv hold Ds, Dt on input, Du, Dv on output; duu, duv, dvv (all three or
/// none) Dss, Dst, Dtt and then Duu, Duv, Dvv (the second derivatives need du
/// and dv). Away from the pole corners they are left as they are (Osd's are
/// Far's there). At the pole (IsPole()) one patch cannot give the derivatives
/// along the edge u = 0: Du and Duu are converted, Dv, Duv and Dvv set to NaN
/// (evaluate those coordinates on the CPU: PolarPatchTable::Evaluate(coord),
/// or PtexLimitEvaluator).
/// @param coords the coordinates the buffers were evaluated at
/// @param count the number of coordinates
/// @param length the values per element (3 for points)
/// @param stride the values from one element to the next
/// @param[in,out] du, dv the first derivatives
/// @param[in,out] duu, duv, dvv the second derivatives (or null)
/// \note Throws far_polar::Error for an invalid coordinate, a count or length
///       below 0, a stride below length, or second derivatives without first.
void ConvertToPtexDerivatives(PolarPatchCoord const* coords, int count, int length, int stride,
                              float* du, float* dv, float* duu = nullptr, float* duv = nullptr,
                              float* dvv = nullptr);

/// \brief The same in double.
/// @param coords the coordinates the buffers were evaluated at
/// @param count the number of coordinates
/// @param length the values per element (3 for points)
/// @param stride the values from one element to the next
/// @param[in,out] du, dv the first derivatives
/// @param[in,out] duu, duv, dvv the second derivatives (or null)
void ConvertToPtexDerivatives(PolarPatchCoord const* coords, int count, int length, int stride,
                              double* du, double* dv, double* duu = nullptr, double* duv = nullptr,
                              double* dvv = nullptr);

}  // namespace far_polar

#endif  // FAR_POLAR_POLAR_PATCH_COORD_H
