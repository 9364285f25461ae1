//
// far_polar fuzzing -- the stencil-file reader (far_polar/stencilIO.h), shared
// by the libFuzzer target stencil_fuzz.cpp and the corpus replay in
// tests/robustness_test.cpp.
//
// Bytes -> a file -> ReadStencilFileInfo, ReadStencils<float|double> ->
// EvaluateStencilFile and EvaluateStencilFileChannel for every face-varying
// channel. So that mutations get past the checksum, the input's fileSize and
// CRC-32 fields are set to what the bytes hold (the CRC of the version the
// bytes state) when its first byte is odd (even: the bytes as they are, the
// checksum checks themselves).
// far_polar::Error is the expected outcome of a malformed file; anything else
// is a finding and aborts: a crash or sanitizer report (a read past a table),
// another exception, a multi-line message, an evaluated buffer of the wrong
// size. (Finite weights may still overflow when chained: not a finding.)
//
#ifndef FAR_POLAR_STENCIL_FUZZ_TARGET_H
#define FAR_POLAR_STENCIL_FUZZ_TARGET_H

#include "far_polar/error.h"
#include "far_polar/stencilIO.h"

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

namespace far_polar_stencil_fuzz {

constexpr size_t kMaxInputBytes = 1 << 16;
constexpr int64_t kMaxBufferElements = 1 << 16;

[[noreturn]] inline void Finding(char const* what, std::string const& detail = std::string()) {
    std::fprintf(stderr, "far_polar stencil fuzz finding: %s %s\n", what, detail.c_str());
    std::abort();
}

inline uint32_t Crc32(unsigned char const* p, size_t n, uint32_t crc = 0) {
    uint32_t c = ~crc;
    for (size_t i = 0; i < n; ++i) {
        c ^= p[i];
        for (int k = 0; k < 8; ++k)
            c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return c ^ 0xFFFFFFFFu;
}

/// Header fields fileSize (offset 16, u64) and crc32 (offset 24) made
/// consistent with the bytes (docs/stencil-format.md): for version 1 the CRC
/// of bytes [28, size), for any other version that of [0, 24) and [28, size).
inline void FixChecksum(std::string& bytes) {
    if (bytes.size() < 28)
        return;
    uint64_t size = bytes.size();
    for (int i = 0; i < 8; ++i)
        bytes[16 + i] = (char)((size >> (8 * i)) & 0xFF);
    auto const* d = reinterpret_cast<unsigned char const*>(bytes.data());
    uint32_t version =
        uint32_t(d[8]) | uint32_t(d[9]) << 8 | uint32_t(d[10]) << 16 | uint32_t(d[11]) << 24;
    uint32_t crc = Crc32(d + 28, size - 28, version == 1 ? 0 : Crc32(d, 24));
    for (int i = 0; i < 4; ++i)
        bytes[24 + i] = (char)((crc >> (8 * i)) & 0xFF);
}

template <typename REAL>
void ReadAndEvaluate(std::string const& path) {
    far_polar::StencilFileReal<REAL> file = far_polar::ReadStencils<REAL>(path);
    if (file.chain.bufferSize < 0 || file.chain.bufferSize > kMaxBufferElements)
        return;  // valid but too large to evaluate quickly
    std::vector<REAL> control(3 * (size_t)file.chain.numControlVertices);
    for (size_t i = 0; i < control.size(); ++i)
        control[i] = REAL(std::sin(0.7 * double(i)));
    std::vector<REAL> buffer = far_polar::EvaluateStencilFile(file, control);
    if (buffer.size() != 3 * (size_t)file.chain.bufferSize)
        Finding("evaluated buffer of the wrong size");
    for (size_t c = 0; c < file.fvarChannels.size(); ++c) {
        auto const& ch = file.fvarChannels[c];
        if (ch.chain.bufferSize > kMaxBufferElements || ch.width > 8)
            continue;  // valid but too large to evaluate quickly
        std::vector<REAL> values = far_polar::EvaluateStencilFileChannel(file, (int)c);
        if (values.size() != (size_t)ch.width * (size_t)ch.chain.numOutputVertices)
            Finding("evaluated channel of the wrong size");
        if (ch.valueIndices.size() != file.faceVertices.size())
            Finding("channel value topology of the wrong size");
    }
}

/// One input; returns 0 (libFuzzer's convention).
inline int RunOne(uint8_t const* data, size_t size) {
    if (size > kMaxInputBytes)
        return 0;
    std::string bytes(reinterpret_cast<char const*>(data), size);
    if (!bytes.empty() && (bytes[0] & 1)) {
        bytes.erase(0, 1);
        FixChecksum(bytes);
    }
    static std::string const path = [] {
        char const* dir = std::getenv("TMPDIR");
        return std::string(dir && *dir ? dir : "/tmp") + "/far_polar_stencil_fuzz." +
               std::to_string((long)getpid()) + ".fps";
    }();
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f)
        Finding("cannot write", path);
    if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size())
        Finding("cannot write", path);
    std::fclose(f);
    try {
        far_polar::StencilFileInfo info = far_polar::ReadStencilFileInfo(path);
        if (info.precision == far_polar::StencilPrecision::Double)
            ReadAndEvaluate<double>(path);
        else
            ReadAndEvaluate<float>(path);
    } catch (far_polar::Error const& e) {
        std::string what = e.what();
        if (what.find('\n') != std::string::npos)
            Finding("multi-line error", what);
    } catch (std::exception const& e) {
        Finding("unexpected exception", e.what());
    }
    std::remove(path.c_str());
    return 0;
}

}  // namespace far_polar_stencil_fuzz

#endif
