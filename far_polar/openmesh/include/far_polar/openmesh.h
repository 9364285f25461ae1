//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// The OpenMesh way in (target far_polar::openmesh, built when OpenMesh is
// found): ControlMesh <-> OpenMesh mesh conversions and a C^2PS subdivider
// with the interface of OpenMesh's own uniform subdividers. This is the only
// far_polar header that includes OpenMesh.
//
#ifndef FAR_POLAR_OPENMESH_H
#define FAR_POLAR_OPENMESH_H

#include "far_polar/controlMesh.h"
#include "far_polar/error.h"
#include "far_polar/internal/polarLevel.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/primvarRefiner.h"

#include <opensubdiv/sdc/crease.h>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/SubdividerT.hh>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace far_polar {

/// \brief Name of the OpenMesh edge property (`float`, OpenMesh::EPropHandleT)
/// that holds crease sharpness (Sdc's scale: 0 smooth, 10 infinitely sharp).
constexpr char const* kOpenMeshCreaseProperty = "far_polar:crease_sharpness";
/// \brief Name of the OpenMesh vertex property (`float`, OpenMesh::VPropHandleT)
/// that holds corner sharpness.
constexpr char const* kOpenMeshCornerProperty = "far_polar:corner_sharpness";
/// \brief Name of the OpenMesh face property (`bool`, OpenMesh::FPropHandleT)
/// that marks hole faces (ControlMesh::holeFaces).
constexpr char const* kOpenMeshHoleProperty = "far_polar:hole";

/// \brief How far_polar reads and writes OpenMesh meshes.
///
/// Sharp edges and vertices come from the named properties above (made
/// persistent by ToOpenMesh(), so OpenMesh's OM format keeps them) and from
/// OpenMesh's documented status flags: an edge or vertex whose
/// `status().feature()` is set (when the mesh has edge or vertex status) is
/// infinitely sharp. Where both are present the larger sharpness wins.
/// UVs (face-varying channel 0) come from OpenMesh's 2D texture coordinates.
struct OpenMeshOptions {
    /// \brief Where UVs are read from.
    enum class UVs {
        Auto,               ///< halfedge texcoords when present, else vertex texcoords
        HalfedgeTexCoords,  ///< per face corner: the halfedge pointing to the corner
        VertexTexCoords,    ///< one value per vertex (no seams)
        None                ///< no face-varying channel
    };
    UVs uvs = UVs::Auto;  ///< see UVs
    /// Sdc options of the ControlMesh made by FromOpenMesh() (OpenMesh has
    /// none); default as ReadObj(): edge-only boundary interpolation.
    OpenSubdiv::Sdc::Options sdcOptions = ControlMesh::DefaultSdcOptions();
};

namespace internal {

/// Routes OpenMesh's omerr() and omlog() into strings while alive, instead of
/// std::cerr / std::clog, so that OpenMesh's messages become far_polar's. The
/// streams' buffers are swapped (std::ostream::rdbuf), not their multiplex
/// targets: OpenMesh's mostream::disconnect() does not free its target.
class OpenMeshMessages {
public:
    OpenMeshMessages() {
        ::omerr().flush();
        ::omlog().flush();
        _errBuf = ::omerr().rdbuf(_err.rdbuf());
        _logBuf = ::omlog().rdbuf(_log.rdbuf());
    }
    ~OpenMeshMessages() {
        ::omerr().flush();
        ::omlog().flush();
        ::omerr().rdbuf(_errBuf);
        ::omlog().rdbuf(_logBuf);
    }
    OpenMeshMessages(OpenMeshMessages const&) = delete;
    OpenMeshMessages& operator=(OpenMeshMessages const&) = delete;
    /// The error lines OpenMesh printed so far.
    std::vector<std::string> Errors() {
        ::omerr().flush();
        std::vector<std::string> lines;
        std::istringstream in(_err.str());
        for (std::string line; std::getline(in, line);)
            if (!line.empty())
                lines.push_back(line);
        return lines;
    }

private:
    std::ostringstream _err, _log;
    std::streambuf* _errBuf = nullptr;
    std::streambuf* _logBuf = nullptr;
};

/// Throws when \p mesh has deleted elements (their indices would be gaps).
template <typename MeshT>
void CheckNoDeletedElements(MeshT const& mesh, std::string const& name) {
    bool deleted = false;
    if (mesh.has_vertex_status())
        for (auto v : mesh.all_vertices())
            deleted = deleted || mesh.status(v).deleted();
    if (mesh.has_face_status())
        for (auto f : mesh.all_faces())
            deleted = deleted || mesh.status(f).deleted();
    if (deleted)
        throw Error(name, 0, "OpenMesh mesh has deleted elements: call garbage_collection() first");
}

/// Sharp edges and vertices of \p mesh (properties and feature flags) into \p out.
template <typename MeshT>
void ReadSharpness(MeshT const& mesh, ControlMesh& out) {
    float const kInfinite = OpenSubdiv::Sdc::Crease::SHARPNESS_INFINITE;
    OpenMesh::EPropHandleT<float> crease;
    bool const hasCrease = mesh.get_property_handle(crease, kOpenMeshCreaseProperty);
    for (auto e : mesh.edges()) {
        float s = hasCrease ? mesh.property(crease, e) : 0.0f;
        if (mesh.has_edge_status() && mesh.status(e).feature())
            s = std::max(s, kInfinite);
        if (s > 0.0f) {
            auto h = mesh.halfedge_handle(e, 0);
            out.creaseVertexPairs.push_back(mesh.from_vertex_handle(h).idx());
            out.creaseVertexPairs.push_back(mesh.to_vertex_handle(h).idx());
            out.creaseSharpness.push_back(s);
        }
    }
    OpenMesh::VPropHandleT<float> corner;
    bool const hasCorner = mesh.get_property_handle(corner, kOpenMeshCornerProperty);
    for (auto v : mesh.vertices()) {
        float s = hasCorner ? mesh.property(corner, v) : 0.0f;
        if (mesh.has_vertex_status() && mesh.status(v).feature())
            s = std::max(s, kInfinite);
        if (s > 0.0f) {
            out.cornerVertices.push_back(v.idx());
            out.cornerSharpness.push_back(s);
        }
    }
}

/// Channel 0 from the halfedge texcoords: one value per distinct (vertex, uv).
template <typename MeshT>
FVarChannel HalfedgeUVs(MeshT const& mesh) {
    FVarChannel ch;
    std::vector<std::vector<int>> perVertex(mesh.n_vertices());  // value indices at each vertex
    for (auto f : mesh.faces())
        for (auto h : mesh.fh_range(f)) {
            auto t = mesh.texcoord2D(h);
            double u = t[0], v = t[1];
            std::vector<int>& at = perVertex[mesh.to_vertex_handle(h).idx()];
            int index = -1;
            for (int i : at)
                if (ch.values[2 * i] == u && ch.values[2 * i + 1] == v)
                    index = i;
            if (index < 0) {
                index = ch.numValues++;
                ch.values.insert(ch.values.end(), {u, v});
                at.push_back(index);
            }
            ch.valueIndices.push_back(index);
        }
    return ch;
}

/// Channel 0 from the vertex texcoords: value index = vertex index.
template <typename MeshT>
FVarChannel VertexUVs(MeshT const& mesh) {
    FVarChannel ch;
    ch.numValues = (int)mesh.n_vertices();
    for (auto v : mesh.vertices()) {
        auto t = mesh.texcoord2D(v);
        ch.values.insert(ch.values.end(), {(double)t[0], (double)t[1]});
    }
    for (auto f : mesh.faces())
        for (auto h : mesh.fh_range(f))
            ch.valueIndices.push_back(mesh.to_vertex_handle(h).idx());
    return ch;
}

/// Writes sharpness into the named properties (added, persistent) and, where
/// the mesh has status, the feature flags of infinitely sharp elements.
template <typename MeshT>
void WriteSharpness(std::vector<int> const& creasePairs, std::vector<float> const& creases,
                    std::vector<int> const& cornerVertices, std::vector<float> const& corners,
                    MeshT& mesh, std::string const& name, bool skipMissingEdges = false) {
    float const kInfinite = OpenSubdiv::Sdc::Crease::SHARPNESS_INFINITE;
    if (!creases.empty()) {
        OpenMesh::EPropHandleT<float> crease;
        if (!mesh.get_property_handle(crease, kOpenMeshCreaseProperty))
            mesh.add_property(crease, kOpenMeshCreaseProperty);
        mesh.property(crease).set_persistent(true);
        for (auto e : mesh.edges())
            mesh.property(crease, e) = 0.0f;
        for (size_t i = 0; i < creases.size(); ++i) {
            auto h = mesh.find_halfedge(mesh.vertex_handle(creasePairs[2 * i]),
                                        mesh.vertex_handle(creasePairs[2 * i + 1]));
            if (!h.is_valid() && skipMissingEdges)
                continue;  // an edge of hole faces only, left out of the mesh
            if (!h.is_valid())
                throw Error(name, 0, "crease " + std::to_string(i) + " is no edge of the mesh");
            mesh.property(crease, mesh.edge_handle(h)) = creases[i];
            if (mesh.has_edge_status())
                mesh.status(mesh.edge_handle(h)).set_feature(creases[i] >= kInfinite);
        }
    }
    if (!corners.empty()) {
        OpenMesh::VPropHandleT<float> corner;
        if (!mesh.get_property_handle(corner, kOpenMeshCornerProperty))
            mesh.add_property(corner, kOpenMeshCornerProperty);
        mesh.property(corner).set_persistent(true);
        for (auto v : mesh.vertices())
            mesh.property(corner, v) = 0.0f;
        for (size_t i = 0; i < corners.size(); ++i) {
            auto v = mesh.vertex_handle(cornerVertices[i]);
            mesh.property(corner, v) = corners[i];
            if (mesh.has_vertex_status())
                mesh.status(v).set_feature(corners[i] >= kInfinite);
        }
    }
}

/// The faces as \p mesh stores them: unchanged for a PolyMesh; for a TriMesh
/// (MeshT::IsTriMesh) faces of more than three vertices as fans
/// (c0, ck, ck+1). Lists, per stored corner, the corner of faceVertices it
/// comes from, and per stored face its face.
template <typename MeshT>
void StoredCorners(std::vector<int> const& faceSizes, std::vector<int>& corners,
                   std::vector<int>& faces) {
    corners.clear();
    faces.clear();
    for (int f = 0, first = 0; f < (int)faceSizes.size(); first += faceSizes[f++]) {
        int const size = faceSizes[f];
        if (!MeshT::IsTriMesh || size == 3) {
            for (int k = 0; k < size; ++k)
                corners.push_back(first + k);
            faces.push_back(f);
            continue;
        }
        for (int k = 1; k + 1 < size; ++k) {
            corners.insert(corners.end(), {first, first + k, first + k + 1});
            faces.push_back(f);
        }
    }
}

/// Clears \p mesh's elements (its properties stay) and adds \p positions and
/// the faces (StoredCorners()); throws when OpenMesh refuses a face
/// (non-manifold topology).
template <typename MeshT>
void AssignTopology(std::vector<double> const& positions, std::vector<int> const& faceSizes,
                    std::vector<int> const& faceVertices, MeshT& mesh, std::string const& name) {
    using Scalar = typename MeshT::Point::value_type;
    mesh.clean();
    std::vector<typename MeshT::VertexHandle> vertices(positions.size() / 3);
    for (size_t v = 0; v < vertices.size(); ++v)
        vertices[v] = mesh.add_vertex(typename MeshT::Point(
            Scalar(positions[3 * v]), Scalar(positions[3 * v + 1]), Scalar(positions[3 * v + 2])));
    std::vector<int> corners, faces;
    StoredCorners<MeshT>(faceSizes, corners, faces);
    std::vector<typename MeshT::VertexHandle> face;
    OpenMeshMessages quiet;  // add_face's "complex edge" lines: our error says it
    for (size_t f = 0, c = 0; f < faces.size(); ++f) {
        face.clear();
        for (size_t end = c + (MeshT::IsTriMesh ? 3 : faceSizes[faces[f]]); c < end; ++c)
            face.push_back(vertices[faceVertices[corners[c]]]);
        if (!mesh.add_face(face).is_valid())
            throw Error(name, 0,
                        "face " + std::to_string(faces[f]) +
                            " cannot be added to an OpenMesh mesh (a non-manifold edge or "
                            "vertex, or a repeated vertex): OpenMesh holds manifold meshes only");
    }
}

/// Writes face-varying values (2 or more components; \p valueIndices parallel
/// to the faceVertices of \p faceSizes) as halfedge texcoords, and as vertex
/// texcoords too when the mesh has them.
template <typename MeshT>
void WriteUVs(std::vector<double> const& values, int width, std::vector<int> const& faceSizes,
              std::vector<int> const& valueIndices, MeshT& mesh) {
    using T = typename MeshT::TexCoord2D;
    using Scalar = typename T::value_type;
    if (!mesh.has_halfedge_texcoords2D())
        mesh.request_halfedge_texcoords2D();
    std::vector<int> corners, faces;
    StoredCorners<MeshT>(faceSizes, corners, faces);
    size_t c = 0;
    for (auto f : mesh.faces())
        for (auto h : mesh.fh_range(f)) {
            int i = valueIndices[corners[c++]];
            T const t = T(Scalar(values[width * i]), Scalar(values[width * i + 1]));
            mesh.set_texcoord2D(h, t);
            if (mesh.has_vertex_texcoords2D())
                mesh.set_texcoord2D(mesh.to_vertex_handle(h), t);
        }
}

/// True when every vertex has one value of \p ch (no seam): vertex texcoords hold it.
inline bool IsPerVertex(FVarChannel const& ch, std::vector<int> const& faceVertices,
                        int numVertices) {
    std::vector<int> valueAt(numVertices, -1);
    for (size_t c = 0; c < faceVertices.size(); ++c) {
        int& at = valueAt[faceVertices[c]];
        if (at >= 0 && at != ch.valueIndices[c])
            return false;
        at = ch.valueIndices[c];
    }
    return true;
}

}  // namespace internal

/// \brief Converts an OpenMesh mesh (PolyMesh or TriMesh, any traits) into a
/// ControlMesh.
///
/// Vertex i of the ControlMesh is the vertex of index i; faces in OpenMesh's
/// order, each from its halfedge (OpenMesh::PolyConnectivity::halfedge_handle(f)),
/// counter-clockwise: a mesh built by ToOpenMesh() converts back to the same
/// faces in the same corner order. Sharpness and UVs as OpenMeshOptions says;
/// holes from the face property kOpenMeshHoleProperty.
///
/// @param[in] mesh     the mesh (without deleted elements)
/// @param[in] name     ControlMesh::name, used in messages
/// @param[in] options  UV source and Sdc options
///
/// \note Throws far_polar::Error naming \p name when the mesh has deleted
///       elements. The result is not validated (ValidateControlMesh()).
template <typename MeshT>
ControlMesh FromOpenMesh(MeshT const& mesh, std::string const& name = "<OpenMesh>",
                         OpenMeshOptions const& options = OpenMeshOptions()) {
    internal::CheckNoDeletedElements(mesh, name);
    ControlMesh out;
    out.name = name;
    out.sdcOptions = options.sdcOptions;
    out.numVertices = (int)mesh.n_vertices();
    out.positions.reserve(3 * mesh.n_vertices());
    for (auto v : mesh.vertices()) {
        auto const& p = mesh.point(v);
        out.positions.insert(out.positions.end(), {(double)p[0], (double)p[1], (double)p[2]});
    }
    OpenMesh::FPropHandleT<bool> hole;
    bool const hasHoles = mesh.get_property_handle(hole, kOpenMeshHoleProperty);
    for (auto f : mesh.faces()) {
        int size = 0;
        for (auto h : mesh.fh_range(f)) {
            out.faceVertices.push_back(mesh.to_vertex_handle(h).idx());
            ++size;
        }
        out.faceSizes.push_back(size);
        if (hasHoles && mesh.property(hole, f))
            out.holeFaces.push_back(f.idx());
    }
    internal::ReadSharpness(mesh, out);
    using UVs = OpenMeshOptions::UVs;
    bool const halfedge = options.uvs == UVs::HalfedgeTexCoords ||
                          (options.uvs == UVs::Auto && mesh.has_halfedge_texcoords2D());
    bool const vertex = !halfedge && (options.uvs == UVs::VertexTexCoords ||
                                      (options.uvs == UVs::Auto && mesh.has_vertex_texcoords2D()));
    if ((halfedge && !mesh.has_halfedge_texcoords2D()) ||
        (vertex && !mesh.has_vertex_texcoords2D()))
        throw Error(name, 0, "OpenMesh mesh has no texture coordinates of the kind asked for");
    if (halfedge)
        out.fvarChannels.push_back(internal::HalfedgeUVs(mesh));
    else if (vertex)
        out.fvarChannels.push_back(internal::VertexUVs(mesh));
    return out;
}

/// \brief Replaces \p mesh's elements by \p control's vertices and faces.
///
/// Positions, faces (in order, corner order kept), crease and corner
/// sharpness (the properties kOpenMeshCreaseProperty and
/// kOpenMeshCornerProperty, persistent, plus the feature flags of infinitely
/// sharp elements where the mesh has edge or vertex status), hole faces (the
/// property kOpenMeshHoleProperty) and face-varying channel 0 (width >= 2) as
/// halfedge texcoords (requested when missing), and as vertex texcoords when
/// the mesh has them and the channel has one value per vertex. Properties the
/// mesh already has stay. A TriMesh splits faces of more than three vertices
/// into fans, as OpenMesh's TriConnectivity::add_face does.
///
/// @param[in]  control the mesh to convert (validated first)
/// @param[out] mesh    its elements replaced by \p control's
///
/// \note Throws far_polar::Error for whatever ValidateControlMesh() rejects,
///       and naming ControlMesh::name when OpenMesh refuses a face: OpenMesh's
///       halfedge structure holds only manifold meshes (no edge in more than
///       two faces, no vertex whose faces form several fans, no face repeating
///       a vertex), which far_polar and Far refine; keep such meshes in a
///       ControlMesh (ReadObj()).
template <typename MeshT>
void ToOpenMesh(ControlMesh const& control, MeshT& mesh) {
    ValidateControlMesh(control);
    internal::AssignTopology(control.positions, control.faceSizes, control.faceVertices, mesh,
                             control.name);
    internal::WriteSharpness(control.creaseVertexPairs, control.creaseSharpness,
                             control.cornerVertices, control.cornerSharpness, mesh, control.name);
    if (!control.holeFaces.empty()) {
        OpenMesh::FPropHandleT<bool> hole;
        if (!mesh.get_property_handle(hole, kOpenMeshHoleProperty))
            mesh.add_property(hole, kOpenMeshHoleProperty);
        mesh.property(hole).set_persistent(true);
        for (auto f : mesh.faces())
            mesh.property(hole, f) = false;
        std::vector<uint8_t> isHole(control.GetNumFaces(), 0);
        for (int f : control.holeFaces)
            isHole[f] = 1;
        std::vector<int> corners, faces;
        internal::StoredCorners<MeshT>(control.faceSizes, corners, faces);
        for (auto f : mesh.faces())
            mesh.property(hole, f) = isHole[faces[f.idx()]] != 0;
    }
    if (!control.fvarChannels.empty() && control.fvarChannels[0].width >= 2) {
        FVarChannel const& ch = control.fvarChannels[0];
        if (!mesh.has_vertex_texcoords2D() &&
            internal::IsPerVertex(ch, control.faceVertices, control.numVertices))
            mesh.request_vertex_texcoords2D();
        else if (mesh.has_vertex_texcoords2D() &&
                 !internal::IsPerVertex(ch, control.faceVertices, control.numVertices))
            mesh.release_vertex_texcoords2D();
        internal::WriteUVs(ch.values, ch.width, control.faceSizes, ch.valueIndices, mesh);
    }
}

/// \brief C^2 polar subdivision of an OpenMesh mesh, with the interface of
/// OpenMesh's own uniform subdividers (it is an
/// OpenMesh::Subdivider::Uniform::SubdividerT, as CatmullClarkT is).
///
///     PolarSubdividerT<MyMesh> subdivide;
///     subdivide.attach(mesh);
///     subdivide(3);       // three C^2PS steps: poles by C^2PS, the rest by Far's Catmull-Clark
///     subdivide.detach();
///
/// or `PolarSubdividerT<MyMesh>()(mesh, 3)`. Each call converts the mesh
/// (FromOpenMesh()), refines it by PolarRefiner::RefineUniform(n) and
/// RefinePositions() in double, and replaces the mesh's elements by level n:
/// its vertices in far_polar's level order, its visible faces (pole triangles
/// included, hole faces left out), crease and corner sharpness carried to
/// level n where the mesh has the properties, and UVs (RefineFaceVarying())
/// as halfedge texcoords (and vertex texcoords where the mesh has them) when
/// the mesh had UVs. Other properties stay, with default values on the new
/// elements. n steps at once are n C^2PS steps, not n calls of one step
/// (calls in a row refine the refined mesh again, a different surface at the
/// poles: a pole's valence doubles at every step).
///
/// \note Throws far_polar::Error for meshes far_polar rejects (see
///       PolarRefiner) and memory limits (PolarRefinerOptions::maxBytes).
///       `operator()(n, false)` (topology only) returns false and leaves the
///       mesh as it is: C^2PS places every vertex.
template <typename MeshT, typename RealType = double>
class PolarSubdividerT : public OpenMesh::Subdivider::Uniform::SubdividerT<MeshT, RealType> {
public:
    /// \brief OpenMesh's uniform subdivider base.
    using parent_t = OpenMesh::Subdivider::Uniform::SubdividerT<MeshT, RealType>;
    /// \brief The mesh type.
    using mesh_t = MeshT;

    /// \brief A subdivider to attach() to a mesh.
    /// @param refiner the PolarRefiner options of every call
    /// @param conversion how the mesh is read (FromOpenMesh())
    explicit PolarSubdividerT(PolarRefinerOptions refiner = PolarRefinerOptions(),
                              OpenMeshOptions conversion = OpenMeshOptions())
        : _refiner(refiner), _conversion(conversion) {}
    /// \brief A subdivider attached to \p mesh.
    /// @param mesh the mesh to attach (it must outlive the subdivider or be detached)
    /// @param refiner the PolarRefiner options of every call
    /// @param conversion how the mesh is read (FromOpenMesh())
    explicit PolarSubdividerT(MeshT& mesh, PolarRefinerOptions refiner = PolarRefinerOptions(),
                              OpenMeshOptions conversion = OpenMeshOptions())
        : _refiner(refiner), _conversion(conversion) {
        this->attach(mesh);
    }
    ~PolarSubdividerT() override { this->detach(); }

    /// \brief "C2PS (far_polar)".
    char const* name() const override { return "C2PS (far_polar)"; }

    /// \brief Poles of the last subdivided mesh (accepted configurations).
    int GetNumPoles() const { return _numPoles; }

protected:
    /// \brief Nothing to prepare: every call converts the mesh anew.
    bool prepare(MeshT&) override { return true; }
    /// \brief Nothing to clean up: no property is added.
    bool cleanup(MeshT&) override { return true; }
    /// \brief Replaces \p mesh by its level \p n (see the class comment).
    /// @param[in,out] mesh the attached mesh
    /// @param n the number of C^2PS steps
    /// @param updatePoints false: topology only, refused (C^2PS places every vertex)
    /// \return false when \p updatePoints is false (the mesh left as it is)
    bool subdivide(MeshT& mesh, size_t n, bool const updatePoints = true) override {
        if (!updatePoints)
            return false;
        ControlMesh control = FromOpenMesh(mesh, "<OpenMesh>", _conversion);
        PolarRefiner refiner(control, _refiner);
        _numPoles = refiner.GetNumPoles();
        if (n == 0)
            return true;
        refiner.RefineUniform((int)n);
        assignLevel(refiner, (int)n, mesh);
        return true;
    }

private:
    void assignLevel(PolarRefiner const& refiner, int n, MeshT& mesh) const {
        ControlMesh const& control = refiner.GetControlMesh();
        internal::PolarLevel const& level = refiner.GetLevelData(n);
        std::vector<int> sizes, vertices;
        GetVisibleFaces(level, sizes, vertices);
        internal::AssignTopology(RefinePositions(refiner, control.positions, n), sizes, vertices,
                                 mesh, control.name);
        OpenMesh::EPropHandleT<float> crease;
        OpenMesh::VPropHandleT<float> corner;
        bool const creases =
            mesh.get_property_handle(crease, kOpenMeshCreaseProperty) || mesh.has_edge_status();
        bool const corners =
            mesh.get_property_handle(corner, kOpenMeshCornerProperty) || mesh.has_vertex_status();
        internal::WriteSharpness(
            level.creaseVertexPairs, creases ? level.creaseSharpness : std::vector<float>(),
            level.cornerVertices, corners ? level.cornerSharpness : std::vector<float>(), mesh,
            control.name, true);
        if (!control.fvarChannels.empty()) {
            std::vector<int> valueIndices;
            GetVisibleFaceValues(level, 0, valueIndices);
            internal::WriteUVs(RefineFaceVarying(refiner, 0, n), control.fvarChannels[0].width,
                               sizes, valueIndices, mesh);
        }
    }

    PolarRefinerOptions _refiner;
    OpenMeshOptions _conversion;
    int _numPoles = 0;
};

}  // namespace far_polar

#endif  // FAR_POLAR_OPENMESH_H
