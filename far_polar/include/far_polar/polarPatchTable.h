//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_POLAR_PATCH_TABLE_H
#define FAR_POLAR_POLAR_PATCH_TABLE_H

#include "far_polar/polarPatchCoord.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/sparseRows.h"

#include <opensubdiv/far/patchTable.h>
#include <opensubdiv/far/stencilTable.h>
#include <opensubdiv/osd/types.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace far_polar {

namespace internal {
struct PtexRegion;
struct PolePatches;
struct PolarPatchTableAccess;
class PolarPatchTableBuilder;
}  // namespace internal

/// \brief Where a patch of a PolarPatchTable comes from.
enum class PolarPatchKind : uint8_t {
    Far = 0,   ///< made by Far::PatchTableFactory (Catmull-Clark surface, Far's end caps)
    Ring = 1,  ///< a C^2PS ring patch: exact uniform bi-3 patch of level m, radii [2,4] 2^-m
    Cap = 2,   ///< the polar end cap: radii [0,2] 2^-D (see PolarPatchTableFactory)
};

/// \brief The limit surface of a PolarRefiner's control mesh as patches, in
/// the form Osd's evaluators take (Osd::CpuPatchTable's accessors).
///
/// Point space (what the index buffer refers to), one buffer of
/// GetNumPoints() elements:
///   [0, V0)                 the control vertices,
///   [V0, V0 + M)            five moments per pole (GetMomentStencils()),
///   [V0 + M, GetNumPoints()) local points (GetLocalPointStencils(): Far's
///                           refined and end-cap points, then the polar ring
///                           and cap points, all over [0, V0 + M)).
/// Evaluate the moment table first (source offset 0, destination offset V0),
/// then the local point table (source offset 0, destination offset V0 + M),
/// as with Far's local points; then EvalPatches reads the whole buffer.
///
/// Patch face ids are ptex ids of the control mesh (Far::PtexIndices).
/// Patches made by Far come first, in Far's arrays (same array, patch and
/// index layout); the polar patches follow in one REGULAR array. Polar patches
/// in the pole corners use their own (s, t) (see PolarPatchMap; their
/// PatchParam has depth 0, so Osd takes (s, t) as they are): their
/// derivatives are with respect to the patch's radial s and angular t
/// (PolarPatchCoord, EvaluateBasis(PolarPatchCoord const&, ...) and
/// ConvertToPtexDerivatives() give ptex derivatives).
/// Elsewhere derivatives are as Far and Osd scale them, 2^depth per order
/// (for sub-faces of non-quads twice the sub-face's own ptex parameter).
///
/// \note PolarPatchTableFactory::Create() returns the table owned by the
///       caller. The pointers and references its accessors return (buffers,
///       vectors, stencils, GetFarPatchTable()) point into the table and stay
///       valid while it lives; the Create*StencilTable() tables are the
///       caller's.
class PolarPatchTable {
public:
    /// \brief Far's patch handle (array, global patch index, first index).
    using PatchHandle = OpenSubdiv::Far::PatchTable::PatchHandle;

    ~PolarPatchTable();
    PolarPatchTable(PolarPatchTable const&) = delete;
    PolarPatchTable& operator=(PolarPatchTable const&) = delete;

    // Osd's patch table interface (Osd::CpuEvaluator::EvalPatches):

    /// \brief The patch arrays (Far's, then one REGULAR array of polar patches).
    OpenSubdiv::Osd::PatchArray const* GetPatchArrayBuffer() const { return _arrays.data(); }
    /// \brief Control point indices of all patches, into the point space.
    int const* GetPatchIndexBuffer() const { return _indices.data(); }
    /// \brief One Osd::PatchParam per patch (ptex face id, sub-square, depth, bits).
    OpenSubdiv::Osd::PatchParam const* GetPatchParamBuffer() const { return _params.data(); }

    /// \brief The patch arrays as a vector (what Osd::GLPatchTable::GetPatchArrays() gives).
    std::vector<OpenSubdiv::Osd::PatchArray> const& GetPatchArrays() const { return _arrays; }
    /// \brief The index buffer as a vector.
    std::vector<int> const& GetPatchIndices() const { return _indices; }
    /// \brief The patch params as a vector.
    std::vector<OpenSubdiv::Osd::PatchParam> const& GetPatchParams() const { return _params; }

    /// \brief Number of patches, all arrays.
    int GetNumPatches() const { return (int)_params.size(); }
    /// \brief Number of ptex faces of the control mesh (Far::PtexIndices).
    int GetNumPtexFaces() const { return _numPtexFaces; }
    /// \brief The polar depth D: ring patches at levels 1..D, the end cap at D.
    int GetPolarDepth() const { return _depth; }
    /// \brief Where patch \p patch (global index) comes from.
    /// @param patch 0 <= patch < GetNumPatches()
    /// \note Throws far_polar::Error when the patch does not exist.
    PolarPatchKind GetPatchKind(int patch) const;
    /// \brief The C^2PS level of a polar patch (-1 for Far's patches).
    /// @param patch 0 <= patch < GetNumPatches()
    /// \note Throws far_polar::Error when the patch does not exist.
    int GetPatchLevel(int patch) const;
    /// \brief The handle of patch \p patch (global patch index).
    /// @param patch 0 <= patch < GetNumPatches()
    /// \note Throws far_polar::Error when the patch does not exist.
    PatchHandle GetPatchHandle(int patch) const;
    /// \brief Control point indices of a patch (16 or 20) and their count.
    /// @param h a handle from GetPatchHandle()
    /// @param[out] count the number of control points
    /// \return the first of them, into the point space (pointer into this table)
    /// \note Throws far_polar::Error when the handle's patch does not exist.
    int const* GetPatchVertices(PatchHandle const& h, int* count) const;

    /// \brief V0, the control vertices at the start of the point space.
    int GetNumControlVertices() const { return _numControl; }
    /// \brief Five moments per pole, after the control vertices.
    int GetNumMoments() const { return _moments.GetNumRows(); }
    /// \brief Local points (Far's, then the polar rings and caps), after the moments.
    int GetNumLocalPoints() const { return _local.GetNumRows(); }
    /// \brief The size of the point space the index buffer refers to.
    int GetNumPoints() const { return _numControl + GetNumMoments() + GetNumLocalPoints(); }
    /// \brief How many of the local points Far made (they come first).
    int GetNumFarLocalPoints() const { return _numFarLocal; }

    /// \brief Control vertices -> moments (GetNumMoments() rows).
    SparseRows const& GetMomentStencils() const { return _moments; }
    /// \brief [control | moments] -> local points (GetNumLocalPoints() rows).
    SparseRows const& GetLocalPointStencils() const { return _local; }

    /// \brief The moment stencils as a Far table (float or double).
    /// \note The caller owns the table (std::unique_ptr).
    template <typename REAL>
    std::unique_ptr<OpenSubdiv::Far::StencilTableReal<REAL> const> CreateMomentStencilTable() const;
    /// \brief The local point stencils as a Far table over [control | moments].
    /// \note The caller owns the table (std::unique_ptr).
    template <typename REAL>
    std::unique_ptr<OpenSubdiv::Far::StencilTableReal<REAL> const> CreateLocalPointStencilTable()
        const;

    /// \brief All GetNumPoints() points (3 doubles each) from control positions.
    /// @param controlPositions 3 doubles per control vertex (GetNumControlVertices())
    /// \note Throws far_polar::Error when controlPositions has another size.
    std::vector<double> ComputePoints(std::vector<double> const& controlPositions) const;

    /// \brief Basis weights of the limit surface at \p coord
    /// (PolarPatchMap::FindPatch), derivatives with respect to ptex (u, v) in
    /// Far's convention: what Far::PatchTable::EvaluateBasis gives at the same
    /// ptex location of a Far patch table, in the pole corners included. The
    /// weights apply to the points \p indices names (into the point space:
    /// GetNumPoints()); arrays hold PolarPatchCoord::kMaxBasisPoints entries
    /// (at the pole two patches' points), null derivative pointers skip.
    /// @param coord a coordinate from PolarPatchMap::FindPatch on this table
    /// @param[out] indices the points the weights apply to
    /// @param[out] wP the point weights
    /// @param[out] wDu, wDv the first-derivative weights (or null)
    /// @param[out] wDuu, wDuv, wDvv the second-derivative weights (or null)
    /// \return the number of points
    /// \note Throws far_polar::Error when the coordinate's patch does not exist.
    int EvaluateBasis(PolarPatchCoord const& coord, int indices[], double wP[],
                      double wDu[] = nullptr, double wDv[] = nullptr, double wDuu[] = nullptr,
                      double wDuv[] = nullptr, double wDvv[] = nullptr) const;

    /// \brief Position and ptex derivatives (Far's convention) of the limit
    /// surface at \p coord from \p points (ComputePoints()); each output is 3
    /// doubles or null.
    /// @param coord a coordinate from PolarPatchMap::FindPatch on this table
    /// @param points GetNumPoints() points, 3 doubles each
    /// @param[out] P the position
    /// @param[out] Du, Dv the first derivatives (or null)
    /// @param[out] Duu, Duv, Dvv the second derivatives (or null)
    /// \note Throws far_polar::Error when the coordinate's patch does not exist
    ///       or \p points has another size.
    void Evaluate(PolarPatchCoord const& coord, std::vector<double> const& points, double* P,
                  double* Du = nullptr, double* Dv = nullptr, double* Duu = nullptr,
                  double* Duv = nullptr, double* Dvv = nullptr) const;

    /// \brief Basis weights of patch \p h at its own coordinates (s, t), what
    /// Osd::PatchCoord holds (PolarPatchCoord::GetPatchS(), GetPatchT()), in
    /// double, as Far::PatchTable::EvaluateBasis: derivatives with respect to
    /// (s, t). In a pole corner (s, t) are not ptex (u, v) (for those use
    /// EvaluateBasis(PolarPatchCoord const&, ...)). Arrays hold 20 entries;
    /// null derivative pointers skip.
    /// @param h a handle from GetPatchHandle()
    /// @param s, t the patch coordinates
    /// @param[out] wP the point weights
    /// @param[out] wDs, wDt the first-derivative weights (or null)
    /// @param[out] wDss, wDst, wDtt the second-derivative weights (or null)
    /// \return the number of control points
    /// \note Throws far_polar::Error when the handle's patch does not exist.
    int EvaluateBasisAtPatchCoord(PatchHandle const& h, double s, double t, double wP[],
                                  double wDs[] = nullptr, double wDt[] = nullptr,
                                  double wDss[] = nullptr, double wDst[] = nullptr,
                                  double wDtt[] = nullptr) const;

    /// \brief Position and (s, t) derivatives at the patch coordinates (s, t)
    /// of patch \p h from \p points (ComputePoints()), as
    /// EvaluateBasisAtPatchCoord(); each output is 3 doubles or null.
    /// @param h a handle from GetPatchHandle()
    /// @param s, t the patch coordinates
    /// @param points GetNumPoints() points, 3 doubles each
    /// @param[out] P the position
    /// @param[out] Ds, Dt the first derivatives (or null)
    /// @param[out] Dss, Dst, Dtt the second derivatives (or null)
    /// \note Throws far_polar::Error when the handle's patch does not exist or
    ///       \p points has another size.
    void EvaluateAtPatchCoord(PatchHandle const& h, double s, double t,
                              std::vector<double> const& points, double* P, double* Ds = nullptr,
                              double* Dt = nullptr, double* Dss = nullptr, double* Dst = nullptr,
                              double* Dtt = nullptr) const;

    /// \brief Far's own table for the Catmull-Clark part (null when Far made no patches).
    /// \note This table owns it; do not delete it.
    OpenSubdiv::Far::PatchTable const* GetFarPatchTable() const { return _far.get(); }

    /// \name Face-varying patches
    /// Made with PolarPatchTableOptions::generateFVarTables, one set per
    /// face-varying channel of the control mesh, as Far::PatchTable has them:
    /// per channel one patch array per vertex patch array (same patch counts,
    /// the same handles), value indices and one PatchParam per patch, in the
    /// buffers Osd::CpuPatchTable gives Osd::CpuEvaluator::EvalPatchesFaceVarying
    /// (so face-varying data is evaluated at the same Osd::PatchCoord as the
    /// positions). Channel c's value space, GetNumFVarPoints(c) values of
    /// GetFVarValueWidth(c) doubles: the control values, five moments per pole
    /// where the channel is continuous (GetFVarMomentStencils()), then its
    /// local points (GetFVarLocalPointStencils(), over [values | moments]):
    /// Far's refined and end-cap values, then the polar ones. On Far's faces
    /// the patches are Far's face-varying patches (non-legacy: they follow the
    /// channel's Sdc FVarLinearInterpolation); on the polar faces of a pole
    /// where the channel is continuous (IsFVarChannelPolar) the C^2PS ring and
    /// cap patches of the channel's values and moments, as the positions'
    /// (REGULAR, the vertex patches' params); at a seam pole, and at every pole
    /// in mode FVAR_LINEAR_ALL, the limit of the refiner's linear fan rule:
    /// each fan triangle's own values refined linearly in the C^2PS split (face
    /// child (P + X + Y) / 3 in mode FVAR_LINEAR_ALL as Far's linear rule,
    /// (2 P + X + Y) / 4 at a seam fan), the faces between every level's 1- and
    /// 2-links bilinear, the 1-2 quads bilinear in their own values: QUADS
    /// patches in the same array (PatchParam regular bit cleared; Osd picks
    /// the array's irregular descriptor for them), seams kept. In mode
    /// FVAR_LINEAR_ALL this is the refiner's limit exactly (inside radius
    /// 2^-D the end cap's band 0 is bilinear in the level-D fan); at a seam
    /// pole in a smooth mode the fan's values are exact but the 1-2 quads are
    /// bilinear where Far's smooth rules act: C0 at the seams and at link 1,
    /// not at the 2-link against Far's smooth patches (on the jittered UV
    /// sphere a 2-link vertex's UVs differ by 4.5e-3 between its faces, UV
    /// step 0.125).
    /// \note The accessors taking a channel throw far_polar::Error when the
    ///       channel does not exist (channel: 0 <= channel < GetNumFVarChannels()),
    ///       those taking a handle or pole when it does not exist. Pointers and
    ///       references they return point into this table.
    ///@{

    /// \brief Number of face-varying channels with patches (0 unless generateFVarTables).
    int GetNumFVarChannels() const { return (int)_fvar.size(); }
    /// \brief Channel \p channel's patch arrays (one per vertex patch array).
    /// @param channel the face-varying channel
    OpenSubdiv::Osd::PatchArray const* GetFVarPatchArrayBuffer(int channel = 0) const {
        return fvar(channel).arrays.data();
    }
    /// \brief Channel \p channel's value indices of all patches, into its value space.
    /// @param channel the face-varying channel
    int const* GetFVarPatchIndexBuffer(int channel = 0) const {
        return fvar(channel).indices.data();
    }
    /// \brief Channel \p channel's PatchParam of every patch (Osd::PatchParam).
    /// @param channel the face-varying channel
    OpenSubdiv::Osd::PatchParam const* GetFVarPatchParamBuffer(int channel = 0) const {
        return fvar(channel).params.data();
    }
    /// \brief The patch arrays as a vector (Osd::GLPatchTable::GetFVarPatchArrays()).
    /// @param channel the face-varying channel
    std::vector<OpenSubdiv::Osd::PatchArray> const& GetFVarPatchArrays(int channel = 0) const {
        return fvar(channel).arrays;
    }
    /// \brief The value indices as a vector.
    /// @param channel the face-varying channel
    std::vector<int> const& GetFVarPatchIndices(int channel = 0) const {
        return fvar(channel).indices;
    }
    /// \brief The face-varying patch params as a vector.
    /// @param channel the face-varying channel
    std::vector<OpenSubdiv::Osd::PatchParam> const& GetFVarPatchParams(int channel = 0) const {
        return fvar(channel).params;
    }
    /// \brief The value indices of patch \p h (as many as its basis has).
    /// @param h a handle from GetPatchHandle()
    /// @param channel the face-varying channel
    OpenSubdiv::Far::ConstIndexArray GetPatchFVarValues(PatchHandle const& h,
                                                        int channel = 0) const;
    /// \brief The face-varying PatchParam of patch \p h.
    /// @param h a handle from GetPatchHandle()
    /// @param channel the face-varying channel
    OpenSubdiv::Far::PatchParam GetPatchFVarPatchParam(PatchHandle const& h, int channel = 0) const;
    /// \brief Doubles per value of channel \p channel (ControlMesh's FVarChannel::width).
    /// @param channel the face-varying channel
    int GetFVarValueWidth(int channel = 0) const { return fvar(channel).width; }
    /// \brief Control values of the channel (at the start of its value space).
    /// @param channel the face-varying channel
    int GetNumFVarControlValues(int channel = 0) const { return fvar(channel).numControl; }
    /// \brief The channel's moments (five per pole where it is continuous).
    /// @param channel the face-varying channel
    int GetNumFVarMoments(int channel = 0) const { return fvar(channel).moments.GetNumRows(); }
    /// \brief The channel's local points (Far's, then the polar ones).
    /// @param channel the face-varying channel
    int GetNumFVarLocalPoints(int channel = 0) const { return fvar(channel).local.GetNumRows(); }
    /// \brief How many of the channel's local points Far made (they come first).
    /// @param channel the face-varying channel
    int GetNumFVarFarLocalPoints(int channel = 0) const { return fvar(channel).numFarLocal; }
    /// \brief The size of the channel's value space.
    /// @param channel the face-varying channel
    int GetNumFVarPoints(int channel = 0) const {
        return GetNumFVarControlValues(channel) + GetNumFVarMoments(channel) +
               GetNumFVarLocalPoints(channel);
    }
    /// \brief Control values -> the channel's moments.
    /// @param channel the face-varying channel
    SparseRows const& GetFVarMomentStencils(int channel = 0) const { return fvar(channel).moments; }
    /// \brief [values | moments] -> the channel's local points.
    /// @param channel the face-varying channel
    SparseRows const& GetFVarLocalPointStencils(int channel = 0) const {
        return fvar(channel).local;
    }
    /// \brief Whether the channel's patches at pole \p pole are C^2PS's
    /// (the channel is continuous there), not the linear fan rule's.
    /// @param pole 0 <= pole < PolarRefiner::GetNumPoles()
    /// @param channel the face-varying channel
    bool IsFVarChannelPolar(int pole, int channel = 0) const;
    /// \brief All GetNumFVarPoints() values of the channel from its control
    /// values (GetFVarValueWidth() doubles each).
    /// @param controlValues GetNumFVarControlValues() values
    /// @param channel the face-varying channel
    /// \note Throws far_polar::Error when controlValues has another size.
    std::vector<double> ComputeFVarPoints(std::vector<double> const& controlValues,
                                          int channel = 0) const;
    /// \brief Basis weights of channel \p channel at \p coord, derivatives
    /// with respect to ptex (u, v) in Far's convention (as
    /// EvaluateBasis(PolarPatchCoord const&, ...)); the weights apply to the
    /// values \p indices names (into the channel's value space), arrays of
    /// PolarPatchCoord::kMaxBasisPoints entries.
    /// @param coord a coordinate from PolarPatchMap::FindPatch on this table
    /// @param[out] indices the values the weights apply to
    /// @param[out] wP the value weights
    /// @param[out] wDu, wDv the first-derivative weights (or null)
    /// @param[out] wDuu, wDuv, wDvv the second-derivative weights (or null)
    /// @param channel the face-varying channel
    /// \return the number of values
    int EvaluateBasisFaceVarying(PolarPatchCoord const& coord, int indices[], double wP[],
                                 double wDu[] = nullptr, double wDv[] = nullptr,
                                 double wDuu[] = nullptr, double wDuv[] = nullptr,
                                 double wDvv[] = nullptr, int channel = 0) const;
    /// \brief Channel \p channel's value and ptex derivatives (Far's
    /// convention) at \p coord from \p points (ComputeFVarPoints()); each
    /// output is GetFVarValueWidth() doubles or null.
    /// @param coord a coordinate from PolarPatchMap::FindPatch on this table
    /// @param points GetNumFVarPoints() values (ComputeFVarPoints())
    /// @param channel the face-varying channel
    /// @param[out] P the value
    /// @param[out] Du, Dv the first derivatives (or null)
    /// @param[out] Duu, Duv, Dvv the second derivatives (or null)
    /// \note Throws far_polar::Error when points has another size.
    void EvaluateFaceVarying(PolarPatchCoord const& coord, std::vector<double> const& points,
                             int channel, double* P, double* Du = nullptr, double* Dv = nullptr,
                             double* Duu = nullptr, double* Duv = nullptr,
                             double* Dvv = nullptr) const;
    /// \brief Basis weights of channel \p channel's patch \p h at its own
    /// coordinates (s, t), as Far::PatchTable::EvaluateBasisFaceVarying (the
    /// same (s, t) as EvaluateBasisAtPatchCoord(): not ptex (u, v) in a pole
    /// corner).
    /// @param h a handle from GetPatchHandle()
    /// @param s, t the patch coordinates
    /// @param[out] wP the value weights
    /// @param[out] wDs, wDt the first-derivative weights (or null)
    /// @param[out] wDss, wDst, wDtt the second-derivative weights (or null)
    /// @param channel the face-varying channel
    /// \return the number of values
    int EvaluateBasisFaceVaryingAtPatchCoord(PatchHandle const& h, double s, double t, double wP[],
                                             double wDs[] = nullptr, double wDt[] = nullptr,
                                             double wDss[] = nullptr, double wDst[] = nullptr,
                                             double wDtt[] = nullptr, int channel = 0) const;
    /// \brief Channel \p channel's value and first (s, t) derivatives at the
    /// patch coordinates (s, t) of patch \p h from \p points
    /// (ComputeFVarPoints()); each output is GetFVarValueWidth() doubles or null.
    /// @param h a handle from GetPatchHandle()
    /// @param s, t the patch coordinates
    /// @param points GetNumFVarPoints() values (ComputeFVarPoints())
    /// @param channel the face-varying channel
    /// @param[out] P the value
    /// @param[out] Ds, Dt the first derivatives (or null)
    /// \note Throws far_polar::Error when points has another size.
    void EvaluateFaceVaryingAtPatchCoord(PatchHandle const& h, double s, double t,
                                         std::vector<double> const& points, int channel, double* P,
                                         double* Ds = nullptr, double* Dt = nullptr) const;
    ///@}

private:
    friend class internal::PolarPatchTableBuilder;
    friend struct internal::PolarPatchTableAccess;
    PolarPatchTable();

    std::vector<OpenSubdiv::Osd::PatchArray> _arrays;
    std::vector<int> _indices;
    std::vector<OpenSubdiv::Osd::PatchParam> _params;
    std::vector<PolarPatchKind> _kind;
    std::vector<int> _level;
    int _numFarArrays = 0;
    int _numFarPatches = 0;
    int _numControl = 0;
    int _numFarLocal = 0;
    int _numPtexFaces = 0;
    int _depth = 0;
    SparseRows _moments, _local;
    std::unique_ptr<OpenSubdiv::Far::PatchTable> _far;

    // One face-varying channel's patches and value space.
    struct FVarChannel {
        std::vector<OpenSubdiv::Osd::PatchArray> arrays;
        std::vector<int> indices;
        std::vector<OpenSubdiv::Osd::PatchParam> params;
        std::vector<uint8_t> polarPole;  // per pole: C^2PS patches (continuous)
        int numControl = 0;
        int width = 2;
        int numFarLocal = 0;
        SparseRows moments, local;
    };
    FVarChannel const& fvar(int channel) const;
    std::vector<FVarChannel> _fvar;

    std::vector<internal::PtexRegion> _regions;  // one per ptex face
    std::vector<internal::PolePatches> _poles;   // one per pole
};

/// \brief The polar rings of pole \p pole refined to \p level by C^2PS alone,
/// in O(n 2^level), from the control positions: 3 doubles per element,
/// element 0 the pole, element 1 + (k-1) N + j the
/// point of link k, column j (N = n 2^level, columns in link1 order), k = 1..5
/// (level 0: k = 1..3). Levels 0 and 1 require the configuration's 2-link to
/// be regular (rows 3 of level 0 and 4, 5 of level 1 are link 3 and read it;
/// an error when a 2-link vertex has not 4 neighbours); levels 2 and up read
/// links 0-2 only and take any accepted pole.
/// @param refiner the refiner (level 0 is enough)
/// @param controlPositions 3 doubles per control vertex
/// @param pole 0 <= pole < refiner.GetNumPoles()
/// @param level 0..20
/// \note Throws far_polar::Error for a pole or level out of range, positions
///       of another size, or (levels 0 and 1) an irregular 2-link.
std::vector<double> RefinePolarRings(PolarRefiner const& refiner,
                                     std::vector<double> const& controlPositions, int pole,
                                     int level);

}  // namespace far_polar

#endif  // FAR_POLAR_POLAR_PATCH_TABLE_H
