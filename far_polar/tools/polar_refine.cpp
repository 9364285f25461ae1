//
// polar_refine -- refine an OBJ with C^2 polar subdivision (or plain Far
// Catmull-Clark), write the level-L mesh and report the poles.
//
// Usage: polar_refine IN.obj --level L [--scheme c2ps|catmark]
//            [--no-uniform-first-step] [--fvar-interpolation MODE]
//            [--out OUT.obj [--limit-positions]] [--report] [--max-memory MIB]
//            [--stencils OUT.fps [--per-level | --flatten] [--limit]
//             [--precision float|double]]
//
// Texture coordinates (OBJ vt, face-varying channel 0) are refined with the
// mesh and written by --out; stencil files carry every channel's tables.
// Stencil files are described in docs/stencil-format.md.
//
#include "far_polar/error.h"
#include "far_polar/objIO.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarPatchMap.h"
#include "far_polar/polarPatchTableFactory.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/primvarRefiner.h"
#include "far_polar/stencilIO.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace far_polar;

namespace {

[[noreturn]] void fail(std::string const& msg) {
    std::fprintf(stderr, "polar_refine: %s\n", msg.c_str());
    std::exit(2);
}

void usage(FILE* to) {
    std::fprintf(
        to,
        "usage: polar_refine IN.obj --level L [--scheme c2ps|catmark]\n"
        "                    [--no-uniform-first-step] [--fvar-interpolation MODE]\n"
        "                    [--out OUT.obj [--limit-positions\n"
        "                    [--limit-from patches|stencils]] [--tessellate N]]\n"
        "                    [--report] [--max-memory MIB] [--prepare-poles]\n"
        "                    [--stencils OUT.fps [--per-level | --flatten] [--limit]\n"
        "                     [--precision float|double]]\n"
        "  --level L                 refinement level, 0..%d\n"
        "  --scheme c2ps|catmark     C^2 polar subdivision at poles (default) or plain\n"
        "                            OpenSubdiv Catmull-Clark everywhere\n"
        "  --no-uniform-first-step   use rule (3) for the 2-link in the first step too\n"
        "                            (default: uniform bi-3 there, as in section 6)\n"
        "  --fvar-interpolation none|corners-only|corners-plus1|corners-plus2|boundaries|all\n"
        "                            face-varying (texture coordinate) interpolation, as\n"
        "                            OpenSubdiv's Sdc FVarLinearInterpolation; overrides the\n"
        "                            file's t facevaryinginterpolateboundary (default: the\n"
        "                            file's, else all, OpenSubdiv's default)\n"
        "  --out OUT.obj             write the level-L mesh (positions in double, %%.17g), with\n"
        "                            the level-L texture coordinates (vt, f v/vt) when the\n"
        "                            input has them\n"
        "  --report                  print a JSON report of poles and rejected candidates\n"
        "  --max-memory MIB          refuse refinements estimated above MIB (default 2048)\n"
        "  --prepare-poles           make pole-like spots polar first by local, exact edits\n"
        "                            (poke n-gon caps, split quad poles, a new link where a\n"
        "                            fan's 1-link is irregular, creased or shared); inputs stay\n"
        "                            the control points; --out at level 0 writes that cage\n"
        "  --limit-positions         with --out: move the level-L vertices to the limit\n"
        "                            surface and write their normals as vn\n"
        "  --limit-from patches|stencils  with --limit-positions: evaluate the limit through\n"
        "                            the patch table at each vertex's ptex location, or (default)\n"
        "                            through the limit stencils\n"
        "  --tessellate N            with --out: write the limit surface sampled on an N x N grid\n"
        "                            of every ptex face, welded, with vn normals (no --level\n"
        "                            needed; no texture coordinates)\n"
        "  --stencils OUT.fps        write stencil tables (docs/stencil-format.md): by\n"
        "                            default the composed table, level L from the control\n"
        "                            points (after the Fourier table of the pole moments),\n"
        "                            and the same chain for every face-varying channel\n"
        "  --per-level               with --stencils: the factorized tables, one per level\n"
        "  --flatten                 with --stencils: one table, control -> level L\n"
        "  --limit                   with --stencils: add limit stencils (position, du, dv)\n"
        "                            of the level-L vertices\n"
        "  --precision float|double  with --stencils: weight precision (default float)\n",
        PolarRefiner::kMaxLevel);
}

long parseLong(char const* s, char const* what) {
    char* end = nullptr;
    errno = 0;
    long v = std::strtol(s, &end, 10);
    if (!*s || *end || errno)
        fail(std::string("invalid ") + what + " '" + s + "'");
    return v;
}

std::string jsonString(std::string const& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if ((unsigned char)c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

std::string num(double x) {
    if (!std::isfinite(x))
        return "null";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}

std::string vec(std::array<double, 3> const& v) {
    return "[" + num(v[0]) + "," + num(v[1]) + "," + num(v[2]) + "]";
}

using FVarInterpolation = OpenSubdiv::Sdc::Options::FVarLinearInterpolation;

/// --fvar-interpolation's names, in Sdc's order (FVAR_LINEAR_NONE .. FVAR_LINEAR_ALL).
char const* const kFVarNames[] = {"none",          "corners-only", "corners-plus1",
                                  "corners-plus2", "boundaries",   "all"};

std::string fvarName(FVarInterpolation mode) {
    return (unsigned)mode < 6 ? kFVarNames[(unsigned)mode] : std::to_string((int)mode);
}

/// Everything the command line asks for.
struct ToolOptions {
    std::string in, out, stencils;
    long level = -1;
    bool levelGiven = false;
    bool report = false;
    bool limitPositions = false, perLevel = false, flatten = false, limitStencils = false;
    bool doublePrecision = false, precisionGiven = false;
    long maxMiB = 2048;
    long tessellate = 0;                 ///< --tessellate N (patches)
    std::string limitFrom = "stencils";  ///< --limit-from patches|stencils
    int fvarInterpolation = -1;          ///< --fvar-interpolation (Sdc's value), -1: the file's
    PolarRefiner::Options refiner;
};

/// Reads argv[i] (and its value, advancing i); returns false for --help.
bool parseArgument(int argc, char** argv, int& i, ToolOptions& o) {
    std::string a = argv[i];
    auto value = [&](char const* flag) -> char const* {
        if (i + 1 >= argc)
            fail(std::string(flag) + " needs a value");
        return argv[++i];
    };
    if (a == "--help" || a == "-h") {
        return false;
    } else if (a == "--level") {
        o.level = parseLong(value("--level"), "level");
        o.levelGiven = true;
    } else if (a == "--scheme") {
        std::string s = value("--scheme");
        if (s == "c2ps")
            o.refiner.scheme = PolarRefiner::Scheme::C2PS;
        else if (s == "catmark")
            o.refiner.scheme = PolarRefiner::Scheme::Catmark;
        else
            fail("unknown scheme '" + s + "' (c2ps or catmark)");
    } else if (a == "--no-uniform-first-step") {
        o.refiner.uniformFirstStep = false;
    } else if (a == "--fvar-interpolation") {
        std::string m = value("--fvar-interpolation");
        o.fvarInterpolation = -1;
        for (int k = 0; k < 6; ++k)
            if (m == kFVarNames[k])
                o.fvarInterpolation = k;
        if (o.fvarInterpolation < 0)
            fail("unknown --fvar-interpolation '" + m +
                 "' (none, corners-only, corners-plus1, corners-plus2, boundaries or all)");
    } else if (a == "--out") {
        o.out = value("--out");
    } else if (a == "--limit-positions") {
        o.limitPositions = true;
    } else if (a == "--stencils") {
        o.stencils = value("--stencils");
    } else if (a == "--per-level") {
        o.perLevel = true;
    } else if (a == "--flatten") {
        o.flatten = true;
    } else if (a == "--limit") {
        o.limitStencils = true;
    } else if (a == "--precision") {
        std::string p = value("--precision");
        if (p == "float")
            o.doublePrecision = false;
        else if (p == "double")
            o.doublePrecision = true;
        else
            fail("unknown precision '" + p + "' (float or double)");
        o.precisionGiven = true;
    } else if (a == "--tessellate") {
        o.tessellate = parseLong(value("--tessellate"), "tessellation rate");
        if (o.tessellate < 1 || o.tessellate > 1024)
            fail("--tessellate must be in 1..1024");
    } else if (a == "--limit-from") {
        o.limitFrom = value("--limit-from");
        if (o.limitFrom != "patches" && o.limitFrom != "stencils")
            fail("unknown --limit-from '" + o.limitFrom + "' (patches or stencils)");
    } else if (a == "--report") {
        o.report = true;
    } else if (a == "--prepare-poles") {
        o.refiner.preparePoles = true;
    } else if (a == "--max-memory") {
        o.maxMiB = parseLong(value("--max-memory"), "memory limit");
        if (o.maxMiB <= 0)
            fail("--max-memory must be positive");
    } else if (!a.empty() && a[0] == '-') {
        fail("unknown option '" + a + "' (see --help)");
    } else if (o.in.empty()) {
        o.in = a;
    } else {
        fail("more than one input file ('" + o.in + "', '" + a + "')");
    }
    return true;
}

/// The combinations the flags allow; fails (exit 2) on any other.
void checkOptions(ToolOptions& o) {
    if (o.tessellate && !o.levelGiven)
        o.level = 0, o.levelGiven = true;
    if (o.tessellate && o.out.empty())
        fail("--tessellate needs --out OUT.obj");
    if (o.tessellate && o.limitPositions)
        fail("--tessellate and --limit-positions exclude each other");
    if (o.limitFrom == "patches" && !o.limitPositions)
        fail("--limit-from needs --limit-positions");
    if (!o.levelGiven)
        fail("--level L is required");
    if (o.level < 0)
        fail("level must be >= 0");
    if (o.level > PolarRefiner::kMaxLevel)
        fail("level " + std::to_string(o.level) + " is above the maximum " +
             std::to_string(PolarRefiner::kMaxLevel));
    // MiB -> bytes without overflow (a huge limit means no limit).
    o.refiner.maxBytes = o.maxMiB > (INT64_MAX >> 20) ? INT64_MAX : int64_t(o.maxMiB) << 20;
    if (o.limitPositions && o.out.empty())
        fail("--limit-positions needs --out OUT.obj");
    if (o.stencils.empty() && (o.perLevel || o.flatten || o.limitStencils || o.precisionGiven))
        fail("--per-level, --flatten, --limit and --precision need --stencils OUT.fps");
    if (o.perLevel && o.flatten)
        fail("--per-level and --flatten exclude each other");
    if (!o.stencils.empty() && o.stencils == o.out)
        fail("--stencils and --out name the same file");
}

/// What --out writes: positions, normals (limit positions, tessellation),
/// faces, and the level-L texture coordinates (channel 0) when the input had them.
struct OutMesh {
    std::vector<double> pos, normals;
    std::vector<int> faceSizes, faceVertices;
    bool hasUVs = false;
    FVarChannel uvs;  ///< level-L values, value indices of the visible faces
};

/// The level-L positions (or limit positions and normals) that --out writes,
/// with channel 0's level-L values (the refined values, also with
/// --limit-positions); with --tessellate the welded limit tessellation and
/// its quads (no texture coordinates).
void computeMesh(ToolOptions const& o, PolarRefiner const& refiner, ControlMesh const& mesh,
                 OutMesh& out) {
    std::vector<double>& pos = out.pos;
    std::vector<double>& normals = out.normals;
    std::vector<int>& faceSizes = out.faceSizes;
    std::vector<int>& faceVertices = out.faceVertices;
    int level = (int)o.level;
    internal::PolarLevel const& LL = refiner.GetLevelData(level);
    GetVisibleFaces(LL, faceSizes, faceVertices);  // hole faces left out
    if (!o.tessellate && refiner.GetNumFVarChannels() > 0) {
        FVarChannel const& source = mesh.fvarChannels[0];
        out.hasUVs = true;
        out.uvs.name = source.name;
        out.uvs.width = source.width;
        out.uvs.numValues = LL.fvar[0].numValues;
        out.uvs.values = RefineFaceVarying(refiner, 0, level);
        GetVisibleFaceValues(LL, 0, out.uvs.valueIndices);
    }
    if (o.tessellate) {
        auto table = PolarPatchTableFactory::Create(refiner);
        LimitTessellation t = TessellateLimit(
            refiner, *table, table->ComputePoints(PrepareControlPoints(refiner, mesh.positions)),
            (int)o.tessellate);
        pos = std::move(t.positions);
        normals = std::move(t.normals);
        faceSizes.assign(t.quads.size() / 4, 4);
        faceVertices = std::move(t.quads);
    } else if (o.limitPositions && o.limitFrom == "patches") {
        auto table = PolarPatchTableFactory::Create(refiner);
        EvaluateVertexLimitsFromPatches(
            refiner, *table, level, PrepareControlPoints(refiner, mesh.positions), &pos, &normals);
    } else if (o.limitPositions) {
        VertexLimits lim = EvaluateLimits(CreateLimitRows(refiner, level),
                                          RefineExtended(refiner, mesh.positions, level));
        pos = std::move(lim.position);
        normals = std::move(lim.normal);
    } else {
        pos = RefinePositions(refiner, mesh.positions, level);
    }
}

void writeStencilFile(ToolOptions const& o, PolarRefiner const& refiner) {
    StencilExportOptions so;
    so.layout = o.perLevel  ? StencilFileLayout::PerLevel
                : o.flatten ? StencilFileLayout::Flattened
                            : StencilFileLayout::Composed;
    so.limit = o.limitStencils;
    so.faceVarying = true;  // every channel of the input
    if (o.doublePrecision)
        WriteStencils(o.stencils, CreateStencilFile<double>(refiner, (int)o.level, so));
    else
        WriteStencils(o.stencils, CreateStencilFile<float>(refiner, (int)o.level, so));
}

/// The report's pole-like spots (issue 19), only when there are any:
/// ,"spots":[{"kind","face","vertex","valence","reason","remedy","edits",
/// "polar","remaining"}] ("polar": true where --prepare-poles made it polar).
std::string spotsJson(PolarRefiner const& refiner) {
    std::vector<PoleSpot> spots = ReportPoleSpots(refiner);
    if (spots.empty())
        return std::string();
    std::string s = ",\"spots\":[";
    for (size_t i = 0; i < spots.size(); ++i) {
        PoleSpot const& p = spots[i];
        std::string edits;
        for (size_t e = 0; e < p.edits.size(); ++e)
            edits += (e ? "," : "") + jsonString(p.edits[e]);
        s += std::string(i ? "," : "") + "{\"kind\":" + jsonString(PoleSpotKindName(p.kind)) +
             ",\"face\":" + std::to_string(p.face) + ",\"vertex\":" + std::to_string(p.vertex) +
             ",\"valence\":" + std::to_string(p.valence) + ",\"reason\":" + jsonString(p.reason) +
             ",\"remedy\":" + jsonString(p.remedy) + ",\"edits\":[" + edits +
             "],\"polar\":" + (p.polar ? "true" : "false") +
             ",\"remaining\":" + jsonString(p.remaining) + "}";
    }
    return s + "]";
}

/// The --report object: poles with their closed-form limits, rejected candidates, counts.
std::string reportJson(ToolOptions const& o, PolarRefiner const& refiner, ControlMesh const& mesh) {
    std::vector<PoleJet> jets = ComputePoleJets(refiner, mesh.positions);
    std::string s = "{\"poles\":[";
    internal::PolarLevel const& L0 = refiner.GetLevelData(0);
    for (size_t p = 0; p < jets.size(); ++p) {
        PoleJet const& j = jets[p];
        if (p)
            s += ",";
        s += "{\"vertex\":" + std::to_string(L0.poles[p].pole) +
             ",\"valence\":" + std::to_string(L0.poles[p].GetValence()) +
             ",\"limit\":" + vec(j.limit) + ",\"normal\":" + vec(j.normal) +
             ",\"gaussian\":" + num(j.gaussian) + ",\"mean\":" + num(j.mean) + "}";
    }
    s += "],\"rejected\":[";
    bool first = true;
    for (PoleCandidate const& c : refiner.GetCandidates()) {
        if (c.accepted)
            continue;
        if (!first)
            s += ",";
        first = false;
        s +=
            "{\"vertex\":" + std::to_string(c.vertex) + ",\"reason\":" + jsonString(c.reason) + "}";
    }
    s += "]" + spotsJson(refiner);
    internal::PolarLevel const& L = refiner.GetLevelData((int)o.level);
    std::vector<int> visibleSizes, visibleVertices;  // hole faces left out
    GetVisibleFaces(L, visibleSizes, visibleVertices);
    s += ",\"level\":" + std::to_string(o.level) +
         ",\"vertices\":" + std::to_string(L.numVertices) +
         ",\"faces\":" + std::to_string(visibleSizes.size());
    // Face-varying channels: values per level 0..L, and the poles (their
    // control vertices, as in "poles") where the channel is continuous (C^2PS
    // rules on its values); at the others it has a seam at the pole or on
    // links 1-2, or the mode is all (Far's rules).
    s += ",\"fvarChannels\":[";
    for (int c = 0; c < refiner.GetNumFVarChannels(); ++c) {
        FVarChannel const& ch = mesh.fvarChannels[c];
        if (c)
            s += ",";
        s += "{\"name\":" + jsonString(ch.name) + ",\"width\":" + std::to_string(ch.width) +
             ",\"interpolation\":" +
             jsonString(fvarName(mesh.sdcOptions.GetFVarLinearInterpolation())) + ",\"values\":[";
        for (int m = 0; m <= (int)o.level; ++m)
            s += (m ? "," : "") + std::to_string(refiner.GetLevelData(m).fvar[c].numValues);
        s += "],\"continuousPoles\":[";
        std::vector<int> const& config = L0.fvar[c].poleConfig;
        bool firstPole = true;
        for (size_t p = 0; p < L0.poles.size(); ++p)
            if (p < config.size() && config[p] >= 0) {
                s += (firstPole ? "" : ",") + std::to_string(L0.poles[p].pole);
                firstPole = false;
            }
        s += "]}";
    }
    s += "]}\n";
    return s;
}

/// Reads, refines, computes everything, then writes: an error leaves no output file.
void run(ToolOptions const& o) {
    std::vector<std::string> warnings;
    ControlMesh mesh = ReadObj(o.in, &warnings);
    if (o.fvarInterpolation >= 0)  // overrides t facevaryinginterpolateboundary
        mesh.sdcOptions.SetFVarLinearInterpolation(FVarInterpolation(o.fvarInterpolation));
    for (std::string const& w : warnings)
        std::fprintf(stderr, "polar_refine: warning: %s\n", w.c_str());
    PolarRefiner refiner(mesh, o.refiner);
    std::string nonManifold = DescribeNonManifold(refiner);
    if (!nonManifold.empty())
        std::fprintf(stderr, "polar_refine: warning: %s: %s\n", o.in.c_str(), nonManifold.c_str());
    refiner.RefineUniform((int)o.level);
    // Everything is computed before anything is written, and a failed
    // second write removes the first, so an error leaves no output file.
    OutMesh m;
    if (!o.out.empty())
        computeMesh(o, refiner, mesh, m);
    if (!o.stencils.empty())
        writeStencilFile(o, refiner);
    if (!o.out.empty()) {
        try {
            WriteObj(
                o.out, m.pos, m.faceSizes, m.faceVertices,
                o.limitPositions || o.tessellate ? &m.normals : nullptr,
                "# polar_refine " + o.in + " level " + std::to_string(o.level) + " scheme " +
                    (o.refiner.scheme == PolarRefiner::Scheme::C2PS ? "c2ps" : "catmark") +
                    (o.limitPositions ? " limit positions" : "") +
                    (o.tessellate ? " limit tessellation " + std::to_string(o.tessellate)
                                  : std::string()) +
                    (m.hasUVs ? " fvar " + fvarName(mesh.sdcOptions.GetFVarLinearInterpolation())
                              : std::string()) +
                    "\n",
                m.hasUVs ? &m.uvs : nullptr);
        } catch (...) {
            if (!o.stencils.empty())
                std::remove(o.stencils.c_str());
            throw;
        }
    }
    // After the output is written, so that a failing run prints one line.
    if (o.tessellate && !mesh.fvarChannels.empty())
        std::fprintf(stderr,
                     "polar_refine: warning: %s: --tessellate writes no texture coordinates (vt "
                     "left out)\n",
                     o.in.c_str());
    if (o.report)
        std::fputs(reportJson(o, refiner, mesh).c_str(), stdout);
}

}  // namespace

int main(int argc, char** argv) {
    ToolOptions o;
    for (int i = 1; i < argc; ++i)
        if (!parseArgument(argc, argv, i, o)) {
            usage(stdout);
            return 0;
        }
    if (o.in.empty())  // one line, as every failure (usage: --help)
        fail("no input file (usage: polar_refine IN.obj --level L [options]; --help lists them)");
    checkOptions(o);
    try {
        run(o);
    } catch (Error const& e) {
        fail(e.what());
    } catch (std::bad_alloc const&) {
        fail(o.in + ": out of memory (try a lower --level)");
    } catch (std::exception const& e) {
        fail(o.in + ": " + e.what());
    }
    return 0;
}
