//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// Preparing the poles of a cage (issue 19): local, exact edits that turn the
// pole-like spots of meshes made by modelling tools (n-gon caps, quad poles,
// fans whose 1-link is irregular, creased or shared) into polar configurations.
//
#ifndef FAR_POLAR_POLE_PREPARATION_H
#define FAR_POLAR_POLE_PREPARATION_H

#include "far_polar/controlMesh.h"
#include "far_polar/sparseRows.h"

#include <string>
#include <vector>

namespace far_polar {

class PolarRefiner;

/// \brief Which pole-like spots PreparePoles() examines, and where it puts new points.
struct PolePreparationOptions {
    /// n-gon faces of at least this many vertices are cap candidates (a
    /// pentagon or larger; quads and triangles never are).
    int minNgonSize = 5;
    /// Interior vertices whose faces are all quads are quad-pole candidates
    /// from this valence on (valence-5 extraordinary vertices are not).
    int minQuadPoleValence = 6;
    /// Smallest polar valence (PolarRefinerOptions::minValence; PolarRefiner
    /// sets it from its own options).
    int minValence = 3;
    /// A new link is put at this fraction of each spoke, from the pole
    /// (0 < ringPosition < 1). A third keeps the surface nearest the
    /// unprepared Catmull-Clark surface over the primitives measured (a link
    /// near the pole leaves the old faces' shape; one near the rim sharpens it).
    double ringPosition = 1.0 / 3.0;
    /// Place each poked centre so that the C^2PS limit at the new pole is
    /// Catmull-Clark's limit at the n-gon's face point (off: the face's
    /// centroid, which is Catmull-Clark's face point itself).
    bool matchPoleLimits = true;
    /// Ring insertions are repeated (a ring can make a neighbouring
    /// configuration acceptable) at most this many passes.
    int maxRingPasses = 4;
};

/// \brief The kind of a pole-like spot.
enum class PoleSpotKind {
    NgonCap,      ///< an n-gon face (PolePreparationOptions::minNgonSize or more)
    QuadPole,     ///< an interior vertex of high valence whose faces are all quads
    TriangleFan,  ///< a triangle fan that detection rejects for a reason a new link fixes
};

/// \brief One pole-like spot of a cage, what would make it polar, and what
/// PreparePoles() did with it.
struct PoleSpot {
    PoleSpotKind kind = PoleSpotKind::NgonCap;  ///< what the spot is
    int face = -1;                              ///< the control face (NgonCap), else -1
    int vertex = -1;     ///< the control vertex (QuadPole, TriangleFan), else -1
    int valence = 0;     ///< n-gon size or number of faces at the vertex
    std::string reason;  ///< why the spot is not polar in the control mesh
    std::string remedy;  ///< the local edit that makes it polar (or why none does)
    /// Edits PreparePoles() made, in order ("poked", "split", "new link");
    /// empty when only reported.
    std::vector<std::string> edits;
    int preparedPole = -1;  ///< its pole vertex in the prepared cage (-1: none)
    bool polar = false;     ///< whether the prepared cage has a polar configuration there
    /// Why the prepared cage still has no polar configuration there (empty when polar).
    std::string remaining;
};

/// \brief A prepared cage: the edited mesh, and how its points follow from the original ones.
///
/// Vertices 0 .. original numVertices-1 of the prepared mesh are the original
/// vertices; new vertices follow. Each is a fixed linear combination of the
/// original control points (vertexOperator), so every consumer can keep
/// taking the original control points.
struct PreparedCage {
    ControlMesh mesh;  ///< the prepared cage (positions = vertexOperator * original)
    /// Original vertices -> prepared vertices (identity rows for kept ones).
    SparseRows vertexOperator;
    /// Per face-varying channel: original values -> prepared values.
    std::vector<SparseRows> fvarOperators;
    std::vector<PoleSpot> spots;  ///< every pole-like spot found, with its outcome
    /// \brief Number of spots that are polar in the prepared cage.
    int GetNumPolarSpots() const {
        int n = 0;
        for (PoleSpot const& s : spots)
            n += s.polar;
        return n;
    }
};

/// \brief Finds the pole-like spots of \p mesh and edits the cage locally so
/// that as many as possible become polar configurations.
///
/// The edits, in this order: (1) every n-gon cap whose other faces at its
/// vertices are quads or triangles on its rim is poked into a fan around a
/// new centre; (2) every quad pole has its quads split along the diagonal
/// through the pole (no new vertex); (3) every fan (a poked cap, a split quad
/// pole, or a control fan whose 1-link vertices touch only quads and rim
/// triangles) that detection rejects because its 1-link is irregular, has no
/// quad ring, carries a crease or corner, or overlaps another configuration
/// gets a new link at PolePreparationOptions::ringPosition on each spoke: the
/// old 1-link becomes the 2-link, where Far's crease and corner rules stay in
/// force. With PolePreparationOptions::matchPoleLimits each poked centre is
/// then placed so that the C^2PS limit at the pole is Catmull-Clark's limit at
/// the n-gon's face point. A spot whose edits leave it rejected is left
/// unedited (the preparation runs again without it) and keeps its reason.
/// Tags, holes and the other faces are kept; face-varying values are edited
/// face by face (a new value per face island: seams stay seams).
///
/// \note Throws far_polar::Error for an invalid mesh (ValidateControlMesh) or options.
PreparedCage PreparePoles(ControlMesh const& mesh,
                          PolePreparationOptions const& options = PolePreparationOptions());

/// \brief The pole-like spots of \p mesh as PreparePoles() would report them,
/// without editing anything (PoleSpot::edits empty, preparedPole the spot's own
/// vertex for accepted fans only).
/// \note Throws far_polar::Error for an invalid mesh.
std::vector<PoleSpot> FindPoleSpots(
    ControlMesh const& mesh, PolePreparationOptions const& options = PolePreparationOptions());

/// \brief The level-0 points of \p refiner from the original control points
/// (\p width values per control vertex): the preparation operator applied,
/// or a copy of \p control when the refiner has no preparation.
/// \note Throws far_polar::Error when \p control does not have width values
///       per control vertex (PolarRefiner::GetNumControlVertices()).
std::vector<double> PrepareControlPoints(PolarRefiner const& refiner,
                                         std::vector<double> const& control, int width = 3);

/// \brief The pole-like spots of \p refiner's control mesh: with a
/// preparation, what it did (PreparedCage::spots); without one, what it
/// would do (FindPoleSpots() with the refiner's minValence).
std::vector<PoleSpot> ReportPoleSpots(PolarRefiner const& refiner);

/// \brief How far a pole preparation moves the surface: per spot of
/// PreparePoles(\p mesh, \p options) that became polar, the Hausdorff distance
/// between the prepared cage's C^2PS surface and \p mesh's own Catmull-Clark
/// surface near that spot, relative to the bounding-box diagonal of \p mesh.
///
/// Both surfaces are taken at uniform level \p level (the level-L points
/// against the other's level-L faces, split into triangles, both ways); each
/// point counts for the nearest prepared pole. The level-L points lie within
/// O(4^-L) of their limits, so the figure is the limit figure to about that.
/// Entries are parallel to PreparedCage::spots (-1 for a spot that is not polar).
/// \note Throws far_polar::Error for an invalid mesh or options.
std::vector<double> MeasurePreparationShapeChange(
    ControlMesh const& mesh, PolePreparationOptions const& options = PolePreparationOptions(),
    int level = 4);

/// \brief The name of \p kind ("ngon", "quad pole", "fan").
char const* PoleSpotKindName(PoleSpotKind kind);

}  // namespace far_polar

#endif  // FAR_POLAR_POLE_PREPARATION_H
