//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_OBJ_IO_H
#define FAR_POLAR_OBJ_IO_H

#include "far_polar/controlMesh.h"
#include "far_polar/error.h"

#include <string>
#include <vector>

namespace far_polar {

/// \brief Reads an OBJ file into a ControlMesh.
///
/// Accepts `v x y z [w]`, `f` with any polygon size in the `i`, `i/t`, `i//n`,
/// `i/t/n` forms (negative indices count back from the last vertex), comments,
/// and the tags of OpenSubdiv's regression shapes, read as its shape utilities
/// read them: `t crease 2/1/0 A B S`, `t corner 1/1/0 A S`, `t hole N/0/0 F...`
/// (ControlMesh::holeFaces), `t interpolateboundary 1/0/0 K` (0 none,
/// 1 edge-and-corner, 2 edge-only; default edge-only),
/// `t facevaryinginterpolateboundary 1/0/0 K` (Sdc FVarLinearInterpolation
/// 0..5), `t facevaryingpropagatecorners 1/0/0 K` (checked; no Sdc option),
/// `t creasemethod 0/0/1 normal|chaikin`, `t smoothtriangles 0/0/1
/// catmark|smooth`. Hierarchical edits (`t vertexedit`, `t edgeedit`,
/// `t faceedit`), which Far does not implement, and unknown tags are ignored
/// and listed in \p warnings; so are `vn`, `g`, `o`, `s`, `usemtl`,
/// `mtllib` lines (silently). `vt u [v [w]]` with `f v/vt` or `f v/vt/vn`
/// fills ControlMesh::fvarChannels[0] (u and v; a face with texture
/// coordinates on some corners only is an error, a file whose faces mix faces
/// with and without them keeps none and says so in \p warnings). Non-manifold edges and vertices
/// and faces that repeat a vertex are valid (OpenSubdiv Far refines them).
///
/// @param[in]  path      the file to read
/// @param[out] warnings  if not null, receives one line per ignored construct
///
/// \note Throws far_polar::Error "PATH:LINE: problem" for an unreadable file,
///       a malformed line or tag, an index out of range, a face with fewer than
///       3 vertices, NaN or Inf coordinates, coordinates above
///       ControlMesh::kMaxCoordinate in magnitude, a crease on a pair of
///       vertices that is no edge, vertices in more faces or faces of more
///       vertices than OpenSubdiv's limit (65535), binary data (NUL or control
///       bytes) and lines longer than 1 MiB. `l` and `p` elements and vertices
///       in no face are kept out of / in the mesh as they are and listed in
///       \p warnings.
ControlMesh ReadObj(std::string const& path, std::vector<std::string>* warnings = nullptr);

/// \brief As ReadObj(), from OBJ text held in memory (no file is opened).
///
/// @param[in]  text      the OBJ contents (may hold any bytes; NUL is an error)
/// @param[in]  name      used as the path in messages and as ControlMesh::name
/// @param[out] warnings  as ReadObj()
ControlMesh ReadObjFromString(std::string const& text, std::string const& name = "<string>",
                              std::vector<std::string>* warnings = nullptr);

/// \brief Writes positions (3 doubles per vertex, "%.17g") and faces as OBJ,
/// atomically (a temporary file renamed over \p path).
///
/// @param[in] path         the file to write
/// @param[in] positions    3 doubles per vertex
/// @param[in] faceSizes    vertices per face
/// @param[in] faceVertices sum(faceSizes) vertex indices (0-based)
/// @param[in] normals  optional, 3 per vertex; written as `vn` and referenced
///                     as `f v//n`
/// @param[in] uvs      optional face-varying channel (width >= 2, value
///                     indices parallel to \p faceVertices): its first two
///                     components written as `vt` and referenced as `f v/t`
///                     (or `f v/t/n`)
/// @param[in] header   optional text written verbatim before the data (its own
///                     `#` and newlines included)
/// \note Throws far_polar::Error when the file cannot be written or \p uvs
///       does not match the faces; no partial file is left behind.
void WriteObj(std::string const& path, std::vector<double> const& positions,
              std::vector<int> const& faceSizes, std::vector<int> const& faceVertices,
              std::vector<double> const* normals = nullptr,
              std::string const& header = std::string(), FVarChannel const* uvs = nullptr);

}  // namespace far_polar

#endif  // FAR_POLAR_OBJ_IO_H
