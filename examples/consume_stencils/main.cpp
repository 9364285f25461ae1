//
// consume_stencils -- evaluate a far_polar stencil file with OpenSubdiv alone.
//
// Usage: consume_stencils TABLE.fps CONTROL.obj OUT.obj
//
// Reads the file format of docs/stencil-format.md with its own reader (no
// far_polar code), takes the control points from the `v` lines of CONTROL.obj,
// runs the chain of tables in one buffer and writes the level-L mesh; when the
// file has face-varying channels (version 3), channel 0's chain runs on its
// control values (stored in the file) in a buffer of its own and the level-L
// values are written as `vt` with `f v/vt`. Float files are evaluated with
// Osd::CpuEvaluator::EvalStencils on an Osd::CpuVertexBuffer; double files
// with Far::StencilTableReal<double>::UpdateValues (Osd's CPU evaluator is
// float only). Makes every check of the document's "Checks a reader must
// make". Errors: one line, exit 2.
//
#include <opensubdiv/far/stencilTable.h>
#include <opensubdiv/osd/bufferDescriptor.h>
#include <opensubdiv/osd/cpuEvaluator.h>
#include <opensubdiv/osd/cpuVertexBuffer.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

using namespace OpenSubdiv;

[[noreturn]] static void fail(std::string const& msg) {
    std::fprintf(stderr, "consume_stencils: %s\n", msg.c_str());
    std::exit(2);
}

// Bounded little-endian reader: every read is checked against the file's end.
struct Reader {
    std::vector<unsigned char> d;
    size_t pos = 0;
    void need(uint64_t n) {
        if (n > d.size() - pos)
            fail("truncated file");
    }
    uint64_t le(int bytes) {
        need(bytes);
        uint64_t v = 0;
        for (int i = 0; i < bytes; ++i)
            v |= uint64_t(d[pos + i]) << (8 * i);
        pos += bytes;
        return v;
    }
    int count() {  // u32 that must fit an int
        uint64_t v = le(4);
        if (v > 0x7fffffff)
            fail("count out of range");
        return (int)v;
    }
    std::vector<int> ints(int n) {
        need(4ull * n);
        std::vector<int> v(n);
        for (int& x : v)
            x = (int)le(4);
        return v;
    }
    std::vector<double> reals(int n, int bytes) {  // float or double weights
        need((uint64_t)bytes * n);
        std::vector<double> v(n);
        for (double& x : v) {
            uint64_t b = le(bytes);
            uint32_t b32 = (uint32_t)b;
            float f;
            std::memcpy(&f, &b32, 4);
            if (bytes == 4)
                x = f;
            else
                std::memcpy(&x, &b, 8);
            if (!std::isfinite(x))
                fail("non-finite weight");
        }
        return v;
    }
};

// IEEE CRC-32, as zlib's crc32(crc, p, n) (crc continues an earlier value).
static uint32_t crc32(unsigned char const* p, size_t n, uint32_t crc = 0) {
    uint32_t c = ~crc;
    for (size_t i = 0; i < n; ++i) {
        c ^= p[i];
        for (int k = 0; k < 8; ++k)
            c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    }
    return ~c;
}

struct Table {
    int numStencils, numSources, srcOffset, dstOffset;
    std::vector<int> sizes, offsets, indices;
    std::vector<double> weights;
};

// Far's explicit-array constructor is protected; a subclass may fill it.
struct FarTableD : Far::StencilTableReal<double> {
    explicit FarTableD(Table const& t) {
        _numControlVertices = t.numSources;
        _sizes = t.sizes, _offsets = t.offsets, _indices = t.indices, _weights = t.weights;
    }
};
struct Point {  // Far's UpdateValues interface
    double p[3];
    void Clear() { p[0] = p[1] = p[2] = 0; }
    void AddWithWeight(Point const& s, double w) {
        for (int i = 0; i < 3; ++i)
            p[i] += w * s.p[i];
    }
};
struct Scalar {  // one component of a face-varying value
    double x;
    void Clear() { x = 0; }
    void AddWithWeight(Scalar const& s, double w) { x += w * s.x; }
};

// The fixed header (72 bytes), checked.
struct Header {
    int prec = 4;
    int numControl = 0, bufferSize = 0, outOffset = 0, numOut = 0, numTables = 0, hasLimit = 0;
    int numFaces = 0, numFaceVerts = 0;
    int numChannels = 0;  // face-varying channel sections (version 3)
};

Header readHeader(Reader& in) {
    in.need(72);
    if (std::memcmp(in.d.data(), "FPSTENCL", 8) != 0)
        fail("bad magic");
    in.pos = 8;
    uint64_t version = in.le(4);
    if (version < 1 || version > 3)
        fail("unsupported version " + std::to_string(version));
    Header h;
    h.prec = (int)in.le(4);
    if (h.prec != 4 && h.prec != 8)
        fail("bad precision");
    if (in.le(8) != in.d.size())
        fail("file size mismatch (truncated?)");
    // Versions 2 and 3: the CRC of bytes [0, 24) and [28, end); version 1: [28, end).
    uint32_t crc = version >= 2 ? crc32(in.d.data(), 24) : 0;
    if (in.le(4) != crc32(in.d.data() + 28, in.d.size() - 28, crc))
        fail("CRC mismatch");
    if (in.le(4) > 2)  // layout: informational, but 0, 1 or 2
        fail("bad layout");
    if (in.count() > 12)  // level: far_polar refines to level 12 at most
        fail("bad level");
    h.numControl = in.count(), h.bufferSize = in.count(), h.outOffset = in.count();
    h.numOut = in.count(), h.numTables = in.count(), h.hasLimit = in.count();
    h.numFaces = in.count(), h.numFaceVerts = in.count();
    if (h.hasLimit > 1)
        fail("bad hasLimit");
    // Version 3: numFVarChannels; before: reserved, 0.
    uint64_t field68 = in.le(4);
    if (version < 3 && field68 != 0)
        fail("reserved field is not 0");
    if (field68 > in.d.size() / 32)  // a channel record alone takes 32 bytes
        fail("bad numFVarChannels");
    h.numChannels = (int)field68;
    if (h.numControl < 1 || h.bufferSize < h.numControl ||
        (uint64_t)h.bufferSize - h.numControl > in.d.size() / 8 ||  // each stencil takes >= 8 bytes
        (int64_t)h.outOffset + h.numOut > h.bufferSize)
        fail("bad buffer layout");
    return h;
}

// One table's arrays, checked against its record.
void readTableArrays(Reader& in, Table& T, int numWeights, int prec, bool limit) {
    T.sizes = in.ints(T.numStencils);
    T.offsets = in.ints(T.numStencils);
    int64_t sum = 0;
    for (int s = 0; s < T.numStencils; ++s) {
        if (T.sizes[s] < 0 || T.offsets[s] != sum)
            fail("sizes and offsets disagree");
        sum += T.sizes[s];
    }
    if (sum != numWeights)
        fail("sizes do not add up to numWeights");
    T.indices = in.ints(numWeights);
    for (int i : T.indices)
        if (i < 0 || i >= T.numSources)
            fail("stencil index out of range");
    T.weights = in.reals(numWeights, prec);
    for (int k = 0; limit && k < 2; ++k)
        in.reals(numWeights, prec);  // limit du, dv
}

// The tables (and the limit table), checked as a chain: which buffer elements
// hold values -- the control points, then what each table writes. A table
// reads only values and writes only new elements. A channel's chain is read
// with its own numbers in \p h (and hasLimit 0).
std::vector<Table> readTables(Reader& in, Header const& h) {
    std::vector<char> defined(h.bufferSize, 0);
    std::fill(defined.begin(), defined.begin() + h.numControl, 1);
    auto count = [&](int first, int n) {  // defined elements of [first, first + n)
        return (int64_t)std::count(defined.begin() + first, defined.begin() + first + n, 1);
    };
    std::vector<Table> tables(h.numTables + h.hasLimit);
    for (int t = 0; t < h.numTables + h.hasLimit; ++t) {
        Table& T = tables[t];
        std::string what = t < h.numTables ? "table " + std::to_string(t) : "the limit table";
        T.numStencils = in.count(), T.numSources = in.count();
        T.srcOffset = in.count(), T.dstOffset = in.count();
        int numWeights = in.count();
        if ((int64_t)T.srcOffset + T.numSources > h.bufferSize ||
            (t < h.numTables && (int64_t)T.dstOffset + T.numStencils > h.bufferSize))
            fail(what + " outside the buffer");
        if (count(T.srcOffset, T.numSources) != T.numSources)
            fail(what + " reads elements no earlier table writes");
        if (t == h.numTables && (T.numStencils != h.numOut || T.dstOffset != 0))
            fail("the limit table needs one stencil per level-L vertex and dstOffset 0");
        if (t < h.numTables && T.numStencils > 0) {
            if (T.dstOffset < T.srcOffset + T.numSources &&
                T.srcOffset < T.dstOffset + T.numStencils)
                fail(what + ": source and destination overlap");
            if (count(T.dstOffset, T.numStencils) != 0)
                fail(what + " overwrites control points or an earlier table's output");
            std::fill(defined.begin() + T.dstOffset, defined.begin() + T.dstOffset + T.numStencils,
                      1);
        }
        readTableArrays(in, T, numWeights, h.prec, t == h.numTables);
    }
    if (count(h.outOffset, h.numOut) != h.numOut)
        fail("the tables leave level-L vertices unwritten");
    return tables;
}

// The level-L faces and their pole-triangle flags, checked; nothing may follow.
void readTopology(Reader& in, Header const& h, std::vector<int>& faceSizes,
                  std::vector<int>& faceVerts) {
    faceSizes = in.ints(h.numFaces);
    int64_t sum = 0;
    for (int s : faceSizes) {
        if (s < 3)
            fail("bad face size");
        sum += s;
    }
    if (sum != h.numFaceVerts)
        fail("face sizes do not add up");
    faceVerts = in.ints(h.numFaceVerts);
    for (int v : faceVerts)
        if (v < 0 || v >= h.numOut)
            fail("face vertex out of range");
    in.need(h.numFaces);  // pole-triangle flags: 0, or 1 on a triangle (not used here)
    for (int f = 0; f < h.numFaces; ++f)
        if (in.d[in.pos + f] > 1 || (in.d[in.pos + f] == 1 && faceSizes[f] != 3))
            fail("bad pole-triangle flag");
    in.pos += h.numFaces;
}

// A face-varying channel section: its record, control values, chain and
// value index per face-vertex.
struct Channel {
    int width = 0;
    Header chain;  // numControl, bufferSize, outOffset, numOut, numTables of its buffer
    std::vector<double> control;
    std::vector<Table> tables;
    std::vector<int> valueIndices;
};

Channel readChannel(Reader& in, Header const& h) {
    Channel c;
    c.width = in.count();
    if (c.width < 1 || c.width > 64)
        fail("bad channel width");
    if (in.le(4) > 5)  // fvarInterpolation: informational, Sdc's 0..5
        fail("bad channel interpolation");
    Header& k = c.chain;
    k.prec = h.prec;
    k.numControl = in.count(), k.bufferSize = in.count(), k.outOffset = in.count();
    k.numOut = in.count(), k.numTables = in.count();
    if (in.le(4) != 0)
        fail("channel reserved field is not 0");
    if (k.numControl < 1 || k.bufferSize < k.numControl ||
        (uint64_t)k.bufferSize - k.numControl > in.d.size() / 8 ||
        (int64_t)k.outOffset + k.numOut > k.bufferSize)
        fail("bad channel buffer layout");
    c.control = in.reals((int)std::min<uint64_t>((uint64_t)c.width * k.numControl, 0x7fffffff), 8);
    c.tables = readTables(in, k);
    c.valueIndices = in.ints(h.numFaceVerts);
    for (int v : c.valueIndices)
        if (v < 0 || v >= k.numOut)
            fail("channel value index out of range");
    return c;
}

// Control points: the `v` lines of an OBJ file.
std::vector<double> readControl(char const* path, int numControl) {
    std::vector<double> control;
    std::ifstream obj(path);
    if (!obj)
        fail(std::string("cannot open ") + path);
    for (std::string line; std::getline(obj, line);) {
        std::istringstream ls(line);
        std::string tag;
        double x, y, z;
        if (ls >> tag && tag == "v") {
            if (!(ls >> x >> y >> z))
                fail(std::string(path) + ": bad v line");
            control.insert(control.end(), {x, y, z});
        }
    }
    if ((int)control.size() != 3 * numControl)
        fail(std::to_string(control.size() / 3) + " control points, the table expects " +
             std::to_string(numControl));
    return control;
}

// The chain, in one buffer of bufferSize elements of \p width values (3 for
// points, a channel's width for its values): float files through
// Osd::CpuEvaluator, double files through Far's UpdateValues (on 3D points,
// or one component at a time). Returns the level-L elements.
std::vector<double> evaluate(Header const& h, std::vector<Table> const& tables,
                             std::vector<double> const& control, int width = 3) {
    std::vector<double> out((size_t)width * h.numOut);
    if (h.prec == 4) {
        Osd::CpuVertexBuffer* buffer = Osd::CpuVertexBuffer::Create(width, h.bufferSize);
        std::vector<float> c(control.begin(), control.end());
        buffer->UpdateData(c.data(), 0, h.numControl);
        for (int t = 0; t < h.numTables; ++t) {
            Table const& T = tables[t];
            if (T.numStencils == 0)
                continue;
            std::vector<float> w(T.weights.begin(), T.weights.end());
            Osd::BufferDescriptor src(width * T.srcOffset, width, width),
                dst(width * T.dstOffset, width, width);
            Osd::CpuEvaluator::EvalStencils(buffer->BindCpuBuffer(), src, buffer->BindCpuBuffer(),
                                            dst, T.sizes.data(), T.offsets.data(), T.indices.data(),
                                            w.data(), 0, T.numStencils);
        }
        float const* b = buffer->BindCpuBuffer() + (size_t)width * h.outOffset;
        out.assign(b, b + out.size());
        delete buffer;
    } else if (width == 3) {
        std::vector<Point> buffer(h.bufferSize, Point{{0, 0, 0}});
        std::memcpy(buffer.data(), control.data(), control.size() * sizeof(double));
        for (int t = 0; t < h.numTables; ++t) {
            Point* dst = buffer.data() + tables[t].dstOffset;
            FarTableD(tables[t]).UpdateValues(buffer.data() + tables[t].srcOffset, dst);
        }
        std::memcpy(out.data(), buffer.data() + h.outOffset, out.size() * sizeof(double));
    } else {
        for (int k = 0; k < width; ++k) {  // component k of every element
            std::vector<Scalar> buffer(h.bufferSize, Scalar{0});
            for (int i = 0; i < h.numControl; ++i)
                buffer[i].x = control[(size_t)width * i + k];
            for (int t = 0; t < h.numTables; ++t) {
                Scalar* dst = buffer.data() + tables[t].dstOffset;
                FarTableD(tables[t]).UpdateValues(buffer.data() + tables[t].srcOffset, dst);
            }
            for (int i = 0; i < h.numOut; ++i)
                out[(size_t)width * i + k] = buffer[h.outOffset + i].x;
        }
    }
    return out;
}

// The level-L mesh, written to a temporary file renamed over \p path; with
// \p uv (a channel's level-L values, \p uvWidth components each) also `vt`
// (its first two components, or one) and `f v/vt`.
void writeObj(char const* path, std::vector<double> const& out, std::vector<int> const& faceSizes,
              std::vector<int> const& faceVerts, std::vector<double> const* uv = nullptr,
              int uvWidth = 0, std::vector<int> const* uvIndices = nullptr) {
    std::string tmp = std::string(path) + ".tmp";
    std::FILE* o = std::fopen(tmp.c_str(), "w");
    if (!o)
        fail(std::string("cannot write ") + path);
    for (size_t v = 0; v < out.size() / 3; ++v)
        std::fprintf(o, "v %.17g %.17g %.17g\n", out[3 * v], out[3 * v + 1], out[3 * v + 2]);
    for (size_t t = 0; uv && t < uv->size() / uvWidth; ++t) {
        std::fprintf(o, "vt %.17g", (*uv)[uvWidth * t]);
        if (uvWidth > 1)
            std::fprintf(o, " %.17g", (*uv)[uvWidth * t + 1]);
        std::fputc('\n', o);
    }
    for (size_t f = 0, k = 0; f < faceSizes.size(); ++f) {
        std::fputc('f', o);
        for (int j = 0; j < faceSizes[f]; ++j, ++k) {
            if (uv)
                std::fprintf(o, " %d/%d", faceVerts[k] + 1, (*uvIndices)[k] + 1);
            else
                std::fprintf(o, " %d", faceVerts[k] + 1);
        }
        std::fputc('\n', o);
    }
    if (std::fclose(o) != 0 || std::rename(tmp.c_str(), path) != 0) {
        std::remove(tmp.c_str());
        fail(std::string("cannot write ") + path);
    }
}

int main(int argc, char** argv) {
    if (argc != 4)
        fail("usage: consume_stencils TABLE.fps CONTROL.obj OUT.obj");
    Reader in;
    std::ifstream f(argv[1], std::ios::binary);
    if (!f)
        fail(std::string("cannot open ") + argv[1]);
    in.d.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
    Header h = readHeader(in);
    std::vector<Table> tables = readTables(in, h);
    std::vector<int> faceSizes, faceVerts;
    readTopology(in, h, faceSizes, faceVerts);
    std::vector<Channel> channels;
    for (int c = 0; c < h.numChannels; ++c)
        channels.push_back(readChannel(in, h));
    if (in.pos != in.d.size())
        fail("unexpected bytes at the end");
    std::vector<double> control = readControl(argv[2], h.numControl);
    std::vector<double> points = evaluate(h, tables, control);
    if (channels.empty()) {
        writeObj(argv[3], points, faceSizes, faceVerts);
    } else {  // channel 0 as texture coordinates
        Channel const& c = channels[0];
        std::vector<double> uv = evaluate(c.chain, c.tables, c.control, c.width);
        writeObj(argv[3], points, faceSizes, faceVerts, &uv, c.width, &c.valueIndices);
    }
    return 0;
}
