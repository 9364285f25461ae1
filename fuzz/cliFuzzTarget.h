//
// far_polar fuzzing -- the polar_refine command line, in process: the fuzz
// input is split into arguments and an OBJ, and polar_refine's own main()
// (compiled into the target as polar_refine_main, its exit() an exception:
// cliExit.h) runs on them.
//
// Input: arguments separated by '\n', then a NUL byte, then the OBJ text (a
// small cap is used when there is no NUL). Paths are never the fuzzer's: a
// positional argument becomes the OBJ's path, the value of --out or
// --stencils a file in a private directory, and "--max-memory 16" is
// appended, so that no input refines for long.
//
// The contract checked: exit status 0, or 2 with exactly one line on stderr
// and no file left in the output directory; anything else (another status,
// an exception out of main, a crash or sanitizer report) is a finding.
//
#ifndef FAR_POLAR_CLI_FUZZ_TARGET_H
#define FAR_POLAR_CLI_FUZZ_TARGET_H

#include "cliExitType.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

int polar_refine_main(int argc, char** argv);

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

inline std::string ReadAll(std::string const& path) {
    std::string s;
    if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
        char buf[4096];
        size_t n;
        while ((n = std::fread(buf, 1, sizeof buf, f)) > 0)
            s.append(buf, n);
        std::fclose(f);
    }
    return s;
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
    std::vector<std::string> args = Arguments(text, objPath);
    args.insert(args.begin(), "polar_refine");
    std::vector<char*> argv;
    for (std::string& a : args)
        argv.push_back(&a[0]);
    argv.push_back(nullptr);

    // stdout and stderr of the call into files
    std::string const errPath = WorkDir() + "/stderr", outPath = WorkDir() + "/stdout";
    std::fflush(stdout);
    std::fflush(stderr);
    int savedOut = dup(1), savedErr = dup(2);
    int fo = open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    int fe = open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    dup2(fo, 1);
    dup2(fe, 2);
    close(fo);
    close(fe);
    int status = -1;
    std::string escaped;
    try {
        status = polar_refine_main((int)args.size(), argv.data());
    } catch (Exit const& e) {
        status = e.code;
    } catch (std::exception const& e) {
        escaped = e.what();
    } catch (...) {
        escaped = "unknown exception";
    }
    std::fflush(stdout);
    std::fflush(stderr);
    dup2(savedOut, 1);
    dup2(savedErr, 2);
    close(savedOut);
    close(savedErr);
    std::string err = ReadAll(errPath);
    if (!escaped.empty())
        Finding("exception out of polar_refine's main:", escaped);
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
