//
// far_polar tests -- one exception type for every misuse: public accessors and
// factories handed a bad index, level, channel, option or size throw
// far_polar::Error (never std::out_of_range or another type), with a message
// that names the problem.
//
#include "far_polar/error.h"
#include "far_polar/levelOperators.h"
#include "far_polar/limitRows.h"
#include "far_polar/limitTessellation.h"
#include "far_polar/names.h"
#include "far_polar/patchSampling.h"
#include "far_polar/polarPatchMap.h"
#include "far_polar/polarPatchTable.h"
#include "far_polar/polarPatchTableFactory.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/polarStencilTableFactory.h"
#include "far_polar/poleJet.h"
#include "far_polar/primvarRefiner.h"
#include "far_polar/refinePrimvars.h"
#include "far_polar/sparseRows.h"
#include "far_polar/stencilTableFactory.h"

#include "uvMeshes.h"

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace far_polar {
namespace {

// Runs \p call and checks that it throws far_polar::Error (any other exception
// fails the test) whose message contains \p words.
void ExpectError(std::function<void()> const& call, std::string const& words) {
    try {
        call();
    } catch (Error const& e) {
        EXPECT_NE(std::string(e.what()).find(words), std::string::npos)
            << "message '" << e.what() << "' does not name '" << words << "'";
        return;
    } catch (std::exception const& e) {
        ADD_FAILURE() << "threw " << typeid(e).name() << " (" << e.what()
                      << "), not far_polar::Error; expected '" << words << "'";
        return;
    }
    ADD_FAILURE() << "threw nothing; expected far_polar::Error naming '" << words << "'";
}

// A dome with a valence-6 pole and a continuous UV channel, refined to level 2,
// varying weights recorded.
class Errors : public ::testing::Test {
protected:
    void SetUp() override {
        PolarRefinerOptions o;
        o.varying = true;
        refiner = std::make_unique<PolarRefiner>(test::UvDome(6, 4), o);
        refiner->RefineUniform(2);
        ASSERT_EQ(refiner->GetNumPoles(), 1);
        ASSERT_EQ(refiner->GetNumFVarChannels(), 1);
    }
    std::unique_ptr<PolarRefiner> refiner;
};

TEST_F(Errors, RefinerAccessorsRejectMissingLevelsAndChannels) {
    PolarRefiner const& r = *refiner;
    ExpectError([&] { r.GetLevel(99); }, "level 99");
    ExpectError([&] { r.GetLevel(-1); }, "level -1");
    ExpectError([&] { r.GetLevelOperator(99); }, "level operator 99");
    ExpectError([&] { r.GetFVarLevelOperator(5, 0); }, "face-varying channel 5");
    ExpectError([&] { r.GetFVarLevelOperator(0, 2); }, "level operator 2");
    ExpectError([&] { r.GetFVarFourierOperator(5); }, "face-varying channel 5");
    ExpectError([&] { r.GetVaryingLevelOperator(99); }, "varying level operator 99");
    ExpectError([&] { r.GetLevel(0).GetPole(-1); }, "no configuration -1");
    ExpectError([&] { r.GetLevel(2).GetPole(1); }, "no configuration 1");
}

TEST_F(Errors, LevelFunctionsRejectUnrefinedLevelsAndBadSizes) {
    PolarRefiner const& r = *refiner;
    std::vector<double> const& P = r.GetControlMesh().positions;
    ExpectError([&] { RefinePositions(r, P, 3); }, "refine");
    ExpectError([&] { RefinePositions(r, std::vector<double>(5), 1); }, "3 coordinates");
    ExpectError([&] { RefineFaceVarying(r, 7, 1); }, "channel");
    ExpectError([&] { RefineVarying(r, P, 3, 9); }, "refine");
    ExpectError([&] { ComposeLevels(r, 9); }, "refine first");
    ExpectError([&] { CreateLimitRows(r, 9); }, "refine first");
    ExpectError([&] { ComputePoleJets(r, std::vector<double>(2)); }, "3 coordinates");
    ExpectError([&] { PoleJet::DerivativeRow(6); }, "0..5");
    ExpectError([&] { PoleJet::EigenRow(-1); }, "0..5");
    SparseRows A, B;
    A.numColumns = 2;  // B has no rows
    ExpectError([&] { Compose(A, B); }, "inner dimensions");
}

TEST_F(Errors, StencilFactoriesRejectMissingChannelsLevelsAndModes) {
    PolarRefiner const& r = *refiner;
    PolarStencilTableFactoryReal<double>::Options o;
    o.interpolationMode =
        OpenSubdiv::Far::StencilTableFactoryReal<double>::INTERPOLATE_FACE_VARYING;
    o.fvarChannel = 5;
    ExpectError([&] { PolarStencilTableFactoryReal<double>::Create(r, o); },
                "face-varying channel 5 does not exist");
    o = PolarStencilTableFactoryReal<double>::Options();
    o.level = 7;
    ExpectError([&] { PolarStencilTableFactoryReal<double>::Create(r, o); }, "level 7");
    o = PolarStencilTableFactoryReal<double>::Options();
    o.layout = StencilLayout(9);
    ExpectError([&] { PolarStencilTableFactoryReal<double>::Create(r, o); }, "unknown layout");
    PolarStencilChainReal<double> chain = PolarStencilTableFactoryReal<double>::Create(r);
    ExpectError([&] { chain.Evaluate(std::vector<double>(4)); }, "per control point");

    StencilTableFactory::Options f;
    f.interpolationMode = StencilTableFactory::INTERPOLATE_FACE_VARYING;
    f.fvarChannel = 5;
    ExpectError([&] { delete StencilTableFactory::Create(r, f); },
                "face-varying channel 5 does not exist");
}

// A buffer element of Far's concept that adds nothing (the calls below throw
// before any row is applied).
struct NullValue {
    void Clear() {}
    void AddWithWeight(NullValue const&, float) {}
};

TEST_F(Errors, PrimvarRefinerRejectsUnrefinedLevelsAndMissingChannels) {
    PrimvarRefiner pr(*refiner);
    std::vector<NullValue> src(1000), dst(1000);
    ExpectError([&] { pr.Interpolate(0, src, dst); }, "level 0 cannot be interpolated");
    ExpectError([&] { pr.Interpolate(3, src, dst); }, "level 3 cannot be interpolated");
    ExpectError([&] { pr.InterpolateFaceVarying(1, src, dst, 4); }, "channel 4");
    ExpectError([&] { pr.LimitFaceVarying(src, dst, 4); }, "channel 4");
}

TEST_F(Errors, PatchTableAccessorsRejectMissingPatchesPolesAndChannels) {
    PolarPatchTableOptions o;
    o.polarDepth = 2;
    o.generateFVarTables = true;
    std::unique_ptr<PolarPatchTable const> T = PolarPatchTableFactory::Create(*refiner, o);
    int n = T->GetNumPatches();
    ASSERT_GT(n, 0);
    ExpectError([&] { T->GetPatchKind(n); }, "GetPatchKind: no such patch");
    ExpectError([&] { T->GetPatchLevel(-1); }, "GetPatchLevel: no such patch");
    ExpectError([&] { T->GetPatchHandle(n); }, "GetPatchHandle: no such patch");
    PolarPatchTable::PatchHandle h = T->GetPatchHandle(0);
    h.arrayIndex = 99;
    int count = 0;
    ExpectError([&] { T->GetPatchVertices(h, &count); }, "patch array does not exist");
    ExpectError([&] { T->GetPatchFVarValues(h, 0); }, "patch array does not exist");
    double w[20];
    ExpectError([&] { T->EvaluateBasisAtPatchCoord(h, 0.5, 0.5, w); }, "patch does not exist");
    h = T->GetPatchHandle(0);
    h.patchIndex = -1;
    ExpectError([&] { T->EvaluateBasisAtPatchCoord(h, 0.5, 0.5, w); }, "patch does not exist");
    ExpectError([&] { T->GetPatchVertices(h, &count); }, "not in its array");
    ExpectError([&] { T->GetFVarValueWidth(3); }, "no face-varying channel 3");
    ExpectError([&] { T->IsFVarChannelPolar(0, 3); }, "no face-varying channel 3");
    ExpectError([&] { T->IsFVarChannelPolar(99, 0); }, "no pole 99");
    ExpectError([&] { T->ComputePoints(std::vector<double>(3)); }, "3 coordinates");
    ExpectError([&] { PolarToPtex(*T, 99, 0.5, 0.25); }, "no pole 99");
    ExpectError([&] { PolarToPtex(*T, -1, 0.5, 0.25); }, "no pole -1");

    PolarPatchMap map(*T);
    ExpectError([&] { map.FindPatch(-1, 0.5, 0.5); }, "ptex face -1");
    ExpectError([&] { map.FindPatch(T->GetNumPtexFaces(), 0.5, 0.5); }, "ptex face");
    PolarPatchCoord none;  // not made by a map
    EXPECT_FALSE(map.FindPatch(-1, 0.5, 0.5, &none));
    EXPECT_FALSE(none.IsValid());
    int idx[PolarPatchCoord::kMaxBasisPoints];
    double wc[PolarPatchCoord::kMaxBasisPoints];
    ExpectError([&] { T->EvaluateBasis(none, idx, wc); }, "invalid PolarPatchCoord");
    ExpectError([&] { T->EvaluateFaceVarying(none, std::vector<double>(), 0, wc); },
                "GetNumFVarPoints() values");
    double d[3] = {0, 0, 0};
    ExpectError([&] { ConvertToPtexDerivatives(&none, 1, 3, 3, d, d); }, "invalid PolarPatchCoord");
    PolarPatchCoord some = map.FindPatch(0, 0.5, 0.5);
    ExpectError([&] { ConvertToPtexDerivatives(&some, 1, 3, 2, d, d); }, "stride below length");
    ExpectError([&] { ConvertToPtexDerivatives(&some, 1, 3, 3, d, d, d); },
                "all three second-derivative buffers");
    std::vector<double> points = T->ComputePoints(refiner->GetControlMesh().positions);
    double P[3], N[3];
    ExpectError([&] { SamplePositionNormal(*T, map, points, -1, 0.5, 0.5, P, N); }, "no patch");
    ExpectError([&] { TessellateLimit(*refiner, *T, std::vector<double>(3), 2); },
                "GetNumPoints() points");
    ExpectError([&] { TessellateLimit(*refiner, *T, points, 0); }, "N outside 1..1024");
    ExpectError([&] { ComputeVertexLocations(*refiner, *T, 5); }, "refine");
}

TEST(ErrorsNames, ParseOrThrowNamesTheUnknownValue) {
    ExpectError([] { ParseOrThrow<StencilLayout>("sideways", "layout"); },
                "unknown layout 'sideways'");
}

}  // namespace
}  // namespace far_polar
