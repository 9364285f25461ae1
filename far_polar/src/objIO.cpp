//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// OBJ input: each line is parsed here (so that every error names its line),
// and the faces are assembled into an OpenMesh PolyMesh, whose add_face() is
// the manifold check of record; the ControlMesh is read back from it.
//
#include "far_polar/objIO.h"

#include "far_polar/error.h"
#include "meshChecks.h"

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cfloat>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace far_polar {

namespace {

constexpr size_t kMaxLineLength = size_t(1) << 20;  // 1 MiB

using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<>;

void split(std::string const& line, std::vector<std::string>& out) {
    out.clear();
    size_t i = 0, n = line.size();
    while (i < n) {
        while (i < n && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
            ++i;
        if (i >= n)
            break;
        size_t j = i;
        while (j < n && line[j] != ' ' && line[j] != '\t' && line[j] != '\r')
            ++j;
        out.emplace_back(line, i, j - i);
        i = j;
    }
}

bool parseDouble(std::string const& s, double* v) {
    if (s.empty())
        return false;
    char* end = nullptr;
    errno = 0;
    *v = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size();
}

bool parseInt(char const* b, char const* e, long long* v) {
    if (b == e)
        return false;
    char* end = nullptr;
    errno = 0;
    *v = std::strtoll(b, &end, 10);
    return end == e && errno == 0;
}

// Byte sources for the parser: a FILE (buffered, unlocked reads) or memory.
struct FileReader {
    std::FILE* f;
    int get() { return getc_unlocked(f); }
    bool failed() const { return std::ferror(f) != 0; }
};

struct MemoryReader {
    char const* p;
    char const* e;
    int get() { return p < e ? (unsigned char)*p++ : EOF; }
    bool failed() const { return false; }
};

// Reads one line (without the newline) of at most kMaxLineLength bytes.
// Returns false at end of input.
template <class Reader>
bool readLine(Reader& in, std::string& line, std::string const& path, int lineNo) {
    line.clear();
    int c;
    bool any = false;
    while ((c = in.get()) != EOF) {
        any = true;
        if (c == '\n')
            return true;
        if (c == '\0')
            throw Error(path, lineNo, "binary data (NUL byte) in an OBJ file");
        line.push_back((char)c);
        if (line.size() > kMaxLineLength)
            throw Error(path, lineNo, "line longer than 1 MiB");
    }
    if (in.failed())
        throw Error(path, lineNo, "read error: " + std::string(std::strerror(errno)));
    return any;
}

// OpenSubdiv's tag syntax: t NAME nint/nfloat/nstring INTS... FLOATS... STRINGS...
struct Tag {
    std::string name;
    std::vector<long long> ints;
    std::vector<double> floats;
};

Tag parseTag(std::vector<std::string> const& tok, std::string const& path, int lineNo) {
    Tag t;
    if (tok.size() < 3)
        throw Error(path, lineNo, "malformed 't' tag: expected 't NAME i/f/s ...'");
    t.name = tok[1];
    // Three decimal counts "I/F/S", each checked against the tokens present
    // (so that no sum of counts can wrap around).
    size_t counts[3] = {0, 0, 0};
    {
        std::string const& c = tok[2];
        size_t pos = 0;
        for (int k = 0; k < 3; ++k) {
            size_t start = pos;
            while (pos < c.size() && c[pos] >= '0' && c[pos] <= '9' && pos - start < 9)
                counts[k] = counts[k] * 10 + size_t(c[pos++] - '0');
            bool sepOk = k < 2 ? (pos < c.size() && c[pos] == '/') : pos == c.size();
            if (pos == start || !sepOk)
                throw Error(path, lineNo,
                            "malformed 't' tag counts '" + c.substr(0, 32) + "' (expected I/F/S)");
            ++pos;
        }
    }
    size_t ni = counts[0], nf = counts[1], ns = counts[2];
    size_t given = tok.size() - 3;
    if (ni > given || nf > given || ns > given || ni + nf + ns != given)
        throw Error(path, lineNo,
                    "'t " + t.name.substr(0, 32) + "' announces " + std::to_string(ni) + "/" +
                        std::to_string(nf) + "/" + std::to_string(ns) + " arguments but has " +
                        std::to_string(given));
    for (size_t i = 0; i < ni; ++i) {
        long long v;
        std::string const& s = tok[3 + i];
        if (!parseInt(s.data(), s.data() + s.size(), &v) || v < INT_MIN || v > INT_MAX)
            throw Error(path, lineNo,
                        "'t " + t.name.substr(0, 32) + "': bad integer '" + s.substr(0, 32) + "'");
        t.ints.push_back(v);
    }
    for (size_t i = 0; i < nf; ++i) {
        double v;
        std::string const& s = tok[3 + ni + i];
        if (!parseDouble(s, &v) || !std::isfinite(v) || std::fabs(v) > FLT_MAX)
            throw Error(path, lineNo,
                        "'t " + t.name.substr(0, 32) + "': bad number '" + s.substr(0, 32) +
                            "' (finite, within float range)");
        t.floats.push_back(v);
    }
    return t;
}

struct ParsedObj {
    std::vector<double> positions;
    std::vector<int> faceSizes, faceVertices, faceLine;
    std::vector<int> creasePairs, creaseLine;
    std::vector<float> creaseSharp;
    std::vector<int> corners, cornerLine;
    std::vector<float> cornerSharp;
    int boundary = -1;
};

template <class Reader>
void parse(Reader& in, std::string const& path, ParsedObj& obj,
           std::vector<std::string>* warnings) {
    std::string line;
    std::vector<std::string> tok;
    int lineNo = 0;
    while (readLine(in, line, path, lineNo + 1)) {
        ++lineNo;
        size_t hash = line.find('#');
        if (hash != std::string::npos)
            line.resize(hash);
        for (unsigned char ch : line)
            if (ch < 0x20 && ch != '\t' && ch != '\r')
                throw Error(path, lineNo, "binary data (control character) in an OBJ file");
        split(line, tok);
        if (tok.empty())
            continue;
        std::string const& kw = tok[0];
        if (kw == "v") {
            if (tok.size() < 4 || tok.size() > 5)
                throw Error(path, lineNo, "'v' needs 3 coordinates (and an optional w)");
            if (obj.positions.size() / 3 >= size_t(INT_MAX))
                throw Error(path, lineNo, "more than 2^31-1 vertices");
            for (size_t c = 1; c < tok.size(); ++c) {
                double x;
                if (!parseDouble(tok[c], &x))
                    throw Error(path, lineNo, "bad coordinate '" + tok[c].substr(0, 32) + "'");
                if (!std::isfinite(x))
                    throw Error(path, lineNo,
                                "non-finite coordinate '" + tok[c].substr(0, 32) + "'");
                if (c == 4)
                    break;  // w: checked, not used
                if (std::fabs(x) > ControlMesh::kMaxCoordinate)
                    throw Error(path, lineNo,
                                "coordinate '" + tok[c].substr(0, 32) +
                                    "' is too large (|x| > 1e30 is not supported)");
                obj.positions.push_back(x);
            }
        } else if (kw == "f") {
            if (tok.size() < 4)
                throw Error(
                    path, lineNo,
                    "face has " + std::to_string(tok.size() - 1) + " vertices (at least 3 needed)");
            long long nv = (long long)(obj.positions.size() / 3);
            for (size_t i = 1; i < tok.size(); ++i) {
                std::string const& s = tok[i];
                size_t slash = s.find('/');
                char const* b = s.data();
                char const* e = b + (slash == std::string::npos ? s.size() : slash);
                long long idx;
                if (!parseInt(b, e, &idx))
                    throw Error(path, lineNo, "bad face index '" + s.substr(0, 32) + "'");
                if (idx == 0)
                    throw Error(path, lineNo, "face index 0 (OBJ indices start at 1)");
                if (idx < 0)
                    idx = nv + idx + 1;  // relative to the vertices read so far
                if (idx < 1 || idx > nv)
                    throw Error(path, lineNo,
                                "face index " + s.substr(0, 32) + " out of range (" +
                                    std::to_string(nv) + " vertices defined so far)");
                obj.faceVertices.push_back((int)(idx - 1));
            }
            obj.faceSizes.push_back((int)tok.size() - 1);
            obj.faceLine.push_back(lineNo);
        } else if (kw == "t") {
            Tag t = parseTag(tok, path, lineNo);
            if (t.name == "crease") {
                if (t.ints.size() < 2 || t.ints.size() % 2 || t.floats.empty() ||
                    (t.floats.size() != 1 && t.floats.size() != t.ints.size() / 2))
                    throw Error(
                        path, lineNo,
                        "'t crease' needs vertex pairs and one sharpness (or one per pair)");
                for (size_t i = 0; i < t.ints.size(); i += 2) {
                    obj.creasePairs.push_back((int)t.ints[i]);
                    obj.creasePairs.push_back((int)t.ints[i + 1]);
                    obj.creaseSharp.push_back((float)t.floats[t.floats.size() == 1 ? 0 : i / 2]);
                    obj.creaseLine.push_back(lineNo);
                }
            } else if (t.name == "corner") {
                if (t.ints.empty() || t.floats.empty() ||
                    (t.floats.size() != 1 && t.floats.size() != t.ints.size()))
                    throw Error(path, lineNo,
                                "'t corner' needs vertices and one sharpness (or one each)");
                for (size_t i = 0; i < t.ints.size(); ++i) {
                    obj.corners.push_back((int)t.ints[i]);
                    obj.cornerSharp.push_back((float)t.floats[t.floats.size() == 1 ? 0 : i]);
                    obj.cornerLine.push_back(lineNo);
                }
            } else if (t.name == "interpolateboundary") {
                if (t.ints.size() != 1 || t.ints[0] < 0 || t.ints[0] > 2)
                    throw Error(path, lineNo,
                                "'t interpolateboundary' takes one integer: 0, 1 or 2");
                obj.boundary = (int)t.ints[0];
            } else if (warnings) {
                warnings->push_back(path + ":" + std::to_string(lineNo) + ": tag 't " +
                                    t.name.substr(0, 32) + "' is not supported and was ignored");
            }
        } else if (kw == "vt" || kw == "vn" || kw == "vp" || kw == "g" || kw == "o" || kw == "s" ||
                   kw == "usemtl" || kw == "mtllib") {
            // not geometry far_polar refines
        } else if (kw == "l" || kw == "p") {
            if (warnings)
                warnings->push_back(path + ":" + std::to_string(lineNo) + ": '" + kw +
                                    "' (line or point element) is not refined and was ignored");
        } else {
            throw Error(path, lineNo, "unknown OBJ statement '" + kw.substr(0, 32) + "'");
        }
    }
}

// The parsed lines -> a checked ControlMesh (through OpenMesh).
ControlMesh assemble(ParsedObj& obj, std::string const& path, std::vector<std::string>* warnings) {
    int nv = (int)(obj.positions.size() / 3);
    if (nv == 0)
        throw Error(path, 0, "no vertices ('v' lines) in the file");
    if (obj.faceSizes.empty())
        throw Error(path, 0, "no faces ('f' lines) in the file");
    int where = -1;
    std::string problem =
        internal::FindTopologyProblem(nv, obj.faceSizes, obj.faceVertices, &where);
    if (!problem.empty())
        throw Error(path, where >= 0 ? obj.faceLine[where] : 0, problem);
    if (warnings) {
        std::vector<uint8_t> used(nv, 0);
        for (int v : obj.faceVertices)
            used[v] = 1;
        long unused = (long)std::count(used.begin(), used.end(), 0);
        if (unused)
            warnings->push_back(path + ": " + std::to_string(unused) +
                                " vertices are in no face (kept as isolated vertices)");
    }

    // Assemble through OpenMesh: its add_face refuses complex edges/vertices.
    PolyMesh om;
    omerr().disable();
    std::vector<PolyMesh::VertexHandle> vh(nv);
    for (int v = 0; v < nv; ++v)
        vh[v] = om.add_vertex(PolyMesh::Point((float)obj.positions[3 * v],
                                              (float)obj.positions[3 * v + 1],
                                              (float)obj.positions[3 * v + 2]));
    std::vector<PolyMesh::VertexHandle> fv;
    size_t base = 0;
    for (size_t f = 0; f < obj.faceSizes.size(); ++f) {
        fv.clear();
        for (int i = 0; i < obj.faceSizes[f]; ++i)
            fv.push_back(vh[obj.faceVertices[base + i]]);
        base += (size_t)obj.faceSizes[f];
        if (!om.add_face(fv).is_valid()) {
            omerr().enable();
            throw Error(path, obj.faceLine[f], "non-manifold face (OpenMesh rejects it)");
        }
    }
    omerr().enable();

    ControlMesh mesh;
    mesh.name = path;
    mesh.numVertices = (int)om.n_vertices();
    mesh.positions = std::move(obj.positions);  // full double precision, same order
    mesh.faceSizes.reserve(om.n_faces());
    for (auto f : om.faces()) {
        int count = 0;
        for (auto v : om.fv_range(f)) {
            mesh.faceVertices.push_back(v.idx());
            ++count;
        }
        mesh.faceSizes.push_back(count);
    }
    // OpenMesh's face-vertex circulator may start at another corner; that is
    // the same face for Far, but keep the file's first corner for stable output.
    base = 0;
    for (size_t f = 0; f < mesh.faceSizes.size(); ++f) {
        int n = mesh.faceSizes[f];
        int first = obj.faceVertices[base];
        auto b = mesh.faceVertices.begin() + base;
        auto it = std::find(b, b + n, first);
        std::rotate(b, it, b + n);
        base += (size_t)n;
    }
    for (size_t i = 0; i < obj.creaseSharp.size(); ++i) {
        int a = obj.creasePairs[2 * i], b = obj.creasePairs[2 * i + 1];
        if (a < 0 || a >= nv || b < 0 || b >= nv)
            throw Error(path, obj.creaseLine[i], "crease vertex index out of range");
        auto he = om.find_halfedge(vh[a], vh[b]);
        if (!he.is_valid())
            throw Error(path, obj.creaseLine[i],
                        "crease on " + std::to_string(a) + "-" + std::to_string(b) +
                            ", which is not an edge of the mesh");
        if (obj.creaseSharp[i] < 0.0f)
            throw Error(path, obj.creaseLine[i], "negative crease sharpness");
    }
    for (size_t i = 0; i < obj.cornerSharp.size(); ++i) {
        if (obj.corners[i] < 0 || obj.corners[i] >= nv)
            throw Error(path, obj.cornerLine[i], "corner vertex index out of range");
        if (obj.cornerSharp[i] < 0.0f)
            throw Error(path, obj.cornerLine[i], "negative corner sharpness");
    }
    mesh.creaseVertexPairs = std::move(obj.creasePairs);
    mesh.creaseSharpness = std::move(obj.creaseSharp);
    mesh.cornerVertices = std::move(obj.corners);
    mesh.cornerSharpness = std::move(obj.cornerSharp);
    using SdcOpt = OpenSubdiv::Sdc::Options;
    if (obj.boundary == 0)
        mesh.sdcOptions.SetVtxBoundaryInterpolation(SdcOpt::VTX_BOUNDARY_NONE);
    if (obj.boundary == 1)
        mesh.sdcOptions.SetVtxBoundaryInterpolation(SdcOpt::VTX_BOUNDARY_EDGE_AND_CORNER);
    if (obj.boundary == 2)
        mesh.sdcOptions.SetVtxBoundaryInterpolation(SdcOpt::VTX_BOUNDARY_EDGE_ONLY);
    return mesh;
}

}  // namespace

ControlMesh ReadObj(std::string const& path, std::vector<std::string>* warnings) {
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (!file)
        throw Error(path, 0, "cannot open: " + std::string(std::strerror(errno)));
    struct stat st;
    if (fstat(fileno(file), &st) == 0 && S_ISDIR(st.st_mode)) {
        std::fclose(file);
        throw Error(path, 0, "is a directory, not an OBJ file");
    }
    ParsedObj obj;
    try {
        FileReader in{file};
        parse(in, path, obj, warnings);
    } catch (...) {
        std::fclose(file);
        throw;
    }
    std::fclose(file);
    return assemble(obj, path, warnings);
}

ControlMesh ReadObjFromString(std::string const& text, std::string const& name,
                              std::vector<std::string>* warnings) {
    ParsedObj obj;
    MemoryReader in{text.data(), text.data() + text.size()};
    parse(in, name, obj, warnings);
    return assemble(obj, name, warnings);
}

void WriteObj(std::string const& path, std::vector<double> const& positions,
              std::vector<int> const& faceSizes, std::vector<int> const& faceVertices,
              std::vector<double> const* normals, std::string const& header) {
    std::string tmp = path + ".tmp." + std::to_string((long)getpid());
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f)
        throw Error(path, 0, "cannot write: " + std::string(std::strerror(errno)));
    bool ok = true;
    if (!header.empty())
        ok &= std::fprintf(f, "%s", header.c_str()) >= 0;
    size_t nv = positions.size() / 3;
    for (size_t v = 0; v < nv && ok; ++v)
        ok &= std::fprintf(f, "v %.17g %.17g %.17g\n", positions[3 * v], positions[3 * v + 1],
                           positions[3 * v + 2]) > 0;
    if (normals)
        for (size_t v = 0; v < nv && ok; ++v)
            ok &= std::fprintf(f, "vn %.17g %.17g %.17g\n", (*normals)[3 * v],
                               (*normals)[3 * v + 1], (*normals)[3 * v + 2]) > 0;
    size_t base = 0;
    for (size_t i = 0; i < faceSizes.size() && ok; ++i) {
        ok &= std::fputc('f', f) != EOF;
        for (int k = 0; k < faceSizes[i] && ok; ++k) {
            int idx = faceVertices[base + k] + 1;
            ok &=
                (normals ? std::fprintf(f, " %d//%d", idx, idx) : std::fprintf(f, " %d", idx)) > 0;
        }
        ok &= std::fputc('\n', f) != EOF;
        base += (size_t)faceSizes[i];
    }
    ok &= std::fflush(f) == 0;
    ok &= std::fclose(f) == 0;
    if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
        int err = errno;
        std::remove(tmp.c_str());
        throw Error(path, 0, "write failed: " + std::string(std::strerror(err)));
    }
}

}  // namespace far_polar
