//
// far_polar tests -- hostile input (issue 6): the corpus of tests/data/bad/,
// generated huge inputs, resource limits, and "never a partial output file".
//
// Every file of tests/data/bad/ has an entry in kFailing or kRefining below
// (CorpusTest.EveryFileHasATest fails otherwise). A failing file must make
// polar_refine exit 2 with exactly one line on stderr naming the file, the
// line and the problem, print nothing on stdout and leave no file behind; the
// reader must throw far_polar::Error with that line from the file and from
// memory alike. A refining file must exit 0, write a finite mesh and report
// what it did with the odd part (rejected poles with their reason, warnings).
//
#include "far_polar/error.h"
#include "far_polar/farDescriptor.h"
#include "far_polar/objIO.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/primvarRefiner.h"
#include "testUtils.h"

#include "../fuzz/cliFuzzTarget.h"
#include "../fuzz/fuzzTarget.h"
#include "../fuzz/stencilFuzzTarget.h"

#include <gtest/gtest.h>
#include <opensubdiv/far/topologyRefiner.h>
#include <opensubdiv/sdc/crease.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace fs = std::filesystem;
using namespace far_polar;

namespace {

// Sanitized builds inflate memory (shadow, redzones) and time: the bounds on
// RSS are checked in plain builds only.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif
double const kSlow = kSanitized ? 5.0 : 1.0;  // time bounds scale

std::string const kTool = std::string(FAR_POLAR_BINARY_DIR) + "/bin/polar_refine";

std::string BadPath(std::string const& name) {
    return std::string(FAR_POLAR_SOURCE_DIR) + "/tests/data/bad/" + name;
}

std::string ReadFile(std::string const& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void WriteFile(std::string const& path, std::string const& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    ASSERT_TRUE(out.good()) << path;
}

/// A fresh directory under $TMPDIR (or /tmp), removed with its contents.
class TempDir {
public:
    TempDir() {
        char const* base = std::getenv("TMPDIR");
        std::string pattern = std::string(base && *base ? base : "/tmp") + "/far_polar_rb.XXXXXX";
        std::vector<char> buf(pattern.begin(), pattern.end());
        buf.push_back('\0');
        char* made = mkdtemp(buf.data());
        if (made)
            _path = made;
    }
    ~TempDir() {
        std::error_code ec;
        if (!_path.empty())
            fs::remove_all(_path, ec);
    }
    std::string const& Path() const { return _path; }
    std::string File(std::string const& name) const { return _path + "/" + name; }
    /// Names of everything in the directory.
    std::vector<std::string> Entries() const {
        std::vector<std::string> names;
        for (auto const& e : fs::directory_iterator(_path))
            names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }

private:
    std::string _path;
};

struct RunResult {
    bool exited = false;  ///< false: killed by a signal (a crash)
    int code = -1;        ///< exit status when exited, else the signal
    std::string out, err;
    double seconds = 0.0;
    long maxRssKiB = 0;  ///< peak resident set of this run alone
};

/// Runs polar_refine with \p args; its stdout and stderr are captured in files
/// of their own directory (never the directory the tool writes to).
RunResult RunTool(std::vector<std::string> const& args) {
    TempDir io;
    std::string outPath = io.File("stdout"), errPath = io.File("stderr");
    std::vector<std::string> all{kTool};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all)
        argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, 2, errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    RunResult r;
    auto t0 = std::chrono::steady_clock::now();
    pid_t pid = -1;
    int rc = posix_spawn(&pid, kTool.c_str(), &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) {
        r.err = "posix_spawn failed: " + std::string(std::strerror(rc));
        return r;
    }
    // Peak RSS: the child's rusage would count the memory of this (larger)
    // process it was spawned from, so VmHWM of the running tool is polled
    // until it exits (VmHWM only grows; the last read is within ~1 ms of exit).
    std::string statusPath = "/proc/" + std::to_string(pid) + "/status";
    int status = 0;
    for (;;) {
        std::ifstream st(statusPath);
        for (std::string line; std::getline(st, line);)
            if (line.rfind("VmHWM:", 0) == 0)
                r.maxRssKiB = std::max(r.maxRssKiB, std::atol(line.c_str() + 6));
        pid_t done = waitpid(pid, &status, WNOHANG);
        if (done == pid)
            break;
        if (done < 0) {
            r.err = "waitpid failed";
            return r;
        }
        usleep(1000);
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.exited = WIFEXITED(status);
    r.code = r.exited ? WEXITSTATUS(status) : WTERMSIG(status);
    r.out = ReadFile(outPath);
    r.err = ReadFile(errPath);
    return r;
}

std::string Describe(RunResult const& r) {
    return std::string(r.exited ? "exit " : "killed by signal ") + std::to_string(r.code) +
           "\nstderr: " + r.err.substr(0, 2000) + "\nstdout: " + r.out.substr(0, 500);
}

int CountLines(std::string const& s) {
    return (int)std::count(s.begin(), s.end(), '\n');
}

/// The failure contract: exit 2, one line "polar_refine: PATH[:LINE]: ...PROBLEM...",
/// nothing on stdout, nothing in \p outDir.
void ExpectCleanFailure(RunResult const& r, std::string const& path, int line,
                        std::string const& problem, TempDir const& outDir) {
    EXPECT_TRUE(r.exited && r.code == 2) << Describe(r);
    EXPECT_EQ(CountLines(r.err), 1) << r.err;
    std::string where =
        "polar_refine: " + path + (line > 0 ? ":" + std::to_string(line) : "") + ": ";
    EXPECT_EQ(r.err.rfind(where, 0), 0u) << "expected prefix '" << where << "' in: " << r.err;
    EXPECT_NE(r.err.find(problem), std::string::npos)
        << "expected '" << problem << "' in: " << r.err;
    EXPECT_EQ(r.out, "") << "no partial report on stdout";
    EXPECT_TRUE(outDir.Entries().empty())
        << "left behind: " << (outDir.Entries().empty() ? "" : outDir.Entries()[0]);
}

/// The reader throws far_polar::Error at \p line, from the file and from memory.
void ExpectReadError(std::string const& path, int line, std::string const& problem) {
    try {
        ReadObj(path);
        ADD_FAILURE() << path << ": ReadObj accepted the file";
    } catch (Error const& e) {
        EXPECT_EQ(e.GetPath(), path);
        EXPECT_EQ(e.GetLine(), line) << e.what();
        EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
    }
    try {
        ReadObjFromString(ReadFile(path), "mem.obj");
        ADD_FAILURE() << path << ": ReadObjFromString accepted the text";
    } catch (Error const& e) {
        EXPECT_EQ(e.GetPath(), "mem.obj");
        EXPECT_EQ(e.GetLine(), line) << e.what();
        EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
    }
}

/// Every vertex line of a written OBJ: finite coordinates; returns the count.
int CheckFiniteObj(std::string const& path) {
    std::ifstream in(path);
    std::string line;
    int vertices = 0;
    while (std::getline(in, line)) {
        if (line.rfind("v ", 0) != 0)
            continue;
        double x = NAN, y = NAN, z = NAN;
        EXPECT_EQ(std::sscanf(line.c_str(), "v %lf %lf %lf", &x, &y, &z), 3) << line;
        EXPECT_TRUE(std::isfinite(x) && std::isfinite(y) && std::isfinite(z)) << line;
        ++vertices;
    }
    return vertices;
}

// --- the corpus ---------------------------------------------------------------

struct FailingFile {
    char const* file;
    int line;  ///< 1-based line the error names, 0: the file as a whole
    char const* problem;
};

FailingFile const kFailing[] = {
    {"empty.obj", 0, "no vertices ('v' lines) in the file"},
    {"comments_only.obj", 0, "no vertices ('v' lines) in the file"},
    {"binary_garbage.bin", 1, "binary data (NUL byte) in an OBJ file"},
    {"binary_no_nul.bin", 1, "binary data (control character) in an OBJ file"},
    {"unknown_statement.obj", 5, "unknown OBJ statement 'frobnicate'"},
    {"face_0_vertices.obj", 5, "face has 0 vertices (at least 3 needed)"},
    {"face_1_vertex.obj", 5, "face has 1 vertices (at least 3 needed)"},
    {"face_2_vertices.obj", 5, "face has 2 vertices (at least 3 needed)"},
    {"index_zero.obj", 5, "face index 0 (OBJ indices start at 1)"},
    {"index_negative.obj", 5, "face index -5 out of range (4 vertices defined so far)"},
    {"index_past_end.obj", 5, "face index 5 out of range (4 vertices defined so far)"},
    {"index_huge.obj", 5, "bad face index '99999999999999999999'"},
    {"index_bad_token.obj", 5, "bad face index '3x'"},
    {"vertex_bad_w.obj", 1, "bad coordinate 'w'"},
    {"vertex_too_few.obj", 1, "'v' needs 3 coordinates (and an optional w)"},
    {"nan_coordinate.obj", 2, "non-finite coordinate 'nan'"},
    {"inf_coordinate.obj", 3, "non-finite coordinate '-inf'"},
    {"overflow_coordinate.obj", 2, "non-finite coordinate '1e999'"},
    {"huge_coordinate.obj", 2, "coordinate '1e300' is too large (|x| > 1e30 is not supported)"},
    {"tag_bad_counts.obj", 51, "malformed 't' tag counts '-1/3/0' (expected I/F/S)"},
    {"tag_count_mismatch.obj", 51, "'t crease' announces 2/1/0 arguments but has 2"},
    {"tag_index_wraps.obj", 51, "'t crease': bad integer '4294967296'"},
    {"tag_not_an_edge.obj", 51, "crease on 0-20, which is not an edge of the mesh"},
    {"tag_huge_sharpness.obj", 51, "'t crease': bad number '1e300'"},
};

struct Rejection {
    int vertex;
    char const* reason;
};

struct RefiningFile {
    char const* file;
    std::vector<int> poles;             ///< accepted pole vertices
    std::vector<Rejection> rejected;    ///< exactly these, in this order
    std::vector<std::string> warnings;  ///< substrings of ReadObj's warnings, in order
};

std::vector<RefiningFile> const& Refining() {
    static std::vector<RefiningFile> const files = {
        {"negative_relative.obj", {}, {}, {}},
        {"isolated_vertex.obj", {}, {}, {"1 vertices are in no face (kept as isolated vertices)"}},
        {"degenerate_fan.obj", {0}, {}, {}},
        {"collinear_fan.obj", {0}, {}, {}},
        {"valence3.obj", {0}, {}, {}},
        {"pole_on_boundary.obj", {}, {{0, "pole is on a boundary"}}, {}},
        {"two_poles_share_1link.obj",
         {},
         {{0, "1-link vertex 1 is not surrounded by two fan triangles and two quads"},
          {1, "1-link vertex 2 is not surrounded by two fan triangles and two quads"},
          {2, "1-link vertex 0 has valence 8 (4 needed)"},
          {3, "1-link vertex 0 has valence 8 (4 needed)"},
          {4, "1-link vertex 0 has valence 8 (4 needed)"},
          {5, "1-link vertex 0 has valence 8 (4 needed)"},
          {6, "1-link vertex 0 has valence 8 (4 needed)"},
          {7, "1-link vertex 0 has valence 8 (4 needed)"},
          {8, "1-link vertex 0 has valence 8 (4 needed)"},
          {9, "1-link vertex 2 is not surrounded by two fan triangles and two quads"}},
         {}},
        {"pole_2link_is_1link.obj",
         {0},
         {{17, "its links 0-1 overlap the configuration of pole 0"}},
         {}},
        // The middle ring is the 2-link of both poles: rule (3) only reads a
        // 2-link, so both are accepted (see SharedTwoLinkIsSymmetric).
        {"two_poles_share_2link.obj", {0, 25}, {}, {}},
        {"crease_fan_edge.obj", {}, {{0, "crease tag on a fan edge"}}, {}},
        {"crease_rim_edge.obj", {}, {{0, "crease tag on an edge of 1-link vertex 1"}}, {}},
        {"crease_radial_edge.obj", {}, {{0, "crease tag on an edge of 1-link vertex 1"}}, {}},
        {"corner_on_pole.obj", {}, {{0, "corner tag on the pole"}}, {}},
        {"unknown_tags.obj",
         {0},
         {},
         {"unknown_tags.obj:51: tag 't holes' is not supported and was ignored",
          "unknown_tags.obj:52: tag 't vertexedit' is a hierarchical edit, which OpenSubdiv Far "
          "does not implement; ignored",
          "unknown_tags.obj:53: tag 't faceedit' is a hierarchical edit"}},
    };
    return files;
}

void PrintTo(FailingFile const& f, std::ostream* os) {
    *os << f.file;
}
void PrintTo(RefiningFile const& f, std::ostream* os) {
    *os << f.file;
}

class FailingCorpus : public ::testing::TestWithParam<FailingFile> {};

TEST_P(FailingCorpus, FailsWithOneLineAndNoOutput) {
    FailingFile const& c = GetParam();
    std::string path = BadPath(c.file);
    ASSERT_TRUE(fs::exists(path)) << path;
    ExpectReadError(path, c.line, c.problem);
    TempDir dir;
    RunResult r = RunTool({path, "--level", "2", "--out", dir.File("out.obj"), "--report"});
    ExpectCleanFailure(r, path, c.line, c.problem, dir);
}

std::string FileParamName(char const* file) {
    std::string s = file;
    for (char& ch : s)
        if (!std::isalnum((unsigned char)ch))
            ch = '_';
    return s;
}

INSTANTIATE_TEST_SUITE_P(Bad, FailingCorpus, ::testing::ValuesIn(kFailing),
                         [](auto const& info) { return FileParamName(info.param.file); });

class RefiningCorpus : public ::testing::TestWithParam<RefiningFile> {};

TEST_P(RefiningCorpus, RefinesAndSaysWhatItDid) {
    RefiningFile const& c = GetParam();
    std::string path = BadPath(c.file);
    ASSERT_TRUE(fs::exists(path)) << path;

    // The API: the warnings, then detection's verdicts.
    std::vector<std::string> warnings;
    ControlMesh mesh = ReadObj(path, &warnings);
    ASSERT_EQ(warnings.size(), c.warnings.size());
    for (size_t i = 0; i < warnings.size(); ++i)
        EXPECT_NE(warnings[i].find(c.warnings[i]), std::string::npos) << warnings[i];
    PolarRefiner refiner(mesh);
    std::vector<int> poles;
    std::vector<std::pair<int, std::string>> rejected;
    for (PoleCandidate const& cand : refiner.GetCandidates()) {
        if (cand.accepted)
            poles.push_back(cand.vertex);
        else
            rejected.push_back({cand.vertex, cand.reason});
    }
    EXPECT_EQ(poles, c.poles);
    ASSERT_EQ(rejected.size(), c.rejected.size());
    for (size_t i = 0; i < rejected.size(); ++i) {
        EXPECT_EQ(rejected[i].first, c.rejected[i].vertex);
        EXPECT_EQ(rejected[i].second, c.rejected[i].reason);
    }
    refiner.RefineUniform(3);
    std::vector<double> pos = RefinePositions(refiner, mesh.positions, 3);
    ASSERT_EQ(pos.size(), 3 * (size_t)refiner.GetLevelData(3).numVertices);
    for (double x : pos)
        ASSERT_TRUE(std::isfinite(x));

    // The tool: exit 0, a finite mesh, the verdicts in the report, the
    // warnings on stderr.
    TempDir dir;
    std::string out = dir.File("out.obj");
    RunResult r = RunTool({path, "--level", "3", "--out", out, "--report"});
    ASSERT_TRUE(r.exited && r.code == 0) << Describe(r);
    EXPECT_EQ(dir.Entries(), std::vector<std::string>{"out.obj"}) << "no temporary file left";
    EXPECT_EQ(CheckFiniteObj(out), refiner.GetLevelData(3).numVertices);
    EXPECT_EQ(r.out.find("null"), std::string::npos) << "non-finite value in the report: " << r.out;
    EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
    for (int p : c.poles)
        EXPECT_NE(r.out.find("{\"vertex\":" + std::to_string(p) + ",\"valence\""),
                  std::string::npos)
            << r.out;
    for (Rejection const& rej : c.rejected)
        EXPECT_NE(r.out.find("{\"vertex\":" + std::to_string(rej.vertex) + ",\"reason\":\"" +
                             rej.reason + "\"}"),
                  std::string::npos)
            << r.out;
    for (std::string const& w : c.warnings)
        EXPECT_NE(r.err.find(w), std::string::npos)
            << "polar_refine does not pass on the reader's warning '" << w
            << "'; stderr: " << r.err;
    if (c.warnings.empty()) {
        EXPECT_EQ(r.err, "");
    }
}

INSTANTIATE_TEST_SUITE_P(Bad, RefiningCorpus, ::testing::ValuesIn(Refining()),
                         [](auto const& info) { return FileParamName(info.param.file); });

TEST(CorpusTest, EveryFileHasATest) {
    std::set<std::string> covered;
    for (FailingFile const& c : kFailing)
        covered.insert(c.file);
    for (RefiningFile const& c : Refining())
        covered.insert(c.file);
    int files = 0;
    for (auto const& e : fs::directory_iterator(BadPath(""))) {
        std::string name = e.path().filename().string();
        if (name == "README.md" || name == "make_corpus.py")
            continue;
        ++files;
        EXPECT_TRUE(covered.count(name)) << "tests/data/bad/" << name << " has no test";
        EXPECT_NE(ReadFile(BadPath("README.md")).find("`" + name + "`"), std::string::npos)
            << name << " is not listed in tests/data/bad/README.md";
    }
    EXPECT_EQ(files, (int)covered.size()) << "a test names a file that is not in the corpus";
}

// --- non-manifold input: valid, as Far refines it -----------------------------

std::vector<std::string> NonManifoldFiles() {
    std::vector<std::string> names;
    for (auto const& e :
         fs::directory_iterator(fs::path(FAR_POLAR_SOURCE_DIR) / "tests/data/nonmanifold"))
        if (e.path().extension() == ".obj")
            names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// Each file once refused as bad input refines: exit 0, a finite mesh, and one
// warning line naming the non-manifold features.
TEST(NonManifoldCorpus, RefinesWithAWarningLine) {
    std::vector<std::string> files = NonManifoldFiles();
    EXPECT_EQ(files.size(), 5u);
    std::string readme =
        ReadFile(std::string(FAR_POLAR_SOURCE_DIR) + "/tests/data/nonmanifold/README.md");
    for (std::string const& name : files) {
        SCOPED_TRACE(name);
        std::string path = std::string(FAR_POLAR_SOURCE_DIR) + "/tests/data/nonmanifold/" + name;
        EXPECT_NE(readme.find("`" + name + "`"), std::string::npos) << "not in the README";
        TempDir dir;
        std::string out = dir.File("out.obj");
        RunResult r = RunTool({path, "--level", "2", "--out", out, "--report"});
        ASSERT_TRUE(r.exited && r.code == 0) << Describe(r);
        EXPECT_GT(CheckFiniteObj(out), 0);
        // one line of its own names the features (a reader warning may come first)
        int lines = 0;
        std::istringstream err(r.err);
        for (std::string line; std::getline(err, line);)
            lines += line.rfind("polar_refine: warning: " + path + ": ", 0) == 0 &&
                     line.find(" non-manifold ") != std::string::npos &&
                     line.find("(refined as OpenSubdiv Far refines them, never polar)") !=
                         std::string::npos;
        EXPECT_EQ(lines, 1) << r.err;
    }
}

// Degenerate fans: the geometry is singular at the pole; the refined mesh and
// the pole's limit stay finite, the undefined normal is reported as zero.
TEST(CorpusTest, DegenerateFanHasFiniteZeroNormal) {
    for (char const* file : {"degenerate_fan.obj", "collinear_fan.obj"}) {
        RunResult r = RunTool({BadPath(file), "--level", "2", "--report"});
        ASSERT_TRUE(r.exited && r.code == 0) << Describe(r);
        EXPECT_NE(r.out.find("\"normal\":[0,0,0]"), std::string::npos) << file << ": " << r.out;
    }
}

// Both poles of a z-symmetric sphere share their 2-link (the equator): the
// refined mesh must stay z-symmetric (neither pole's rules may overwrite the
// other's).
TEST(CorpusTest, SharedTwoLinkIsSymmetric) {
    ControlMesh mesh = ReadObj(BadPath("two_poles_share_2link.obj"));
    PolarRefiner refiner(mesh);
    ASSERT_EQ(refiner.GetNumPoles(), 2);
    refiner.RefineUniform(3);
    std::vector<double> p = RefinePositions(refiner, mesh.positions, 3);
    auto sorted = [](std::vector<double> v, double zSign) {
        std::vector<std::array<double, 3>> pts(v.size() / 3);
        for (size_t i = 0; i < pts.size(); ++i)
            pts[i] = {v[3 * i], v[3 * i + 1], zSign * v[3 * i + 2]};
        auto key = [](std::array<double, 3> const& a) {
            return std::array<long long, 3>{std::llround(a[0] * 1e7), std::llround(a[1] * 1e7),
                                            std::llround(a[2] * 1e7)};
        };
        std::sort(pts.begin(), pts.end(),
                  [&](auto const& a, auto const& b) { return key(a) < key(b); });
        return pts;
    };
    auto a = sorted(p, 1.0), b = sorted(p, -1.0);
    double d = 0.0;
    for (size_t i = 0; i < a.size(); ++i)
        for (int c = 0; c < 3; ++c)
            d = std::max(d, std::fabs(a[i][c] - b[i][c]));
    EXPECT_LE(d, 1e-9) << "the level-3 mesh is not symmetric under z -> -z";
}

// Relative (negative) indices name the same vertices as absolute ones.
TEST(CorpusTest, NegativeIndicesAreRelative) {
    ControlMesh a = ReadObj(BadPath("negative_relative.obj"));
    ControlMesh b = ReadObjFromString("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
    EXPECT_EQ(a.faceVertices, b.faceVertices);
    EXPECT_EQ(a.positions, b.positions);
}

// --- generated inputs -----------------------------------------------------------

std::string CapObj(int n, int rings) {
    ControlMesh m = test::FlatCap(n, rings);
    std::string s;
    s.reserve(size_t(40) * m.numVertices + size_t(24) * m.GetNumFaces());
    char buf[128];
    for (int v = 0; v < m.numVertices; ++v) {
        std::snprintf(buf, sizeof buf, "v %.9g %.9g %.9g\n", m.positions[3 * v],
                      m.positions[3 * v + 1], m.positions[3 * v + 2]);
        s += buf;
    }
    size_t base = 0;
    for (int f = 0; f < m.GetNumFaces(); ++f) {
        s += "f";
        for (int k = 0; k < m.faceSizes[f]; ++k)
            s += " " + std::to_string(m.faceVertices[base + k] + 1);
        s += "\n";
        base += m.faceSizes[f];
    }
    return s;
}

// A 100 MB line (generated here, never committed): refused after the first
// MiB, quickly, with the line named.
TEST(GeneratedTest, HundredMegabyteLine) {
    TempDir dir;
    std::string path = dir.File("long_line.obj");
    {
        std::FILE* f = std::fopen(path.c_str(), "wb");
        ASSERT_NE(f, nullptr);
        std::fputs("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n# ", f);
        std::string chunk(1 << 20, 'x');
        for (int i = 0; i < 100; ++i)
            ASSERT_EQ(std::fwrite(chunk.data(), 1, chunk.size(), f), chunk.size());
        std::fputs("\nf 1 2 3\n", f);
        ASSERT_EQ(std::fclose(f), 0);
    }
    ASSERT_GE(fs::file_size(path), size_t(100) << 20);
    ExpectReadError(path, 5, "line longer than 1 MiB");
    TempDir out;
    RunResult r = RunTool({path, "--level", "1", "--out", out.File("o.obj"), "--report"});
    ExpectCleanFailure(r, path, 5, "line longer than 1 MiB", out);
    EXPECT_LT(r.seconds, 5.0 * kSlow);
    if (!kSanitized) {
        EXPECT_LT(r.maxRssKiB, 64 * 1024) << "the line is not read into memory";
    }
}

// A pole of valence 100000 (generated): above OpenSubdiv's valence limit,
// refused by the reader with one line, at the face that puts the pole in its
// 65536th face (Far's own error print never runs).
TEST(GeneratedTest, Valence100000) {
    TempDir dir;
    std::string path = dir.File("valence100000.obj");
    WriteFile(path, CapObj(100000, 2));
    ControlMesh cap = test::FlatCap(100000, 2);
    int firstFaceLine = cap.numVertices + 1, line = 0, facesAtPole = 0;
    size_t base = 0;
    for (int f = 0; f < cap.GetNumFaces() && !line; ++f) {
        for (int k = 0; k < cap.faceSizes[f]; ++k)
            if (cap.faceVertices[base + k] == 0 && ++facesAtPole == 65536)
                line = firstFaceLine + f;
        base += (size_t)cap.faceSizes[f];
    }
    ASSERT_GT(line, 0);
    char const* problem = "vertex 0 is in more than 65535 faces, above OpenSubdiv's valence limit";
    ExpectReadError(path, line, problem);
    TempDir out;
    RunResult r = RunTool({path, "--level", "1", "--out", out.File("o.obj"), "--report"});
    ExpectCleanFailure(r, path, line, problem, out);
    // Through the API too.
    EXPECT_THROW(PolarRefiner refiner(cap), Error);
}

// A crease tag on two vertices without an edge, through the API: refused as
// the reader refuses it (Far would drop it with a warning on stdout, inside
// polar_refine's JSON report).
TEST(GeneratedTest, ApiCreaseThatIsNoEdgeIsRefused) {
    ControlMesh m = test::FlatCap(8, 2);
    m.creaseVertexPairs = {1, 2, 0, 12};  // 1-2 is a rim edge; 0-12 is no edge
    m.creaseSharpness = {1.0f, 2.0f};
    try {
        PolarRefiner r(m);
        ADD_FAILURE() << "accepted a crease on a pair that is no edge";
    } catch (Error const& e) {
        EXPECT_NE(std::string(e.what()).find("crease on 0-12, which is not an edge of the mesh"),
                  std::string::npos)
            << e.what();
    }
    m.creaseVertexPairs = {1, 2, 2, 1};
    EXPECT_NO_THROW(PolarRefiner r(m));
}

// Topology OpenSubdiv Far itself rejects: 40000 triangles meeting only at
// vertex 0 (each a part of its own, a bowtie vertex) give it 80000 edges,
// above Far's valence limit, while its 40000 faces pass far_polar's own
// check. Far's reason becomes the one line (Far prints nothing itself).
TEST(GeneratedTest, TopologyFarRejectsIsOneLineNamingFarsReason) {
    TempDir dir;
    std::string path = dir.File("edge_valence.obj");
    std::string s = "v 0 0 0\n";
    int const n = 40000;
    for (int i = 0; i < n; ++i)
        s += "v " + std::to_string(i + 1) + " 1 0\nv " + std::to_string(i + 1) + " 1 1\n";
    for (int i = 0; i < n; ++i)
        s += "f 1 " + std::to_string(2 + 2 * i) + " " + std::to_string(3 + 2 * i) + "\n";
    WriteFile(path, s);
    EXPECT_NO_THROW(ReadObj(path));
    TempDir out;
    RunResult r = RunTool({path, "--level", "1", "--out", out.File("o.obj"), "--report"});
    ExpectCleanFailure(r, path, 0,
                       "OpenSubdiv Far rejected the mesh topology: vertex with valence 80000 > "
                       "65535 max",
                       out);
}

// A face that visits a boundary vertex twice (found by the fuzzer): OpenSubdiv
// 3.5.0's Far gives that vertex the dart rule with 4 face corners and 5 edge
// ends, and its vertex mask then reads weights it never wrote (Far's own
// debug build asserts there; the release build refined it into garbage, NaN
// when the stack held some). Refused in one line naming the vertex, as any
// other topology Far cannot refine; the vertex's Far rule is checked too.
TEST(GeneratedTest, FaceVisitingABoundaryVertexTwiceIsRefused) {
    TempDir dir;
    std::string path = dir.File("boundary_vertex_twice.obj");
    std::string s;
    for (int i = 0; i < 9; ++i)
        s += "v " + std::to_string(std::cos(0.5 * i) * (1 + i % 3)) + " " +
             std::to_string(std::sin(0.5 * i) * (1 + i % 3)) + " 0\n";
    s += "f 1 2 6 3\nf 1 3 7 1 4 8 5\nf 1 5 9 2\n";
    WriteFile(path, s);
    ControlMesh mesh = ReadObj(path);
    {
        auto far = CreateFarTopologyRefiner(mesh);
        ASSERT_TRUE(far);
        OpenSubdiv::Far::TopologyLevel const& L = far->GetLevel(0);
        EXPECT_TRUE(L.IsVertexBoundary(0));
        EXPECT_EQ(L.GetVertexRule(0), OpenSubdiv::Sdc::Crease::RULE_DART);
        EXPECT_NE(L.GetVertexFaces(0).size(), L.GetVertexEdges(0).size());
    }
    EXPECT_THROW(PolarRefiner{mesh}, Error);
    TempDir out;
    RunResult r = RunTool({path, "--level", "2", "--out", out.File("o.obj"), "--report"});
    ExpectCleanFailure(r, path, 0, "vertex 1 (4 face corners, 5 edge ends, a face visits it twice)",
                       out);
}

// C2PS doubles the polar valence each level: a valence-32769 pole is within
// OpenSubdiv's limit at level 0 but would reach 65538 at level 1, which Far
// refuses when level 2 is built. RefineUniform must refuse up front, in one
// line, like the memory limit (today it refines level 1, then Far prints its
// own error line and the message is "OpenSubdiv Far rejected the mesh
// topology").
TEST(GeneratedTest, PoleValenceDoublingPastFarLimit) {
    ControlMesh m = test::FlatCap(32769, 2);
    PolarRefiner::Options o;
    o.maxBytes = int64_t(1) << 40;
    PolarRefiner refiner(m, o);
    ASSERT_EQ(refiner.GetNumPoles(), 1);
    try {
        refiner.RefineUniform(2);
        ADD_FAILURE() << "level 2 was refined past OpenSubdiv's valence limit";
    } catch (Error const& e) {
        EXPECT_NE(std::string(e.what()).find("65535"), std::string::npos) << e.what();
        EXPECT_EQ(refiner.GetMaxLevel(), 0) << "refused only after refining: " << e.what();
    }
}

// A face of 70000 vertices: above Far's face-size limit; the repeated-vertex
// check is linear (a quadratic one took ~10 s on 150000).
TEST(GeneratedTest, HugeFace) {
    int const n = 70000;
    std::string s;
    for (int i = 0; i < n; ++i)
        s += "v " + std::to_string(std::cos(2 * M_PI * i / n)) + " " +
             std::to_string(std::sin(2 * M_PI * i / n)) + " 0\n";
    s += "f";
    for (int i = 1; i <= n; ++i)
        s += " " + std::to_string(i);
    s += "\n";
    auto t0 = std::chrono::steady_clock::now();
    try {
        ReadObjFromString(s, "face.obj");
        ADD_FAILURE() << "a 70000-gon was accepted";
    } catch (Error const& e) {
        EXPECT_EQ(e.GetLine(), n + 1);
        EXPECT_NE(std::string(e.what()).find("face has 70000 vertices, above OpenSubdiv's limit"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
              5.0 * kSlow);
}

// The largest accepted polygon: a quadratic check would take minutes.
TEST(GeneratedTest, LargestFaceIsCheckedInLinearTime) {
    ControlMesh m;
    int const n = 65535;
    m.numVertices = n;
    for (int i = 0; i < n; ++i)
        m.positions.insert(m.positions.end(),
                           {std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), 0.0});
    m.faceSizes = {n};
    for (int i = 0; i < n; ++i)
        m.faceVertices.push_back(i);
    auto t0 = std::chrono::steady_clock::now();
    EXPECT_NO_THROW(ValidateControlMesh(m));
    m.faceVertices[n - 1] = 0;  // repeats the first vertex: valid, Far refines it
    EXPECT_NO_THROW(ValidateControlMesh(m));
    m.faceVertices[n - 1] = n;  // out of range
    EXPECT_THROW(ValidateControlMesh(m), Error);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
              2.0 * kSlow);
}

// --- the tool's files and arguments -----------------------------------------------

TEST(ToolTest, MissingAndDirectoryInputs) {
    TempDir dir;
    RunResult r = RunTool({dir.File("missing.obj"), "--level", "1"});
    ExpectCleanFailure(r, dir.File("missing.obj"), 0, "cannot open: No such file or directory",
                       dir);
    r = RunTool({dir.Path(), "--level", "1"});
    ExpectCleanFailure(r, dir.Path(), 0, "is a directory, not an OBJ file", dir);
}

TEST(ToolTest, UnwritableOutputLeavesNothing) {
    TempDir dir;
    std::string out = dir.File("no/such/dir/out.obj");
    RunResult r = RunTool({test::ShapePath("catmark_pole8.obj"), "--level", "1", "--out", out});
    EXPECT_TRUE(r.exited && r.code == 2) << Describe(r);
    EXPECT_EQ(CountLines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
    EXPECT_TRUE(dir.Entries().empty());
}

// A failing run leaves an existing --out file as it was (no truncation).
TEST(ToolTest, FailureKeepsExistingOutput) {
    TempDir dir;
    std::string out = dir.File("out.obj");
    WriteFile(out, "previous\n");
    RunResult r = RunTool({BadPath("bowtie.obj"), "--level", "1", "--out", out});
    EXPECT_TRUE(r.exited && r.code == 2) << Describe(r);
    EXPECT_EQ(ReadFile(out), "previous\n");
    EXPECT_EQ(dir.Entries(), std::vector<std::string>{"out.obj"});
    r = RunTool({test::ShapePath("catmark_car.obj"), "--level", "9", "--out", out});
    EXPECT_TRUE(r.exited && r.code == 2) << Describe(r);
    EXPECT_EQ(ReadFile(out), "previous\n");
    EXPECT_EQ(dir.Entries(), std::vector<std::string>{"out.obj"});
}

TEST(ToolTest, BadArguments) {
    std::string in = test::ShapePath("catmark_pole8.obj");
    struct {
        std::vector<std::string> args;
        char const* message;
    } const cases[] = {
        {{in}, "--level L is required"},
        {{in, "--level", "-1"}, "level must be >= 0"},
        {{in, "--level", "-2"}, "level must be >= 0"},
        {{in, "--level", "13"}, "level 13 is above the maximum 12"},
        {{in, "--level", "99999999999999999999999"}, "invalid level"},
        {{in, "--level", "2x"}, "invalid level '2x'"},
        {{in, "--level"}, "--level needs a value"},
        {{in, "--level", "1", "--scheme", "loop"}, "unknown scheme 'loop'"},
        {{in, "--level", "1", "--max-memory", "0"}, "--max-memory must be positive"},
        {{in, "--level", "1", "--max-memory", "-5"}, "--max-memory must be positive"},
        {{in, "--level", "1", "--frobnicate"}, "unknown option '--frobnicate'"},
        {{in, in, "--level", "1"}, "more than one input file"},
    };
    for (auto const& c : cases) {
        TempDir dir;
        RunResult r = RunTool(c.args);
        EXPECT_TRUE(r.exited && r.code == 2) << c.message << ": " << Describe(r);
        EXPECT_EQ(CountLines(r.err), 1) << c.message << ": " << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.message << ": " << r.err;
        EXPECT_EQ(r.out, "") << c.message;
    }
}

// --- resource limits -------------------------------------------------------------

// A huge level on a big mesh is refused from the estimate, before anything of
// the refinement is allocated: at once and in a few MB.
TEST(LimitTest, HugeLevelRefusedInstantly) {
    std::string in = test::ShapePath("catmark_car.obj");
    for (char const* level : {"7", "12"}) {
        TempDir dir;
        RunResult r = RunTool({in, "--level", level, "--out", dir.File("o.obj"), "--report"});
        ExpectCleanFailure(r, in, 0, "level " + std::string(level) + " would need about", dir);
        EXPECT_NE(r.err.find("MiB"), std::string::npos);
        EXPECT_NE(r.err.find("above the limit of 2048 MiB"), std::string::npos) << r.err;
        EXPECT_LT(r.seconds, 2.0 * kSlow);
        if (!kSanitized) {
            EXPECT_LT(r.maxRssKiB, 48 * 1024) << "allocated before the check";
        }
    }
}

TEST(LimitTest, MaxMemoryRaisesAndLowersTheLimit) {
    std::string in = test::ShapePath("catmark_pole64.obj");
    ControlMesh mesh = ReadObj(in);
    PolarRefiner probe(mesh);
    int64_t need = probe.EstimateRefinement(4).bytes;
    ASSERT_GT(need, int64_t(1) << 20);
    long below = (long)(need >> 20) - 1, above = (long)(need >> 20) + 1;
    TempDir dir;
    RunResult r = RunTool(
        {in, "--level", "4", "--max-memory", std::to_string(below), "--out", dir.File("o.obj")});
    ExpectCleanFailure(r, in, 0, "above the limit of " + std::to_string(below) + " MiB", dir);
    r = RunTool(
        {in, "--level", "4", "--max-memory", std::to_string(above), "--out", dir.File("o.obj")});
    EXPECT_TRUE(r.exited && r.code == 0) << Describe(r);
    EXPECT_EQ(dir.Entries(), std::vector<std::string>{"o.obj"});
}

// --max-memory accepts any positive MiB count: a huge one must not wrap
// around into a negative limit.
TEST(LimitTest, HugeMaxMemoryDoesNotOverflow) {
    RunResult r = RunTool({test::ShapePath("catmark_pole8.obj"), "--level", "1", "--max-memory",
                           "9223372036854775807"});
    bool accepted = r.exited && r.code == 0;
    bool refusedClearly =
        r.exited && r.code == 2 && r.err.find("--max-memory") != std::string::npos;
    EXPECT_TRUE(accepted || refusedClearly) << Describe(r);
    EXPECT_EQ(r.err.find("limit of -"), std::string::npos) << r.err;
}

// The API refuses without refining anything.
TEST(LimitTest, RefineUniformRefusesBeforeRefining) {
    ControlMesh mesh = ReadObj(test::ShapePath("catmark_pole64.obj"));
    PolarRefiner::Options o;
    o.maxBytes = 1 << 20;
    PolarRefiner r(mesh, o);
    EXPECT_THROW(r.RefineUniform(5), Error);
    EXPECT_EQ(r.GetMaxLevel(), 0);
    EXPECT_THROW(r.RefineUniform(PolarRefiner::kMaxLevel + 1), Error);
    EXPECT_THROW(r.RefineUniform(-1), Error);
    EXPECT_EQ(r.GetMaxLevel(), 0);
    r.RefineUniform(1);
    EXPECT_EQ(r.GetMaxLevel(), 1);
}

// The estimate bounds what a refinement really holds: counts from above and
// peak memory (measured RSS of polar_refine, minus its start-up) from above,
// and not by more than a small factor (measured: 1.5-1.7x).
TEST(LimitTest, EstimateBoundsTheRefinement) {
    struct {
        char const* shape;
        int level;
    } const cases[] = {
        {"catmark_car.obj", 3}, {"catmark_pole64.obj", 5}, {"catmark_bishop.obj", 3}};
    RunResult base = RunTool({test::ShapePath("catmark_pole8.obj"), "--level", "0"});
    ASSERT_TRUE(base.exited && base.code == 0) << Describe(base);
    for (auto const& c : cases) {
        ControlMesh mesh = test::LoadShape(c.shape);
        PolarRefiner refiner(mesh);
        RefinementEstimate est = refiner.EstimateRefinement(c.level);
        refiner.RefineUniform(c.level);
        internal::PolarLevel const& L = refiner.GetLevelData(c.level);
        EXPECT_GE(est.vertices, L.numVertices) << c.shape;
        EXPECT_GE(est.faces, L.GetNumFaces()) << c.shape;
        EXPECT_LE(est.vertices, 2 * (int64_t)L.numVertices) << c.shape;
        int64_t weights = 0;
        for (int m = 0; m < c.level; ++m)
            weights += refiner.GetLevelOperator(m).GetNumWeights();
        EXPECT_GE(est.weights, weights) << c.shape;
        if (kSanitized)
            continue;
        RunResult r = RunTool({test::ShapePath(c.shape), "--level", std::to_string(c.level)});
        ASSERT_TRUE(r.exited && r.code == 0) << Describe(r);
        double used = double(r.maxRssKiB - base.maxRssKiB) * 1024.0;
        std::printf("%s level %d: estimate %.1f MiB, measured %.1f MiB (RSS above start-up)\n",
                    c.shape, c.level, est.bytes / 1048576.0, used / 1048576.0);
        EXPECT_LE(used, double(est.bytes)) << c.shape << " level " << c.level;
        EXPECT_GE(used * 4.0, double(est.bytes)) << c.shape << ": the estimate is far too high";
    }
}

// --- the fuzz corpus -----------------------------------------------------------

// Every committed fuzz input (fuzz/corpus: findings and minimized inputs) and
// every fuzz seed goes through the fuzz target's pipeline and checks
// (fuzz/fuzzTarget.h); a finding aborts this test.
TEST(FuzzCorpus, ReplaysWithoutFindings) {
    int replayed = 0;
    for (char const* dir : {"fuzz/corpus", "tests/data/bad", "tests/data/nonmanifold", "data",
                            "tests/data/opensubdiv-shapes"}) {
        fs::path d = fs::path(FAR_POLAR_SOURCE_DIR) / dir;
        if (!fs::is_directory(d))
            continue;
        std::vector<fs::path> files;
        for (auto const& e : fs::directory_iterator(d))
            if (e.is_regular_file())
                files.push_back(e.path());
        std::sort(files.begin(), files.end());
        for (fs::path const& f : files) {
            SCOPED_TRACE(f.string());
            std::string bytes = ReadFile(f.string());
            far_polar_fuzz::RunOne(reinterpret_cast<uint8_t const*>(bytes.data()), bytes.size());
            ++replayed;
        }
    }
    EXPECT_GT(replayed, 60);
}

// The stencil-file reader's fuzz corpus (fuzz/corpus-stencil: seeds and
// findings) through the stencil target's checks (fuzz/stencilFuzzTarget.h).
TEST(FuzzCorpus, StencilReaderReplaysWithoutFindings) {
    int replayed = 0;
    fs::path d = fs::path(FAR_POLAR_SOURCE_DIR) / "fuzz/corpus-stencil";
    std::vector<fs::path> files;
    for (auto const& e : fs::directory_iterator(d))
        if (e.is_regular_file())
            files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (fs::path const& f : files) {
        SCOPED_TRACE(f.string());
        std::string bytes = ReadFile(f.string());
        far_polar_stencil_fuzz::RunOne(reinterpret_cast<uint8_t const*>(bytes.data()),
                                       bytes.size());
        ++replayed;
    }
    EXPECT_GE(replayed, 8);
}

// The command-line fuzz corpus (fuzz/corpus-cli) through the real tool: each
// input's arguments (paths replaced as cli_fuzz replaces them) exit 0, or 2
// with one line on stderr and no file left behind.
TEST(FuzzCorpus, CommandLineReplaysWithoutFindings) {
    int replayed = 0;
    fs::path d = fs::path(FAR_POLAR_SOURCE_DIR) / "fuzz/corpus-cli";
    std::vector<fs::path> files;
    for (auto const& e : fs::directory_iterator(d))
        if (e.is_regular_file())
            files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (fs::path const& f : files) {
        SCOPED_TRACE(f.string());
        std::string bytes = ReadFile(f.string());
        size_t nul = bytes.find('\0');
        std::string text = nul == std::string::npos ? bytes : bytes.substr(0, nul);
        std::string obj = nul == std::string::npos ? std::string(far_polar_cli_fuzz::kDefaultObj)
                                                   : bytes.substr(nul + 1);
        std::string objPath = far_polar_cli_fuzz::WorkDir() + "/in.obj";
        WriteFile(objPath, obj);
        RunResult r = RunTool(far_polar_cli_fuzz::Arguments(text, objPath));
        EXPECT_TRUE(r.exited && (r.code == 0 || r.code == 2)) << Describe(r);
        if (r.code == 2) {
            EXPECT_EQ(CountLines(r.err), 1) << r.err;
            EXPECT_TRUE(far_polar_cli_fuzz::OutEntries().empty());
        }
        far_polar_cli_fuzz::ClearOut();
        ++replayed;
    }
    EXPECT_GE(replayed, 7);
    std::error_code ec;
    fs::remove_all(far_polar_cli_fuzz::WorkDir(), ec);
}

}  // namespace
