//
// far_polar -- polar_refine's command line as a library function
// (far_polar/polarRefineTool.h): refine an OBJ with C^2 polar subdivision (or
// plain Far Catmull-Clark), write the level-L mesh and report the poles.
//
// Usage: polar_refine IN.obj --level L [--scheme c2ps|catmark]
//            [--no-uniform-first-step] [--fvar-interpolation MODE]
//            [--out OUT.obj [--limit-positions]] [--report] [--max-memory MIB]
//            [--stencils OUT.fps [--per-level | --flatten] [--limit]
//             [--precision float|double]]
//
// Texture coordinates (OBJ vt, face-varying channel 0) are refined with the
// mesh and written by --out (their limits with --limit-positions and
// --tessellate); stencil files carry every channel's tables.
// Stencil files are described in docs/stencil-format.md.
//
#include "far_polar/polarRefineTool.h"

#include "far_polar/error.h"
#include "far_polar/fvarLimits.h"
#include "far_polar/limitTessellation.h"
#include "far_polar/meshFile.h"
#include "far_polar/names.h"
#include "far_polar/objIO.h"
#include "far_polar/patchSampling.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarPatchMap.h"
#include "far_polar/polarPatchTableFactory.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/primvarRefiner.h"
#include "far_polar/report.h"
#include "far_polar/stencilIO.h"
#include "far_polar/surfaceTessellation.h"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <ostream>
#include <string>
#include <vector>

namespace far_polar {

namespace {

/// A refused command line: RunPolarRefine() prints "polar_refine: MESSAGE" and returns 2.
struct Refusal {
    std::string message;
};

[[noreturn]] void fail(std::string const& msg) {
    throw Refusal{msg};
}

/// polar_refine's usage text (%d: the maximum level).
char const* const kUsage =
    "usage: polar_refine IN.obj --level L [--scheme c2ps|catmark]\n"
    "                    [--no-uniform-first-step] [--fvar-interpolation MODE]\n"
    "                    [--out OUT.obj [--limit-positions\n"
    "                    [--limit-from patches|stencils]] [--tessellate N]]\n"
    "                    [--report] [--max-memory MIB] [--prepare-poles]\n"
    "                    [--stencils OUT.fps [--per-level | --flatten] [--limit]\n"
    "                     [--precision float|double]]\n"
    "  IN.obj                    the control mesh: OBJ (any Far topology), or .off,\n"
    "                            .ply, .stl, .om through OpenMesh (manifold meshes\n"
    "                            only) when far_polar is built with it\n"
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
    "                            surface and write their normals as vn, and the\n"
    "                            texture coordinates' limits (each face corner's in\n"
    "                            its own face, so seams stay apart) as vt\n"
    "  --limit-from patches|stencils  with --limit-positions: evaluate the limit through\n"
    "                            the patch table at each vertex's ptex location, or (default)\n"
    "                            through the limit stencils\n"
    "  --tessellate N            with --out: write the limit surface tessellated face by\n"
    "                            face (N segments on every control edge, N rounded up to\n"
    "                            even: N x N on quads, N/2 x N/2 on each quad sub-face of\n"
    "                            other faces), welded exactly, with vn normals and, when\n"
    "                            the input has them, limit texture coordinates (vt; no\n"
    "                            --level needed)\n"
    "  --stencils OUT.fps        write stencil tables (docs/stencil-format.md): by\n"
    "                            default the composed table, level L from the control\n"
    "                            points (after the Fourier table of the pole moments),\n"
    "                            and the same chain for every face-varying channel\n"
    "  --per-level               with --stencils: the factorized tables, one per level\n"
    "  --flatten                 with --stencils: one table, control -> level L\n"
    "  --limit                   with --stencils: add limit stencils (position, du, dv)\n"
    "                            of the level-L vertices\n"
    "  --precision float|double  with --stencils: weight precision (default float)\n";

void usage(std::ostream& to) {
    int n = std::snprintf(nullptr, 0, kUsage, PolarRefiner::kMaxLevel);
    std::string text((size_t)n + 1, '\0');
    std::snprintf(&text[0], text.size(), kUsage, PolarRefiner::kMaxLevel);
    text.pop_back();
    to << text;
}

long parseLong(char const* s, char const* what) {
    char* end = nullptr;
    errno = 0;
    long v = std::strtol(s, &end, 10);
    if (!*s || *end || errno)
        fail(std::string("invalid ") + what + " '" + s + "'");
    return v;
}

using FVarInterpolation = SdcOptions::FVarLinearInterpolation;

/// Everything the command line asks for.
struct ToolOptions {
    std::string in, out, stencils;
    long level = -1;
    bool levelGiven = false;
    bool report = false;
    bool limitPositions = false, perLevel = false, flatten = false, limitStencils = false;
    bool doublePrecision = false, precisionGiven = false;
    long maxMiB = 2048;
    long tessellate = 0;                 ///< --tessellate N (TessellateSurfaces)
    std::string limitFrom = "stencils";  ///< --limit-from patches|stencils
    bool fvarGiven = false;              ///< --fvar-interpolation given (else: the file's)
    FVarInterpolation fvarInterpolation = FrontEndDefaults::FVarInterpolation();
    PolarRefiner::Options refiner;
};

/// Reads argv[i] (and its value, advancing i); returns false for --help.
bool parseArgument(int argc, char const* const* argv, int& i, ToolOptions& o) {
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
        if (!Parse(s, &o.refiner.scheme))
            fail("unknown scheme '" + s + "' (" + DescribeNames<SubdivisionScheme>() + ")");
    } else if (a == "--no-uniform-first-step") {
        o.refiner.uniformFirstStep = false;
    } else if (a == "--fvar-interpolation") {
        std::string m = value("--fvar-interpolation");
        if (!Parse(m, &o.fvarInterpolation))
            fail("unknown --fvar-interpolation '" + m + "' (" + DescribeNames<FVarInterpolation>() +
                 ")");
        o.fvarGiven = true;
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
    } else if (a == "--prepare-poles") {
        o.refiner.preparePoles = true;
    } else if (a == "--report") {
        o.report = true;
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

/// --tessellate N: TessellateSurfaces, channel 0 as vt when the input has it.
void tessellate(ToolOptions const& o, PolarRefiner const& refiner, ControlMesh const& mesh,
                OutMesh& out) {
    SurfaceTessellationOptions so;
    so.rate = (int)o.tessellate;
    SurfaceTessellation t = TessellateSurfaces(refiner, mesh.positions, so);
    out.pos = std::move(t.positions);
    out.normals = std::move(t.normals);
    out.faceSizes = std::move(t.faceSizes);
    out.faceVertices = std::move(t.faceVertices);
    if (!t.uvs.empty() || !t.faceUVs.empty()) {
        out.hasUVs = true;
        out.uvs.name = mesh.fvarChannels[0].name;
        out.uvs.width = 2;
        out.uvs.numValues = (int)(t.uvs.size() / 2);
        out.uvs.values = std::move(t.uvs);
        out.uvs.valueIndices = std::move(t.faceUVs);
    }
}

/// The level-L positions (or limit positions and normals) that --out writes,
/// with channel 0's level-L values (the refined values; with
/// --limit-positions their limits, LimitFaceVarying); with --tessellate the welded limit
/// tessellation (TessellateSurfaces: facets, normals, channel 0's limit values).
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
    std::unique_ptr<PolarPatchTable const> table;
    if (o.limitPositions && (out.hasUVs || o.limitFrom == "patches")) {
        PolarPatchTableOptions po;
        po.generateFVarTables = out.hasUVs;
        table = PolarPatchTableFactory::Create(refiner, po);
    }
    if (o.limitPositions && out.hasUVs)  // each corner's limit in its own face
        out.uvs.values = LimitFaceVarying(refiner, *table, level, 0);
    if (o.tessellate) {
        tessellate(o, refiner, mesh, out);
    } else if (o.limitPositions && o.limitFrom == "patches") {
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

/// Reads, refines, computes everything, then writes: an error leaves no output file.
void run(ToolOptions const& o, std::ostream& out, std::ostream& err) {
    std::vector<std::string> warnings;
    // .obj by ReadObj; .off/.ply/.stl/.om through OpenMesh when built with it
    ControlMesh mesh = ReadMeshFile(o.in, &warnings);
    if (o.fvarGiven)  // overrides t facevaryinginterpolateboundary
        mesh.sdcOptions.SetFVarLinearInterpolation(o.fvarInterpolation);
    for (std::string const& w : warnings)
        err << "polar_refine: warning: " << w << "\n";
    PolarRefiner refiner(mesh, o.refiner);
    std::string nonManifold = DescribeNonManifold(refiner);
    if (!nonManifold.empty())
        err << "polar_refine: warning: " << o.in << ": " << nonManifold << "\n";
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
            WriteObj(o.out, m.pos, m.faceSizes, m.faceVertices,
                     o.limitPositions || o.tessellate ? &m.normals : nullptr,
                     "# polar_refine " + o.in + " level " + std::to_string(o.level) + " scheme " +
                         ToString(o.refiner.scheme) + (o.limitPositions ? " limit positions" : "") +
                         (o.tessellate ? " limit tessellation " + std::to_string(o.tessellate)
                                       : std::string()) +
                         (m.hasUVs ? std::string(" fvar ") +
                                         ToString(mesh.sdcOptions.GetFVarLinearInterpolation())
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
    if (o.report)
        out << ToJson(CreatePolarReport(refiner, (int)o.level)) << "\n";
}

/// Parses, checks and runs a command line; fail() and every exception end it.
int runCommandLine(std::vector<std::string> const& args, std::ostream& out, std::ostream& err) {
    ToolOptions o;
    std::vector<char const*> argv{"polar_refine"};
    for (std::string const& a : args)
        argv.push_back(a.c_str());
    int argc = (int)argv.size();
    for (int i = 1; i < argc; ++i)
        if (!parseArgument(argc, argv.data(), i, o)) {
            usage(out);
            return 0;
        }
    if (o.in.empty())  // one line, as every failure (usage: --help)
        fail("no input file (usage: polar_refine IN.obj --level L [options]; --help lists them)");
    checkOptions(o);
    try {
        run(o, out, err);
    } catch (Error const& e) {
        fail(e.what());
    } catch (std::bad_alloc const&) {
        fail(o.in + ": out of memory (try a lower --level)");
    } catch (std::exception const& e) {
        fail(o.in + ": " + e.what());
    }
    return 0;
}

}  // namespace

int RunPolarRefine(std::vector<std::string> const& args, std::ostream& out, std::ostream& err) {
    try {
        return runCommandLine(args, out, err);
    } catch (Refusal const& r) {
        out.flush();
        err << "polar_refine: " << r.message << "\n";
        err.flush();
        return 2;
    }
}

}  // namespace far_polar
