//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_PTEX_LIMIT_EVALUATOR_H
#define FAR_POLAR_PTEX_LIMIT_EVALUATOR_H

#include "far_polar/polarPatchMap.h"
#include "far_polar/polarSurfaceFactory.h"

#include <vector>

namespace far_polar {

/// \brief The limit surface of a PolarRefiner's control mesh at ptex
/// locations (face, u, v), position and derivatives with respect to ptex
/// (u, v) in Far's convention: what a client of Far::PatchMap +
/// Far::PatchTable::EvaluateBasis computes (OpenSubdiv's far_tutorial_5_1),
/// with the patch lookup, the pole corners' own coordinates and the chain
/// rule inside.
///
/// Far's convention: on a quad's ptex face the derivatives are with respect
/// to its (u, v); on a sub-face of a non-quad they are twice those with
/// respect to the sub-face's normalized (u, v) (Far and Osd scale by 2^depth,
/// the sub-faces being depth 1). In a fan triangle's pole corner they are
/// with respect to the corner's ptex (u, v) as anywhere else (the polar
/// parametrization has a kink on its diagonal u = v, where they jump, and at
/// the pole u = v = 0 they are the one-sided derivatives along the corner's
/// edges: see Surface).
///
/// The same numbers come from the patch table: PolarPatchMap::FindPatch gives
/// a PolarPatchCoord, PolarPatchTable::Evaluate(coord, ...) evaluates it (and
/// Osd's evaluators take its GetOsdPatchCoord(), their (s, t) derivatives
/// converted by ConvertToPtexDerivatives()).
///
/// Built on PolarSurfaceFactory: every face's surface and patch points are
/// made at construction, for one set of control points.
class PtexLimitEvaluator {
public:
    /// \brief An evaluator of \p factory's surfaces over \p controlPoints (3
    /// doubles per control vertex).
    /// \note Throws far_polar::Error when the points are not 3 per control vertex.
    PtexLimitEvaluator(PolarSurfaceFactory const& factory,
                       std::vector<double> const& controlPoints);

    /// \brief Number of ptex faces (Far::PtexIndices of the control mesh).
    int GetNumPtexFaces() const { return (int)_ptexFace.size(); }

    /// \brief Position and derivatives at \p location (u, v in [0, 1]); each
    /// output 3 doubles or null.
    /// Returns false for a ptex face out of range or a hole.
    bool Evaluate(PtexLocation const& location, double P[3], double Du[3] = nullptr,
                  double Dv[3] = nullptr, double Duu[3] = nullptr, double Duv[3] = nullptr,
                  double Dvv[3] = nullptr) const;

    /// \brief The Bfr (u, v) of a ptex location in its control face (returns
    /// the face, -1 when out of range).
    int PtexToFaceCoord(PtexLocation const& location, double uv[2]) const;

private:
    std::vector<int> _ptexFace, _ptexSub;  // control face, sub-face (-1: a quad)
    std::vector<Surface<double>> _surfaces;
    std::vector<std::vector<double>> _points;
};

}  // namespace far_polar

#endif  // FAR_POLAR_PTEX_LIMIT_EVALUATOR_H
