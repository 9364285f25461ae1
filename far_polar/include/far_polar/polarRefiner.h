//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_POLAR_REFINER_H
#define FAR_POLAR_POLAR_REFINER_H

#include "far_polar/controlMesh.h"
#include "far_polar/error.h"
#include "far_polar/internal/polarLevel.h"
#include "far_polar/polarConfig.h"
#include "far_polar/polePreparation.h"
#include "far_polar/sparseRows.h"
#include "far_polar/topologyLevel.h"

#include <opensubdiv/far/topologyRefiner.h>
#include <opensubdiv/version.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace far_polar {

namespace internal {
struct RefinerAccess;
struct StepResult;
}  // namespace internal

/// \brief A vertex examined by polar detection, with the verdict.
struct PoleCandidate {
    int vertex = -1;        ///< control vertex index
    int valence = 0;        ///< number of incident faces
    bool accepted = false;  ///< whether it became a polar configuration
    int poleIndex = -1;     ///< index into internal::PolarLevel::poles when accepted
    std::string reason;     ///< why it was rejected (empty when accepted)
};

/// \brief Estimated size of a uniform refinement, computed before any of it is
/// allocated (see PolarRefiner::EstimateRefinement()).
struct RefinementEstimate {
    int64_t vertices = 0;  ///< level-L vertices
    int64_t faces = 0;     ///< level-L faces
    int64_t weights = 0;   ///< upper bound on per-level table weights, all levels
    int64_t bytes = 0;     ///< upper bound on what refinement and tables allocate
};

/// \brief Which rules refine the detected configurations.
enum class SubdivisionScheme {
    C2PS,     ///< Myles & Peters rules at poles, Catmull-Clark elsewhere
    Catmark,  ///< plain Far Catmull-Clark everywhere (detection still reported)
};

/// \brief Options of PolarRefiner.
struct PolarRefinerOptions {
    SubdivisionScheme scheme = SubdivisionScheme::C2PS;  ///< rules at the poles
    bool uniformFirstStep = true;         ///< section 6: uniform bi-3 rule for the 2-link in step 1
    int minValence = 3;                   ///< smallest polar valence accepted
    int64_t maxBytes = int64_t(2) << 30;  ///< RefineUniform() refuses larger refinements
    /// Also record Far's varying (linear) weights of every level
    /// (GetVaryingLevelOperator(), INTERPOLATE_VARYING stencil tables).
    bool varying = false;
    /// Prepare the poles first (PreparePoles(), issue 19): level 0 is the
    /// prepared cage, and every entry point that takes control points still
    /// takes the original ones (GetPreparation()). Off: nothing changes.
    bool preparePoles = false;
    /// What preparePoles examines and where it puts new points (its
    /// minValence is taken from this struct's minValence).
    PolePreparationOptions preparation;
};

/// \brief The C^2PS refiner stage: detects polar configurations and refines
/// level by level, Catmull-Clark through Far everywhere, C^2PS rules (1)-(3)
/// at the pole, 1-link and 2-link, doubling the polar valence each step.
///
/// Each level m is rebuilt as a Far::TopologyRefiner (same Sdc options, edge
/// and vertex sharpness read from the refined level), refined once by Far, and
/// its stencils (Far::StencilTableFactoryReal<double>) are kept except the
/// polar rows, which are replaced by the Fourier forms of PolarScheme. The quad
/// of every fan corner is split along the diagonal (new pole, face point) and
/// the configuration is carried, not re-detected.
///
/// Index spaces: level m has GetLevelData(m).numVertices vertices, numbered as
/// Far numbers the child vertices of level m-1. Its extended space appends the
/// five moment rows of each pole (internal::PolarLevel::GetMomentIndex()).
class PolarRefiner {
public:
    using Scheme = SubdivisionScheme;     ///< which rules refine the poles
    using Options = PolarRefinerOptions;  ///< see PolarRefinerOptions

    /// Largest level RefineUniform() accepts.
    static constexpr int kMaxLevel = 12;

    /// \brief Validates \p mesh, builds the base level and detects poles.
    /// \note Throws far_polar::Error for invalid meshes (ValidateControlMesh).
    explicit PolarRefiner(ControlMesh const& mesh, Options options = Options());
    ~PolarRefiner();
    PolarRefiner(PolarRefiner const&) = delete;
    PolarRefiner& operator=(PolarRefiner const&) = delete;

    /// \brief The size of a refinement to \p level, computed from the base
    /// level's counts alone (nothing is allocated).
    RefinementEstimate EstimateRefinement(int level) const;

    /// \brief Refines uniformly to \p level (levels already built are kept).
    /// \note Throws far_polar::Error when level < 0, level > kMaxLevel, a pole's
    ///       valence n * 2^level would exceed Far's VALENCE_LIMIT, or the
    ///       estimate exceeds Options::maxBytes; nothing is allocated then.
    void RefineUniform(int level);

    /// \brief RefineUniform(options.refinementLevel), as Far's
    /// TopologyRefiner::RefineUniform(UniformOptions).
    /// @param options refinementLevel is the level; fullTopologyInLastLevel
    ///        changes nothing (every level keeps its full topology)
    /// \note Throws far_polar::Error as RefineUniform(int), and when
    ///       orderVerticesFromFacesFirst is set: far_polar numbers vertices
    ///       in Far's default order only.
    void RefineUniform(OpenSubdiv::Far::TopologyRefiner::UniformOptions const& options);

    /// \brief The control mesh's Far refiner, as Far built it: level 0 is the
    /// control mesh (Far::PtexIndices, Bfr::RefinerSurfaceFactory and other
    /// level-0 utilities take it). After RefineUniform() it also holds
    /// Far's level 1, which far_polar uses internally.
    /// \note The reference stays valid while the PolarRefiner lives.
    OpenSubdiv::Far::TopologyRefiner const& GetBaseFarRefiner() const;

    /// \brief The highest level refined so far (0 before RefineUniform()).
    int GetMaxLevel() const { return (int)_levels.size() - 1; }
    /// \brief The options the refiner was built with.
    Options const& GetOptions() const { return _options; }
    /// \brief The control mesh (a copy, named "mesh" when it had no name).
    ControlMesh const& GetControlMesh() const { return _mesh; }

    /// \brief Level \p m, read as Far::TopologyRefiner::GetLevel() is read.
    /// @param m 0 <= m <= GetMaxLevel()
    /// \note Throws far_polar::Error when \p m is out of range.
    TopologyLevel const& GetLevel(int m) const { return _views[checkLevel(m)]; }

    /// \brief Number of levels refined, the control mesh included
    /// (GetMaxLevel() + 1), as Far::TopologyRefiner::GetNumLevels().
    int GetNumLevels() const { return (int)_levels.size(); }
    /// \brief Vertices of all levels, as Far::TopologyRefiner::GetNumVerticesTotal().
    int GetNumVerticesTotal() const;
    /// \brief Faces of all levels, as Far::TopologyRefiner::GetNumFacesTotal().
    int GetNumFacesTotal() const;
    /// \brief Values of channel \p channel over all levels, as
    /// Far::TopologyRefiner::GetNumFVarValuesTotal().
    /// \note Throws far_polar::Error when the channel does not exist.
    int GetNumFVarValuesTotal(int channel = 0) const;

    /// \brief (Internal) The data behind level \p m: the arrays far_polar's
    /// own front ends read in bulk. Clients use GetLevel().
    /// \note Throws far_polar::Error when \p m is out of range.
    internal::PolarLevel const& GetLevelData(int m) const { return _levels[checkLevel(m)]; }

    /// \brief The pole preparation (Options::preparePoles): the prepared cage,
    /// the operator from the control points to its points, the spots; null
    /// without it.
    PreparedCage const* GetPreparation() const { return _preparation.get(); }

    /// \brief Number of control points the entry points take: those of
    /// GetControlMesh() (with a preparation, fewer than level 0's vertices).
    int GetNumControlVertices() const { return _mesh.numVertices; }

    /// \brief Every vertex examined by detection, accepted or rejected.
    std::vector<PoleCandidate> const& GetCandidates() const { return _candidates; }

    /// \brief Number of accepted configurations (0 with Scheme::Catmark).
    int GetNumPoles() const { return (int)_levels[0].poles.size(); }

    /// \brief Control vertices -> level-0 moments (5 * GetNumPoles() rows,
    /// GetLevelData(0).numVertices columns).
    SparseRows const& GetFourierOperator() const { return _fourier; }

    /// \brief Level m's extended space -> level m+1's extended space, m < GetMaxLevel().
    SparseRows const& GetLevelOperator(int m) const { return at(_operators, m, "level operator"); }

    /// \brief Number of face-varying channels (those of the control mesh).
    int GetNumFVarChannels() const { return (int)_mesh.fvarChannels.size(); }

    /// \brief Channel \p channel's control values -> its level-0 moments (5
    /// rows per pole where the channel is continuous, internal::PolarFVarLevel::configs).
    SparseRows const& GetFVarFourierOperator(int channel) const {
        return at(_fvarFourier, channel, "face-varying channel");
    }

    /// \brief Channel \p channel: level m's extended value space -> level
    /// m+1's (values, then moments), m < GetMaxLevel().
    SparseRows const& GetFVarLevelOperator(int channel, int m) const {
        return at(at(_fvarOperators, channel, "face-varying channel"), m, "level operator");
    }

    /// \brief Far's varying (linear) weights, level-m vertices -> level-m+1
    /// vertices, m < GetMaxLevel().
    /// \note Throws far_polar::Error unless the refiner was built with
    ///       Options::varying.
    SparseRows const& GetVaryingLevelOperator(int m) const;

private:
    friend struct internal::RefinerAccess;
    int checkLevel(int m) const {
        if (m < 0 || m >= (int)_levels.size())
            throw Error("PolarRefiner: level " + std::to_string(m) + " is not refined (levels 0.." +
                        std::to_string((int)_levels.size() - 1) + ")");
        return m;
    }
    void appendLevel(internal::PolarLevel level);
    template <class T>
    static T const& at(std::vector<T> const& v, int i, char const* what) {
        if (i < 0 || i >= (int)v.size())
            throw Error("PolarRefiner: no " + std::string(what) + " " + std::to_string(i) + " (" +
                        std::to_string(v.size()) + " available)");
        return v[i];
    }
    void buildBaseLevel();
    void detectPoles();
    void refineOneLevel();
    void keepStep(internal::StepResult& result);

    ControlMesh _mesh;
    Options _options;
    std::shared_ptr<PreparedCage const> _preparation;  // Options::preparePoles
    std::vector<internal::PolarLevel> _levels;
    std::vector<TopologyLevel> _views;  // one per level, pointing into _levels
    std::vector<SparseRows> _operators;
    SparseRows _fourier;
    std::vector<SparseRows> _fvarFourier;                 // per channel
    std::vector<std::vector<SparseRows>> _fvarOperators;  // per channel, per level
    std::vector<SparseRows> _varyingOperators;            // per level (Options::varying)
    std::vector<PoleCandidate> _candidates;
    // Far's refiner of the control mesh: built once, for detection, then
    // refined by the first step (without configurations: at once to the first
    // RefineUniform() level, and every level is read from it).
    std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> _farBase;
    // Without configurations, a new multi-level refiner when a later
    // RefineUniform() goes deeper than _farBase was refined.
    std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> _farMulti;
    int _refineTarget = 0;  // the level RefineUniform() refines to
};

/// \brief The faces of \p level that are not holes, in the level's order:
/// what WriteObj, the viewer and the stencil files show and export.
void GetVisibleFaces(internal::PolarLevel const& level, std::vector<int>& faceSizes,
                     std::vector<int>& faceVertices);

/// \brief Channel \p channel's value indices of the faces GetVisibleFaces()
/// returns, parallel to its faceVertices.
void GetVisibleFaceValues(internal::PolarLevel const& level, int channel,
                          std::vector<int>& valueIndices);

/// \brief One line naming the control mesh's non-manifold features (edges in
/// more than two faces, vertices whose faces form more than one fan, as Far
/// finds them), or an empty string for a manifold mesh. They are valid input:
/// refined as OpenSubdiv Far refines them, never part of a polar configuration.
std::string DescribeNonManifold(PolarRefiner const& refiner);

}  // namespace far_polar

#endif  // FAR_POLAR_POLAR_REFINER_H
