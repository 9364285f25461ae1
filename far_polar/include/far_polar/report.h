//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// The report of a refinement: what polar_refine --report prints (ToJson) and
// the Python module's Refiner.report() returns (as a dict with the same keys).
//
#ifndef FAR_POLAR_REPORT_H
#define FAR_POLAR_REPORT_H

#include "far_polar/names.h"
#include "far_polar/polarRefiner.h"

#include <array>
#include <string>
#include <vector>

namespace far_polar {

/// \brief Poles with their closed-form limits, rejected candidates, the
/// level's counts and the face-varying channels of a refined PolarRefiner.
///
/// Each member is named as its key in ToJson().
struct PolarReport {
    /// \brief An accepted pole (internal::PolarLevel::poles order) and its limit (eq. 32).
    struct Pole {
        int vertex = -1;                    ///< control vertex of the pole
        int valence = 0;                    ///< polar valence
        std::array<double, 3> limit{};      ///< limit point
        std::array<double, 3> normal{};     ///< unit normal at the limit
        double gaussian = 0.0, mean = 0.0;  ///< curvatures at the limit
    };
    /// \brief A candidate polar detection rejected.
    struct Rejection {
        int vertex = -1;     ///< control vertex
        std::string reason;  ///< why (PoleCandidate::reason)
    };
    /// \brief A face-varying channel of the control mesh.
    struct FVarChannel {
        std::string name;  ///< the channel's name
        int width = 0;     ///< components per value
        /// the mesh's face-varying interpolation (ToString(): "none" .. "all")
        SdcOptions::FVarLinearInterpolation fvarInterpolation = SdcOptions::FVAR_LINEAR_ALL;
        std::vector<int> values;  ///< values per level 0 .. level
        /// the poles (control vertices, as in poles) where the channel is
        /// continuous (C^2PS rules on its values); at the others it has a seam at
        /// the pole or on links 1-2, or the mode is "all" (Far's rules)
        std::vector<int> continuousPoles;
    };
    std::vector<Pole> poles;                ///< accepted poles
    std::vector<Rejection> rejected;        ///< rejected candidates, in vertex order
    int level = 0;                          ///< the level reported
    int vertices = 0;                       ///< vertices of that level
    int faces = 0;                          ///< faces of that level, hole faces left out
    std::vector<FVarChannel> fvarChannels;  ///< one per face-varying channel
    /// Pole-like spots (issue 19, ReportPoleSpots()): what --prepare-poles did,
    /// or would do; written as "spots" only when there are any.
    std::vector<PoleSpot> spots;
};

/// \brief The report of level \p level of \p refiner, pole limits from the
/// control mesh's positions.
/// \note Throws far_polar::Error when \p level is not refined.
PolarReport CreatePolarReport(PolarRefiner const& refiner, int level);

/// \brief As CreatePolarReport(refiner, level), pole limits from other
/// control positions of the same mesh (3 doubles per control vertex).
/// \note Throws far_polar::Error when \p level is not refined or the positions
///       do not fit the mesh.
PolarReport CreatePolarReport(PolarRefiner const& refiner, int level,
                              std::vector<double> const& controlPositions);

/// \brief \p report as one line of JSON (no newline):
/// {"poles":[{"vertex","valence","limit","normal","gaussian","mean"}...],
/// "rejected":[{"vertex","reason"}...],"level","vertices","faces",
/// "fvarChannels":[{"name","width","fvarInterpolation","values","continuousPoles"}...]},
/// "spots" after "rejected" when there are any: [{"kind","face","vertex","valence",
/// "reason","remedy","edits","polar","remaining"}...].
/// Numbers as %.17g, null for non-finite ones.
std::string ToJson(PolarReport const& report);

}  // namespace far_polar

#endif  // FAR_POLAR_REPORT_H
