//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// ReadMeshFile(): OBJ through our reader, OFF/PLY/STL/OM through OpenMesh::IO
// when the library is built with OpenMesh (FAR_POLAR_HAVE_OPENMESH).
//
#include "far_polar/meshFile.h"

#include "far_polar/error.h"
#include "far_polar/objIO.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>

#if FAR_POLAR_HAVE_OPENMESH
#include "far_polar/openmesh.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#endif

namespace far_polar {
namespace {

std::string LowerExtension(std::string const& path) {
    size_t slash = path.find_last_of('/'), dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
        return std::string();
    std::string ext = path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return (char)std::tolower(c); });
    return ext;
}

bool IsOpenMeshFormat(std::string const& ext) {
    return ext == "off" || ext == "ply" || ext == "stl" || ext == "om";
}

#if FAR_POLAR_HAVE_OPENMESH

// Texture coordinates that start as NaN: OpenMesh's readers do not say in
// IO::Options whether an OM file had them, so the values say it (a reader
// that fills them leaves no NaN).
struct UnsetVec2d : OpenMesh::Vec2d {
    UnsetVec2d() : OpenMesh::Vec2d(NAN, NAN) {}
    using OpenMesh::Vec2d::Vec2d;
    UnsetVec2d(OpenMesh::Vec2d const& v) : OpenMesh::Vec2d(v) {}
};

struct ReadTraits : OpenMesh::DefaultTraits {
    using Point = OpenMesh::Vec3d;
    using Normal = OpenMesh::Vec3d;
    using TexCoord2D = UnsetVec2d;
    VertexAttributes(OpenMesh::Attributes::Status);
    EdgeAttributes(OpenMesh::Attributes::Status);
    FaceAttributes(OpenMesh::Attributes::Status);
};
using ReadMesh = OpenMesh::PolyMesh_ArrayKernelT<ReadTraits>;

/// Faces the importer split off (non-manifold: it duplicates their vertices).
int CountSplitFaces(ReadMesh const& mesh) {
    int n = 0;
    for (auto f : mesh.faces())
        n += mesh.status(f).fixed_nonmanifold() ? 1 : 0;
    return n;
}

/// 0: no element has texture coordinates, 1: all, -1: some.
template <typename Range, typename Get>
int TexCoordsSet(Range range, Get get) {
    int set = 0, unset = 0;
    for (auto h : range)
        (std::isnan(get(h)[0]) ? unset : set)++;
    return set == 0 ? 0 : unset == 0 ? 1 : -1;
}

/// Halfedge texcoords where the reader filled all of them, else vertex ones.
OpenMeshOptions::UVs UVSource(ReadMesh const& mesh, std::string const& path,
                              std::vector<std::string>* warnings) {
    std::vector<ReadMesh::HalfedgeHandle> corners;
    for (auto f : mesh.faces())
        for (auto h : mesh.fh_range(f))
            corners.push_back(h);
    int const halfedge =
        TexCoordsSet(corners, [&](ReadMesh::HalfedgeHandle h) { return mesh.texcoord2D(h); });
    int const vertex =
        TexCoordsSet(mesh.vertices(), [&](ReadMesh::VertexHandle v) { return mesh.texcoord2D(v); });
    if (halfedge == 1)
        return OpenMeshOptions::UVs::HalfedgeTexCoords;
    if (vertex == 1)
        return OpenMeshOptions::UVs::VertexTexCoords;
    if ((halfedge < 0 || vertex < 0) && warnings)
        warnings->push_back(path + ": texture coordinates on some elements only: none kept");
    return OpenMeshOptions::UVs::None;
}

ControlMesh ReadThroughOpenMesh(std::string const& path, std::vector<std::string>* warnings) {
    ReadMesh mesh;
    mesh.request_vertex_texcoords2D();
    mesh.request_halfedge_texcoords2D();
    OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexTexCoord;
    opt += OpenMesh::IO::Options::FaceTexCoord;
    std::vector<std::string> messages;
    bool ok;
    {
        internal::OpenMeshMessages capture;
        ok = OpenMesh::IO::read_mesh(mesh, path, opt);
        messages = capture.Errors();
    }
    std::string said = messages.empty() ? std::string() : " (OpenMesh: " + messages[0] + ")";
    if (!ok)
        throw Error(path, 0,
                    "OpenMesh::IO cannot read it as a ." + LowerExtension(path) +
                        " file (malformed or truncated)" + said);
    for (std::string const& m : messages)
        if (m.find("invalid vertex index") != std::string::npos ||
            m.find("equal vertices") != std::string::npos)
            throw Error(path, 0, "OpenMesh's reader dropped a face (" + m + ")");
    if (int split = CountSplitFaces(mesh))
        throw Error(path, 0,
                    std::to_string(split) +
                        " non-manifold faces, which OpenMesh cannot hold (its reader splits them "
                        "off): convert the file to OBJ, which far_polar reads as it is");
    if (mesh.n_faces() == 0)
        throw Error(path, 0, "no faces");
    if (warnings)
        warnings->insert(warnings->end(), messages.begin(), messages.end());
    OpenMeshOptions conversion;
    conversion.uvs = UVSource(mesh, path, warnings);
    ControlMesh out = FromOpenMesh(mesh, path, conversion);
    ValidateControlMesh(out);
    return out;
}

#endif  // FAR_POLAR_HAVE_OPENMESH

}  // namespace

std::vector<std::string> GetMeshFileExtensions() {
#if FAR_POLAR_HAVE_OPENMESH
    return {"obj", "off", "ply", "stl", "om"};
#else
    return {"obj"};
#endif
}

ControlMesh ReadMeshFile(std::string const& path, std::vector<std::string>* warnings) {
    std::string const ext = LowerExtension(path);
    // Any other extension is OBJ text, as polar_refine has always read it.
    if (!IsOpenMeshFormat(ext))
        return ReadObj(path, warnings);
#if FAR_POLAR_HAVE_OPENMESH
    if (!std::ifstream(path))
        throw Error(path, 0, "cannot open file");
    return ReadThroughOpenMesh(path, warnings);
#else
    throw Error(path, 0,
                "reading ." + ext +
                    " files needs far_polar built with OpenMesh (FAR_POLAR_BUILD_OPENMESH); "
                    "this build reads .obj only");
#endif
}

}  // namespace far_polar
