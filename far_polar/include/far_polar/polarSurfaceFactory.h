//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_POLAR_SURFACE_FACTORY_H
#define FAR_POLAR_POLAR_SURFACE_FACTORY_H

#include "far_polar/polarRefiner.h"
#include "far_polar/surface.h"

#include <opensubdiv/bfr/refinerSurfaceFactory.h>

#include <memory>

namespace far_polar {

namespace internal {
struct PolarSurfaceShared;
}  // namespace internal

/// \brief Options of PolarSurfaceFactory: Bfr::SurfaceFactory::Options' own
/// (same names and defaults), plus the polar depth of the C^2PS faces.
class PolarSurfaceFactoryOptions {
public:
    /// \brief Bfr's face-varying channel id type.
    using FVarID = Bfr::SurfaceFactory::FVarID;

    /// \brief The channel InitFaceVaryingSurface(face, surface) uses.
    PolarSurfaceFactoryOptions& SetDefaultFVarID(FVarID id) {
        _bfr.SetDefaultFVarID(id);
        return *this;
    }
    /// \brief The default face-varying channel (-1 unset, as Bfr).
    FVarID GetDefaultFVarID() const { return _bfr.GetDefaultFVarID(); }
    /// \brief Bfr's topology cache for the non-polar faces (default on).
    PolarSurfaceFactoryOptions& EnableCaching(bool on) {
        _bfr.EnableCaching(on);
        return *this;
    }
    /// \brief Whether Bfr's cache is on.
    bool IsCachingEnabled() const { return _bfr.IsCachingEnabled(); }
    /// \brief Bfr's approximation level at smooth irregular features (default 2);
    /// also the isolation level of Far's patches on the 1-2 quads of poles
    /// whose 2-link is irregular (at least 1).
    PolarSurfaceFactoryOptions& SetApproxLevelSmooth(int level) {
        _bfr.SetApproxLevelSmooth(level);
        return *this;
    }
    /// \brief Bfr's approximation level at smooth irregular features.
    int GetApproxLevelSmooth() const { return _bfr.GetApproxLevelSmooth(); }
    /// \brief Bfr's approximation level at sharp features (default 6).
    PolarSurfaceFactoryOptions& SetApproxLevelSharp(int level) {
        _bfr.SetApproxLevelSharp(level);
        return *this;
    }
    /// \brief Bfr's approximation level at sharp features.
    int GetApproxLevelSharp() const { return _bfr.GetApproxLevelSharp(); }
    /// \brief Polar depth D of the C^2PS faces (PolarPatchTableOptions::polarDepth;
    /// default 6: ring patches of levels 1..D, the end cap inside radius 2 2^-D).
    PolarSurfaceFactoryOptions& SetPolarDepth(int depth) {
        _polarDepth = depth;
        return *this;
    }
    /// \brief The polar depth.
    int GetPolarDepth() const { return _polarDepth; }

    /// \brief (Internal) the options given to Bfr's factory.
    Bfr::SurfaceFactory::Options const& GetBfrOptions() const { return _bfr; }

private:
    Bfr::SurfaceFactory::Options _bfr;
    int _polarDepth = 6;
};

/// \brief Makes the limit surface of any face of a PolarRefiner's control
/// mesh as a far_polar::Surface<REAL>, with the interface of
/// Bfr::RefinerSurfaceFactory<> (constructed on the refiner, Init*Surface,
/// InitSurfaces, Create*Surface).
///
/// Faces outside links 0-2 of every pole are Bfr's (a Bfr::RefinerSurfaceFactory
/// on the control mesh's Far refiner: identical to Bfr); the faces of links 0-2
/// are the C^2PS limit (see Surface). The refiner need not be refined. A mesh
/// without an accepted pole, or refined with SubdivisionScheme::Catmark, is Bfr
/// everywhere.
///
/// Vertex surfaces everywhere; varying surfaces as Far's linear rule (Bfr's
/// varying surfaces, which C^2PS does not change); face-varying surfaces of
/// any channel (FVarID = the channel's index; false for one that does not
/// exist, as Bfr): Bfr's away from the poles, and on the polar faces the
/// face-varying patches of PolarPatchTable (generateFVarTables) in Bfr's
/// parameterization: the C^2PS limit of the channel where it is continuous
/// at the pole (the same rows as the positions: values that are the (x, y)
/// of the control points give the (x, y) of the vertex surface), the limit of
/// the linear fan rule at a seam pole and in mode FVAR_LINEAR_ALL (see
/// PolarPatchTable's face-varying patches, and its note on the 1-2 quads of a
/// seam pole in a smooth mode).
///
/// Faces with a corner at a valence-2 interior vertex, where OpenSubdiv
/// 3.5.0's Bfr crashes, are Far's patches instead (IsFaceFromFarPatches()).
///
/// The polar faces' data (the control mesh's PolarPatchTable, its map) is
/// built by the first Init of a polar face, not by the constructor: a factory
/// used only away from the poles costs what Bfr's does. The face-varying
/// surfaces use a second table (with face-varying patches), built by the
/// first face-varying Init of a polar face, so the vertex surfaces do not
/// depend on whether face-varying ones were made.
///
/// \note The refiner must outlive the factory; surfaces do not refer to the
///       factory once made. Throws far_polar::Error for a polar depth outside
///       1..16 (constructor), and where PolarPatchTableFactory does (a pole
///       too large for the depth) at the first polar face's Init.
class PolarSurfaceFactory {
public:
    /// \brief The options (nested, as Bfr's).
    using Options = PolarSurfaceFactoryOptions;
    /// \brief Face index type.
    using Index = int;
    /// \brief Face-varying channel id (the channel's index).
    using FVarID = Bfr::SurfaceFactory::FVarID;

    /// \brief A factory for the faces of \p refiner's control mesh.
    explicit PolarSurfaceFactory(PolarRefiner const& refiner, Options const& options = Options());
    ~PolarSurfaceFactory();
    PolarSurfaceFactory(PolarSurfaceFactory const&) = delete;
    PolarSurfaceFactory& operator=(PolarSurfaceFactory const&) = delete;

    /// \brief The refiner.
    PolarRefiner const& GetRefiner() const { return _refiner; }
    /// \brief The options it was made with.
    Options const& GetOptions() const { return _options; }
    /// \brief Number of faces of the control mesh.
    int GetNumFaces() const;
    /// \brief Number of face-varying channels of the control mesh.
    int GetNumFVarChannels() const { return _bfr->GetNumFVarChannels(); }
    /// \brief The control mesh's Far refiner (Bfr::RefinerSurfaceFactory::GetMesh()).
    OpenSubdiv::Far::TopologyRefiner const& GetMesh() const { return _bfr->GetMesh(); }
    /// \brief Catmark (Bfr's GetSchemeType(): the scheme away from the poles).
    OpenSubdiv::Sdc::SchemeType GetSchemeType() const { return _bfr->GetSchemeType(); }
    /// \brief The Sdc options (Bfr's GetSchemeOptions()).
    OpenSubdiv::Sdc::Options GetSchemeOptions() const { return _bfr->GetSchemeOptions(); }
    /// \brief Whether face \p face has a limit surface (false for holes).
    bool FaceHasLimitSurface(Index face) const;
    /// \brief Bfr's parameterization of face \p face under Catmark.
    Bfr::Parameterization GetFaceParameterization(Index face) const;
    /// \brief Whether face \p face lies in links 0-2 of a pole (C^2PS surface).
    bool IsFacePolar(Index face) const;
    /// \brief Whether face \p face's surfaces are Far's patches (PolarPatchTable
    /// at isolation GetApproxLevelSmooth(), Gregory end caps) instead of Bfr's:
    /// the non-polar faces with a corner at a valence-2 interior vertex, where
    /// OpenSubdiv 3.5.0's Bfr crashes building the surface (fixed upstream
    /// after 3.5.0, PixarAnimationStudios/OpenSubdiv#1353).
    bool IsFaceFromFarPatches(Index face) const;

    /// \brief Initializes \p surface with the vertex surface of \p face.
    template <typename REAL>
    bool InitVertexSurface(Index face, Surface<REAL>* surface) const;
    /// \brief Initializes \p surface with the varying surface of \p face.
    template <typename REAL>
    bool InitVaryingSurface(Index face, Surface<REAL>* surface) const;
    /// \brief The face-varying surface of the default channel (Options).
    template <typename REAL>
    bool InitFaceVaryingSurface(Index face, Surface<REAL>* surface) const {
        return InitFaceVaryingSurface(face, surface, _options.GetDefaultFVarID());
    }
    /// \brief The face-varying surface of channel \p fvarID.
    template <typename REAL>
    bool InitFaceVaryingSurface(Index face, Surface<REAL>* surface, FVarID fvarID) const;
    /// \brief Several surfaces of one face at once (as Bfr::SurfaceFactory).
    template <typename REAL>
    bool InitSurfaces(Index face, Surface<REAL>* vtxSurface, Surface<REAL>* fvarSurfaces,
                      FVarID const fvarIDs[] = nullptr, int fvarCount = 0,
                      Surface<REAL>* varSurface = nullptr) const;

    /// \brief A new vertex surface (the caller deletes it), or null.
    template <typename REAL = float>
    Surface<REAL>* CreateVertexSurface(Index face) const {
        return create<REAL>(face, 0, 0);
    }
    /// \brief A new varying surface (the caller deletes it), or null.
    template <typename REAL = float>
    Surface<REAL>* CreateVaryingSurface(Index face) const {
        return create<REAL>(face, 1, 0);
    }
    /// \brief A new face-varying surface of the default channel, or null.
    template <typename REAL = float>
    Surface<REAL>* CreateFaceVaryingSurface(Index face) const {
        return create<REAL>(face, 2, _options.GetDefaultFVarID());
    }
    /// \brief A new face-varying surface of channel \p id, or null.
    template <typename REAL = float>
    Surface<REAL>* CreateFaceVaryingSurface(Index face, FVarID id) const {
        return create<REAL>(face, 2, id);
    }

    /// \brief Bfr's factory on the control mesh's Far refiner (the non-polar faces).
    Bfr::RefinerSurfaceFactory<> const& GetBfrFactory() const { return *_bfr; }

private:
    template <typename REAL>
    Surface<REAL>* create(Index face, int kind, FVarID id) const;
    template <typename REAL>
    bool initPolar(Index face, int channel, Surface<REAL>* surface) const;
    bool fromTable(Index face) const;  // polar, or Bfr 3.5.0 cannot make it

    PolarRefiner const& _refiner;
    Options _options;
    std::unique_ptr<Bfr::RefinerSurfaceFactory<>> _bfr;
    std::shared_ptr<internal::PolarSurfaceShared const> _shared;  // null: no polar face
};

}  // namespace far_polar

#endif  // FAR_POLAR_POLAR_SURFACE_FACTORY_H
