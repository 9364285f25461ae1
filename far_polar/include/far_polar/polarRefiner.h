//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_POLAR_REFINER_H
#define FAR_POLAR_POLAR_REFINER_H

#include "far_polar/controlMesh.h"
#include "far_polar/sparseRows.h"

#include <opensubdiv/version.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace OpenSubdiv {
namespace OPENSUBDIV_VERSION {
namespace Far {
class TopologyRefiner;
}
}  // namespace OPENSUBDIV_VERSION
}  // namespace OpenSubdiv

namespace far_polar {

namespace internal {
struct RefinerAccess;
struct StepResult;
}  // namespace internal

/// \brief One polar configuration at one level: the pole, its fan and two links.
///
/// link1[h] and link1[h+1] are the rim of fan triangle fanFaces[h], wound
/// (pole, link1[h], link1[h+1]); link2[h] is the radial neighbour of link1[h].
struct PolarConfig {
    int pole = -1;              ///< the polar vertex q_00
    std::vector<int> link1;     ///< q_{1h}, h = 0..n-1
    std::vector<int> link2;     ///< q_{2h}
    std::vector<int> fanFaces;  ///< triangle (pole, link1[h], link1[h+1])
    /// \brief The valence n (size of the 1-link).
    int GetValence() const { return (int)link1.size(); }
};

/// \brief A vertex examined by polar detection, with the verdict.
struct PoleCandidate {
    int vertex = -1;        ///< control vertex index
    int valence = 0;        ///< number of incident faces
    bool accepted = false;  ///< whether it became a polar configuration
    int poleIndex = -1;     ///< index into PolarLevel::poles when accepted
    std::string reason;     ///< why it was rejected (empty when accepted)
};

/// \brief One face-varying channel of one refinement level.
///
/// Values are numbered as Far numbers a refined level's face-varying values;
/// the extended space appends five moment rows per configuration in which the
/// channel is continuous (configs), refined there by the C^2PS rules as the
/// positions are. At the other poles (a seam at the pole or on links 1-2) and
/// everywhere else the channel is refined by Far's face-varying rules.
struct PolarFVarLevel {
    int numValues = 0;              ///< values of the level
    std::vector<int> valueIndices;  ///< one per face-vertex, parallel to PolarLevel::faceVertices
    /// Per pole of PolarLevel::poles: its index into configs when the channel
    /// has one value at every vertex of links 0-2 there, else -1.
    std::vector<int> poleConfig;
    /// The continuous poles' configurations in value indices (pole, link1,
    /// link2 hold value indices; fanFaces are the vertex configuration's).
    std::vector<PolarConfig> configs;

    /// \brief Moment rows of this channel (five per continuous pole).
    int GetNumMoments() const { return 5 * (int)configs.size(); }
    /// \brief The channel's extended space: values, then the moment rows.
    int GetExtendedSize() const { return numValues + GetNumMoments(); }
    /// \brief Index of moment k of configs[i] in the extended space.
    int GetMomentIndex(int i, int k) const { return numValues + 5 * i + k; }
};

/// \brief The topology of one refinement level.
struct PolarLevel {
    int numVertices = 0;                ///< vertices of the level
    std::vector<int> faceSizes;         ///< vertices per face
    std::vector<int> faceVertices;      ///< face vertex indices, concatenated
    std::vector<uint8_t> poleTriangle;  ///< 1 for a face of a polar fan
    /// 1 for a hole face (Far's TopologyLevel::IsFaceHole: a control hole, a
    /// child of one, or a face at the boundary with VTX_BOUNDARY_NONE). Hole
    /// faces stay in the face lists (their vertices refine as Far refines
    /// them) but are left out of what is shown or exported (GetVisibleFaces()).
    std::vector<uint8_t> faceHole;
    std::vector<PolarConfig> poles;      ///< configurations, valence n * 2^m
    std::vector<int> creaseVertexPairs;  ///< sharp edges carried to the next level
    std::vector<float> creaseSharpness;  ///< sharpness of each edge of creaseVertexPairs
    std::vector<int> cornerVertices;     ///< sharp vertices carried to the next level
    std::vector<float> cornerSharpness;  ///< sharpness of each vertex of cornerVertices
    std::vector<PolarFVarLevel> fvar;    ///< face-varying channels (ControlMesh::fvarChannels)

    /// \brief Number of faces (entries of faceSizes).
    int GetNumFaces() const { return (int)faceSizes.size(); }
    /// \brief Auxiliary moment rows of this level (five per pole, see Moment).
    int GetNumMoments() const { return 5 * (int)poles.size(); }
    /// \brief The level's extended space: vertices, then the moment rows.
    int GetExtendedSize() const { return numVertices + GetNumMoments(); }
    /// \brief Index of moment k of pole p in the extended space.
    int GetMomentIndex(int p, int k) const { return numVertices + 5 * p + k; }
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
/// Index spaces: level m has GetLevel(m).numVertices vertices, numbered as
/// Far numbers the child vertices of level m-1. Its extended space appends the
/// five moment rows of each pole (PolarLevel::GetMomentIndex()).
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

    /// \brief The highest level refined so far (0 before RefineUniform()).
    int GetMaxLevel() const { return (int)_levels.size() - 1; }
    /// \brief The options the refiner was built with.
    Options const& GetOptions() const { return _options; }
    /// \brief The control mesh (a copy, named "mesh" when it had no name).
    ControlMesh const& GetControlMesh() const { return _mesh; }

    /// \brief Level m, 0 <= m <= GetMaxLevel().
    PolarLevel const& GetLevel(int m) const { return _levels.at(m); }

    /// \brief Every vertex examined by detection, accepted or rejected.
    std::vector<PoleCandidate> const& GetCandidates() const { return _candidates; }

    /// \brief Number of accepted configurations (0 with Scheme::Catmark).
    int GetNumPoles() const { return (int)_levels[0].poles.size(); }

    /// \brief Control vertices -> level-0 moments (5 * GetNumPoles() rows,
    /// GetLevel(0).numVertices columns).
    SparseRows const& GetFourierOperator() const { return _fourier; }

    /// \brief Level m's extended space -> level m+1's extended space, m < GetMaxLevel().
    SparseRows const& GetLevelOperator(int m) const { return _operators.at(m); }

    /// \brief Number of face-varying channels (those of the control mesh).
    int GetNumFVarChannels() const { return (int)_mesh.fvarChannels.size(); }

    /// \brief Channel \p channel's control values -> its level-0 moments (5
    /// rows per pole where the channel is continuous, PolarFVarLevel::configs).
    SparseRows const& GetFVarFourierOperator(int channel) const { return _fvarFourier.at(channel); }

    /// \brief Channel \p channel: level m's extended value space -> level
    /// m+1's (values, then moments), m < GetMaxLevel().
    SparseRows const& GetFVarLevelOperator(int channel, int m) const {
        return _fvarOperators.at(channel).at(m);
    }

    /// \brief Far's varying (linear) weights, level-m vertices -> level-m+1
    /// vertices, m < GetMaxLevel().
    /// \note Throws far_polar::Error unless the refiner was built with
    ///       Options::varying.
    SparseRows const& GetVaryingLevelOperator(int m) const;

private:
    friend struct internal::RefinerAccess;
    void buildBaseLevel();
    void detectPoles();
    void refineOneLevel();
    void keepStep(internal::StepResult& result);

    ControlMesh _mesh;
    Options _options;
    std::vector<PolarLevel> _levels;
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
void GetVisibleFaces(PolarLevel const& level, std::vector<int>& faceSizes,
                     std::vector<int>& faceVertices);

/// \brief Channel \p channel's value indices of the faces GetVisibleFaces()
/// returns, parallel to its faceVertices.
void GetVisibleFaceValues(PolarLevel const& level, int channel, std::vector<int>& valueIndices);

/// \brief One line naming the control mesh's non-manifold features (edges in
/// more than two faces, vertices whose faces form more than one fan, as Far
/// finds them), or an empty string for a manifold mesh. They are valid input:
/// refined as OpenSubdiv Far refines them, never part of a polar configuration.
std::string DescribeNonManifold(PolarRefiner const& refiner);

}  // namespace far_polar

#endif  // FAR_POLAR_POLAR_REFINER_H
