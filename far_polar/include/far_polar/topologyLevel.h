//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_TOPOLOGY_LEVEL_H
#define FAR_POLAR_TOPOLOGY_LEVEL_H

#include "far_polar/error.h"
#include "far_polar/internal/polarLevel.h"
#include "far_polar/polarConfig.h"

#include <opensubdiv/far/types.h>

#include <string>

namespace far_polar {

/// \brief One refinement level of a PolarRefiner, read as Far's
/// Far::TopologyLevel is read: the same accessor names for what clients use
/// (faces, their vertices, holes, face-varying values, sharpness), plus the
/// level's polar configurations.
///
/// A light view (one pointer) owned by the PolarRefiner; valid while it lives.
/// Face and vertex indices are Far's numbering of the level: vertices numbered
/// as Far numbers the child vertices of the level above, faces as Far numbers
/// child faces, except that each fan quad at a pole is split into two
/// triangles (the polar fans are triangles at every level; docs/far-interfaces.md).
/// \note Accessors taking an index check nothing, as Far's do; an index out of
///       range is undefined behaviour. The accessors are thread-safe.
class TopologyLevel {
public:
    using Index = OpenSubdiv::Far::Index;                      ///< Far's index type
    using ConstIndexArray = OpenSubdiv::Far::ConstIndexArray;  ///< Far's index array

    /// \brief A view of \p level (PolarRefiner builds these).
    /// @param level the level's data (not owned; null: an empty view)
    explicit TopologyLevel(internal::PolarLevel const* level = nullptr) : _level(level) {}

    /// \name Counts, as Far::TopologyLevel
    //@{
    /// \brief Number of vertices of the level.
    int GetNumVertices() const { return _level->numVertices; }
    /// \brief Number of faces of the level (hole faces included, as in Far).
    int GetNumFaces() const { return _level->GetNumFaces(); }
    /// \brief Total number of face-vertices (the sum of all face sizes).
    int GetNumFaceVertices() const { return (int)_level->faceVertices.size(); }
    //@}

    /// \name Faces
    //@{
    /// \brief The vertices of face \p f, in winding order.
    /// @param f a face of this level, 0 <= f < GetNumFaces()
    ConstIndexArray GetFaceVertices(Index f) const {
        return ConstIndexArray(_level->faceVertices.data() + _level->faceOffsets[f],
                               _level->faceSizes[f]);
    }
    /// \brief Whether face \p f is a hole (Far's IsFaceHole(): a control hole,
    /// a child of one, or a face Far makes a hole for VTX_BOUNDARY_NONE).
    /// @param f a face of this level
    bool IsFaceHole(Index f) const { return _level->faceHole[f] != 0; }
    /// \brief Whether face \p f is a triangle of a polar fan.
    /// @param f a face of this level
    bool IsFacePolarFan(Index f) const { return _level->poleTriangle[f] != 0; }
    //@}

    /// \name Face-varying channels, as Far::TopologyLevel
    //@{
    /// \brief Number of face-varying channels (those of the control mesh).
    int GetNumFVarChannels() const { return (int)_level->fvar.size(); }
    /// \brief Number of values of channel \p channel at this level.
    /// @param channel 0 <= channel < GetNumFVarChannels()
    int GetNumFVarValues(int channel = 0) const { return _level->fvar[channel].numValues; }
    /// \brief The value indices of face \p f in channel \p channel, parallel
    /// to GetFaceVertices(f).
    /// @param f a face of this level
    /// @param channel 0 <= channel < GetNumFVarChannels()
    ConstIndexArray GetFaceFVarValues(Index f, int channel = 0) const {
        return ConstIndexArray(_level->fvar[channel].valueIndices.data() + _level->faceOffsets[f],
                               _level->faceSizes[f]);
    }
    //@}

    /// \name Sharpness (the tags Far is handed for this level)
    //@{
    /// \brief Sharpness of vertex \p v (0 when it carries no corner tag).
    /// \note Cost linear in the number of tagged vertices of the level.
    /// @param v a vertex of this level
    float GetVertexSharpness(Index v) const;
    /// \brief Number of edges tagged with a sharpness at this level.
    int GetNumSharpEdges() const { return (int)_level->creaseSharpness.size(); }
    /// \brief The two vertices of tagged edge \p i.
    /// @param i 0 <= i < GetNumSharpEdges()
    ConstIndexArray GetSharpEdgeVertices(int i) const {
        return ConstIndexArray(_level->creaseVertexPairs.data() + 2 * i, 2);
    }
    /// \brief The sharpness of tagged edge \p i.
    /// @param i 0 <= i < GetNumSharpEdges()
    float GetSharpEdgeSharpness(int i) const { return _level->creaseSharpness[i]; }
    /// \brief Sharpness of the edge (\p v0, \p v1), 0 when untagged.
    /// \note Cost linear in GetNumSharpEdges().
    /// @param v0, v1 vertices of this level (either order)
    float GetEdgeSharpness(Index v0, Index v1) const;
    //@}

    /// \name Polar configurations
    //@{
    /// \brief Number of polar configurations at this level (those of level 0,
    /// carried; the valence doubles from one level to the next).
    int GetNumPoles() const { return (int)_level->poles.size(); }
    /// \brief Configuration \p i: pole vertex, 1-link, 2-link, fan faces.
    /// @param i 0 <= i < GetNumPoles()
    /// \return a reference into the refiner's level (valid while it lives)
    /// \note Throws far_polar::Error when \p i is out of range.
    PolarConfig const& GetPole(int i) const;
    /// \brief Moment rows of this level's extended space (five per pole).
    int GetNumMoments() const { return _level->GetNumMoments(); }
    //@}

private:
    internal::PolarLevel const* _level;
};

}  // namespace far_polar

#endif  // FAR_POLAR_TOPOLOGY_LEVEL_H
