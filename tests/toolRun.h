//
// far_polar tests -- running polar_refine from a test: exit status, stdout and
// stderr. RunTool calls far_polar::RunPolarRefine() in process (the tool's
// main() is that call); RunToolProcess runs build/bin/polar_refine (stderr
// through a file per process and call, since ctest runs the tests in parallel).
//
#ifndef FAR_POLAR_TESTS_TOOL_RUN_H
#define FAR_POLAR_TESTS_TOOL_RUN_H

#include "far_polar/polarRefineTool.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace far_polar {
namespace test {

struct ToolRun {
    int status;
    std::string out, err;
};

/// The words of \p args (split at spaces; the tests' paths have none).
inline std::vector<std::string> SplitWords(std::string const& args) {
    std::vector<std::string> words;
    std::istringstream in(args);
    for (std::string w; in >> w;)
        words.push_back(w);
    return words;
}

/// Runs `polar_refine ARGS` (a space-separated word list) in process:
/// far_polar::RunPolarRefine() and what it printed.
inline ToolRun RunTool(std::string const& args) {
    std::ostringstream out, err;
    ToolRun r;
    r.status = RunPolarRefine(SplitWords(args), out, err);
    r.out = out.str();
    r.err = err.str();
    return r;
}

/// Runs build/bin/polar_refine ARGS (a shell word list) as a process.
inline ToolRun RunToolProcess(std::string const& args) {
    static int calls = 0;
    std::string errPath = testing::TempDir() + "/polar_refine." + std::to_string(getpid()) + "." +
                          std::to_string(calls++) + ".err";
    std::string cmd =
        std::string(FAR_POLAR_BINARY_DIR) + "/bin/polar_refine " + args + " 2>" + errPath;
    ToolRun r;
    FILE* p = popen(cmd.c_str(), "r");
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0)
        r.out.append(buf, n);
    int st = pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    std::ifstream e(errPath);
    std::stringstream ss;
    ss << e.rdbuf();
    r.err = ss.str();
    std::remove(errPath.c_str());
    return r;
}

/// Whether a file exists (and can be opened).
inline bool Exists(std::string const& path) {
    return std::ifstream(path).good();
}

/// polar_refine ARGS must fail: exit status 2, one stderr line containing
/// \p expect, and no file at \p out.
inline void ExpectRefused(std::string const& args, std::string const& expect,
                          std::string const& out) {
    ToolRun r = RunTool(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find(expect), std::string::npos) << args << " -> " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(Exists(out)) << args;
}

}  // namespace test
}  // namespace far_polar

#endif  // FAR_POLAR_TESTS_TOOL_RUN_H
