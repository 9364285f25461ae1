//
// PolarRefinerFactory: a PolarRefiner built from what a Far client holds (a
// Far::TopologyDescriptor or a Far::TopologyRefiner), read back through
// TopologyLevel with Far's accessor names, checked against Far itself.
//
#include "far_polar/polarRefinerFactory.h"
#include "farReference.h"
#include "far_polar/farDescriptor.h"
#include "far_polar/objIO.h"
#include "far_polar/primvarRefiner.h"
#include "testUtils.h"

#include <opensubdiv/far/ptexIndices.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <gtest/gtest.h>

#include <memory>

using namespace far_polar;
namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

namespace {

/// Far's descriptor of \p m (which must outlive it), editable as a client's.
struct Descriptor {
    FarTopologyDescriptor far;
    Far::TopologyDescriptor d;
    explicit Descriptor(ControlMesh const& m) : far(m), d(far.Get()) {}
};

std::unique_ptr<Far::TopologyRefiner> farFromDescriptor(Far::TopologyDescriptor const& d,
                                                        Sdc::Options sdc) {
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    return std::unique_ptr<Far::TopologyRefiner>(
        Factory::Create(d, Factory::Options(Sdc::SCHEME_CATMARK, sdc)));
}

/// Every level's faces, holes and counts as Far's own refinement has them.
void expectLevelsEqualFar(PolarRefiner const& r, Far::TopologyRefiner const& far, int levels) {
    for (int l = 0; l <= levels; ++l) {
        TopologyLevel const& L = r.GetLevel(l);
        Far::TopologyLevel const& F = far.GetLevel(l);
        ASSERT_EQ(L.GetNumVertices(), F.GetNumVertices()) << "level " << l;
        ASSERT_EQ(L.GetNumFaces(), F.GetNumFaces()) << "level " << l;
        ASSERT_EQ(L.GetNumFaceVertices(), F.GetNumFaceVertices()) << "level " << l;
        for (int f = 0; f < F.GetNumFaces(); ++f) {
            Far::ConstIndexArray a = L.GetFaceVertices(f), b = F.GetFaceVertices(f);
            ASSERT_EQ(a.size(), b.size());
            for (int k = 0; k < a.size(); ++k)
                ASSERT_EQ(a[k], b[k]) << "level " << l << " face " << f;
            ASSERT_EQ(L.IsFaceHole(f), F.IsFaceHole(f)) << "level " << l << " face " << f;
        }
    }
}

Sdc::Options edgeOnly() {
    Sdc::Options o;
    o.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
    return o;
}

}  // namespace

TEST(PolarRefinerFactory, DescriptorRefinesAsTheControlMeshPath) {
    ControlMesh m = ReadObj(test::DataPath("globe.obj"));
    Descriptor desc(m);
    auto fromDesc = PolarRefinerFactory::Create(
        desc.d, PolarRefinerFactory::Options(Sdc::SCHEME_CATMARK, m.sdcOptions));
    PolarRefiner fromMesh(m);
    ASSERT_GT(fromMesh.GetNumPoles(), 0);
    EXPECT_EQ(fromDesc->GetNumPoles(), fromMesh.GetNumPoles());
    fromDesc->RefineUniform(Far::TopologyRefiner::UniformOptions(3));
    fromMesh.RefineUniform(3);
    EXPECT_EQ(fromDesc->GetNumLevels(), 4);
    // Positions are handed to evaluation: the descriptor carried none.
    EXPECT_TRUE(fromDesc->GetControlMesh().positions.empty());
    EXPECT_EQ(RefinePositions(*fromDesc, m.positions, 3),
              RefinePositions(fromMesh, m.positions, 3));
}

TEST(PolarRefinerFactory, CreasesCornersAndHolesRefineAsFar) {
    // A cube (no pole): every level must be Far's, tags and holes included.
    ControlMesh m = test::LoadShape("catmark_cube_creases2.obj");
    m.cornerVertices = {0, 5};
    m.cornerSharpness = {2.5f, 10.0f};
    m.holeFaces = {3};
    Descriptor desc(m);
    auto r = PolarRefinerFactory::Create(
        desc.d, PolarRefinerFactory::Options(Sdc::SCHEME_CATMARK, m.sdcOptions));
    r->RefineUniform(3);
    test::FarResult far = test::FarRefine(m, 3);
    ASSERT_TRUE(far.refiner);
    expectLevelsEqualFar(*r, *far.refiner, 3);
    EXPECT_LT(test::MaxAbsDiff(RefinePositions(*r, m.positions, 3), far.positions[3]), 1e-12);
    EXPECT_EQ(r->GetNumVerticesTotal(), far.refiner->GetNumVerticesTotal());
    EXPECT_EQ(r->GetNumFacesTotal(), far.refiner->GetNumFacesTotal());
    EXPECT_FLOAT_EQ(r->GetLevel(0).GetVertexSharpness(0), 2.5f);
    EXPECT_GT(r->GetLevel(0).GetNumSharpEdges(), 0);
}

TEST(PolarRefinerFactory, LeftHandedFacesAreReversedAsFarReversesThem) {
    ControlMesh m = test::LoadShape("catmark_lefthanded.obj");
    Descriptor desc(m);
    desc.d.isLeftHanded = true;
    Sdc::Options sdc = edgeOnly();
    auto far = farFromDescriptor(desc.d, sdc);
    ASSERT_TRUE(far);
    far->RefineUniform(Far::TopologyRefiner::UniformOptions(2));
    auto r =
        PolarRefinerFactory::Create(desc.d, PolarRefinerFactory::Options(Sdc::SCHEME_CATMARK, sdc));
    r->RefineUniform(2);
    expectLevelsEqualFar(*r, *far, 2);
}

TEST(PolarRefinerFactory, LeftHandedPoleIsStillDetected) {
    ControlMesh m = test::FlatCap(12, 4);
    // Wind every face the other way: a left-handed client's cap.
    std::vector<int> left;
    size_t base = 0;
    for (int n : m.faceSizes) {
        left.push_back(m.faceVertices[base]);
        for (int j = n - 1; j > 0; --j)
            left.push_back(m.faceVertices[base + j]);
        base += n;
    }
    ControlMesh lm = m;
    lm.faceVertices = left;
    Descriptor desc(lm);
    desc.d.isLeftHanded = true;
    auto r = PolarRefinerFactory::Create(
        desc.d, PolarRefinerFactory::Options(Sdc::SCHEME_CATMARK, edgeOnly()));
    EXPECT_EQ(r->GetNumPoles(), 1);
    r->RefineUniform(2);
    PolarRefiner right(m);
    right.RefineUniform(2);
    EXPECT_EQ(RefinePositions(*r, m.positions, 2), RefinePositions(right, m.positions, 2));
}

TEST(PolarRefinerFactory, FaceVaryingTopologyComesFromTheDescriptor) {
    ControlMesh m = test::LoadShape("catmark_fvar_bound1.obj");
    ASSERT_FALSE(m.fvarChannels.empty());
    Descriptor desc(m);
    auto r = PolarRefinerFactory::Create(
        desc.d, PolarRefinerFactory::Options(Sdc::SCHEME_CATMARK, m.sdcOptions));
    r->RefineUniform(2);
    auto far = test::FarRefiner(m, 2, true);
    ASSERT_TRUE(far);
    for (int l = 0; l <= 2; ++l) {
        ASSERT_EQ(r->GetLevel(l).GetNumFVarChannels(), 1);
        ASSERT_EQ(r->GetLevel(l).GetNumFVarValues(0), far->GetLevel(l).GetNumFVarValues(0));
        for (int f = 0; f < far->GetLevel(l).GetNumFaces(); ++f) {
            Far::ConstIndexArray a = r->GetLevel(l).GetFaceFVarValues(f, 0);
            Far::ConstIndexArray b = far->GetLevel(l).GetFaceFVarValues(f, 0);
            for (int k = 0; k < b.size(); ++k)
                ASSERT_EQ(a[k], b[k]) << "level " << l << " face " << f;
        }
    }
    EXPECT_EQ(r->GetNumFVarValuesTotal(0), far->GetNumFVarValuesTotal(0));
    // No values came with the descriptor: the value-holding call says so.
    EXPECT_THROW(RefineFaceVarying(*r, 0, 1), Error);
}

TEST(PolarRefinerFactory, FarRefinerLevel0BuildsTheSameRefiner) {
    ControlMesh m = ReadObj(test::DataPath("globe.obj"));
    m.creaseVertexPairs = {m.faceVertices[40], m.faceVertices[41]};
    m.creaseSharpness = {1.5f};
    Descriptor desc(m);
    auto far = farFromDescriptor(desc.d, m.sdcOptions);
    ASSERT_TRUE(far);
    auto a = PolarRefinerFactory::Create(*far);
    auto b = PolarRefinerFactory::Create(
        desc.d, PolarRefinerFactory::Options(Sdc::SCHEME_CATMARK, m.sdcOptions));
    EXPECT_EQ(a->GetNumPoles(), b->GetNumPoles());
    a->RefineUniform(2);
    b->RefineUniform(2);
    EXPECT_EQ(RefinePositions(*a, m.positions, 2), RefinePositions(*b, m.positions, 2));
}

TEST(PolarRefinerFactory, BaseFarRefinerServesFarsLevel0Utilities) {
    ControlMesh m = ReadObj(test::DataPath("globe.obj"));
    Descriptor desc(m);
    auto r = PolarRefinerFactory::Create(
        desc.d, PolarRefinerFactory::Options(Sdc::SCHEME_CATMARK, m.sdcOptions));
    auto far = farFromDescriptor(desc.d, m.sdcOptions);
    r->RefineUniform(1);
    Far::PtexIndices ours(r->GetBaseFarRefiner()), theirs(*far);
    EXPECT_EQ(ours.GetNumFaces(), theirs.GetNumFaces());
    EXPECT_EQ(r->GetBaseFarRefiner().GetLevel(0).GetNumVertices(), m.numVertices);
}

TEST(PolarRefinerFactory, LoopAndBilinearAreRefusedByName) {
    ControlMesh m = test::FlatCap(8, 3);
    Descriptor desc(m);
    for (Sdc::SchemeType t : {Sdc::SCHEME_LOOP, Sdc::SCHEME_BILINEAR}) {
        try {
            PolarRefinerFactory::Create(desc.d, PolarRefinerFactory::Options(t));
            FAIL() << "scheme accepted";
        } catch (Error const& e) {
            std::string what = e.what();
            EXPECT_NE(what.find(t == Sdc::SCHEME_LOOP ? "Loop" : "Bilinear"), std::string::npos)
                << what;
        }
    }
}

TEST(PolarRefinerFactory, BadDescriptorsAreErrors) {
    ControlMesh m = test::FlatCap(8, 3);
    Descriptor desc(m);
    Far::TopologyDescriptor d = desc.d;
    d.vertIndicesPerFace = nullptr;
    EXPECT_THROW(PolarRefinerFactory::Create(d), Error);
    d = desc.d;
    d.numFaces = -1;
    EXPECT_THROW(PolarRefinerFactory::Create(d), Error);
    std::vector<int> bad = m.faceVertices;
    bad[5] = m.numVertices + 3;
    d = desc.d;
    d.vertIndicesPerFace = bad.data();
    EXPECT_THROW(PolarRefinerFactory::Create(d), Error);
}

TEST(PolarRefinerFactory, UniformOptionsAsFarsAndLevelsOutOfRangeThrow) {
    ControlMesh m = test::FlatCap(8, 3);
    Descriptor desc(m);
    auto r = PolarRefinerFactory::Create(desc.d);
    Far::TopologyRefiner::UniformOptions uo(2);
    uo.orderVerticesFromFacesFirst = true;
    EXPECT_THROW(r->RefineUniform(uo), Error);
    uo.orderVerticesFromFacesFirst = false;
    r->RefineUniform(uo);
    EXPECT_EQ(r->GetMaxLevel(), 2);
    EXPECT_THROW(r->GetLevel(3), Error);
    EXPECT_THROW(r->GetLevel(-1), Error);
    EXPECT_THROW(r->GetLevel(0).GetPole(1), Error);
    EXPECT_EQ(r->GetLevel(2).GetPole(0).GetValence(), 32);
    int fans = 0;
    for (int f = 0; f < r->GetLevel(2).GetNumFaces(); ++f)
        fans += r->GetLevel(2).IsFacePolarFan(f);
    EXPECT_EQ(fans, 32);
}
