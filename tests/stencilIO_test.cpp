//
// far_polar tests -- stencilIO.h: stencil files (docs/stencil-format.md).
//
#include "far_polar/stencilIO.h"
#include "far_polar/primvarRefiner.h"

#include "../fuzz/stencilFuzzTarget.h"
#include "far_polar/error.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/polarStencilTableFactory.h"
#include "stencilFileBytes.h"
#include "testUtils.h"
#include "uvMeshes.h"

#include <gtest/gtest.h>

#include <dirent.h>
#include <unistd.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <type_traits>
#include <utility>

namespace far_polar {
namespace {

using test::FlatCap;
using test::Get32;
using test::LoadShape;
using test::MaxAbsDiff;
using test::PolarCap;
using test::Put32;
using test::Reseal;
using test::Slurp;
using test::Spit;

std::string TempPath(std::string const& name) {
    return ::testing::TempDir() + "/stencilIO_" + std::to_string(getpid()) + "_" + name;
}

ControlMesh WavyCap(int n) {
    return PolarCap(n, 4, [](double r, double t) { return 0.1 * r * r + 0.05 * r * std::cos(t); });
}

std::vector<StencilFileLayout> const kLayouts = {
    StencilFileLayout::Composed, StencilFileLayout::Flattened, StencilFileLayout::PerLevel};

template <typename A, typename B>
void ExpectSameTable(A const& a, B const& b) {
    EXPECT_EQ(a.GetNumControlVertices(), b.GetNumControlVertices());
    EXPECT_EQ(a.GetSizes(), b.GetSizes());
    EXPECT_EQ(a.GetOffsets(), b.GetOffsets());
    EXPECT_EQ(a.GetControlIndices(), b.GetControlIndices());
    ASSERT_EQ(a.GetWeights().size(), b.GetWeights().size());
    // Bit-exact, not merely equal (distinguishes -0.0, would catch any rounding).
    EXPECT_EQ(0, std::memcmp(a.GetWeights().data(), b.GetWeights().data(),
                             a.GetWeights().size() * sizeof(a.GetWeights()[0])));
}

template <typename REAL>
void RoundTrip(ControlMesh const& mesh, int level) {
    PolarRefiner r(mesh);
    r.RefineUniform(level);
    for (StencilFileLayout layout : kLayouts) {
        SCOPED_TRACE("layout " + std::to_string((int)layout));
        StencilExportOptions o;
        o.layout = layout;
        o.limit = true;
        StencilFileReal<REAL> a = CreateStencilFile<REAL>(r, level, o);
        std::string path = TempPath("roundtrip.fps");
        WriteStencils(path, a);
        EXPECT_EQ(GetStencilFileSize(a), Slurp(path).size());
        StencilFileReal<REAL> b = ReadStencils<REAL>(path);
        std::remove(path.c_str());
        EXPECT_EQ(a.chain.layout, b.chain.layout);
        EXPECT_EQ(a.chain.level, b.chain.level);
        EXPECT_EQ(a.chain.numControlVertices, b.chain.numControlVertices);
        EXPECT_EQ(a.chain.bufferSize, b.chain.bufferSize);
        EXPECT_EQ(a.chain.outputOffset, b.chain.outputOffset);
        EXPECT_EQ(a.chain.numOutputVertices, b.chain.numOutputVertices);
        ASSERT_EQ(a.chain.stages.size(), b.chain.stages.size());
        for (size_t s = 0; s < a.chain.stages.size(); ++s) {
            EXPECT_EQ(a.chain.stages[s].srcOffset, b.chain.stages[s].srcOffset);
            EXPECT_EQ(a.chain.stages[s].dstOffset, b.chain.stages[s].dstOffset);
            ExpectSameTable(*a.chain.stages[s].table, *b.chain.stages[s].table);
        }
        ASSERT_TRUE(b.chain.limit);
        EXPECT_EQ(a.chain.limitSrcOffset, b.chain.limitSrcOffset);
        ExpectSameTable(*a.chain.limit, *b.chain.limit);
        EXPECT_EQ(a.chain.limit->GetDuWeights(), b.chain.limit->GetDuWeights());
        EXPECT_EQ(a.chain.limit->GetDvWeights(), b.chain.limit->GetDvWeights());
        EXPECT_EQ(a.faceSizes, b.faceSizes);
        EXPECT_EQ(a.faceVertices, b.faceVertices);
        EXPECT_EQ(a.poleTriangle, b.poleTriangle);
        // The topology is the refiner's level L.
        EXPECT_EQ(b.faceSizes, r.GetLevelData(level).faceSizes);
        EXPECT_EQ(b.faceVertices, r.GetLevelData(level).faceVertices);
        EXPECT_EQ(b.poleTriangle, r.GetLevelData(level).poleTriangle);
    }
}

TEST(StencilIO, RoundTripIsBitExactFloat) {
    RoundTrip<float>(WavyCap(6), 2);
}
TEST(StencilIO, RoundTripIsBitExactDouble) {
    RoundTrip<double>(LoadShape("catmark_bishop.obj"), 1);
}

// The table's rows are exactly \p rows (the refiner's operators, in double).
void ExpectTableIsRows(OpenSubdiv::Far::StencilTableReal<double> const& t, SparseRows const& rows) {
    ASSERT_EQ(t.GetNumStencils(), rows.GetNumRows());
    EXPECT_EQ(t.GetNumControlVertices(), rows.numColumns);
    for (int r = 0; r < rows.GetNumRows(); ++r) {
        auto st = t.GetStencil(r);
        ASSERT_EQ(st.GetSize(), rows.GetRowSize(r)) << "row " << r;
        for (int k = 0; k < st.GetSize(); ++k) {
            EXPECT_EQ(st.GetVertexIndices()[k], rows.indices[rows.offsets[r] + k]) << "row " << r;
            EXPECT_EQ(st.GetWeights()[k], rows.weights[rows.offsets[r] + k]) << "row " << r;
        }
    }
}

// The tables in the file are the refiner's operators, at the documented offsets.
TEST(StencilIO, TablesAreTheFactoryTables) {
    ControlMesh mesh = WavyCap(5);
    PolarRefiner r(mesh);
    r.RefineUniform(2);
    int V0 = r.GetLevelData(0).numVertices, M0 = r.GetLevelData(0).GetNumMoments();
    StencilFileReal<double> c = CreateStencilFile<double>(r, 2);
    ASSERT_EQ(c.chain.stages.size(), 2u);
    ExpectTableIsRows(*c.chain.stages[0].table, r.GetFourierOperator());
    SparseRows composed = ComposeLevels(r, 2);  // S_0 -> S_2; the table keeps the vertex rows
    int V2 = r.GetLevelData(2).numVertices;
    composed.offsets.resize(V2 + 1);
    composed.indices.resize(composed.offsets.back());
    composed.weights.resize(composed.offsets.back());
    ExpectTableIsRows(*c.chain.stages[1].table, composed);
    EXPECT_EQ(c.chain.stages[0].dstOffset, V0);
    EXPECT_EQ(c.chain.stages[1].dstOffset, V0 + M0);
    EXPECT_EQ(c.chain.outputOffset, V0 + M0);

    StencilExportOptions o;
    o.layout = StencilFileLayout::PerLevel;
    StencilFileReal<double> p = CreateStencilFile<double>(r, 2, o);
    PolarBufferLayout chain(r, 2);
    ASSERT_EQ(p.chain.stages.size(), 3u);
    for (int m = 0; m < 2; ++m) {
        ExpectTableIsRows(*p.chain.stages[m + 1].table, r.GetLevelOperator(m));
        EXPECT_EQ(p.chain.stages[m + 1].srcOffset, chain.levelOffset[m]);
        EXPECT_EQ(p.chain.stages[m + 1].dstOffset, chain.levelOffset[m + 1]);
    }
    EXPECT_EQ(p.chain.bufferSize, chain.totalSize);
    EXPECT_EQ(p.chain.outputOffset, chain.levelOffset[2]);
}

// Evaluating the chain read back reproduces RefinePositions (double, every layout).
TEST(StencilIO, ChainReproducesRefinePositions) {
    for (ControlMesh const& mesh : {WavyCap(7), LoadShape("catmark_bishop.obj")}) {
        PolarRefiner r(mesh);
        r.RefineUniform(2);
        std::vector<double> ref = RefinePositions(r, mesh.positions, 2);
        for (StencilFileLayout layout : kLayouts) {
            StencilExportOptions o;
            o.layout = layout;
            std::string path = TempPath("eval.fps");
            WriteStencils(path, CreateStencilFile<double>(r, 2, o));
            StencilFileReal<double> f = ReadStencils<double>(path);
            std::remove(path.c_str());
            std::vector<double> buf = EvaluateStencilFile(f, mesh.positions);
            std::vector<double> out(
                buf.begin() + 3 * f.chain.outputOffset,
                buf.begin() + 3 * (f.chain.outputOffset + f.chain.numOutputVertices));
            EXPECT_LT(MaxAbsDiff(out, ref), 1e-12) << mesh.name << " layout " << (int)layout;
        }
    }
}

// Limit stencils (read back) applied to the evaluated buffer give the limit
// positions and tangents of EvaluateLimits / CreateLimitRows.
TEST(StencilIO, LimitStencilsMatchLimitRows) {
    ControlMesh mesh = LoadShape("catmark_bishop.obj");
    PolarRefiner r(mesh);
    r.RefineUniform(1);
    LimitRows rows = CreateLimitRows(r, 1);
    std::vector<double> ext = RefineExtended(r, mesh.positions, 1);
    VertexLimits lim = EvaluateLimits(rows, ext);
    SparseRows du = rows.position, dv = rows.position;
    du.weights = rows.du;
    dv.weights = rows.dv;
    std::vector<double> refDu(3 * rows.position.GetNumRows()), refDv(refDu.size());
    du.Apply(ext.data(), refDu.data());
    dv.Apply(ext.data(), refDv.data());
    struct P {
        double v[3];
        void Clear() { v[0] = v[1] = v[2] = 0; }
        void AddWithWeight(P const& s, double w) {
            for (int i = 0; i < 3; ++i)
                v[i] += w * s.v[i];
        }
    };
    for (StencilFileLayout layout : kLayouts) {
        StencilExportOptions o;
        o.layout = layout;
        o.limit = true;
        std::string path = TempPath("limit.fps");
        WriteStencils(path, CreateStencilFile<double>(r, 1, o));
        StencilFileReal<double> f = ReadStencils<double>(path);
        std::remove(path.c_str());
        ASSERT_TRUE(f.chain.limit);
        std::vector<double> buf = EvaluateStencilFile(f, mesh.positions);
        int n = f.chain.limit->GetNumStencils();
        ASSERT_EQ(n, r.GetLevelData(1).numVertices);
        std::vector<P> pos(n), pu(n), pv(n);
        P const* src = reinterpret_cast<P const*>(buf.data()) + f.chain.limitSrcOffset;
        P* dst = pos.data();
        f.chain.limit->UpdateValues(src, dst);
        P* dstU = pu.data();
        P* dstV = pv.data();
        f.chain.limit->UpdateDerivs(src, dstU, dstV);
        auto flat = [](std::vector<P> const& v) {
            return std::vector<double>(&v[0].v[0], &v[0].v[0] + 3 * v.size());
        };
        EXPECT_LT(MaxAbsDiff(flat(pos), lim.position), 1e-11) << "layout " << (int)layout;
        EXPECT_LT(MaxAbsDiff(flat(pu), refDu), 1e-9) << "layout " << (int)layout;
        EXPECT_LT(MaxAbsDiff(flat(pv), refDv), 1e-9) << "layout " << (int)layout;
    }
}

// Limit position, du, dv of every level-L vertex from a file read back: the
// chain evaluated in REAL, then the limit table.
template <typename REAL>
struct FileLimits {
    std::vector<double> position, du, dv;
};
template <typename REAL>
FileLimits<REAL> EvaluateFileLimits(StencilFileReal<REAL> const& f,
                                    std::vector<double> const& control) {
    struct P {
        REAL v[3];
        void Clear() { v[0] = v[1] = v[2] = 0; }
        void AddWithWeight(P const& s, REAL w) {
            for (int i = 0; i < 3; ++i)
                v[i] += w * s.v[i];
        }
    };
    std::vector<REAL> buf =
        EvaluateStencilFile(f, std::vector<REAL>(control.begin(), control.end()));
    int n = f.chain.limit->GetNumStencils();
    std::vector<P> pos(n), pu(n), pv(n);
    P const* src = reinterpret_cast<P const*>(buf.data()) + f.chain.limitSrcOffset;
    P* dst = pos.data();
    f.chain.limit->UpdateValues(src, dst);
    P* dstU = pu.data();
    P* dstV = pv.data();
    f.chain.limit->UpdateDerivs(src, dstU, dstV);
    auto flat = [](std::vector<P> const& v) {
        std::vector<double> out;
        for (P const& p : v)
            out.insert(out.end(), {(double)p.v[0], (double)p.v[1], (double)p.v[2]});
        return out;
    };
    return {flat(pos), flat(pu), flat(pv)};
}

// normalize(du x dv) of vertex v, or zero when the cross product vanishes.
std::array<double, 3> UnitNormal(std::vector<double> const& du, std::vector<double> const& dv,
                                 int v) {
    double const* a = &du[3 * v];
    double const* b = &dv[3 * v];
    std::array<double, 3> n = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                               a[0] * b[1] - a[1] * b[0]};
    double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& x : n)
        x = len > 0 ? x / len : 0.0;
    return n;
}

// The accuracy docs/stencil-format.md states: limit normals of float and
// double files at level 3 of the bishop, against the limit normals computed
// in double in this process (EvaluateLimits of CreateLimitRows).
TEST(StencilIO, LimitNormalsOfFloatAndDoubleFiles) {
    ControlMesh mesh = LoadShape("catmark_bishop.obj");
    int const L = 3;
    PolarRefiner r(mesh);
    r.RefineUniform(L);
    LimitRows rows = CreateLimitRows(r, L);
    VertexLimits ref = EvaluateLimits(rows, RefineExtended(r, mesh.positions, L));
    int nv = r.GetLevelData(L).numVertices;
    char const* kindName[3] = {"pole", "bi-3", "Catmull-Clark mask"};
    for (StencilFileLayout layout : kLayouts) {
        StencilExportOptions o;
        o.layout = layout;
        o.limit = true;
        std::string path = TempPath("normals.fps");
        WriteStencils(path, CreateStencilFile<float>(r, L, o));
        FileLimits<float> f = EvaluateFileLimits(ReadStencils<float>(path), mesh.positions);
        WriteStencils(path, CreateStencilFile<double>(r, L, o));
        FileLimits<double> d = EvaluateFileLimits(ReadStencils<double>(path), mesh.positions);
        std::remove(path.c_str());
        double worst[2] = {0, 0}, worstByKind[3] = {0, 0, 0};
        int defined = 0;
        for (int v = 0; v < nv; ++v) {
            double const* n0 = &ref.normal[3 * v];
            if (n0[0] == 0 && n0[1] == 0 && n0[2] == 0)
                continue;  // undefined (zero cross product)
            ++defined;
            std::array<double, 3> nf = UnitNormal(f.du, f.dv, v), nd = UnitNormal(d.du, d.dv, v);
            double ef = std::hypot(nf[0] - n0[0], nf[1] - n0[1], nf[2] - n0[2]);
            double ed = std::hypot(nd[0] - n0[0], nd[1] - n0[1], nd[2] - n0[2]);
            worst[0] = std::max(worst[0], ef);
            worst[1] = std::max(worst[1], ed);
            int k = (int)rows.kind[v];
            worstByKind[k] = std::max(worstByKind[k], ef);
        }
        std::printf(
            "layout %d: |n - n_double| max float %.2e (pole %.2e, %s %.2e, %s %.2e), "
            "double %.2e; positions float %.2e, double %.2e; %d of %d normals defined\n",
            (int)layout, worst[0], worstByKind[0], kindName[1], worstByKind[1], kindName[2],
            worstByKind[2], worst[1], MaxAbsDiff(f.position, ref.position),
            MaxAbsDiff(d.position, ref.position), defined, nv);
        EXPECT_GT(defined, nv * 99 / 100);
        EXPECT_LT(worst[1], 1e-9) << "layout " << (int)layout;
        EXPECT_LT(worst[0], 1e-2) << "layout " << (int)layout;
        EXPECT_LT(MaxAbsDiff(d.position, ref.position), 1e-12);
        EXPECT_LT(MaxAbsDiff(f.position, ref.position), 1e-5);
    }
}

TEST(StencilIO, PrecisionMismatchIsRefused) {
    PolarRefiner r(FlatCap(4, 3));
    r.RefineUniform(1);
    std::string path = TempPath("prec.fps");
    WriteStencils(path, CreateStencilFile<double>(r, 1));
    EXPECT_EQ(ReadStencilFileInfo(path).precision, StencilPrecision::Double);
    try {
        ReadStencils<float>(path);
        FAIL() << "no error";
    } catch (Error const& e) {
        EXPECT_NE(std::string(e.what()).find("double"), std::string::npos) << e.what();
    }
    std::remove(path.c_str());
}

class StencilIOBadFile : public ::testing::Test {
protected:
    void SetUp() override {
        PolarRefiner r(WavyCap(4));
        r.RefineUniform(1);
        StencilExportOptions o;
        o.limit = true;
        path = TempPath("bad.fps");
        WriteStencils(path, CreateStencilFile<float>(r, 1, o));
        good = Slurp(path);
        numControl = r.GetLevelData(0).numVertices;
    }
    void TearDown() override { std::remove(path.c_str()); }
    // Writes \p bytes and expects ReadStencils to refuse them naming \p what.
    void ExpectRefused(std::vector<unsigned char> const& bytes, std::string const& what) {
        Spit(path, bytes);
        try {
            ReadStencils<float>(path);
            ADD_FAILURE() << "accepted (expected: " << what << ")";
        } catch (Error const& e) {
            std::string msg = e.what();
            EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
            EXPECT_NE(msg.find(what), std::string::npos) << msg;
        }
    }
    std::string path;
    std::vector<unsigned char> good;
    int numControl = 0;
};

TEST_F(StencilIOBadFile, EveryTruncationIsRefused) {
    ASSERT_NO_THROW(ReadStencils<float>(path));
    for (size_t n = 0; n < good.size(); n += (n < 200 ? 1 : 97)) {
        std::vector<unsigned char> cut(good.begin(), good.begin() + n);
        Spit(path, cut);
        EXPECT_THROW(ReadStencils<float>(path), Error) << n << " bytes";
    }
    std::vector<unsigned char> cut(good.begin(), good.end() - 1);
    ExpectRefused(cut, "truncated");
    std::vector<unsigned char> longer = good;
    longer.push_back(0);
    ExpectRefused(longer, "file size");
}

TEST_F(StencilIOBadFile, FlippedBitsAreRefused) {
    std::mt19937 rng(7);
    for (int k = 0; k < 200; ++k) {
        std::vector<unsigned char> b = good;
        size_t at = rng() % b.size();
        b[at] ^= (unsigned char)(1u << (rng() % 8));
        Spit(path, b);
        EXPECT_THROW(ReadStencils<float>(path), Error) << "byte " << at;
    }
    std::vector<unsigned char> b = good;
    b[good.size() / 2] ^= 0x10;
    ExpectRefused(b, "CRC");
}

TEST_F(StencilIOBadFile, HeaderFieldsAreChecked) {
    std::vector<unsigned char> b = good;
    b[0] = 'X';
    ExpectRefused(b, "magic");
    b = good;
    Put32(b, 8, 4);  // the version after this reader's (3)
    ExpectRefused(b, "version");
    b = good;
    Put32(b, 12, 2);
    ExpectRefused(b, "precision");
    b = good;
    Put32(b, 12, 8);  // says double, holds float: sealed, so only the precision is wrong
    Reseal(b);
    ExpectRefused(b, "double");
    b = good;
    Put32(b, 40, 0x7fffffff);  // bufferSize
    Reseal(b);
    ExpectRefused(b, "bufferSize");
    b = good;
    Put32(b, 52, Get32(good, 52) + 1);  // numTables
    Reseal(b);
    EXPECT_THROW((Spit(path, b), ReadStencils<float>(path)), Error);
}

// Sealed (valid CRC) files whose content is inconsistent.
TEST_F(StencilIOBadFile, InconsistentTablesAreRefused) {
    size_t t0 = 72;  // first table: the Fourier table
    uint32_t numStencils = Get32(good, t0), numSources = Get32(good, t0 + 4);
    ASSERT_GT(numStencils, 1u);
    size_t sizes = t0 + 20, offsets = sizes + 4 * numStencils, indices = offsets + 4 * numStencils;

    std::vector<unsigned char> b = good;
    Put32(b, indices, numSources);  // index one past the source span
    Reseal(b);
    ExpectRefused(b, "index");

    b = good;
    Put32(b, offsets + 4, Get32(good, offsets + 4) + 1);
    Reseal(b);
    ExpectRefused(b, "offset");

    b = good;
    Put32(b, sizes, Get32(good, sizes) + 1);
    Reseal(b);
    ExpectRefused(b, "table 0");

    b = good;
    Put32(b, t0 + 12, 0);  // dstOffset onto the control points
    Reseal(b);
    ExpectRefused(b, "control point");

    b = good;
    Put32(b, t0 + 8, (uint32_t)numControl);  // srcOffset: reads what nothing wrote yet
    Reseal(b);
    ExpectRefused(b, "no earlier table");

    b = good;
    Put32(b, t0 + 4, 0x7ffffff0);  // numSources beyond the buffer
    Reseal(b);
    ExpectRefused(b, "exceeds the buffer");
}

TEST_F(StencilIOBadFile, BadTopologyIsRefused) {
    uint32_t numFaces = Get32(good, 60), numFaceVerts = Get32(good, 64);
    size_t flags = good.size() - numFaces, fv = flags - 4 * numFaceVerts;
    std::vector<unsigned char> b = good;
    Put32(b, fv, Get32(good, 48));  // numOutputVertices: one past the last vertex
    Reseal(b);
    ExpectRefused(b, "face vertex");
    b = good;
    b[flags] = 2;
    Reseal(b);
    ExpectRefused(b, "pole-triangle");
}

// Files whose CRC is right but whose meaning is not (docs/stencil-format.md,
// checks 3-8): each is refused with its own message.
TEST_F(StencilIOBadFile, SealedFilesWithWrongMeaningAreRefusedOneErrorEach) {
    ASSERT_EQ(Get32(good, test::kLayoutAt), 0u);     // composed:
    ASSERT_EQ(Get32(good, test::kNumTablesAt), 2u);  // Fourier + composed table
    ASSERT_EQ(Get32(good, test::kHasLimitAt), 1u);
    std::vector<test::BadStencilFile> bad = test::SemanticCorruptions(good);
    ASSERT_EQ(bad.size(), 13u);
    for (test::BadStencilFile const& f : bad) {
        SCOPED_TRACE(f.name);
        ExpectRefused(f.bytes, f.expected);
    }
}

// Version 2's CRC covers the precision field (version 1's started after it).
TEST_F(StencilIOBadFile, CrcCoversThePrecisionField) {
    std::vector<unsigned char> b = good;
    Put32(b, test::kPrecisionAt, 8);  // not resealed
    ExpectRefused(b, "CRC");
    b = good;
    test::ResealVersion1(b);  // sealed as version 1, but says version 2
    EXPECT_NE(Get32(b, 24), Get32(good, 24));
    ExpectRefused(b, "CRC");
}

// The writer seals every byte but the CRC field, as the document says.
TEST_F(StencilIOBadFile, WriterSealsVersion3) {
    EXPECT_EQ(Get32(good, test::kVersionAt), 3u);
    EXPECT_EQ(ReadStencilFileInfo(path).version, 3u);
    std::vector<unsigned char> b = good;
    Put32(b, 24, 0);
    Reseal(b);
    EXPECT_EQ(b, good);
}

// Version 1 files (far_polar 0.1: the same layout, CRC over [28, end)) are
// read, explicitly, into the same tables.
TEST_F(StencilIOBadFile, Version1FilesAreRead) {
    StencilFile current = ReadStencils<float>(path);
    std::vector<unsigned char> b = good;
    Put32(b, test::kVersionAt, 1);
    test::ResealVersion1(b);
    Spit(path, b);
    EXPECT_EQ(ReadStencilFileInfo(path).version, 1u);
    StencilFile old = ReadStencils<float>(path);
    ASSERT_EQ(old.chain.stages.size(), current.chain.stages.size());
    for (size_t s = 0; s < old.chain.stages.size(); ++s)
        ExpectSameTable(*old.chain.stages[s].table, *current.chain.stages[s].table);
    ASSERT_TRUE(old.chain.limit);
    ExpectSameTable(*old.chain.limit, *current.chain.limit);
    EXPECT_EQ(old.faceVertices, current.faceVertices);
    // ...and checked as strictly: a version-1 file with a wrong meaning is refused.
    for (test::BadStencilFile const& f : test::SemanticCorruptions(b)) {
        SCOPED_TRACE(f.name);
        std::vector<unsigned char> v1 = f.bytes;
        test::ResealVersion1(v1);
        ExpectRefused(v1, f.expected);
    }
}

// Version-2 files (no channels; the same bytes as a version-3 file without
// channels but for the version field and the CRC) are read into the same
// tables, and checked as strictly; field 68 is reserved there.
TEST_F(StencilIOBadFile, Version2FilesAreRead) {
    StencilFile current = ReadStencils<float>(path);
    ASSERT_EQ(Get32(good, test::kNumFVarChannelsAt), 0u);
    std::vector<unsigned char> b = good;
    Put32(b, test::kVersionAt, 2);
    Reseal(b);
    Spit(path, b);
    EXPECT_EQ(ReadStencilFileInfo(path).version, 2u);
    StencilFile old = ReadStencils<float>(path);
    ASSERT_EQ(old.chain.stages.size(), current.chain.stages.size());
    for (size_t s = 0; s < old.chain.stages.size(); ++s)
        ExpectSameTable(*old.chain.stages[s].table, *current.chain.stages[s].table);
    ASSERT_TRUE(old.chain.limit);
    ExpectSameTable(*old.chain.limit, *current.chain.limit);
    EXPECT_EQ(old.faceVertices, current.faceVertices);
    EXPECT_TRUE(old.fvarChannels.empty());
    std::vector<test::BadStencilFile> bad = test::SemanticCorruptions(b);
    ASSERT_EQ(bad.size(), 13u);
    for (test::BadStencilFile const& f : bad) {
        SCOPED_TRACE(f.name);
        ExpectRefused(f.bytes, f.expected);
    }
    // A version-3 file with a channel relabelled version 2: field 68 is reserved there.
    PolarRefiner r(test::UvDome(5, 4));
    r.RefineUniform(1);
    WriteStencils(path, CreateStencilFile<float>(r, 1));
    b = Slurp(path);
    ASSERT_EQ(Get32(b, test::kNumFVarChannelsAt), 1u);
    Put32(b, test::kVersionAt, 2);
    Reseal(b);
    ExpectRefused(b, "reserved header field is 1");
}

// --- Face-varying channels (version 3) ------------------------------------

// The dome with UVs continuous at its pole (corners-only: C^2PS rules on the
// channel there, with its own Fourier table) and the UV sphere (a seam at
// both poles: Far's rules on the C^2PS topology).
ControlMesh CornersOnly(ControlMesh m) {
    m.sdcOptions.SetFVarLinearInterpolation(OpenSubdiv::Sdc::Options::FVAR_LINEAR_CORNERS_ONLY);
    return m;
}
std::vector<ControlMesh> UvMeshes() {
    ControlMesh bound1 = LoadShape("catmark_fvar_bound1.obj");
    bound1.sdcOptions.SetFVarLinearInterpolation(OpenSubdiv::Sdc::Options::FVAR_LINEAR_BOUNDARIES);
    return {CornersOnly(test::UvDome(6, 5)), CornersOnly(test::UvSphere(8, 6)), bound1};
}

// Round trip of files with channels: every table bit-exact, the control
// values and the value topology as written; the channel's content is the
// factory's face-varying chain, the mesh's values and GetVisibleFaceValues().
template <typename REAL>
void RoundTripChannels(ControlMesh const& mesh, int level) {
    SCOPED_TRACE(mesh.name);
    PolarRefiner r(mesh);
    r.RefineUniform(level);
    for (StencilFileLayout layout : kLayouts) {
        SCOPED_TRACE("layout " + std::to_string((int)layout));
        StencilExportOptions o;
        o.layout = layout;
        o.limit = true;
        StencilFileReal<REAL> a = CreateStencilFile<REAL>(r, level, o);
        ASSERT_EQ(a.fvarChannels.size(), 1u);
        std::string path = TempPath("channels.fps");
        WriteStencils(path, a);
        EXPECT_EQ(GetStencilFileSize(a), Slurp(path).size());
        EXPECT_EQ(ReadStencilFileInfo(path).numFVarChannels, 1);
        StencilFileReal<REAL> b = ReadStencils<REAL>(path);
        std::remove(path.c_str());
        ASSERT_EQ(b.fvarChannels.size(), 1u);
        StencilFVarChannelReal<REAL> const& ca = a.fvarChannels[0];
        StencilFVarChannelReal<REAL> const& cb = b.fvarChannels[0];
        EXPECT_EQ(cb.chain.interpolationMode,
                  PolarStencilChainReal<REAL>::Mode::INTERPOLATE_FACE_VARYING);
        EXPECT_EQ(cb.chain.fvarChannel, 0);
        EXPECT_EQ(cb.chain.layout, layout);
        EXPECT_EQ(cb.chain.level, level);
        EXPECT_EQ(cb.width, 2);
        EXPECT_EQ(cb.fvarInterpolation, mesh.sdcOptions.GetFVarLinearInterpolation());
        EXPECT_EQ(cb.chain.numControlVertices, mesh.fvarChannels[0].numValues);
        EXPECT_EQ(cb.chain.numOutputVertices, r.GetLevelData(level).fvar[0].numValues);
        EXPECT_EQ(cb.chain.bufferSize, ca.chain.bufferSize);
        EXPECT_EQ(cb.chain.outputOffset, ca.chain.outputOffset);
        EXPECT_EQ(cb.controlValues, mesh.fvarChannels[0].values);
        std::vector<int> visible;
        GetVisibleFaceValues(r.GetLevelData(level), 0, visible);
        EXPECT_EQ(cb.valueIndices, visible);
        EXPECT_FALSE(cb.chain.limit);  // limit stencils: vertex data only
        // The factory's face-varying chain, table for table.
        typename PolarStencilTableFactoryReal<REAL>::Options fo;
        fo.layout = layout;
        fo.level = level;
        fo.interpolationMode = PolarStencilChainReal<REAL>::Mode::INTERPOLATE_FACE_VARYING;
        auto chain = PolarStencilTableFactoryReal<REAL>::Create(r, fo);
        EXPECT_EQ(cb.chain.bufferSize, chain.bufferSize);
        EXPECT_EQ(cb.chain.outputOffset, chain.outputOffset);
        ASSERT_EQ(cb.chain.stages.size(), chain.stages.size());
        ASSERT_EQ(cb.chain.stages.size(), ca.chain.stages.size());
        for (size_t s = 0; s < cb.chain.stages.size(); ++s) {
            EXPECT_EQ(cb.chain.stages[s].srcOffset, chain.stages[s].srcOffset);
            EXPECT_EQ(cb.chain.stages[s].dstOffset, chain.stages[s].dstOffset);
            ExpectSameTable(*cb.chain.stages[s].table, *chain.stages[s].table);
        }
        // The vertex chain is unchanged by the channels.
        EXPECT_EQ(b.faceVertices, a.faceVertices);
        ASSERT_EQ(b.chain.stages.size(), a.chain.stages.size());
    }
}

TEST(StencilIOChannels, RoundTripIsBitExactFloat) {
    for (ControlMesh const& m : UvMeshes())
        RoundTripChannels<float>(m, 2);
}
TEST(StencilIOChannels, RoundTripIsBitExactDouble) {
    for (ControlMesh const& m : UvMeshes())
        RoundTripChannels<double>(m, 2);
}

// Evaluating a channel read back reproduces RefineFaceVarying (the refiner's
// per-level face-varying operators): 1e-12 in double, float within 1e-6.
TEST(StencilIOChannels, ChannelChainReproducesRefineFaceVarying) {
    for (ControlMesh const& mesh : UvMeshes()) {
        PolarRefiner r(mesh);
        r.RefineUniform(3);
        std::vector<double> ref = RefineFaceVarying(r, 0, 3);
        for (StencilFileLayout layout : kLayouts) {
            StencilExportOptions o;
            o.layout = layout;
            std::string path = TempPath("fvar_eval.fps");
            WriteStencils(path, CreateStencilFile<double>(r, 3, o));
            std::vector<double> d = EvaluateStencilFileChannel(ReadStencils<double>(path), 0);
            WriteStencils(path, CreateStencilFile<float>(r, 3, o));
            std::vector<float> f = EvaluateStencilFileChannel(ReadStencils<float>(path), 0);
            std::remove(path.c_str());
            EXPECT_LT(MaxAbsDiff(d, ref), 1e-12) << mesh.name << " layout " << (int)layout;
            EXPECT_LT(MaxAbsDiff(std::vector<double>(f.begin(), f.end()), ref), 1e-6)
                << mesh.name << " layout " << (int)layout;
        }
    }
}

// Where the channel is continuous at the pole (the dome, corners-only), its
// chain carries the channel's own Fourier table (five moments per pole); at
// a seam pole (the sphere) there is none.
TEST(StencilIOChannels, ContinuousPolesGetTheirOwnFourierTable) {
    ControlMesh dome = CornersOnly(test::UvDome(6, 5)), sphere = CornersOnly(test::UvSphere(8, 6));
    for (ControlMesh const* m : {&dome, &sphere}) {
        PolarRefiner r(*m);
        r.RefineUniform(1);
        ASSERT_FALSE(r.GetLevelData(0).poles.empty()) << m->name;
        StencilFile f = CreateStencilFile<float>(r, 1);
        StencilFVarChannelReal<float> const& c = f.fvarChannels.at(0);
        int V0 = m->fvarChannels[0].numValues;
        int M0 = r.GetLevelData(0).fvar[0].GetNumMoments();
        EXPECT_EQ(M0, m == &dome ? 5 : 0) << m->name;
        ASSERT_EQ(c.chain.stages.size(), m == &dome ? 2u : 1u) << m->name;
        EXPECT_EQ(c.chain.outputOffset, V0 + M0);
        EXPECT_EQ(c.chain.bufferSize, V0 + M0 + r.GetLevelData(1).fvar[0].numValues);
    }
}

TEST(StencilIOChannels, ExportWithoutFaceVaryingHasNoChannelSection) {
    PolarRefiner r(CornersOnly(test::UvDome(5, 4)));
    r.RefineUniform(1);
    StencilExportOptions o;
    o.faceVarying = false;
    std::string path = TempPath("nofvar.fps");
    StencilFile f = CreateStencilFile<float>(r, 1, o);
    EXPECT_TRUE(f.fvarChannels.empty());
    WriteStencils(path, f);
    std::vector<unsigned char> b = Slurp(path);
    EXPECT_EQ(Get32(b, test::kNumFVarChannelsAt), 0u);
    size_t end = 0;
    EXPECT_TRUE(test::ChannelSections(b, &end).empty());
    EXPECT_EQ(end, b.size());
    std::remove(path.c_str());
    EXPECT_THROW(EvaluateStencilFileChannel(f, 0), Error);
}

// The document's description of the channel sections (test::ChannelSections,
// written from docs/stencil-format.md alone) walks a written file to its last
// byte and finds there the mesh's control values, the chain's records and the
// value topology.
TEST(StencilIOChannels, DocumentedLayoutWalksTheFile) {
    for (ControlMesh const& mesh : UvMeshes())
        for (StencilFileLayout layout : kLayouts) {
            SCOPED_TRACE(mesh.name + " layout " + std::to_string((int)layout));
            PolarRefiner r(mesh);
            r.RefineUniform(2);
            StencilExportOptions o;
            o.layout = layout;
            o.limit = true;
            std::string path = TempPath("walk.fps");
            StencilFileReal<double> f = CreateStencilFile<double>(r, 2, o);
            WriteStencils(path, f);
            std::vector<unsigned char> b = Slurp(path);
            std::remove(path.c_str());
            size_t end = 0;
            std::vector<test::ChannelSection> cs = test::ChannelSections(b, &end);
            EXPECT_EQ(end, b.size());
            ASSERT_EQ(cs.size(), 1u);
            test::ChannelSection const& c = cs[0];
            FVarChannel const& ch = mesh.fvarChannels[0];
            EXPECT_EQ(c.width, 2u);
            EXPECT_EQ(Get32(b, c.record + 4),
                      (uint32_t)mesh.sdcOptions.GetFVarLinearInterpolation());
            EXPECT_EQ(c.numControl, (uint32_t)ch.numValues);
            EXPECT_EQ(c.numOutput, (uint32_t)r.GetLevelData(2).fvar[0].numValues);
            EXPECT_EQ(c.numTables, (uint32_t)f.fvarChannels[0].chain.stages.size());
            EXPECT_EQ(0, std::memcmp(b.data() + c.controlValues, ch.values.data(),
                                     8 * ch.values.size()));  // little-endian host
            std::vector<int> visible;
            GetVisibleFaceValues(r.GetLevelData(2), 0, visible);
            for (size_t k = 0; k < visible.size(); ++k)
                ASSERT_EQ(Get32(b, c.valueIndices + 4 * k), (uint32_t)visible[k]) << k;
            // The channel's tables read and write its own buffer: the first reads
            // the control values.
            EXPECT_EQ(Get32(b, c.tables.at(0) + 8), 0u);
        }
}

class StencilIOBadChannel : public StencilIOBadFile {
protected:
    void SetUp() override {
        PolarRefiner r(CornersOnly(test::UvDome(5, 4)));
        r.RefineUniform(1);
        StencilExportOptions o;
        o.limit = true;
        path = TempPath("badchannel.fps");
        WriteStencils(path, CreateStencilFile<float>(r, 1, o));
        good = Slurp(path);
        numControl = r.GetLevelData(0).numVertices;
    }
};

TEST_F(StencilIOBadChannel, EveryTruncationIsRefused) {
    ASSERT_NO_THROW(ReadStencils<float>(path));
    size_t channels = test::ChannelSections(good).at(0).record;
    for (size_t n = channels - 8; n < good.size(); n += 7) {
        std::vector<unsigned char> cut(good.begin(), good.begin() + n);
        test::Put64(cut, test::kFileSizeAt, cut.size());  // even with the size field adjusted
        Reseal(cut);
        Spit(path, cut);
        EXPECT_THROW(ReadStencils<float>(path), Error) << n << " bytes";
    }
    std::vector<unsigned char> longer = good;
    longer.push_back(0);
    test::Put64(longer, test::kFileSizeAt, longer.size());
    Reseal(longer);
    ExpectRefused(longer, "unexpected bytes after the last channel");
}

TEST_F(StencilIOBadChannel, FlippedBitsInChannelsAreRefused) {
    std::mt19937 rng(11);
    size_t channels = test::ChannelSections(good).at(0).record;
    for (int k = 0; k < 100; ++k) {
        std::vector<unsigned char> b = good;
        size_t at = channels + rng() % (b.size() - channels);
        b[at] ^= (unsigned char)(1u << (rng() % 8));
        Spit(path, b);
        EXPECT_THROW(ReadStencils<float>(path), Error) << "byte " << at;
    }
}

// Sealed channel sections whose meaning is wrong: one message each.
TEST_F(StencilIOBadChannel, SealedChannelsWithWrongMeaningAreRefusedOneErrorEach) {
    ASSERT_EQ(test::ChannelSections(good).at(0).numTables, 2u);  // Fourier + composed
    std::vector<test::BadStencilFile> bad = test::ChannelCorruptions(good);
    ASSERT_EQ(bad.size(), 10u);
    for (test::BadStencilFile const& f : bad) {
        SCOPED_TRACE(f.name);
        ExpectRefused(f.bytes, f.expected);
    }
    // ...and the vertex part's corruptions still are, with a channel after it.
    for (test::BadStencilFile const& f : test::SemanticCorruptions(good)) {
        SCOPED_TRACE(f.name);
        if (f.name.find("numFVarChannels") == std::string::npos)
            ExpectRefused(f.bytes, f.expected);
    }
    std::vector<unsigned char> b = good;
    Put32(b, test::kNumFVarChannelsAt, 2);  // a second channel that is not there
    Reseal(b);
    ExpectRefused(b, "channel 1");
}

// The stencil fuzzer's seeds (fuzz/corpus-stencil) are valid files of
// versions 1 and 3, with and without channels, and its FixChecksum seals
// each as the version it states: a *_fixcrc.bin seed (an odd first byte,
// then the file) with its size and CRC fields cleared is sealed back into
// the .fps file, so mutations of either get past the checksum.
TEST(StencilIO, FuzzSeedsAreValidAndFixChecksumSealsEveryVersion) {
    std::string dir = std::string(FAR_POLAR_SOURCE_DIR) + "/fuzz/corpus-stencil/";
    std::set<uint32_t> versions;
    int withChannels = 0;
    for (char seed : std::string("abcdef")) {
        std::string fps = dir + "seed_" + seed + ".fps";
        SCOPED_TRACE(fps);
        StencilFileInfo info = ReadStencilFileInfo(fps);
        versions.insert(info.version);
        if (info.precision == StencilPrecision::Double)
            EXPECT_NO_THROW(ReadStencils<double>(fps));
        else
            EXPECT_NO_THROW(ReadStencils<float>(fps));
        withChannels += info.numFVarChannels > 0;
        std::vector<unsigned char> good = Slurp(fps),
                                   fix = Slurp(dir + "seed_" + seed + "_fixcrc.bin");
        ASSERT_EQ(fix.size(), good.size() + 1);
        EXPECT_EQ(fix[0] & 1, 1);
        std::string bytes(fix.begin() + 1, fix.end());
        for (int i = 16; i < 28; ++i)
            bytes[i] = 0;
        far_polar_stencil_fuzz::FixChecksum(bytes);
        EXPECT_EQ(std::vector<unsigned char>(bytes.begin(), bytes.end()), good);
    }
    EXPECT_EQ(versions, (std::set<uint32_t>{1, 3}));
    EXPECT_EQ(withChannels, 2);
}

// A stencil file contains its chains (no slicing base class): it owns its
// tables through std::unique_ptr, so it is move-only, and a move hands the
// very same tables (and the channels' tables) to the new owner.
static_assert(!std::is_copy_constructible<StencilFileReal<double>>::value &&
                  !std::is_copy_assignable<StencilFileReal<double>>::value,
              "a stencil file owns its tables: not copyable");
static_assert(std::is_nothrow_move_constructible<StencilFileReal<float>>::value &&
                  std::is_nothrow_move_assignable<StencilFileReal<float>>::value,
              "a stencil file moves without throwing");
static_assert(!std::is_copy_constructible<StencilFVarChannelReal<float>>::value &&
                  std::is_nothrow_move_constructible<StencilFVarChannelReal<double>>::value,
              "a channel owns its tables: move-only");
static_assert(
    !std::is_base_of<PolarStencilChainReal<float>, StencilFileReal<float>>::value &&
        !std::is_base_of<PolarStencilChainReal<float>, StencilFVarChannelReal<float>>::value,
    "the chain is a member, not a base");

TEST(StencilIO, MoveKeepsTheTablesTheFileOwns) {
    PolarRefiner r(CornersOnly(test::UvDome(5, 4)));
    r.RefineUniform(2);
    StencilExportOptions o;
    o.limit = true;
    StencilFileReal<double> a = CreateStencilFile<double>(r, 2, o);
    ASSERT_FALSE(a.chain.stages.empty());
    ASSERT_TRUE(a.chain.limit);
    ASSERT_EQ(a.fvarChannels.size(), 1u);
    ASSERT_FALSE(a.fvarChannels[0].chain.stages.empty());
    auto const* stage0 = a.chain.stages[0].table.get();
    auto const* limit = a.chain.limit.get();
    auto const* channelStage0 = a.fvarChannels[0].chain.stages[0].table.get();
    std::vector<double> buffer = EvaluateStencilFile(a, r.GetControlMesh().positions);
    std::vector<double> uv = EvaluateStencilFileChannel(a, 0);

    StencilFileReal<double> b = std::move(a);
    EXPECT_EQ(b.chain.stages[0].table.get(), stage0);
    EXPECT_EQ(b.chain.limit.get(), limit);
    EXPECT_EQ(b.fvarChannels.at(0).chain.stages[0].table.get(), channelStage0);
    EXPECT_TRUE(a.chain.stages.empty());  // NOLINT(bugprone-use-after-move): moved from
    EXPECT_FALSE(a.chain.limit);          // NOLINT(bugprone-use-after-move)
    EXPECT_EQ(EvaluateStencilFile(b, r.GetControlMesh().positions), buffer);
    EXPECT_EQ(EvaluateStencilFileChannel(b, 0), uv);

    StencilFileReal<double> c;
    c = std::move(b);
    EXPECT_EQ(c.chain.stages[0].table.get(), stage0);
    EXPECT_EQ(c.fvarChannels.at(0).chain.stages[0].table.get(), channelStage0);
}

TEST(StencilIO, WritesAreAtomic) {
    PolarRefiner r(FlatCap(5, 3));
    r.RefineUniform(1);
    StencilFile f = CreateStencilFile<float>(r, 1);
    // Unwritable: throws, nothing created.
    std::string bad = TempPath("no/such/dir/x.fps");
    EXPECT_THROW(WriteStencils(bad, f), Error);
    // Over an existing file: replaced whole, no temporary left beside it.
    std::string dir = ::testing::TempDir() + "/stencilIO_atomic_" + std::to_string(getpid());
    ASSERT_EQ(0, system(("mkdir -p '" + dir + "'").c_str()));
    std::string path = dir + "/t.fps";
    Spit(path, std::vector<unsigned char>(10, 'x'));
    WriteStencils(path, f);
    EXPECT_NO_THROW(ReadStencils<float>(path));
    int entries = 0;
    if (DIR* d = opendir(dir.c_str())) {
        while (dirent* e = readdir(d))
            entries += e->d_name[0] != '.';
        closedir(d);
    }
    EXPECT_EQ(entries, 1);
    // An inconsistent table is refused before anything is written.
    StencilFile broken = CreateStencilFile<float>(r, 1);
    broken.faceVertices[0] = broken.chain.numOutputVertices;
    std::vector<unsigned char> before = Slurp(path);
    EXPECT_THROW(WriteStencils(path, broken), Error);
    EXPECT_EQ(Slurp(path), before);
    std::remove(path.c_str());
    rmdir(dir.c_str());
}

}  // namespace
}  // namespace far_polar
