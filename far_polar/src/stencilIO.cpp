//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// Stencil files (docs/stencil-format.md): a chain of Far stencil tables, each
// with its source and destination offsets in one buffer, optional limit
// stencils and the level-L topology, little-endian, protected by a CRC-32.
//
#include "far_polar/stencilIO.h"

#include "farTables.h"
#include "far_polar/error.h"
#include "far_polar/polarLimit.h"
#include "far_polar/sparseRows.h"

#include <unistd.h>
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
constexpr uint32_t kVersion = 1;
constexpr size_t kHeaderSize = 72;
constexpr size_t kCrcStart = 28;  // the CRC covers bytes [28, fileSize)
constexpr size_t kTableHeaderSize = 20;

static_assert(std::numeric_limits<float>::is_iec559 && std::numeric_limits<double>::is_iec559,
              "stencil files store IEEE 754 weights");

// ---------------------------------------------------------------------------
// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, as zlib's crc32()).
uint32_t crc32(unsigned char const* data, size_t n) {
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
    uint32_t c = 0xFFFFFFFFu;
    for (size_t i = 0; i < n; ++i)
        c = table[(c ^ data[i]) & 0xFF] ^ (c >> 8);
    return c ^ 0xFFFFFFFFu;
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
// The parser, shared by ReadStencils() and the check WriteStencils() makes on
// its own bytes. With build = false nothing but the header fields is kept.
// The fixed header: layout checks only (sizes against the file, magic,
// version, precision, field ranges); the CRC is checked by parse().
StencilFileInfo parseHeader(Reader& in, unsigned char const* data, size_t size, uint32_t* crc,
                            int* numFaceVertices) {
    in.need(kHeaderSize, "the header");
    if (std::memcmp(data, kMagic, 8) != 0)
        in.fail("not a far_polar stencil file (bad magic)");
    in.bytes(8, "magic");
    StencilFileInfo info;
    uint32_t version = in.u32("version");
    if (version != kVersion)
        in.fail("unsupported version " + std::to_string(version) + " (this reader reads " +
                std::to_string(kVersion) + ")");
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
        in.fail("invalid layout " + std::to_string(layout));
    info.layout = StencilFileLayout(layout);
    info.level = in.count("level");
    info.numControlVertices = in.count("numControlVertices");
    info.bufferSize = in.count("bufferSize");
    info.outputOffset = in.count("outputOffset");
    info.numOutputVertices = in.count("numOutputVertices");
    info.numTables = in.count("numTables");
    uint32_t hasLimit = in.u32("hasLimit");
    if (hasLimit > 1)
        in.fail("invalid hasLimit " + std::to_string(hasLimit));
    info.hasLimit = hasLimit == 1;
    info.numFaces = in.count("numFaces");
    *numFaceVertices = in.count("numFaceVertices");
    if (in.u32("reserved") != 0)
        in.fail("reserved header field is not 0");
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
    return info;
}

template <typename REAL>
StencilFileReal<REAL> parse(unsigned char const* data, size_t size, std::string const& name,
                            bool build) {
    Reader in(data, size, name);
    uint32_t crc = 0;
    int numFaceVertices = 0;
    StencilFileInfo info = parseHeader(in, data, size, &crc, &numFaceVertices);
    if (crc32(data + kCrcStart, size - kCrcStart) != crc)
        in.fail("CRC mismatch (file corrupted)");
    if ((size_t)info.precision != sizeof(REAL))
        in.fail(std::string("holds ") + (sizeof(REAL) == 4 ? "double" : "float") +
                " weights; read it as " + (sizeof(REAL) == 4 ? "double" : "float"));

    auto range = [&](int64_t first, int64_t n, char const* what) {
        if (first + n > info.bufferSize)
            in.fail(std::string(what) + " [" + std::to_string(first) + ", " +
                    std::to_string(first + n) + ") exceeds the buffer size " +
                    std::to_string(info.bufferSize));
    };
    range(info.outputOffset, info.numOutputVertices, "the level-L vertices");

    // Which buffer elements hold values so far: control points first.
    int const V0 = info.numControlVertices;
    std::vector<uint8_t> written(info.bufferSize - V0, 0);  // elements V0 .. bufferSize-1
    auto isDefined = [&](int i) { return i < V0 || written[i - V0]; };
    auto allDefined = [&](int first, int n) {
        for (int i = first; i < first + n; ++i)
            if (!isDefined(i))
                return false;
        return true;
    };

    StencilFileReal<REAL> file;
    file.layout = info.layout;
    file.level = info.level;
    file.numControlVertices = info.numControlVertices;
    file.bufferSize = info.bufferSize;
    file.outputOffset = info.outputOffset;
    file.numOutputVertices = info.numOutputVertices;

    struct Arrays {
        int numStencils, numSources, srcOffset, dstOffset;
        std::vector<int> sizes, offsets, indices;
    };
    auto readArrays = [&](std::string const& what) {
        Arrays a;
        in.need(kTableHeaderSize, what.c_str());
        a.numStencils = in.count("numStencils");
        a.numSources = in.count("numSources");
        a.srcOffset = in.count("srcOffset");
        a.dstOffset = in.count("dstOffset");
        int numWeights = in.count("numWeights");
        range(a.srcOffset, a.numSources, (what + " source span").c_str());
        if (!allDefined(a.srcOffset, a.numSources))
            in.fail(what + " reads buffer elements that no earlier table writes");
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
        if (sum != numWeights)
            in.fail(what + ": sizes add up to " + std::to_string(sum) + ", numWeights is " +
                    std::to_string(numWeights));
        a.indices = in.ints(numWeights, "indices");
        for (int k = 0; k < numWeights; ++k)
            if (a.indices[k] < 0 || a.indices[k] >= a.numSources)
                in.fail(what + ": index " + std::to_string(a.indices[k]) + " outside the " +
                        std::to_string(a.numSources) + " source elements");
        return a;
    };

    for (int t = 0; t < info.numTables; ++t) {
        std::string what = "table " + std::to_string(t);
        Arrays a = readArrays(what);
        range(a.dstOffset, a.numStencils, (what + " destination").c_str());
        for (int i = a.dstOffset; i < a.dstOffset + a.numStencils; ++i)
            if (isDefined(i))
                in.fail(what + " writes buffer element " + std::to_string(i) +
                        ", already a control point or written");
        std::vector<REAL> w = in.reals<REAL>((int)a.indices.size(), "weight");
        if (a.dstOffset < a.srcOffset + a.numSources && a.srcOffset < a.dstOffset + a.numStencils)
            in.fail(what + ": source and destination overlap");
        for (int i = a.dstOffset; i < a.dstOffset + a.numStencils; ++i)
            written[i - V0] = 1;
        if (build) {
            StencilStageReal<REAL> stage;
            stage.table.reset(new internal::OwnedStencilTable<REAL>(
                a.numSources, std::move(a.sizes), std::move(a.offsets), std::move(a.indices),
                std::move(w)));
            stage.srcOffset = a.srcOffset;
            stage.dstOffset = a.dstOffset;
            file.stages.push_back(std::move(stage));
        }
    }
    if (!allDefined(info.outputOffset, info.numOutputVertices))
        in.fail("the tables leave some level-L vertices unwritten");

    if (info.hasLimit) {
        Arrays a = readArrays("the limit table");
        if (a.numStencils != info.numOutputVertices)
            in.fail("the limit table has " + std::to_string(a.numStencils) + " stencils for " +
                    std::to_string(info.numOutputVertices) + " level-L vertices");
        if (a.dstOffset != 0)
            in.fail("the limit table's dstOffset must be 0");
        int nw = (int)a.indices.size();
        std::vector<REAL> w = in.reals<REAL>(nw, "limit weight");
        std::vector<REAL> du = in.reals<REAL>(nw, "limit du weight");
        std::vector<REAL> dv = in.reals<REAL>(nw, "limit dv weight");
        if (build) {
            file.limit.reset(new internal::OwnedLimitStencilTable<REAL>(
                a.numSources, a.sizes, a.offsets, a.indices, w, du, dv, {}, {}, {}));
            file.limitSrcOffset = a.srcOffset;
        }
    }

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
    for (int f = 0; f < info.numFaces; ++f)
        if (pole[f] > 1 || (pole[f] == 1 && faceSizes[f] != 3))
            in.fail("invalid pole-triangle flag of face " + std::to_string(f));
    if (in.remaining() != 0)
        in.fail(std::to_string(in.remaining()) + " unexpected bytes after the topology");
    if (build) {
        file.faceSizes = std::move(faceSizes);
        file.faceVertices = std::move(faceVertices);
        file.poleTriangle = std::move(pole);
    }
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
    Writer out;
    out.bytes(kMagic, 8);
    out.u32(kVersion);
    out.u32(sizeof(REAL));
    out.u64(0);  // file size, patched below
    out.u32(0);  // crc, patched below
    out.u32((uint32_t)file.layout);
    out.u32((uint32_t)file.level);
    out.u32((uint32_t)file.numControlVertices);
    out.u32((uint32_t)file.bufferSize);
    out.u32((uint32_t)file.outputOffset);
    out.u32((uint32_t)file.numOutputVertices);
    out.u32((uint32_t)file.stages.size());
    out.u32(file.limit ? 1 : 0);
    out.u32((uint32_t)file.faceSizes.size());
    out.u32((uint32_t)file.faceVertices.size());
    out.u32(0);  // reserved
    for (StencilStageReal<REAL> const& s : file.stages) {
        FAR_POLAR_CHECK(s.table, "WriteStencils: null table");
        writeArrays<REAL>(out, *s.table, s.srcOffset, s.dstOffset);
    }
    if (file.limit) {
        auto const& t = *file.limit;
        writeArrays<REAL>(out, t, file.limitSrcOffset, 0);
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
    std::vector<unsigned char>& bytes = out.data();
    out.patch64(16, bytes.size());
    out.patch32(24, crc32(bytes.data() + kCrcStart, bytes.size() - kCrcStart));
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
    static_cast<PolarStencilChainReal<REAL>&>(file) =
        PolarStencilTableFactoryReal<REAL>::Create(refiner, chainOptions);
    PolarLevel const& LL = refiner.GetLevel(level);
    file.faceSizes = LL.faceSizes;
    file.faceVertices = LL.faceVertices;
    file.poleTriangle = LL.poleTriangle;
    return file;
}

template <typename REAL>
uint64_t GetStencilFileSize(StencilFileReal<REAL> const& file) {
    auto tableBytes = [](auto const& t, int weightArrays) {
        return kTableHeaderSize + 8 * (uint64_t)t.GetNumStencils() +
               (4 + weightArrays * sizeof(REAL)) * (uint64_t)t.GetControlIndices().size();
    };
    uint64_t n = kHeaderSize;
    for (auto const& s : file.stages)
        n += tableBytes(*s.table, 1);
    if (file.limit)
        n += tableBytes(*file.limit, 3);
    return n + 5 * (uint64_t)file.faceSizes.size() + 4 * (uint64_t)file.faceVertices.size();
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
    FAR_POLAR_CHECK(control.size() == 3 * (size_t)file.numControlVertices,
                    "EvaluateStencilFile: 3 values per control point");
    return file.Evaluate(control, 3);
}

#define FAR_POLAR_INSTANTIATE(REAL)                                                      \
    template StencilFileReal<REAL> CreateStencilFile<REAL>(PolarRefiner const&, int,     \
                                                           StencilExportOptions const&); \
    template void WriteStencils<REAL>(std::string const&, StencilFileReal<REAL> const&); \
    template StencilFileReal<REAL> ReadStencils<REAL>(std::string const&);               \
    template std::vector<REAL> EvaluateStencilFile<REAL>(StencilFileReal<REAL> const&,   \
                                                         std::vector<REAL> const&);      \
    template uint64_t GetStencilFileSize<REAL>(StencilFileReal<REAL> const&);

FAR_POLAR_INSTANTIATE(float)
FAR_POLAR_INSTANTIATE(double)
#undef FAR_POLAR_INSTANTIATE

}  // namespace far_polar
