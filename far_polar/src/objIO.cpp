//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// OBJ input: each line is parsed and checked here (so that every error names
// its line). Non-manifold topology is valid input (whatever OpenSubdiv Far
// accepts): it is neither checked here nor assembled through OpenMesh, whose
// add_face() refuses it.
//
#include "far_polar/objIO.h"

#include "far_polar/error.h"
#include "meshChecks.h"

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
    std::vector<std::string> strings;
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
    for (size_t i = 0; i < ns; ++i)
        t.strings.push_back(tok[3 + ni + nf + i]);
    return t;
}

struct ParsedObj {
    std::vector<double> positions;
    std::vector<int> faceSizes, faceVertices, faceLine;
    std::vector<int> facesAt;  // faces per vertex, for OpenSubdiv's valence limit
    std::vector<int> creasePairs, creaseLine;
    std::vector<float> creaseSharp;
    std::vector<int> corners, cornerLine;
    std::vector<float> cornerSharp;
    std::vector<int> holes, holeLine;
    std::vector<double> uvs;     // vt: u, v per texture coordinate
    std::vector<int> uvIndices;  // per face-vertex (faces with vt)
    int facesWithUV = 0;
    OpenSubdiv::Sdc::Options sdc = ControlMesh::DefaultSdcOptions();
};

struct LineContext {
    std::string const& path;
    int lineNo;
    std::vector<std::string>* warnings;
    void warn(std::string const& what) const {
        if (warnings)
            warnings->push_back(path + ":" + std::to_string(lineNo) + ": " + what);
    }
};

void parseVertex(std::vector<std::string> const& tok, LineContext const& at, ParsedObj& obj) {
    if (tok.size() < 4 || tok.size() > 5)
        throw Error(at.path, at.lineNo, "'v' needs 3 coordinates (and an optional w)");
    if (obj.positions.size() / 3 >= size_t(INT_MAX))
        throw Error(at.path, at.lineNo, "more than 2^31-1 vertices");
    for (size_t c = 1; c < tok.size(); ++c) {
        double x;
        if (!parseDouble(tok[c], &x))
            throw Error(at.path, at.lineNo, "bad coordinate '" + tok[c].substr(0, 32) + "'");
        if (!std::isfinite(x))
            throw Error(at.path, at.lineNo, "non-finite coordinate '" + tok[c].substr(0, 32) + "'");
        if (c == 4)
            break;  // w: checked, not used
        if (std::fabs(x) > ControlMesh::kMaxCoordinate)
            throw Error(at.path, at.lineNo,
                        "coordinate '" + tok[c].substr(0, 32) +
                            "' is too large (|x| > 1e30 is not supported)");
        obj.positions.push_back(x);
    }
    obj.facesAt.push_back(0);
}

// `vt u [v [w]]`: u and v (v = 0 when absent) are kept; w is checked only.
void parseTexCoord(std::vector<std::string> const& tok, LineContext const& at, ParsedObj& obj) {
    if (tok.size() < 2 || tok.size() > 4)
        throw Error(at.path, at.lineNo, "'vt' needs 1 to 3 coordinates");
    if (obj.uvs.size() / 2 >= size_t(INT_MAX))
        throw Error(at.path, at.lineNo, "more than 2^31-1 texture coordinates");
    double uv[2] = {0.0, 0.0};
    for (size_t c = 1; c < tok.size(); ++c) {
        double x;
        if (!parseDouble(tok[c], &x))
            throw Error(at.path, at.lineNo,
                        "bad texture coordinate '" + tok[c].substr(0, 32) + "'");
        if (!std::isfinite(x) || std::fabs(x) > ControlMesh::kMaxCoordinate)
            throw Error(at.path, at.lineNo,
                        "texture coordinate '" + tok[c].substr(0, 32) +
                            "' is not finite or above 1e30 in magnitude");
        if (c <= 2)
            uv[c - 1] = x;
    }
    obj.uvs.push_back(uv[0]);
    obj.uvs.push_back(uv[1]);
}

// The `vt` index of one face corner `v/vt[/vn]` (-1 when it has none).
long long texIndex(std::string const& s, LineContext const& at, ParsedObj const& obj) {
    size_t slash = s.find('/');
    if (slash == std::string::npos)
        return -1;
    size_t end = s.find('/', slash + 1);
    if (end == std::string::npos)
        end = s.size();
    if (end == slash + 1)
        return -1;  // v//vn
    long long idx;
    if (!parseInt(s.data() + slash + 1, s.data() + end, &idx))
        throw Error(at.path, at.lineNo,
                    "bad texture coordinate index in '" + s.substr(0, 32) + "'");
    long long nt = (long long)(obj.uvs.size() / 2);
    if (idx < 0)
        idx = nt + idx + 1;
    if (idx < 1 || idx > nt)
        throw Error(at.path, at.lineNo,
                    "texture coordinate index in '" + s.substr(0, 32) + "' out of range (" +
                        std::to_string(nt) + " 'vt' lines so far)");
    return idx - 1;
}

// Either every corner of a face has a `vt` index or none (an error otherwise);
// a file whose faces mix the two keeps no texture coordinates (assemble()).
void parseFaceUVs(std::vector<std::string> const& tok, LineContext const& at, ParsedObj& obj) {
    size_t with = 0;
    size_t first = obj.uvIndices.size();
    for (size_t i = 1; i < tok.size(); ++i) {
        long long t = texIndex(tok[i], at, obj);
        if (t >= 0) {
            ++with;
            obj.uvIndices.push_back((int)t);
        }
    }
    if (with != 0 && with != tok.size() - 1)
        throw Error(at.path, at.lineNo,
                    "face gives texture coordinates for some corners only (" +
                        std::to_string(with) + " of " + std::to_string(tok.size() - 1) + ")");
    if (with == 0)
        obj.uvIndices.resize(first);
    obj.facesWithUV += with > 0;
}

// Sizes, index ranges and OpenSubdiv's valence limit are checked here, line
// by line; everything else about the topology is Far's to judge.
void parseFace(std::vector<std::string> const& tok, LineContext const& at, ParsedObj& obj) {
    std::string problem = internal::FaceSizeProblem((int)std::min<size_t>(tok.size() - 1, INT_MAX));
    if (!problem.empty())
        throw Error(at.path, at.lineNo, problem);
    long long nv = (long long)(obj.positions.size() / 3);
    for (size_t i = 1; i < tok.size(); ++i) {
        std::string const& s = tok[i];
        size_t slash = s.find('/');
        char const* b = s.data();
        char const* e = b + (slash == std::string::npos ? s.size() : slash);
        long long idx;
        if (!parseInt(b, e, &idx))
            throw Error(at.path, at.lineNo, "bad face index '" + s.substr(0, 32) + "'");
        if (idx == 0)
            throw Error(at.path, at.lineNo, "face index 0 (OBJ indices start at 1)");
        if (idx < 0)
            idx = nv + idx + 1;  // relative to the vertices read so far
        if (idx < 1 || idx > nv)
            throw Error(at.path, at.lineNo,
                        "face index " + s.substr(0, 32) + " out of range (" + std::to_string(nv) +
                            " vertices defined so far)");
        problem = internal::CountVertexFace(obj.facesAt, (int)(idx - 1));
        if (!problem.empty())
            throw Error(at.path, at.lineNo, problem);
        obj.faceVertices.push_back((int)(idx - 1));
    }
    parseFaceUVs(tok, at, obj);
    obj.faceSizes.push_back((int)tok.size() - 1);
    obj.faceLine.push_back(at.lineNo);
}

void applyCrease(Tag const& t, LineContext const& at, ParsedObj& obj) {
    if (t.ints.size() < 2 || t.ints.size() % 2 || t.floats.empty() ||
        (t.floats.size() != 1 && t.floats.size() != t.ints.size() / 2))
        throw Error(at.path, at.lineNo,
                    "'t crease' needs vertex pairs and one sharpness (or one per pair)");
    for (size_t i = 0; i < t.ints.size(); i += 2) {
        obj.creasePairs.push_back((int)t.ints[i]);
        obj.creasePairs.push_back((int)t.ints[i + 1]);
        obj.creaseSharp.push_back((float)t.floats[t.floats.size() == 1 ? 0 : i / 2]);
        obj.creaseLine.push_back(at.lineNo);
    }
}

void applyCorner(Tag const& t, LineContext const& at, ParsedObj& obj) {
    if (t.ints.empty() || t.floats.empty() ||
        (t.floats.size() != 1 && t.floats.size() != t.ints.size()))
        throw Error(at.path, at.lineNo,
                    "'t corner' needs vertices and one sharpness (or one each)");
    for (size_t i = 0; i < t.ints.size(); ++i) {
        obj.corners.push_back((int)t.ints[i]);
        obj.cornerSharp.push_back((float)t.floats[t.floats.size() == 1 ? 0 : i]);
        obj.cornerLine.push_back(at.lineNo);
    }
}

/// The one integer of an option tag, within [0, max].
int optionInt(Tag const& t, LineContext const& at, int max) {
    if (t.ints.size() != 1 || t.ints[0] < 0 || t.ints[0] > max)
        throw Error(at.path, at.lineNo,
                    "'t " + t.name + "' takes one integer from 0 to " + std::to_string(max));
    return (int)t.ints[0];
}

/// The one string of an option tag, one of \p a or \p b: 0 for a, 1 for b.
int optionString(Tag const& t, LineContext const& at, char const* a, char const* b) {
    if (t.strings.size() != 1 || (t.strings[0] != a && t.strings[0] != b))
        throw Error(at.path, at.lineNo, "'t " + t.name + "' takes one string: " + a + " or " + b);
    return t.strings[0] == a ? 0 : 1;
}

// The tags of OpenSubdiv's regression shapes, as its shape utilities
// (regression/common/far_utils.h) turn them into Far's tags and Sdc::Options.
void applyTag(Tag const& t, LineContext const& at, ParsedObj& obj) {
    using Opt = OpenSubdiv::Sdc::Options;
    if (t.name == "crease") {
        applyCrease(t, at, obj);
    } else if (t.name == "corner") {
        applyCorner(t, at, obj);
    } else if (t.name == "hole") {
        if (t.ints.empty())
            throw Error(at.path, at.lineNo, "'t hole' needs face indices");
        for (long long f : t.ints) {
            obj.holes.push_back((int)f);
            obj.holeLine.push_back(at.lineNo);
        }
    } else if (t.name == "interpolateboundary") {
        static Opt::VtxBoundaryInterpolation const rule[] = {
            Opt::VTX_BOUNDARY_NONE, Opt::VTX_BOUNDARY_EDGE_AND_CORNER, Opt::VTX_BOUNDARY_EDGE_ONLY};
        obj.sdc.SetVtxBoundaryInterpolation(rule[optionInt(t, at, 2)]);
    } else if (t.name == "facevaryinginterpolateboundary") {
        static Opt::FVarLinearInterpolation const rule[] = {
            Opt::FVAR_LINEAR_NONE,          Opt::FVAR_LINEAR_CORNERS_ONLY,
            Opt::FVAR_LINEAR_CORNERS_PLUS1, Opt::FVAR_LINEAR_CORNERS_PLUS2,
            Opt::FVAR_LINEAR_BOUNDARIES,    Opt::FVAR_LINEAR_ALL};
        obj.sdc.SetFVarLinearInterpolation(rule[optionInt(t, at, 5)]);
    } else if (t.name == "facevaryingpropagatecorners") {
        // Sdc::Options has no such field (OpenSubdiv's shape utilities assert
        // on it; only Hbr had it): checked, then without effect, as in Far.
        optionInt(t, at, 1);
    } else if (t.name == "creasemethod") {
        obj.sdc.SetCreasingMethod(optionString(t, at, "normal", "chaikin") ? Opt::CREASE_CHAIKIN
                                                                           : Opt::CREASE_UNIFORM);
    } else if (t.name == "smoothtriangles") {
        obj.sdc.SetTriangleSubdivision(
            optionString(t, at, "catmark", "smooth") ? Opt::TRI_SUB_SMOOTH : Opt::TRI_SUB_CATMARK);
    } else if (t.name == "vertexedit" || t.name == "edgeedit" || t.name == "faceedit") {
        at.warn("tag 't " + t.name +
                "' is a hierarchical edit, which OpenSubdiv Far does not implement; ignored");
    } else {
        at.warn("tag 't " + t.name.substr(0, 32) + "' is not supported and was ignored");
    }
}

// One OBJ statement.
void parseLine(std::vector<std::string> const& tok, LineContext const& at, ParsedObj& obj) {
    std::string const& kw = tok[0];
    if (kw == "v") {
        parseVertex(tok, at, obj);
    } else if (kw == "f") {
        parseFace(tok, at, obj);
    } else if (kw == "t") {
        applyTag(parseTag(tok, at.path, at.lineNo), at, obj);
    } else if (kw == "vt") {
        parseTexCoord(tok, at, obj);
    } else if (kw == "vn" || kw == "vp" || kw == "g" || kw == "o" || kw == "s" || kw == "usemtl" ||
               kw == "mtllib") {
        // not geometry far_polar refines
    } else if (kw == "l" || kw == "p") {
        at.warn("'" + kw + "' (line or point element) is not refined and was ignored");
    } else {
        throw Error(at.path, at.lineNo, "unknown OBJ statement '" + kw.substr(0, 32) + "'");
    }
}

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
        if (!tok.empty())
            parseLine(tok, LineContext{path, lineNo, warnings}, obj);
    }
}

// Crease pairs must be edges of the mesh (OpenSubdiv's shape utilities refuse
// the shape otherwise).
void checkCreaseEdges(ParsedObj const& obj, std::string const& path) {
    int nv = (int)(obj.positions.size() / 3);
    for (size_t i = 0; i < obj.creaseSharp.size(); ++i) {
        int a = obj.creasePairs[2 * i], b = obj.creasePairs[2 * i + 1];
        if (a < 0 || a >= nv || b < 0 || b >= nv)
            throw Error(path, obj.creaseLine[i], "crease vertex index out of range");
    }
    int i = internal::FindCreaseNotAnEdge(nv, obj.faceSizes, obj.faceVertices, obj.creasePairs);
    if (i >= 0)
        throw Error(path, obj.creaseLine[i],
                    "crease on " + std::to_string(obj.creasePairs[2 * i]) + "-" +
                        std::to_string(obj.creasePairs[2 * i + 1]) +
                        ", which is not an edge of the mesh");
}

void checkTagIndices(ParsedObj const& obj, std::string const& path) {
    checkCreaseEdges(obj, path);
    int nv = (int)(obj.positions.size() / 3);
    for (size_t i = 0; i < obj.cornerSharp.size(); ++i)
        if (obj.corners[i] < 0 || obj.corners[i] >= nv)
            throw Error(path, obj.cornerLine[i], "corner vertex index out of range");
    for (size_t i = 0; i < obj.holes.size(); ++i)
        if (obj.holes[i] < 0 || obj.holes[i] >= (int)obj.faceSizes.size())
            throw Error(path, obj.holeLine[i],
                        "hole face " + std::to_string(obj.holes[i]) + " out of range (" +
                            std::to_string(obj.faceSizes.size()) + " faces)");
}

void warnUnusedVertices(ParsedObj const& obj, std::string const& path,
                        std::vector<std::string>* warnings) {
    if (!warnings)
        return;
    long unused = (long)std::count(obj.facesAt.begin(), obj.facesAt.end(), 0);
    if (unused)
        warnings->push_back(path + ": " + std::to_string(unused) +
                            " vertices are in no face (kept as isolated vertices)");
}

// The parsed lines -> a ControlMesh. Every line was checked as it was read;
// what is left are the counts and the tags' indices.
ControlMesh assemble(ParsedObj& obj, std::string const& path, std::vector<std::string>* warnings) {
    if (obj.positions.empty())
        throw Error(path, 0, "no vertices ('v' lines) in the file");
    if (obj.faceSizes.empty())
        throw Error(path, 0, "no faces ('f' lines) in the file");
    checkTagIndices(obj, path);
    warnUnusedVertices(obj, path, warnings);
    ControlMesh mesh;
    mesh.name = path;
    mesh.numVertices = (int)(obj.positions.size() / 3);
    mesh.positions = std::move(obj.positions);
    mesh.faceSizes = std::move(obj.faceSizes);
    mesh.faceVertices = std::move(obj.faceVertices);
    mesh.creaseVertexPairs = std::move(obj.creasePairs);
    mesh.creaseSharpness = std::move(obj.creaseSharp);
    mesh.cornerVertices = std::move(obj.corners);
    mesh.cornerSharpness = std::move(obj.cornerSharp);
    mesh.holeFaces = std::move(obj.holes);
    mesh.sdcOptions = obj.sdc;
    int withoutUV = (int)mesh.faceSizes.size() - obj.facesWithUV;
    if (obj.facesWithUV > 0 && withoutUV > 0) {
        if (warnings)
            warnings->push_back(path + ": " + std::to_string(obj.facesWithUV) +
                                " faces have texture coordinates and " + std::to_string(withoutUV) +
                                " have none; texture coordinates were dropped");
    } else if (obj.facesWithUV > 0) {
        FVarChannel uv;
        uv.numValues = (int)(obj.uvs.size() / 2);
        uv.width = 2;
        uv.values = std::move(obj.uvs);
        uv.valueIndices = std::move(obj.uvIndices);
        mesh.fvarChannels.push_back(std::move(uv));
    } else if (!obj.uvs.empty() && warnings) {
        warnings->push_back(path + ": 'vt' lines but no face refers to them (no UVs kept)");
    }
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
              std::vector<double> const* normals, std::string const& header,
              FVarChannel const* uvs) {
    if (uvs && (uvs->width < 2 || uvs->valueIndices.size() != faceVertices.size() ||
                uvs->values.size() != (size_t)uvs->width * (size_t)uvs->numValues))
        throw Error(path, 0, "WriteObj: texture coordinates do not match the faces");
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
    if (uvs)
        for (int t = 0; t < uvs->numValues && ok; ++t)
            ok &= std::fprintf(f, "vt %.17g %.17g\n", uvs->values[(size_t)uvs->width * t],
                               uvs->values[(size_t)uvs->width * t + 1]) > 0;
    size_t base = 0;
    for (size_t i = 0; i < faceSizes.size() && ok; ++i) {
        ok &= std::fputc('f', f) != EOF;
        for (int k = 0; k < faceSizes[i] && ok; ++k) {
            int idx = faceVertices[base + k] + 1;
            if (uvs) {
                int t = uvs->valueIndices[base + k] + 1;
                ok &= (normals ? std::fprintf(f, " %d/%d/%d", idx, t, idx)
                               : std::fprintf(f, " %d/%d", idx, t)) > 0;
            } else {
                ok &= (normals ? std::fprintf(f, " %d//%d", idx, idx)
                               : std::fprintf(f, " %d", idx)) > 0;
            }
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
