//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_MESH_FILE_H
#define FAR_POLAR_MESH_FILE_H

#include "far_polar/controlMesh.h"

#include <string>
#include <vector>

namespace far_polar {

/// \brief Reads a mesh file into a ControlMesh, choosing the reader by the
/// file's extension (case-insensitive).
///
/// `.obj`, and every extension not listed below, is read by ReadObj()
/// (always; OBJ is the format for non-manifold meshes, OpenSubdiv's tags and
/// UV seams). When far_polar is built with
/// OpenMesh (FAR_POLAR_BUILD_OPENMESH; GetMeshFileExtensions() lists "off"),
/// `.off`, `.ply`, `.stl` and `.om` are read through OpenMesh::IO::read_mesh
/// into a double-precision PolyMesh and converted by FromOpenMesh()
/// (far_polar/openmesh.h): positions, faces, texture coordinates as UV
/// channel 0 (halfedge ones where the reader filled every face corner, as
/// OM's can, else vertex ones: PLY's u/v or s/t, OFF's ST), the persistent
/// properties of OM files (kOpenMeshCreaseProperty, kOpenMeshCornerProperty,
/// kOpenMeshHoleProperty), ControlMesh::DefaultSdcOptions(). OpenMesh 9's
/// OFF, PLY and STL readers read coordinates in single precision (about 7
/// digits, even PLY's `double` properties); OM keeps doubles. STL vertices
/// are merged where their coordinates are equal, as OpenMesh's STL reader
/// does. OpenMesh holds manifold meshes only, so such a file must be manifold.
///
/// @param[in]  path      the file to read
/// @param[out] warnings  if not null, receives ReadObj()'s warnings, or the
///                       lines OpenMesh's reader printed
///
/// \note Throws far_polar::Error naming \p path for an unreadable file, an
///       OpenMesh format in a build without OpenMesh, a file OpenMesh::IO cannot read
///       (malformed, truncated), a file whose faces OpenMesh had to drop or
///       split off (a face with an invalid or repeated vertex index, a
///       non-manifold face: convert it to OBJ), a file without faces, and
///       whatever ReadObj() or ValidateControlMesh() reject.
ControlMesh ReadMeshFile(std::string const& path, std::vector<std::string>* warnings = nullptr);

/// \brief The extensions (lower case, without the dot) ReadMeshFile() reads in
/// this build: "obj", and with OpenMesh "off", "ply", "stl", "om".
std::vector<std::string> GetMeshFileExtensions();

}  // namespace far_polar

#endif  // FAR_POLAR_MESH_FILE_H
