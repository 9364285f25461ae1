//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_POLAR_PATCH_TABLE_H
#define FAR_POLAR_POLAR_PATCH_TABLE_H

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
/// derivatives are with respect to the patch's radial s and angular t.
/// Elsewhere derivatives are as Far and Osd scale them, 2^depth per order
/// (for sub-faces of non-quads twice the sub-face's own ptex parameter).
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
    PolarPatchKind GetPatchKind(int patch) const { return _kind[patch]; }
    /// \brief The C^2PS level of a polar patch (-1 for Far's patches).
    int GetPatchLevel(int patch) const { return _level[patch]; }
    /// \brief The handle of patch \p patch (global patch index).
    PatchHandle GetPatchHandle(int patch) const;
    /// \brief Control point indices of a patch (16 or 20) and their count.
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
    template <typename REAL>
    std::unique_ptr<OpenSubdiv::Far::StencilTableReal<REAL> const> CreateMomentStencilTable() const;
    /// \brief The local point stencils as a Far table over [control | moments].
    template <typename REAL>
    std::unique_ptr<OpenSubdiv::Far::StencilTableReal<REAL> const> CreateLocalPointStencilTable()
        const;

    /// \brief All GetNumPoints() points (3 doubles each) from control positions.
    std::vector<double> ComputePoints(std::vector<double> const& controlPositions) const;

    /// \brief Basis weights of patch \p h at (s, t) in double, as
    /// Far::PatchTable::EvaluateBasis: (s, t) is what Osd::PatchCoord holds
    /// (ptex coordinates, or the pole-corner patch's own), derivatives are with
    /// respect to them. Arrays hold 20 entries; null derivative pointers skip.
    /// Returns the number of control points.
    int EvaluateBasis(PatchHandle const& h, double s, double t, double wP[], double wDs[] = nullptr,
                      double wDt[] = nullptr, double wDss[] = nullptr, double wDst[] = nullptr,
                      double wDtt[] = nullptr) const;

    /// \brief Position and derivatives at (s, t) of patch \p h from \p points
    /// (ComputePoints()); each output is 3 doubles or null.
    void Evaluate(PatchHandle const& h, double s, double t, std::vector<double> const& points,
                  double* P, double* Ds = nullptr, double* Dt = nullptr, double* Dss = nullptr,
                  double* Dst = nullptr, double* Dtt = nullptr) const;

    /// \brief Far's own table for the Catmull-Clark part (null when Far made no patches).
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
    /// bilinear where Far's smooth rules act (see NOTES-patches.md).
    /// \note The accessors taking a channel throw far_polar::Error when the
    ///       channel does not exist.
    ///@{

    /// \brief Number of face-varying channels with patches (0 unless generateFVarTables).
    int GetNumFVarChannels() const { return (int)_fvar.size(); }
    /// \brief Channel \p channel's patch arrays (one per vertex patch array).
    OpenSubdiv::Osd::PatchArray const* GetFVarPatchArrayBuffer(int channel = 0) const {
        return fvar(channel).arrays.data();
    }
    /// \brief Channel \p channel's value indices of all patches, into its value space.
    int const* GetFVarPatchIndexBuffer(int channel = 0) const {
        return fvar(channel).indices.data();
    }
    /// \brief Channel \p channel's PatchParam of every patch (Osd::PatchParam).
    OpenSubdiv::Osd::PatchParam const* GetFVarPatchParamBuffer(int channel = 0) const {
        return fvar(channel).params.data();
    }
    /// \brief The patch arrays as a vector (Osd::GLPatchTable::GetFVarPatchArrays()).
    std::vector<OpenSubdiv::Osd::PatchArray> const& GetFVarPatchArrays(int channel = 0) const {
        return fvar(channel).arrays;
    }
    /// \brief The value indices as a vector.
    std::vector<int> const& GetFVarPatchIndices(int channel = 0) const {
        return fvar(channel).indices;
    }
    /// \brief The face-varying patch params as a vector.
    std::vector<OpenSubdiv::Osd::PatchParam> const& GetFVarPatchParams(int channel = 0) const {
        return fvar(channel).params;
    }
    /// \brief The value indices of patch \p h (as many as its basis has).
    OpenSubdiv::Far::ConstIndexArray GetPatchFVarValues(PatchHandle const& h,
                                                        int channel = 0) const;
    /// \brief The face-varying PatchParam of patch \p h.
    OpenSubdiv::Far::PatchParam GetPatchFVarPatchParam(PatchHandle const& h, int channel = 0) const;
    /// \brief Doubles per value of channel \p channel (ControlMesh's FVarChannel::width).
    int GetFVarValueWidth(int channel = 0) const { return fvar(channel).width; }
    /// \brief Control values of the channel (at the start of its value space).
    int GetNumFVarControlValues(int channel = 0) const { return fvar(channel).numControl; }
    /// \brief The channel's moments (five per pole where it is continuous).
    int GetNumFVarMoments(int channel = 0) const { return fvar(channel).moments.GetNumRows(); }
    /// \brief The channel's local points (Far's, then the polar ones).
    int GetNumFVarLocalPoints(int channel = 0) const { return fvar(channel).local.GetNumRows(); }
    /// \brief How many of the channel's local points Far made (they come first).
    int GetNumFVarFarLocalPoints(int channel = 0) const { return fvar(channel).numFarLocal; }
    /// \brief The size of the channel's value space.
    int GetNumFVarPoints(int channel = 0) const {
        return GetNumFVarControlValues(channel) + GetNumFVarMoments(channel) +
               GetNumFVarLocalPoints(channel);
    }
    /// \brief Control values -> the channel's moments.
    SparseRows const& GetFVarMomentStencils(int channel = 0) const { return fvar(channel).moments; }
    /// \brief [values | moments] -> the channel's local points.
    SparseRows const& GetFVarLocalPointStencils(int channel = 0) const {
        return fvar(channel).local;
    }
    /// \brief Whether the channel's patches at pole \p pole are C^2PS's
    /// (the channel is continuous there), not the linear fan rule's.
    bool IsFVarChannelPolar(int pole, int channel = 0) const {
        return fvar(channel).polarPole.at(pole) != 0;
    }
    /// \brief All GetNumFVarPoints() values of the channel from its control
    /// values (GetFVarValueWidth() doubles each).
    std::vector<double> ComputeFVarPoints(std::vector<double> const& controlValues,
                                          int channel = 0) const;
    /// \brief Basis weights of channel \p channel's patch \p h at (s, t), as
    /// Far::PatchTable::EvaluateBasisFaceVarying (the same (s, t) as
    /// EvaluateBasis()); returns the number of values.
    int EvaluateBasisFaceVarying(PatchHandle const& h, double s, double t, double wP[],
                                 double wDs[] = nullptr, double wDt[] = nullptr,
                                 double wDss[] = nullptr, double wDst[] = nullptr,
                                 double wDtt[] = nullptr, int channel = 0) const;
    /// \brief Channel \p channel's value and first derivatives at (s, t) of
    /// patch \p h from \p points (ComputeFVarPoints()); each output is
    /// GetFVarValueWidth() doubles or null.
    void EvaluateFaceVarying(PatchHandle const& h, double s, double t,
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
std::vector<double> RefinePolarRings(PolarRefiner const& refiner,
                                     std::vector<double> const& controlPositions, int pole,
                                     int level);

}  // namespace far_polar

#endif  // FAR_POLAR_POLAR_PATCH_TABLE_H
