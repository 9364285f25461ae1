//
// polar_refine -- refine an OBJ with C^2 polar subdivision (or plain Far
// Catmull-Clark), write the level-L mesh and report the poles.
//
// Usage: polar_refine IN.obj --level L [--scheme c2ps|catmark]
//            [--no-uniform-first-step] [--out OUT.obj [--limit-positions]] [--report]
//            [--max-memory MIB]
//            [--stencils OUT.fps [--per-level | --flatten] [--limit]
//             [--precision float|double]]
//
// Stencil files are described in docs/stencil-format.md.
//
#include "far_polar/error.h"
#include "far_polar/objIO.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarPatchMap.h"
#include "far_polar/polarPatchTableFactory.h"
#include "far_polar/polarRefiner.h"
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
        "                    [--no-uniform-first-step] [--out OUT.obj [--limit-positions\n"
        "                    [--limit-from patches|stencils]] [--tessellate N]]\n"
        "                    [--report] [--max-memory MIB]\n"
        "                    [--stencils OUT.fps [--per-level | --flatten] [--limit]\n"
        "                     [--precision float|double]]\n"
        "  --level L                 refinement level, 0..%d\n"
        "  --scheme c2ps|catmark     C^2 polar subdivision at poles (default) or plain\n"
        "                            OpenSubdiv Catmull-Clark everywhere\n"
        "  --no-uniform-first-step   use rule (3) for the 2-link in the first step too\n"
        "                            (default: uniform bi-3 there, as in section 6)\n"
        "  --out OUT.obj             write the level-L mesh (positions in double, %%.17g)\n"
        "  --report                  print a JSON report of poles and rejected candidates\n"
        "  --max-memory MIB          refuse refinements estimated above MIB (default 2048)\n"
        "  --limit-positions         with --out: move the level-L vertices to the limit\n"
        "  --limit-from patches|stencils  with --limit-positions: evaluate the limit through\n"
        "                            the patch table at each vertex's ptex location, or (default)\n"
        "                            through the limit stencils\n"
        "  --tessellate N            with --out: write the limit surface sampled on an N x N grid\n"
        "                            of every ptex face, welded, with vn normals (no --level "
        "needed)\n"
        "                            surface and write their normals as vn\n"
        "  --stencils OUT.fps        write stencil tables (docs/stencil-format.md): by\n"
        "                            default the composed table, level L from the control\n"
        "                            points (after the Fourier table of the pole moments)\n"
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

}  // namespace

int main(int argc, char** argv) {
    std::string in, out, stencils;
    long level = -1;
    bool levelGiven = false;
    bool report = false;
    bool limitPositions = false, perLevel = false, flatten = false, limitStencils = false;
    bool doublePrecision = false, precisionGiven = false;
    long maxMiB = 2048;
    long tessellate = 0;                 // --tessellate N (patches)
    std::string limitFrom = "stencils";  // --limit-from patches|stencils
    PolarRefiner::Options options;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto value = [&](char const* flag) -> char const* {
            if (i + 1 >= argc)
                fail(std::string(flag) + " needs a value");
            return argv[++i];
        };
        if (a == "--help" || a == "-h") {
            usage(stdout);
            return 0;
        } else if (a == "--level") {
            level = parseLong(value("--level"), "level");
            levelGiven = true;
        } else if (a == "--scheme") {
            std::string s = value("--scheme");
            if (s == "c2ps")
                options.scheme = PolarRefiner::Scheme::C2PS;
            else if (s == "catmark")
                options.scheme = PolarRefiner::Scheme::Catmark;
            else
                fail("unknown scheme '" + s + "' (c2ps or catmark)");
        } else if (a == "--no-uniform-first-step") {
            options.uniformFirstStep = false;
        } else if (a == "--out") {
            out = value("--out");
        } else if (a == "--limit-positions") {
            limitPositions = true;
        } else if (a == "--stencils") {
            stencils = value("--stencils");
        } else if (a == "--per-level") {
            perLevel = true;
        } else if (a == "--flatten") {
            flatten = true;
        } else if (a == "--limit") {
            limitStencils = true;
        } else if (a == "--precision") {
            std::string p = value("--precision");
            if (p == "float")
                doublePrecision = false;
            else if (p == "double")
                doublePrecision = true;
            else
                fail("unknown precision '" + p + "' (float or double)");
            precisionGiven = true;
        } else if (a == "--tessellate") {
            tessellate = parseLong(value("--tessellate"), "tessellation rate");
            if (tessellate < 1 || tessellate > 1024)
                fail("--tessellate must be in 1..1024");
        } else if (a == "--limit-from") {
            limitFrom = value("--limit-from");
            if (limitFrom != "patches" && limitFrom != "stencils")
                fail("unknown --limit-from '" + limitFrom + "' (patches or stencils)");
        } else if (a == "--report") {
            report = true;
        } else if (a == "--max-memory") {
            maxMiB = parseLong(value("--max-memory"), "memory limit");
            if (maxMiB <= 0)
                fail("--max-memory must be positive");
        } else if (!a.empty() && a[0] == '-') {
            fail("unknown option '" + a + "' (see --help)");
        } else if (in.empty()) {
            in = a;
        } else {
            fail("more than one input file ('" + in + "', '" + a + "')");
        }
    }
    if (in.empty()) {
        usage(stderr);
        return 2;
    }
    if (tessellate && !levelGiven)
        level = 0, levelGiven = true;
    if (tessellate && out.empty())
        fail("--tessellate needs --out OUT.obj");
    if (tessellate && limitPositions)
        fail("--tessellate and --limit-positions exclude each other");
    if (limitFrom == "patches" && !limitPositions)
        fail("--limit-from needs --limit-positions");
    if (!levelGiven)
        fail("--level L is required");
    if (level < 0)
        fail("level must be >= 0");
    if (level > PolarRefiner::kMaxLevel)
        fail("level " + std::to_string(level) + " is above the maximum " +
             std::to_string(PolarRefiner::kMaxLevel));
    // MiB -> bytes without overflow (a huge limit means no limit).
    options.maxBytes = maxMiB > (INT64_MAX >> 20) ? INT64_MAX : int64_t(maxMiB) << 20;
    if (limitPositions && out.empty())
        fail("--limit-positions needs --out OUT.obj");
    if (stencils.empty() && (perLevel || flatten || limitStencils || precisionGiven))
        fail("--per-level, --flatten, --limit and --precision need --stencils OUT.fps");
    if (perLevel && flatten)
        fail("--per-level and --flatten exclude each other");
    if (!stencils.empty() && stencils == out)
        fail("--stencils and --out name the same file");

    try {
        std::vector<std::string> warnings;
        ControlMesh mesh = ReadObj(in, &warnings);
        for (std::string const& w : warnings)
            std::fprintf(stderr, "polar_refine: warning: %s\n", w.c_str());
        PolarRefiner refiner(mesh, options);
        refiner.RefineUniform((int)level);
        PolarLevel const& L = refiner.GetLevel((int)level);
        // Everything is computed before anything is written, and a failed
        // second write removes the first, so an error leaves no output file.
        std::vector<double> pos, normals;
        std::vector<int> faceSizes = L.faceSizes, faceVertices = L.faceVertices;
        if (!out.empty()) {
            if (tessellate) {
                auto table = PolarPatchTableFactory::Create(refiner);
                LimitTessellation t = TessellateLimit(
                    refiner, *table, table->ComputePoints(mesh.positions), (int)tessellate);
                pos = std::move(t.positions);
                normals = std::move(t.normals);
                faceSizes.assign(t.quads.size() / 4, 4);
                faceVertices = std::move(t.quads);
            } else if (limitPositions && limitFrom == "patches") {
                auto table = PolarPatchTableFactory::Create(refiner);
                EvaluateVertexLimitsFromPatches(refiner, *table, (int)level, mesh.positions, &pos,
                                                &normals);
            } else if (limitPositions) {
                VertexLimits lim =
                    EvaluateLimits(CreateLimitRows(refiner, (int)level),
                                   RefineExtended(refiner, mesh.positions, (int)level));
                pos = std::move(lim.position);
                normals = std::move(lim.normal);
            } else {
                pos = RefinePositions(refiner, mesh.positions, (int)level);
            }
        }
        if (!stencils.empty()) {
            StencilExportOptions so;
            so.layout = perLevel  ? StencilFileLayout::PerLevel
                        : flatten ? StencilFileLayout::Flattened
                                  : StencilFileLayout::Composed;
            so.limit = limitStencils;
            if (doublePrecision)
                WriteStencils(stencils, CreateStencilFile<double>(refiner, (int)level, so));
            else
                WriteStencils(stencils, CreateStencilFile<float>(refiner, (int)level, so));
        }
        if (!out.empty()) {
            try {
                WriteObj(out, pos, faceSizes, faceVertices,
                         limitPositions || tessellate ? &normals : nullptr,
                         "# polar_refine " + in + " level " + std::to_string(level) + " scheme " +
                             (options.scheme == PolarRefiner::Scheme::C2PS ? "c2ps" : "catmark") +
                             (limitPositions ? " limit positions" : "") +
                             (tessellate ? " limit tessellation " + std::to_string(tessellate)
                                         : std::string()) +
                             "\n");
            } catch (...) {
                if (!stencils.empty())
                    std::remove(stencils.c_str());
                throw;
            }
        }
        if (report) {
            std::vector<PoleJet> jets = ComputePoleJets(refiner, mesh.positions);
            std::string s = "{\"poles\":[";
            PolarLevel const& L0 = refiner.GetLevel(0);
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
                s += "{\"vertex\":" + std::to_string(c.vertex) +
                     ",\"reason\":" + jsonString(c.reason) + "}";
            }
            s += "],\"level\":" + std::to_string(level) +
                 ",\"vertices\":" + std::to_string(L.numVertices) +
                 ",\"faces\":" + std::to_string(L.GetNumFaces()) + "}\n";
            std::fputs(s.c_str(), stdout);
        }
    } catch (Error const& e) {
        fail(e.what());
    } catch (std::bad_alloc const&) {
        fail(in + ": out of memory (try a lower --level)");
    } catch (std::exception const& e) {
        fail(in + ": " + e.what());
    }
    return 0;
}
