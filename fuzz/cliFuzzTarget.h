//
// far_polar fuzzing -- the polar_refine command line, in process: the fuzz
// input is split into arguments and an OBJ, and far_polar::RunPolarRefine()
// (what polar_refine's main() calls) runs on them.
//
// Input: arguments separated by '\n', then a NUL byte, then the OBJ text (a
// small cap is used when there is no NUL). Paths are never the fuzzer's: a
// positional argument becomes the OBJ's path, the value of --out or
// --stencils a file in a private directory, and "--max-memory 16" is
// appended, so that no input refines for long.
//
// The contract checked: exit status 0, or 2 with exactly one line on stderr
// and no file left in the output directory; anything else (another status,
// an exception out of RunPolarRefine, a crash or sanitizer report) is a finding.
//
#ifndef FAR_POLAR_CLI_FUZZ_TARGET_H
#define FAR_POLAR_CLI_FUZZ_TARGET_H

#include "far_polar/polarRefineTool.h"

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

namespace far_polar_cli_fuzz {

constexpr size_t kMaxInputBytes = 1 << 14;
constexpr size_t kMaxArgs = 24;

[[noreturn]] inline void Finding(char const* what, std::string const& detail = std::string()) {
    std::fprintf(stderr, "far_polar cli fuzz finding: %s %s\n", what, detail.c_str());
    std::abort();
}

inline std::string const& WorkDir() {
    static std::string const dir = [] {
        char const* base = std::getenv("TMPDIR");
        std::string d = std::string(base && *base ? base : "/tmp") + "/far_polar_cli_fuzz." +
                        std::to_string((long)getpid());
        mkdir(d.c_str(), 0700);
        mkdir((d + "/out").c_str(), 0700);
        return d;
    }();
    return dir;
}

inline std::vector<std::string> OutEntries() {
    std::vector<std::string> names;
    if (DIR* d = opendir((WorkDir() + "/out").c_str())) {
        while (dirent* e = readdir(d))
            if (std::strcmp(e->d_name, ".") && std::strcmp(e->d_name, ".."))
                names.push_back(e->d_name);
        closedir(d);
    }
    return names;
}

inline void ClearOut() {
    for (std::string const& n : OutEntries())
        std::remove((WorkDir() + "/out/" + n).c_str());
}

/// The command line of an input (without argv[0]), paths replaced.
inline std::vector<std::string> Arguments(std::string const& text, std::string const& objPath) {
    std::vector<std::string> args;
    size_t i = 0;
    while (i <= text.size() && args.size() < kMaxArgs) {
        size_t j = text.find('\n', i);
        if (j == std::string::npos)
            j = text.size();
        args.push_back(text.substr(i, std::min<size_t>(j - i, 256)));
        i = j + 1;
    }
    std::string const out = WorkDir() + "/out/";
    for (size_t k = 0; k < args.size(); ++k) {
        std::string const prev = k ? args[k - 1] : std::string();
        if (prev == "--out")
            args[k] = out + "mesh.obj";
        else if (prev == "--stencils")
            args[k] = out + "tables.fps";
        else if (prev == "--level" || prev == "--max-memory" || prev == "--scheme" ||
                 prev == "--precision")
            continue;
        else if (args[k].empty() || args[k][0] != '-')
            args[k] = objPath;
    }
    args.push_back("--max-memory");
    args.push_back("16");
    return args;
}

inline char const* kDefaultObj =
    "v 0 0 1\nv 1 0 0.5\nv 0 1 0.5\nv -1 0 0.5\nv 0 -1 0.5\n"
    "v 2 0 0\nv 0 2 0\nv -2 0 0\nv 0 -2 0\n"
    "f 1 2 3\nf 1 3 4\nf 1 4 5\nf 1 5 2\n"
    "f 2 6 7 3\nf 3 7 8 4\nf 4 8 9 5\nf 5 9 6 2\n";

/// Runs one command line; returns 0 (libFuzzer's convention).
inline int RunOne(uint8_t const* data, size_t size) {
    if (size > kMaxInputBytes)
        return 0;
    std::string bytes(reinterpret_cast<char const*>(data), size);
    size_t nul = bytes.find('\0');
    std::string text = nul == std::string::npos ? bytes : bytes.substr(0, nul);
    std::string obj = nul == std::string::npos ? std::string(kDefaultObj) : bytes.substr(nul + 1);
    std::string const objPath = WorkDir() + "/in.obj";
    if (std::FILE* f = std::fopen(objPath.c_str(), "wb")) {
        std::fwrite(obj.data(), 1, obj.size(), f);
        std::fclose(f);
    }
    std::vector<std::string> const args = Arguments(text, objPath);
    std::ostringstream out, errStream;
    int status = -1;
    std::string escaped;
    try {
        status = far_polar::RunPolarRefine(args, out, errStream);
    } catch (std::exception const& e) {
        escaped = e.what();
    } catch (...) {
        escaped = "unknown exception";
    }
    std::string const err = errStream.str();
    if (!escaped.empty())
        Finding("exception out of RunPolarRefine:", escaped);
    if (status != 0 && status != 2)
        Finding("exit status", std::to_string(status) + "; stderr: " + err.substr(0, 500));
    if (status == 2) {
        if (std::count(err.begin(), err.end(), '\n') != 1)
            Finding("failure without exactly one line on stderr:", err.substr(0, 500));
        if (!OutEntries().empty())
            Finding("a failed run left a file behind:", OutEntries()[0]);
    }
    ClearOut();
    return 0;
}

}  // namespace far_polar_cli_fuzz

#endif
