//
// far_polar tests -- byte-level edits of stencil files, written from
// docs/stencil-format.md alone (no far_polar code): the tampering both
// stencilIO_test (far_polar's reader) and consumeStencils_test (the
// OpenSubdiv-only consumer) must refuse.
//
#ifndef FAR_POLAR_TESTS_STENCIL_FILE_BYTES_H
#define FAR_POLAR_TESTS_STENCIL_FILE_BYTES_H

#include <cstdint>
#include <fstream>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace far_polar {
namespace test {

inline std::vector<unsigned char> Slurp(std::string const& path) {
    std::ifstream f(path, std::ios::binary);
    return std::vector<unsigned char>(std::istreambuf_iterator<char>(f),
                                      std::istreambuf_iterator<char>());
}

inline void Spit(std::string const& path, std::vector<unsigned char> const& bytes) {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<char const*>(bytes.data()), (std::streamsize)bytes.size());
}

/// Independent bitwise CRC-32 (IEEE, as zlib's crc32(crc, p, n)).
inline uint32_t Crc(unsigned char const* p, size_t n, uint32_t crc = 0) {
    uint32_t c = ~crc;
    for (size_t i = 0; i < n; ++i) {
        c ^= p[i];
        for (int k = 0; k < 8; ++k)
            c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1)));
    }
    return ~c;
}
inline void Put32(std::vector<unsigned char>& b, size_t at, uint32_t v) {
    if (at + 4 > b.size())
        throw std::out_of_range("Put32 past the end");
    for (int i = 0; i < 4; ++i)
        b[at + i] = (unsigned char)(v >> (8 * i));
}
inline void Put64(std::vector<unsigned char>& b, size_t at, uint64_t v) {
    if (at + 8 > b.size())
        throw std::out_of_range("Put64 past the end");
    for (int i = 0; i < 8; ++i)
        b[at + i] = (unsigned char)(v >> (8 * i));
}
inline uint32_t Get32(std::vector<unsigned char> const& b, size_t at) {
    if (at + 4 > b.size())
        throw std::out_of_range("Get32 past the end");
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
        v |= uint32_t(b[at + i]) << (8 * i);
    return v;
}

/// Version 2's and 3's CRC: bytes [0, 24) then [28, end) (everything but the field).
inline void Reseal(std::vector<unsigned char>& b) {
    Put32(b, 24, Crc(b.data() + 28, b.size() - 28, Crc(b.data(), 24)));
}
/// Version 1's CRC: bytes [28, end) only.
inline void ResealVersion1(std::vector<unsigned char>& b) {
    Put32(b, 24, Crc(b.data() + 28, b.size() - 28));
}

// Header fields (byte offsets).
constexpr size_t kVersionAt = 8, kPrecisionAt = 12, kFileSizeAt = 16, kLayoutAt = 28, kLevelAt = 32,
                 kNumControlAt = 36, kBufferSizeAt = 40, kOutputOffsetAt = 44, kNumOutputAt = 48,
                 kNumTablesAt = 52, kHasLimitAt = 56, kNumFacesAt = 60, kNumFaceVerticesAt = 64,
                 kReservedAt = 68;         // version 1 and 2: reserved, 0
constexpr size_t kNumFVarChannelsAt = 68;  // version 3: channel sections after the topology

/// Where the tables (and the limit table) of a file start: its 20-byte records.
inline std::vector<size_t> TableStarts(std::vector<unsigned char> const& b) {
    uint32_t precision = Get32(b, kPrecisionAt);
    uint32_t n = Get32(b, kNumTablesAt) + Get32(b, kHasLimitAt);
    std::vector<size_t> starts;
    size_t pos = 72;
    for (uint32_t t = 0; t < n; ++t) {
        starts.push_back(pos);
        uint32_t ns = Get32(b, pos), nw = Get32(b, pos + 16);
        uint32_t weightArrays = t < Get32(b, kNumTablesAt) ? 1 : 3;
        pos += 20 + 8 * (size_t)ns + (4 + weightArrays * precision) * (size_t)nw;
    }
    starts.push_back(pos);  // the topology
    return starts;
}

/// Where a file's face-varying channel sections (version 3) are, as the
/// document describes them: each 32-byte record, its control values
/// (f64[width * numControlValues]), its tables, its value indices
/// (i32[numFaceVertices]); \p end is where the last section ends (the file's
/// end for a well-formed file).
struct ChannelSection {
    size_t record = 0, controlValues = 0, valueIndices = 0;
    std::vector<size_t> tables;  ///< each table's 20-byte record
    uint32_t width = 0, numControl = 0, bufferSize = 0, outputOffset = 0, numOutput = 0,
             numTables = 0;
};
inline std::vector<ChannelSection> ChannelSections(std::vector<unsigned char> const& b,
                                                   size_t* end = nullptr) {
    uint32_t precision = Get32(b, kPrecisionAt);
    uint32_t numFaces = Get32(b, kNumFacesAt), numFaceVerts = Get32(b, kNumFaceVerticesAt);
    size_t pos = TableStarts(b).back() + 5 * (size_t)numFaces + 4 * (size_t)numFaceVerts;
    std::vector<ChannelSection> out;
    uint32_t n = Get32(b, kVersionAt) >= 3 ? Get32(b, kNumFVarChannelsAt) : 0;
    for (uint32_t c = 0; c < n; ++c) {
        ChannelSection s;
        s.record = pos;
        s.width = Get32(b, pos);
        s.numControl = Get32(b, pos + 8);
        s.bufferSize = Get32(b, pos + 12);
        s.outputOffset = Get32(b, pos + 16);
        s.numOutput = Get32(b, pos + 20);
        s.numTables = Get32(b, pos + 24);
        s.controlValues = pos + 32;
        pos = s.controlValues + 8 * (size_t)s.width * s.numControl;
        for (uint32_t t = 0; t < s.numTables; ++t) {
            s.tables.push_back(pos);
            uint32_t ns = Get32(b, pos), nw = Get32(b, pos + 16);
            pos += 20 + 8 * (size_t)ns + (4 + precision) * (size_t)nw;
        }
        s.valueIndices = pos;
        pos += 4 * (size_t)numFaceVerts;
        out.push_back(s);
    }
    if (end)
        *end = pos;
    return out;
}

/// \p b (version 3) without its channel sections, as version \p version
/// (1 or 2: the same layout without channels, field 68 reserved), sealed as
/// that version.
inline std::vector<unsigned char> AsOldVersion(std::vector<unsigned char> const& b,
                                               uint32_t version) {
    std::vector<ChannelSection> c = ChannelSections(b);
    std::vector<unsigned char> out(b.begin(), c.empty() ? b.end() : b.begin() + (long)c[0].record);
    Put32(out, kVersionAt, version);
    Put32(out, kReservedAt, 0);
    Put64(out, kFileSizeAt, out.size());
    if (version == 1)
        ResealVersion1(out);
    else
        Reseal(out);
    return out;
}

/// Cuts table \p t out of the chain (numTables, fileSize follow), unsealed.
inline std::vector<unsigned char> WithoutTable(std::vector<unsigned char> const& b, int t) {
    std::vector<size_t> s = TableStarts(b);
    std::vector<unsigned char> out(b.begin(), b.begin() + (long)s[t]);
    out.insert(out.end(), b.begin() + (long)s[t + 1], b.end());
    Put32(out, kNumTablesAt, Get32(b, kNumTablesAt) - 1);
    Put64(out, kFileSizeAt, out.size());
    return out;
}

/// A file whose CRC is right but whose meaning is not.
struct BadStencilFile {
    std::string name;      ///< what is wrong
    std::string expected;  ///< a word far_polar's error message must contain
    std::vector<unsigned char> bytes;
};

/// The semantic corruptions of \p good: a float file of the composed layout
/// (a Fourier table, then the composed table) with limit stencils, of a mesh
/// with poles, whose topology has triangles and quads.
inline std::vector<BadStencilFile> SemanticCorruptions(std::vector<unsigned char> const& good) {
    std::vector<BadStencilFile> out;
    auto add = [&](std::string name, std::string expected,
                   std::function<void(std::vector<unsigned char>&)> edit) {
        std::vector<unsigned char> b = good;
        edit(b);
        Reseal(b);
        out.push_back({std::move(name), std::move(expected), std::move(b)});
    };
    std::vector<size_t> t = TableStarts(good);
    uint32_t V0 = Get32(good, kNumControlAt);
    size_t topology = t.back();
    uint32_t numFaces = Get32(good, kNumFacesAt), numFaceVerts = Get32(good, kNumFaceVerticesAt);
    size_t flags = topology + 4 * (size_t)numFaces + 4 * (size_t)numFaceVerts;
    int quad = -1;
    for (uint32_t f = 0; f < numFaces && quad < 0; ++f)
        if (Get32(good, topology + 4 * f) == 4)
            quad = (int)f;

    add("the Fourier table's dstOffset 0 overwrites the control points", "control points",
        [&](auto& b) { Put32(b, t[0] + 12, 0); });
    add("the composed table's destination overlaps its source", "overlap", [&](auto& b) {
        uint32_t src = Get32(good, t[1] + 8), n = Get32(good, t[1] + 4);
        Put32(b, t[1] + 12, src + n - 1);
    });
    add("the composed table writes what the Fourier table wrote", "already written by table 0",
        [&](auto& b) {
            // Source: the control points alone; destination from V0 on, where the
            // Fourier table wrote the moments.
            Put32(b, t[1] + 4, V0);
            Put32(b, t[1] + 12, V0);
        });
    {
        std::vector<unsigned char> b = WithoutTable(good, 0);
        Reseal(b);
        out.push_back({"no Fourier table: the composed table reads moments no table wrote",
                       "no earlier table", std::move(b)});
    }
    add("the limit table's dstOffset is not 0", "dstOffset",
        [&](auto& b) { Put32(b, t[2] + 12, 1); });
    add("a pole-triangle flag of 2", "pole-triangle flag 2", [&](auto& b) { b[flags] = 2; });
    if (quad >= 0)
        add("a quad flagged as a pole triangle", "pole-triangle flag of 1",
            [&](auto& b) { b[flags + quad] = 1; });
    add("layout 3", "layout 3", [&](auto& b) { Put32(b, kLayoutAt, 3); });
    if (Get32(good, kVersionAt) < 3)
        add("a reserved field set", "reserved", [&](auto& b) { Put32(b, kReservedAt, 1); });
    else  // one channel more than the file holds
        add("numFVarChannels one above the channel sections",
            "channel " + std::to_string(Get32(good, kNumFVarChannelsAt)),
            [&](auto& b) { Put32(b, kNumFVarChannelsAt, Get32(good, kNumFVarChannelsAt) + 1); });
    add("level 2^31", "level", [&](auto& b) { Put32(b, kLevelAt, 0x80000000u); });
    add("level 13, above any level far_polar refines to", "level 13",
        [&](auto& b) { Put32(b, kLevelAt, 13); });
    add("hasLimit 2", "hasLimit", [&](auto& b) { Put32(b, kHasLimitAt, 2); });
    add("output range beyond the buffer", "exceed the buffer",
        [&](auto& b) { Put32(b, kOutputOffsetAt, Get32(good, kBufferSizeAt)); });
    return out;
}

/// The semantic corruptions of channel 0 of \p good (a version-3 file with
/// a channel of a mesh with poles, composed layout: the channel's Fourier
/// table, then its composed table), sealed.
inline std::vector<BadStencilFile> ChannelCorruptions(std::vector<unsigned char> const& good) {
    std::vector<BadStencilFile> out;
    auto add = [&](std::string name, std::string expected,
                   std::function<void(std::vector<unsigned char>&)> edit) {
        std::vector<unsigned char> b = good;
        edit(b);
        Reseal(b);
        out.push_back({std::move(name), std::move(expected), std::move(b)});
    };
    ChannelSection c = ChannelSections(good).at(0);
    add("channel width 0", "width 0", [&](auto& b) { Put32(b, c.record, 0); });
    add("channel fvarInterpolation 6", "fvarInterpolation 6",
        [&](auto& b) { Put32(b, c.record + 4, 6); });
    add("channel reserved field set", "channel 0 reserved",
        [&](auto& b) { Put32(b, c.record + 28, 1); });
    add("channel without control values", "no control values",
        [&](auto& b) { Put32(b, c.record + 8, 0); });
    add("channel level-L values beyond its buffer", "exceed its buffer",
        [&](auto& b) { Put32(b, c.record + 16, c.bufferSize); });
    add("a channel control value NaN", "not finite",
        [&](auto& b) { Put64(b, c.controlValues + 8, 0x7ff8000000000000ull); });
    add("channel table 0 writes onto its control values", "channel 0 table 0 destination",
        [&](auto& b) { Put32(b, c.tables.at(0) + 12, 0); });
    add("channel table 1 reads what no table wrote", "channel 0 table 1 reads", [&](auto& b) {
        // Source: from the control values on, one element past what
        // table 0 wrote (the composed table's span is control | moments).
        Put32(b, c.tables.at(1) + 4, Get32(good, c.tables.at(1) + 4) + 1);
    });
    add("a channel value index past the level-L values", "value index",
        [&](auto& b) { Put32(b, c.valueIndices, c.numOutput); });
    add("a negative channel value index", "value index",
        [&](auto& b) { Put32(b, c.valueIndices + 4, 0xffffffffu); });
    return out;
}

}  // namespace test
}  // namespace far_polar

#endif  // FAR_POLAR_TESTS_STENCIL_FILE_BYTES_H
