//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// Whole-array refinement in double: control values in, one level's values
// out (the per-level interface with Far's signatures is PrimvarRefinerReal,
// primvarRefiner.h, which includes this header).
//
#ifndef FAR_POLAR_REFINE_PRIMVARS_H
#define FAR_POLAR_REFINE_PRIMVARS_H

#include "far_polar/polarRefiner.h"

#include <vector>

namespace far_polar {

/// \brief Level-L positions (3 doubles per vertex) from control positions,
/// through the per-level operators in double precision.
/// @param refiner the refiner, refined to at least \p level
/// @param control 3 doubles per control vertex
/// @param level 0 <= level <= refiner.GetMaxLevel()
/// \note Throws far_polar::Error when control has another size or the level
///       is not refined.
std::vector<double> RefinePositions(PolarRefiner const& refiner, std::vector<double> const& control,
                                    int level);

/// \brief The extended level-L values (vertices then moments), as RefinePositions().
/// @param refiner the refiner, refined to at least \p level
/// @param control 3 doubles per control vertex
/// @param level 0 <= level <= refiner.GetMaxLevel()
/// \note Throws far_polar::Error as RefinePositions().
std::vector<double> RefineExtended(PolarRefiner const& refiner, std::vector<double> const& control,
                                   int level);

/// \brief Channel \p channel's level-L values (ControlMesh::FVarChannel::width
/// components each; internal::PolarLevel::fvar[channel] holds their face topology),
/// refined from the control mesh's values through the channel's operators in
/// double precision.
/// @param refiner the refiner, refined to at least \p level
/// @param channel 0 <= channel < refiner.GetNumFVarChannels()
/// @param level 0 <= level <= refiner.GetMaxLevel()
/// \note Throws far_polar::Error when the channel does not exist or has no
///       values (a topology-only mesh), or the level is not refined.
std::vector<double> RefineFaceVarying(PolarRefiner const& refiner, int channel, int level);

/// \brief RefineFaceVarying() with the channel's level-L moments appended
/// (five per continuous pole, internal::PolarFVarLevel::GetMomentIndex()): with
/// PoleJet::DerivativeRow() they give the channel's limit at those poles.
/// @param refiner the refiner, refined to at least \p level
/// @param channel 0 <= channel < refiner.GetNumFVarChannels()
/// @param level 0 <= level <= refiner.GetMaxLevel()
/// \note Throws far_polar::Error as RefineFaceVarying().
std::vector<double> RefineFaceVaryingExtended(PolarRefiner const& refiner, int channel, int level);

/// \brief Varying data (\p width components per vertex) refined to level L by
/// Far's varying (linear) weights; needs PolarRefiner::Options::varying.
/// @param refiner the refiner, refined to at least \p level
/// @param control \p width doubles per control vertex
/// @param width components per vertex (>= 1)
/// @param level 0 <= level <= refiner.GetMaxLevel()
/// \note Throws far_polar::Error when control has another size, the level is
///       not refined, or (level > 0) the refiner was built without
///       PolarRefiner::Options::varying.
std::vector<double> RefineVarying(PolarRefiner const& refiner, std::vector<double> const& control,
                                  int width, int level);

}  // namespace far_polar

#endif  // FAR_POLAR_REFINE_PRIMVARS_H
