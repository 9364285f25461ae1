//
// far_polar osd_viewer -- what is shown: the mesh, its surfaces, the shared
// curvature scale (no GL). Scene::Update() is the one place that rebuilds.
//
#ifndef FAR_POLAR_VIEWER_SCENE_H
#define FAR_POLAR_VIEWER_SCENE_H

#include "camera.h"
#include "state.h"
#include "surface.h"

#include <far_polar/controlMesh.h>

#include <memory>
#include <string>
#include <vector>

namespace far_polar {
namespace viewer {

class Scene {
public:
    /// \brief Consumes the state's dirty flags: loads the mesh, rebuilds the
    /// surfaces, animates the control points and re-evaluates through Osd.
    /// \note Throws far_polar::Error for a mesh that cannot be read or refined.
    void Update(ViewerState& state);

    ControlMesh const& GetMesh() const { return _mesh; }
    std::string const& GetMeshName() const { return _name; }
    /// The control points as last evaluated (animated), 3 floats each.
    std::vector<float> const& GetControlPositions() const { return _control; }
    std::vector<uint32_t> const& GetCageEdges() const { return _cageEdges; }

    /// The shown surfaces: one, or [C2PS, Catmark] in split mode.
    int GetNumSurfaces() const { return (int)_surfaces.size(); }
    Surface const& GetSurface(int i) const { return *_surfaces[i]; }
    char const* GetSurfaceLabel(int i) const;

    Bounds const& GetBounds() const { return _bounds; }

    /// Whether the mesh has face-varying channel 0 (UVs).
    bool HasUVs() const { return !_mesh.fvarChannels.empty(); }
    /// Sdc::Options::FVarLinearInterpolation of the surfaces (0..5).
    int GetFVarInterpolation() const { return _fvarMode; }
    /// Where GetFVarInterpolation() comes from: "--fvar-interpolation", "the
    /// file's tag", or "no tag in the file".
    char const* GetFVarSource() const { return _fvarSource; }

    /// \brief A detected pole of the control mesh, for framing it.
    struct PoleView {
        Vec3f position;  ///< the control pole q00
        Vec3f normal;    ///< unit sum of its fan's normals (outwards)
        float radius;    ///< farthest 2-link vertex
    };
    std::vector<PoleView> const& GetPoles() const { return _poles; }
    /// With ViewerState::preparePoles: the pole-like spots of the mesh that
    /// the C2PS side's preparation made polar (PreparedCage::GetNumPolarSpots()),
    /// -1 without the flag; and how many spots it found.
    int GetNumPreparedPoles() const { return _preparedPoles; }
    int GetNumPoleSpots() const { return _preparedSpots; }
    /// Symmetric colour scales shared by all surfaces (from the unanimated mesh).
    float GetGaussScale() const { return _gaussScale; }
    float GetMeanScale() const { return _meanScale; }

    /// Bumped when the drawn topology changes / when positions change.
    int GetTopologyVersion() const { return _topologyVersion; }
    int GetPositionsVersion() const { return _positionsVersion; }
    /// Milliseconds of the last Osd CPU evaluation (all surfaces, refine + limit).
    double GetEvalMs() const { return _evalMs; }
    /// Milliseconds of the last rebuild: every surface's refiner and tables
    /// (the colour scale's hidden one too) and their first evaluation.
    double GetBuildMs() const { return _buildMs; }

    /// \brief Faces of \p mesh uniformly refined to \p level (quads and
    /// triangles 4^L, an n-gon n 4^(L-1)): what a rebuild costs, before it is made.
    static long long EstimateFaces(ControlMesh const& mesh, int level);
    /// \brief What the next Update() will build when that is big (at least
    /// kReportBuildFaces faces or limit grid quads, the current mesh at the
    /// state's level), as a line for the window to show first; "" otherwise.
    std::string PendingBuild(ViewerState const& state) const;
    /// Builds of at least this many faces (or limit grid quads) report on stderr.
    static constexpr long long kReportBuildFaces = 200000;

private:
    void load(std::string const& path);
    void rebuild(ViewerState const& state);
    std::unique_ptr<Surface> makeSurface(ViewerState const& state, PolarRefiner::Scheme scheme,
                                         bool shown);
    void findPoles(Surface const& c2ps);
    void reportPreparation(ViewerState const& state, std::vector<Surface*> const& all);
    void animate(int frame);

    ControlMesh _mesh;
    std::string _name;
    std::vector<float> _base, _control;
    std::vector<uint32_t> _cageEdges;
    std::vector<std::unique_ptr<Surface>> _surfaces;
    std::vector<char const*> _labels;
    Bounds _bounds;
    std::vector<PoleView> _poles;
    int _preparedPoles = -1, _preparedSpots = 0;
    float _gaussScale = 1, _meanScale = 1;
    int _topologyVersion = 0, _positionsVersion = 0;
    double _evalMs = 0, _buildMs = 0;
    bool _wasAnimated = false;
    bool _limitShown = false;    // the surfaces are limit (patch table) surfaces
    bool _textureShown = false;  // the surfaces carry UV corners
    bool _fvarTagged = false;    // the file has t facevaryinginterpolateboundary
    int _fileFVar = 0;           // the mode the file's tag sets
    int _fvarMode = 0;
    char const* _fvarSource = "";
    bool _warnedNoUVs = false;  // said once per mesh on stderr
};

}  // namespace viewer
}  // namespace far_polar

#endif  // FAR_POLAR_VIEWER_SCENE_H
