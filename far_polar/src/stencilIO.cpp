//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// Stencil files (docs/stencil-format.md): a chain of Far stencil tables, each
// with its source and destination offsets in one buffer, optional limit
// stencils, the level-L topology and the face-varying channels (each its own
// chain, control values and value topology), little-endian, protected by a
// CRC-32.
//
#include "far_polar/stencilIO.h"

#include "farTables.h"
#include "far_polar/error.h"
#include "far_polar/polarLimit.h"
#include "far_polar/sparseRows.h"

#include <unistd.h>
#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <type_traits>

namespace far_polar {

namespace {

namespace Far = OpenSubdiv::Far;

constexpr char kMagic[8] = {'F', 'P', 'S', 'T', 'E', 'N', 'C', 'L'};
// Version 3: face-varying channel sections after the topology, counted by
// header field 68 (reserved, 0, before). Version 2: the CRC covers every byte
// but its own field. Version 1 (far_polar 0.1) is version 2's layout with a
// CRC of bytes [28, fileSize) only; it is still read (the fields it leaves out
// are each checked by value, see fileCrc()).
constexpr uint32_t kVersion = 3;
constexpr uint32_t kOldestVersion = 1;
constexpr uint32_t kFirstVersionWithChannels = 3;
constexpr size_t kHeaderSize = 72;
constexpr size_t kCrcField = 24;  // the u32 crc32 field: bytes [24, 28)
constexpr size_t kTableHeaderSize = 20;
constexpr size_t kChannelHeaderSize = 32;
constexpr uint32_t kMaxChannelWidth = 64;

static_assert(std::numeric_limits<float>::is_iec559 && std::numeric_limits<double>::is_iec559,
              "stencil files store IEEE 754 weights");

// ---------------------------------------------------------------------------
// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, as zlib's crc32()).
// \p crc continues an earlier value, as zlib's crc32(crc, data, n) does.
uint32_t crc32(unsigned char const* data, size_t n, uint32_t crc = 0) {
    static std::array<uint32_t, 256> const table = [] {
        std::array<uint32_t, 256> t{};
        for (uint32_t i = 0; i < 256; ++i) {
            uint32_t c = i;
            for (int k = 0; k < 8; ++k)
                c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            t[i] = c;
        }
        return t;
    }();
    uint32_t c = crc ^ 0xFFFFFFFFu;
    for (size_t i = 0; i < n; ++i)
        c = table[(c ^ data[i]) & 0xFF] ^ (c >> 8);
    return c ^ 0xFFFFFFFFu;
}

// The CRC a file of \p version must carry. Version 2: bytes [0, 24) then
// [28, size), i.e. magic, version, precision and fileSize too. Version 1:
// [28, size) only; its magic, version and precision are checked by value and
// fileSize against the file's length, and a precision that disagrees with the
// weights cannot add up to the file's length, so a version-1 file is still read.
uint32_t fileCrc(unsigned char const* data, size_t size, uint32_t version) {
    uint32_t tail = kCrcField + 4;
    if (version == 1)
        return crc32(data + tail, size - tail);
    return crc32(data + tail, size - tail, crc32(data, kCrcField));
}

// ---------------------------------------------------------------------------
// Little-endian encoding, independent of the host's byte order.
class Writer {
public:
    void u8(uint8_t v) { _bytes.push_back(v); }
    void u32(uint32_t v) {
        for (int i = 0; i < 4; ++i)
            _bytes.push_back((unsigned char)(v >> (8 * i)));
    }
    void u64(uint64_t v) {
        for (int i = 0; i < 8; ++i)
            _bytes.push_back((unsigned char)(v >> (8 * i)));
    }
    void i32(int v) { u32((uint32_t)v); }
    void real(float v) {
        uint32_t b;
        std::memcpy(&b, &v, 4);
        u32(b);
    }
    void real(double v) {
        uint64_t b;
        std::memcpy(&b, &v, 8);
        u64(b);
    }
    template <typename T>
    void array(std::vector<T> const& v) {
        for (T x : v) {
            if constexpr (std::is_floating_point<T>::value)
                real(x);
            else
                i32(x);
        }
    }
    void bytes(void const* p, size_t n) {
        auto c = static_cast<unsigned char const*>(p);
        _bytes.insert(_bytes.end(), c, c + n);
    }
    void patch32(size_t at, uint32_t v) {
        for (int i = 0; i < 4; ++i)
            _bytes[at + i] = (unsigned char)(v >> (8 * i));
    }
    void patch64(size_t at, uint64_t v) {
        for (int i = 0; i < 8; ++i)
            _bytes[at + i] = (unsigned char)(v >> (8 * i));
    }
    std::vector<unsigned char>& data() { return _bytes; }

private:
    std::vector<unsigned char> _bytes;
};

// Bounded reader: every access is checked against the end of the data first,
// so a truncated or lying file is refused before anything is read or allocated.
class Reader {
public:
    Reader(unsigned char const* p, size_t n, std::string const& name) : _p(p), _n(n), _name(name) {}

    [[noreturn]] void fail(std::string const& problem) const { throw Error(_name, 0, problem); }

    size_t pos() const { return _pos; }
    size_t remaining() const { return _n - _pos; }

    void need(uint64_t bytes, char const* what) const {
        if (bytes > remaining())
            fail(std::string("truncated: ") + what + " needs " + std::to_string(bytes) +
                 " bytes at offset " + std::to_string(_pos) + ", " + std::to_string(remaining()) +
                 " left");
    }
    uint32_t u32(char const* what) {
        need(4, what);
        uint32_t v = 0;
        for (int i = 0; i < 4; ++i)
            v |= uint32_t(_p[_pos + i]) << (8 * i);
        _pos += 4;
        return v;
    }
    uint64_t u64(char const* what) {
        need(8, what);
        uint64_t v = 0;
        for (int i = 0; i < 8; ++i)
            v |= uint64_t(_p[_pos + i]) << (8 * i);
        _pos += 8;
        return v;
    }
    // A count or offset: a u32 that must fit a (non-negative) int.
    int count(char const* what) {
        uint32_t v = u32(what);
        if (v > (uint32_t)std::numeric_limits<int>::max())
            fail(std::string(what) + " " + std::to_string(v) + " is above 2^31-1");
        return (int)v;
    }
    std::vector<int> ints(int n, char const* what) {
        need(uint64_t(n) * 4, what);
        std::vector<int> v(n);
        for (int i = 0; i < n; ++i)
            v[i] = (int)u32(what);
        return v;
    }
    template <typename REAL>
    std::vector<REAL> reals(int n, char const* what) {
        need(uint64_t(n) * sizeof(REAL), what);
        std::vector<REAL> v(n);
        for (int i = 0; i < n; ++i) {
            if constexpr (sizeof(REAL) == 4) {
                uint32_t b = u32(what);
                std::memcpy(&v[i], &b, 4);
            } else {
                uint64_t b = u64(what);
                std::memcpy(&v[i], &b, 8);
            }
            if (!std::isfinite(v[i]))
                fail(std::string(what) + " " + std::to_string(i) + " is not finite");
        }
        return v;
    }
    std::vector<uint8_t> bytes(int n, char const* what) {
        need(uint64_t(n), what);
        std::vector<uint8_t> v(_p + _pos, _p + _pos + n);
        _pos += n;
        return v;
    }

private:
    unsigned char const* _p;
    size_t _n;
    size_t _pos = 0;
    std::string _name;
};

// ---------------------------------------------------------------------------
// The reader, shared by ReadStencils() and the check WriteStencils() makes on
// its own bytes, in the order of docs/stencil-format.md's checks: the fixed
// header, the CRC, the tables against a record of which buffer elements hold
// values, the limit table, the topology. With build = false nothing but the
// header fields is kept.

// The fixed header: magic, version, precision, sizes against the file, field
// ranges. The CRC is checked by checkCrc().
StencilFileInfo parseHeader(Reader& in, unsigned char const* data, size_t size, uint32_t* crc,
                            int* numFaceVertices) {
    in.need(kHeaderSize, "the header");
    if (std::memcmp(data, kMagic, 8) != 0)
        in.fail("not a far_polar stencil file (bad magic)");
    in.bytes(8, "magic");
    StencilFileInfo info;
    uint32_t version = in.u32("version");
    if (version < kOldestVersion || version > kVersion)
        in.fail("unsupported version " + std::to_string(version) + " (this reader reads " +
                std::to_string(kOldestVersion) + " to " + std::to_string(kVersion) + ")");
    info.version = version;
    uint32_t precision = in.u32("precision");
    if (precision != 4 && precision != 8)
        in.fail("invalid precision " + std::to_string(precision) + " (4 float, 8 double)");
    info.precision = StencilPrecision(precision);
    info.fileSize = in.u64("file size");
    if (info.fileSize != size)
        in.fail("file size field says " + std::to_string(info.fileSize) + " bytes, the file has " +
                std::to_string(size) + (info.fileSize > size ? " (truncated)" : ""));
    *crc = in.u32("crc");
    uint32_t layout = in.u32("layout");
    if (layout > 2)
        in.fail("invalid layout " + std::to_string(layout) +
                " (0 composed, 1 flattened, 2 per-level)");
    info.layout = StencilFileLayout(layout);
    info.level = in.count("level");
    if (info.level > PolarRefiner::kMaxLevel)
        in.fail("level " + std::to_string(info.level) + " is above the highest level " +
                std::to_string(PolarRefiner::kMaxLevel));
    info.numControlVertices = in.count("numControlVertices");
    info.bufferSize = in.count("bufferSize");
    info.outputOffset = in.count("outputOffset");
    info.numOutputVertices = in.count("numOutputVertices");
    info.numTables = in.count("numTables");
    uint32_t hasLimit = in.u32("hasLimit");
    if (hasLimit > 1)
        in.fail("invalid hasLimit " + std::to_string(hasLimit) + " (0 or 1)");
    info.hasLimit = hasLimit == 1;
    info.numFaces = in.count("numFaces");
    *numFaceVertices = in.count("numFaceVertices");
    if (version >= kFirstVersionWithChannels) {
        info.numFVarChannels = in.count("numFVarChannels");
        if (uint64_t(info.numFVarChannels) > size / kChannelHeaderSize)
            in.fail("numFVarChannels " + std::to_string(info.numFVarChannels) +
                    " channel sections cannot fit a " + std::to_string(size) + "-byte file");
    } else {
        uint32_t reserved = in.u32("reserved");
        if (reserved != 0)
            in.fail("reserved header field is " + std::to_string(reserved) + ", not 0");
    }
    if (info.numControlVertices < 1)
        in.fail("no control vertices");
    if (info.bufferSize < info.numControlVertices)
        in.fail("bufferSize " + std::to_string(info.bufferSize) + " is below numControlVertices " +
                std::to_string(info.numControlVertices));
    // Every element past the control points is written by a stencil, and each
    // stencil takes at least 8 bytes (its size and offset).
    if (uint64_t(info.bufferSize - info.numControlVertices) > size / 8)
        in.fail("bufferSize " + std::to_string(info.bufferSize) +
                " cannot be filled by the stencils of a " + std::to_string(size) + "-byte file");
    if (int64_t(info.outputOffset) + info.numOutputVertices > info.bufferSize)
        in.fail("the level-L vertices [" + std::to_string(info.outputOffset) + ", " +
                std::to_string(int64_t(info.outputOffset) + info.numOutputVertices) +
                ") exceed the buffer size " + std::to_string(info.bufferSize));
    return info;
}

void checkCrc(Reader& in, unsigned char const* data, size_t size, StencilFileInfo const& info,
              uint32_t crc) {
    if (fileCrc(data, size, info.version) != crc)
        in.fail("CRC mismatch (file corrupted)");
}

// One chain's buffer as a file declares it: the vertex chain's (header
// fields) or a face-varying channel's (its section's fields). \p what names
// it in messages: "" for the vertex chain, "channel C " for a channel.
struct ChainInfo {
    int numControl = 0, bufferSize = 0, outputOffset = 0, numOutput = 0, numTables = 0;
    std::string what;
    std::string outputName = "level-L vertex";
};

ChainInfo vertexChainInfo(StencilFileInfo const& info) {
    ChainInfo c;
    c.numControl = info.numControlVertices;
    c.bufferSize = info.bufferSize;
    c.outputOffset = info.outputOffset;
    c.numOutput = info.numOutputVertices;
    c.numTables = info.numTables;
    return c;
}

// Which buffer elements hold values: the control points, then each element a
// table wrote (and which table), in evaluation order.
class BufferRecord {
public:
    explicit BufferRecord(ChainInfo const& info)
        : _numControl(info.numControl), _writer(info.bufferSize - info.numControl, -1) {}
    int GetNumControlVertices() const { return _numControl; }
    // The first element of [first, first + n) that holds no value, or -1.
    int FirstUndefined(int first, int n) const {
        for (int i = std::max(first, _numControl); i < first + n; ++i)
            if (_writer[i - _numControl] < 0)
                return i;
        return -1;
    }
    // The first element of [first, first + n) a table wrote already, or -1
    // (control points are checked separately).
    int FirstWritten(int first, int n) const {
        for (int i = std::max(first, _numControl); i < first + n; ++i)
            if (_writer[i - _numControl] >= 0)
                return i;
        return -1;
    }
    int WriterOf(int i) const { return _writer[i - _numControl]; }
    void MarkWritten(int first, int n, int table) {
        for (int i = first; i < first + n; ++i)
            _writer[i - _numControl] = table;
    }

private:
    int _numControl;
    std::vector<int> _writer;  // elements numControl .. bufferSize-1: table, -1 none
};

std::string span(int64_t first, int64_t n) {
    return "[" + std::to_string(first) + ", " + std::to_string(first + n) + ")";
}

// One table's 20-byte record and its sizes, offsets and indices (the weights
// follow; their precision is the caller's).
struct TableRecord {
    int numStencils = 0, numSources = 0, srcOffset = 0, dstOffset = 0, numWeights = 0;
    std::vector<int> sizes, offsets, indices;
};

TableRecord readTableRecord(Reader& in, ChainInfo const& info, std::string const& what) {
    TableRecord a;
    in.need(kTableHeaderSize, what.c_str());
    a.numStencils = in.count("numStencils");
    a.numSources = in.count("numSources");
    a.srcOffset = in.count("srcOffset");
    a.dstOffset = in.count("dstOffset");
    a.numWeights = in.count("numWeights");
    if (int64_t(a.srcOffset) + a.numSources > info.bufferSize)
        in.fail(what + " source span " + span(a.srcOffset, a.numSources) +
                " exceeds the buffer size " + std::to_string(info.bufferSize));
    return a;
}

// The arrays of \p a: offsets follow from the sizes, the sizes add up to
// numWeights, every index lies in the source span.
void readTableArrays(Reader& in, TableRecord& a, std::string const& what) {
    a.sizes = in.ints(a.numStencils, "sizes");
    a.offsets = in.ints(a.numStencils, "offsets");
    int64_t sum = 0;
    for (int s = 0; s < a.numStencils; ++s) {
        if (a.sizes[s] < 0)
            in.fail(what + ": negative size of stencil " + std::to_string(s));
        if (a.offsets[s] != sum)
            in.fail(what + ": offset of stencil " + std::to_string(s) + " is " +
                    std::to_string(a.offsets[s]) + ", the sizes before it add up to " +
                    std::to_string(sum));
        sum += a.sizes[s];
    }
    if (sum != a.numWeights)
        in.fail(what + ": sizes add up to " + std::to_string(sum) + ", numWeights is " +
                std::to_string(a.numWeights));
    a.indices = in.ints(a.numWeights, "indices");
    for (int k = 0; k < a.numWeights; ++k)
        if (a.indices[k] < 0 || a.indices[k] >= a.numSources)
            in.fail(what + ": index " + std::to_string(a.indices[k]) + " outside the " +
                    std::to_string(a.numSources) + " source elements");
}

// A table reads only values: control points and elements earlier tables wrote.
void checkSourceDefined(Reader& in, TableRecord const& a, BufferRecord const& buffer,
                        std::string const& what) {
    int i = buffer.FirstUndefined(a.srcOffset, a.numSources);
    if (i >= 0)
        in.fail(what + " reads buffer element " + std::to_string(i) + " of its source span " +
                span(a.srcOffset, a.numSources) + ", which no earlier table writes");
}

// Where a chain table may write: inside the buffer, not onto the control
// points, not onto its own source, not onto what an earlier table wrote.
void checkDestination(Reader& in, ChainInfo const& info, TableRecord const& a,
                      BufferRecord const& buffer, std::string const& what) {
    std::string dst = span(a.dstOffset, a.numStencils);
    if (int64_t(a.dstOffset) + a.numStencils > info.bufferSize)
        in.fail(what + " destination " + dst + " exceeds the buffer size " +
                std::to_string(info.bufferSize));
    int V0 = buffer.GetNumControlVertices();
    if (a.numStencils > 0 && a.dstOffset < V0)
        in.fail(what + " destination " + dst + " overwrites the control points [0, " +
                std::to_string(V0) + ")");
    if (a.numStencils > 0 && a.numSources > 0 && a.dstOffset < a.srcOffset + a.numSources &&
        a.srcOffset < a.dstOffset + a.numStencils)
        in.fail(what + ": source " + span(a.srcOffset, a.numSources) + " and destination " + dst +
                " overlap");
    int i = buffer.FirstWritten(a.dstOffset, a.numStencils);
    if (i >= 0)
        in.fail(what + " writes buffer element " + std::to_string(i) +
                ", already written by table " + std::to_string(buffer.WriterOf(i)));
}

template <typename REAL>
void readStages(Reader& in, ChainInfo const& info, BufferRecord& buffer, bool build,
                PolarStencilChainReal<REAL>& chain) {
    for (int t = 0; t < info.numTables; ++t) {
        std::string what = info.what + "table " + std::to_string(t);
        TableRecord a = readTableRecord(in, info, what);
        checkSourceDefined(in, a, buffer, what);
        checkDestination(in, info, a, buffer, what);
        readTableArrays(in, a, what);
        std::vector<REAL> w = in.reals<REAL>(a.numWeights, "weight");
        buffer.MarkWritten(a.dstOffset, a.numStencils, t);
        if (build) {
            StencilStageReal<REAL> stage;
            stage.table.reset(new internal::OwnedStencilTable<REAL>(
                a.numSources, std::move(a.sizes), std::move(a.offsets), std::move(a.indices),
                std::move(w)));
            stage.srcOffset = a.srcOffset;
            stage.dstOffset = a.dstOffset;
            chain.stages.push_back(std::move(stage));
        }
    }
    int i = buffer.FirstUndefined(info.outputOffset, info.numOutput);
    if (i >= 0)
        in.fail(info.what + (info.what.empty() ? "the tables" : "tables") + " leave " +
                info.outputName + " " + std::to_string(i - info.outputOffset) +
                " (buffer element " + std::to_string(i) + ") unwritten");
}

template <typename REAL>
void readLimit(Reader& in, StencilFileInfo const& info, BufferRecord const& buffer, bool build,
               PolarStencilChainReal<REAL>& chain) {
    std::string what = "the limit table";
    TableRecord a = readTableRecord(in, vertexChainInfo(info), what);
    checkSourceDefined(in, a, buffer, what);
    if (a.numStencils != info.numOutputVertices)
        in.fail("the limit table has " + std::to_string(a.numStencils) + " stencils for " +
                std::to_string(info.numOutputVertices) + " level-L vertices");
    if (a.dstOffset != 0)
        in.fail("the limit table's dstOffset is " + std::to_string(a.dstOffset) + ", must be 0");
    readTableArrays(in, a, what);
    std::vector<REAL> w = in.reals<REAL>(a.numWeights, "limit weight");
    std::vector<REAL> du = in.reals<REAL>(a.numWeights, "limit du weight");
    std::vector<REAL> dv = in.reals<REAL>(a.numWeights, "limit dv weight");
    if (build) {
        chain.limit.reset(new internal::OwnedLimitStencilTable<REAL>(
            a.numSources, a.sizes, a.offsets, a.indices, w, du, dv, {}, {}, {}));
        chain.limitSrcOffset = a.srcOffset;
    }
}

template <typename REAL>
void readTopology(Reader& in, StencilFileInfo const& info, int numFaceVertices, bool build,
                  StencilFileReal<REAL>& file) {
    std::vector<int> faceSizes = in.ints(info.numFaces, "face sizes");
    int64_t sum = 0;
    for (int f = 0; f < info.numFaces; ++f) {
        if (faceSizes[f] < 3)
            in.fail("face " + std::to_string(f) + " has " + std::to_string(faceSizes[f]) +
                    " vertices");
        sum += faceSizes[f];
    }
    if (sum != numFaceVertices)
        in.fail("face sizes add up to " + std::to_string(sum) + ", numFaceVertices is " +
                std::to_string(numFaceVertices));
    std::vector<int> faceVertices = in.ints(numFaceVertices, "face vertices");
    for (int v : faceVertices)
        if (v < 0 || v >= info.numOutputVertices)
            in.fail("face vertex " + std::to_string(v) + " outside the " +
                    std::to_string(info.numOutputVertices) + " level-L vertices");
    std::vector<uint8_t> pole = in.bytes(info.numFaces, "pole-triangle flags");
    for (int f = 0; f < info.numFaces; ++f) {
        if (pole[f] > 1)
            in.fail("invalid pole-triangle flag " + std::to_string(pole[f]) + " of face " +
                    std::to_string(f) + " (0 or 1)");
        if (pole[f] == 1 && faceSizes[f] != 3)
            in.fail("face " + std::to_string(f) + " has " + std::to_string(faceSizes[f]) +
                    " vertices but a pole-triangle flag of 1 (only triangles are)");
    }
    if (build) {
        file.faceSizes = std::move(faceSizes);
        file.faceVertices = std::move(faceVertices);
        file.poleTriangle = std::move(pole);
    }
}

// The buffer a channel section declares, checked as the header's (check 4).
void checkChainBuffer(Reader& in, ChainInfo const& c, size_t size) {
    if (c.numControl < 1)
        in.fail(c.what + "has no control values");
    if (c.bufferSize < c.numControl)
        in.fail(c.what + "bufferSize " + std::to_string(c.bufferSize) +
                " is below its numControlValues " + std::to_string(c.numControl));
    if (uint64_t(c.bufferSize - c.numControl) > size / 8)
        in.fail(c.what + "bufferSize " + std::to_string(c.bufferSize) +
                " cannot be filled by the stencils of a " + std::to_string(size) + "-byte file");
    if (int64_t(c.outputOffset) + c.numOutput > c.bufferSize)
        in.fail(c.what + "level-L values " + span(c.outputOffset, c.numOutput) +
                " exceed its buffer size " + std::to_string(c.bufferSize));
}

// Channel section \p index (version 3): its 32-byte record, control values,
// chain and value topology (one value index per face-vertex of the topology).
template <typename REAL>
void readChannel(Reader& in, int index, size_t size, int numFaceVertices, bool build,
                 StencilFileReal<REAL>& file) {
    ChainInfo c;
    c.what = "channel " + std::to_string(index) + " ";
    c.outputName = "level-L value";
    in.need(kChannelHeaderSize, ("the record of channel " + std::to_string(index)).c_str());
    uint32_t width = in.u32("width");
    if (width < 1 || width > kMaxChannelWidth)
        in.fail(c.what + "width " + std::to_string(width) + " (1 to " +
                std::to_string(kMaxChannelWidth) + " components per value)");
    uint32_t interpolation = in.u32("fvarInterpolation");
    if (interpolation > OpenSubdiv::Sdc::Options::FVAR_LINEAR_ALL)
        in.fail(c.what + "invalid fvarInterpolation " + std::to_string(interpolation) +
                " (0 none .. 5 all)");
    c.numControl = in.count("numControlValues");
    c.bufferSize = in.count("bufferSize");
    c.outputOffset = in.count("outputOffset");
    c.numOutput = in.count("numOutputValues");
    c.numTables = in.count("numTables");
    uint32_t reserved = in.u32("reserved");
    if (reserved != 0)
        in.fail(c.what + "reserved field is " + std::to_string(reserved) + ", not 0");
    checkChainBuffer(in, c, size);
    uint64_t components = uint64_t(width) * uint64_t(c.numControl);
    if (components > (uint64_t)std::numeric_limits<int>::max())
        in.fail(c.what + "has " + std::to_string(components) + " control value components");
    in.need(8 * components, "control values");
    std::vector<double> control = in.reals<double>((int)components, "control value");

    StencilFVarChannelReal<REAL> channel;
    BufferRecord buffer(c);
    readStages(in, c, buffer, build, channel.chain);
    std::vector<int> values = in.ints(numFaceVertices, "value indices");
    for (int v : values)
        if (v < 0 || v >= c.numOutput)
            in.fail(c.what + "value index " + std::to_string(v) + " outside its " +
                    std::to_string(c.numOutput) + " level-L values");
    if (build) {
        PolarStencilChainReal<REAL>& chain = channel.chain;
        chain.layout = file.chain.layout;
        chain.level = file.chain.level;
        chain.interpolationMode = PolarStencilChainReal<REAL>::Mode::INTERPOLATE_FACE_VARYING;
        chain.fvarChannel = index;
        chain.numControlVertices = c.numControl;
        chain.bufferSize = c.bufferSize;
        chain.outputOffset = c.outputOffset;
        chain.numOutputVertices = c.numOutput;
        channel.width = (int)width;
        channel.fvarInterpolation =
            OpenSubdiv::Sdc::Options::FVarLinearInterpolation(interpolation);
        channel.controlValues = std::move(control);
        channel.valueIndices = std::move(values);
        file.fvarChannels.push_back(std::move(channel));
    }
}

template <typename REAL>
StencilFileReal<REAL> parse(unsigned char const* data, size_t size, std::string const& name,
                            bool build) {
    Reader in(data, size, name);
    uint32_t crc = 0;
    int numFaceVertices = 0;
    StencilFileInfo info = parseHeader(in, data, size, &crc, &numFaceVertices);
    checkCrc(in, data, size, info, crc);
    if ((size_t)info.precision != sizeof(REAL))
        in.fail(std::string("holds ") + (sizeof(REAL) == 4 ? "double" : "float") +
                " weights; read it as " + (sizeof(REAL) == 4 ? "double" : "float"));

    StencilFileReal<REAL> file;
    PolarStencilChainReal<REAL>& chain = file.chain;
    chain.layout = info.layout;
    chain.level = info.level;
    chain.numControlVertices = info.numControlVertices;
    chain.bufferSize = info.bufferSize;
    chain.outputOffset = info.outputOffset;
    chain.numOutputVertices = info.numOutputVertices;

    BufferRecord buffer(vertexChainInfo(info));
    readStages(in, vertexChainInfo(info), buffer, build, chain);
    if (info.hasLimit)
        readLimit(in, info, buffer, build, chain);
    readTopology(in, info, numFaceVertices, build, file);
    for (int c = 0; c < info.numFVarChannels; ++c)
        readChannel(in, c, size, numFaceVertices, build, file);
    if (in.remaining() != 0)
        in.fail(std::to_string(in.remaining()) + " unexpected bytes after the " +
                (info.numFVarChannels ? "last channel" : "topology"));
    return file;
}

template <typename REAL, typename TABLE>
void writeArrays(Writer& out, TABLE const& t, int srcOffset, int dstOffset) {
    out.u32((uint32_t)t.GetNumStencils());
    out.u32((uint32_t)t.GetNumControlVertices());
    out.u32((uint32_t)srcOffset);
    out.u32((uint32_t)dstOffset);
    out.u32((uint32_t)t.GetControlIndices().size());
    out.array(t.GetSizes());
    out.array(t.GetOffsets());
    out.array(t.GetControlIndices());
    out.array(t.GetWeights());
}

template <typename REAL>
std::vector<unsigned char> serialize(StencilFileReal<REAL> const& file) {
    PolarStencilChainReal<REAL> const& chain = file.chain;
    Writer out;
    out.bytes(kMagic, 8);
    out.u32(kVersion);
    out.u32(sizeof(REAL));
    out.u64(0);  // file size, patched below
    out.u32(0);  // crc, patched below
    out.u32((uint32_t)chain.layout);
    out.u32((uint32_t)chain.level);
    out.u32((uint32_t)chain.numControlVertices);
    out.u32((uint32_t)chain.bufferSize);
    out.u32((uint32_t)chain.outputOffset);
    out.u32((uint32_t)chain.numOutputVertices);
    out.u32((uint32_t)chain.stages.size());
    out.u32(chain.limit ? 1 : 0);
    out.u32((uint32_t)file.faceSizes.size());
    out.u32((uint32_t)file.faceVertices.size());
    out.u32((uint32_t)file.fvarChannels.size());
    for (StencilStageReal<REAL> const& s : chain.stages) {
        FAR_POLAR_CHECK(s.table, "WriteStencils: null table");
        writeArrays<REAL>(out, *s.table, s.srcOffset, s.dstOffset);
    }
    if (chain.limit) {
        auto const& t = *chain.limit;
        writeArrays<REAL>(out, t, chain.limitSrcOffset, 0);
        FAR_POLAR_CHECK(t.GetDuWeights().size() == t.GetWeights().size() &&
                            t.GetDvWeights().size() == t.GetWeights().size(),
                        "WriteStencils: the limit table needs du and dv weights");
        out.array(t.GetDuWeights());
        out.array(t.GetDvWeights());
    }
    out.array(file.faceSizes);
    out.array(file.faceVertices);
    FAR_POLAR_CHECK(file.poleTriangle.size() == file.faceSizes.size(),
                    "WriteStencils: one pole-triangle flag per face");
    out.bytes(file.poleTriangle.data(), file.poleTriangle.size());
    for (StencilFVarChannelReal<REAL> const& channel : file.fvarChannels) {
        PolarStencilChainReal<REAL> const& c = channel.chain;
        FAR_POLAR_CHECK(
            channel.controlValues.size() == (size_t)channel.width * c.numControlVertices &&
                channel.valueIndices.size() == file.faceVertices.size(),
            "WriteStencils: a channel needs width values per control value and "
            "one value index per face-vertex");
        out.u32((uint32_t)channel.width);
        out.u32((uint32_t)channel.fvarInterpolation);
        out.u32((uint32_t)c.numControlVertices);
        out.u32((uint32_t)c.bufferSize);
        out.u32((uint32_t)c.outputOffset);
        out.u32((uint32_t)c.numOutputVertices);
        out.u32((uint32_t)c.stages.size());
        out.u32(0);  // reserved
        out.array(channel.controlValues);
        for (StencilStageReal<REAL> const& s : c.stages) {
            FAR_POLAR_CHECK(s.table, "WriteStencils: null table");
            writeArrays<REAL>(out, *s.table, s.srcOffset, s.dstOffset);
        }
        out.array(channel.valueIndices);
    }
    std::vector<unsigned char>& bytes = out.data();
    out.patch64(16, bytes.size());
    out.patch32(kCrcField, fileCrc(bytes.data(), bytes.size(), kVersion));
    return std::move(bytes);
}

}  // namespace

template <typename REAL>
StencilFileReal<REAL> CreateStencilFile(PolarRefiner const& refiner, int level,
                                        StencilExportOptions const& options) {
    if (level < 0)
        level = refiner.GetMaxLevel();
    FAR_POLAR_CHECK(level <= refiner.GetMaxLevel(), "CreateStencilFile: refine first");
    typename PolarStencilTableFactoryReal<REAL>::Options chainOptions;
    chainOptions.layout = options.layout;
    chainOptions.level = level;
    chainOptions.limitStencils = options.limit;
    chainOptions.dropTolerance = options.dropTolerance;
    StencilFileReal<REAL> file;
    file.chain = PolarStencilTableFactoryReal<REAL>::Create(refiner, chainOptions);
    internal::PolarLevel const& LL = refiner.GetLevelData(level);
    // The visible faces (hole faces left out, GetVisibleFaces()) with their pole flags.
    GetVisibleFaces(LL, file.faceSizes, file.faceVertices);
    for (int f = 0; f < LL.GetNumFaces(); ++f)
        if (f >= (int)LL.faceHole.size() || !LL.faceHole[f])
            file.poleTriangle.push_back(LL.poleTriangle[f]);
    if (!options.faceVarying)
        return file;
    ControlMesh const& mesh = refiner.GetControlMesh();
    for (int c = 0; c < refiner.GetNumFVarChannels(); ++c) {
        chainOptions.interpolationMode =
            PolarStencilTableFactoryReal<REAL>::Options::Mode::INTERPOLATE_FACE_VARYING;
        chainOptions.fvarChannel = c;
        chainOptions.limitStencils = false;  // vertex data only
        StencilFVarChannelReal<REAL> channel;
        channel.chain = PolarStencilTableFactoryReal<REAL>::Create(refiner, chainOptions);
        FVarChannel const& source = mesh.fvarChannels[c];
        channel.width = source.width;
        channel.fvarInterpolation = mesh.sdcOptions.GetFVarLinearInterpolation();
        channel.controlValues = source.values;
        GetVisibleFaceValues(LL, c, channel.valueIndices);
        file.fvarChannels.push_back(std::move(channel));
    }
    return file;
}

template <typename REAL>
uint64_t GetStencilFileSize(StencilFileReal<REAL> const& file) {
    auto tableBytes = [](auto const* t, int weightArrays) {
        FAR_POLAR_CHECK(t, "GetStencilFileSize: null table");
        return kTableHeaderSize + 8 * (uint64_t)t->GetNumStencils() +
               (4 + weightArrays * sizeof(REAL)) * (uint64_t)t->GetControlIndices().size();
    };
    uint64_t n = kHeaderSize;
    for (auto const& s : file.chain.stages)
        n += tableBytes(s.table.get(), 1);
    if (file.chain.limit)
        n += tableBytes(file.chain.limit.get(), 3);
    n += 5 * (uint64_t)file.faceSizes.size() + 4 * (uint64_t)file.faceVertices.size();
    for (StencilFVarChannelReal<REAL> const& c : file.fvarChannels) {
        n += kChannelHeaderSize + 8 * (uint64_t)c.controlValues.size() +
             4 * (uint64_t)c.valueIndices.size();
        for (auto const& s : c.chain.stages)
            n += tableBytes(s.table.get(), 1);
    }
    return n;
}

template <typename REAL>
void WriteStencils(std::string const& path, StencilFileReal<REAL> const& file) {
    std::vector<unsigned char> bytes = serialize(file);
    // Check what we are about to write exactly as a reader would.
    parse<REAL>(bytes.data(), bytes.size(), path + " (being written)", /*build=*/false);

    std::string tmp = path + ".tmp." + std::to_string((long)getpid());
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f)
        throw Error(path, 0, std::string("cannot write: ") + std::strerror(errno));
    bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    ok = (std::fflush(f) == 0) && ok;
    ok = (fsync(fileno(f)) == 0) && ok;
    ok = (std::fclose(f) == 0) && ok;
    if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
        int err = errno;
        std::remove(tmp.c_str());
        throw Error(path, 0, std::string("cannot write: ") + std::strerror(err));
    }
}

namespace {
std::vector<unsigned char> readAll(std::string const& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f)
        throw Error(path, 0, std::string("cannot open: ") + std::strerror(errno));
    std::vector<unsigned char> bytes;
    unsigned char buf[1 << 16];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0)
        bytes.insert(bytes.end(), buf, buf + n);
    bool err = std::ferror(f) != 0;
    std::fclose(f);
    if (err)
        throw Error(path, 0, "read error");
    return bytes;
}
}  // namespace

StencilFileInfo ReadStencilFileInfo(std::string const& path) {
    std::vector<unsigned char> bytes = readAll(path);
    Reader in(bytes.data(), bytes.size(), path);
    uint32_t crc = 0;
    int numFaceVertices = 0;
    return parseHeader(in, bytes.data(), bytes.size(), &crc, &numFaceVertices);
}

template <typename REAL>
StencilFileReal<REAL> ReadStencils(std::string const& path) {
    std::vector<unsigned char> bytes = readAll(path);
    return parse<REAL>(bytes.data(), bytes.size(), path, /*build=*/true);
}

template <typename REAL>
std::vector<REAL> EvaluateStencilFile(StencilFileReal<REAL> const& file,
                                      std::vector<REAL> const& control) {
    FAR_POLAR_CHECK(control.size() == 3 * (size_t)file.chain.numControlVertices,
                    "EvaluateStencilFile: 3 values per control point");
    return file.chain.Evaluate(control, 3);
}

template <typename REAL>
std::vector<REAL> EvaluateStencilFileChannel(StencilFileReal<REAL> const& file, int channel) {
    if (channel < 0 || channel >= (int)file.fvarChannels.size())
        throw Error("EvaluateStencilFileChannel: no face-varying channel " +
                    std::to_string(channel) + " (the file has " +
                    std::to_string(file.fvarChannels.size()) + ")");
    StencilFVarChannelReal<REAL> const& c = file.fvarChannels[channel];
    std::vector<REAL> control(c.controlValues.begin(), c.controlValues.end());
    return c.chain.EvaluateOutput(control, c.width);
}

#define FAR_POLAR_INSTANTIATE(REAL)                                                           \
    template StencilFileReal<REAL> CreateStencilFile<REAL>(PolarRefiner const&, int,          \
                                                           StencilExportOptions const&);      \
    template void WriteStencils<REAL>(std::string const&, StencilFileReal<REAL> const&);      \
    template StencilFileReal<REAL> ReadStencils<REAL>(std::string const&);                    \
    template std::vector<REAL> EvaluateStencilFile<REAL>(StencilFileReal<REAL> const&,        \
                                                         std::vector<REAL> const&);           \
    template std::vector<REAL> EvaluateStencilFileChannel<REAL>(StencilFileReal<REAL> const&, \
                                                                int);                         \
    template uint64_t GetStencilFileSize<REAL>(StencilFileReal<REAL> const&);

FAR_POLAR_INSTANTIATE(float)
FAR_POLAR_INSTANTIATE(double)
#undef FAR_POLAR_INSTANTIATE

}  // namespace far_polar
