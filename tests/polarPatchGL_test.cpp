//
// far_polar tests -- the patch table on the GPU: Osd::GLComputeEvaluator::
// EvalPatches with the table's buffers in the form Osd::GLPatchTable gives
// them (patch arrays, an index buffer and a patch param buffer as GL buffer
// objects) equals Osd::CpuEvaluator::EvalPatches on the same float points.
// Needs a GL 4.3 context: a hidden GLFW window, under xvfb-run when there is
// no DISPLAY (the test runs itself there).
//
#include "far_polar/objIO.h"
#include "far_polar/polarPatchMap.h"
#include "far_polar/polarPatchTableFactory.h"
#include "testUtils.h"

#include <gtest/gtest.h>

#ifdef FAR_POLAR_HAVE_GL
#include <GLFW/glfw3.h>
#include <opensubdiv/osd/cpuEvaluator.h>
#include <opensubdiv/osd/cpuVertexBuffer.h>
#include <opensubdiv/osd/glComputeEvaluator.h>
#include <opensubdiv/osd/glVertexBuffer.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace Osd = OpenSubdiv::Osd;

namespace far_polar {
namespace {

namespace OsdNS = OpenSubdiv::Osd;

std::string g_self;

// Bits into a GL buffer: Osd::GLVertexBuffer holds floats, and UpdateData
// copies bytes (glBufferSubData), so ints and structs go in unchanged.
template <class T>
std::unique_ptr<OsdNS::GLVertexBuffer> upload(std::vector<T> const& v, int elementsPerItem) {
    size_t bytes = v.size() * sizeof(T);
    int count = (int)(bytes / (sizeof(float) * elementsPerItem));
    std::vector<float> f(bytes / sizeof(float));
    std::memcpy(f.data(), v.data(), bytes);
    std::unique_ptr<OsdNS::GLVertexBuffer> b(OsdNS::GLVertexBuffer::Create(elementsPerItem, count));
    b->UpdateData(f.data(), 0, count);
    return b;
}

// The table in Osd::GLPatchTable's form.
struct GLPolarPatchTable {
    std::vector<Osd::PatchArray> arrays;
    std::unique_ptr<OsdNS::GLVertexBuffer> indices, params;
    std::vector<Osd::PatchArray> const& GetPatchArrays() const { return arrays; }
    GLuint GetPatchIndexBuffer() const { return indices->BindVBO(); }
    GLuint GetPatchParamBuffer() const { return params->BindVBO(); }
};

struct CoordBuffer {
    std::vector<Osd::PatchCoord> c;
    Osd::PatchCoord* BindCpuBuffer() { return c.data(); }
};

using GetBufferSubData = void (*)(GLenum, GLintptr, GLsizeiptr, void*);
using MemoryBarrier = void (*)(GLbitfield);

TEST(PolarPatchGL, GLComputeEvaluatorEqualsTheCpuEvaluator) {
    if (!std::getenv("DISPLAY")) {
        // Run this test again under a virtual X server.
        std::string cmd = "xvfb-run -a -s '-screen 0 640x480x24' " + g_self +
                          " --gtest_filter=PolarPatchGL.GLComputeEvaluatorEqualsTheCpuEvaluator";
        int st = std::system(cmd.c_str());
        ASSERT_TRUE(WIFEXITED(st)) << cmd;
        EXPECT_EQ(WEXITSTATUS(st), 0) << cmd;
        return;
    }
    ASSERT_TRUE(glfwInit());
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    GLFWwindow* w = glfwCreateWindow(64, 64, "polarPatchGL_test", nullptr, nullptr);
    ASSERT_NE(w, nullptr) << "no GL 4.3 context";
    glfwMakeContextCurrent(w);
    auto getSub = (GetBufferSubData)glfwGetProcAddress("glGetBufferSubData");
    auto barrier = (MemoryBarrier)glfwGetProcAddress("glMemoryBarrier");
    auto bind = (void (*)(GLenum, GLuint))glfwGetProcAddress("glBindBuffer");
    ASSERT_TRUE(getSub && barrier && bind);
    {
        ControlMesh mesh = ReadObj(test::DataPath("globe.obj"));
        PolarRefiner refiner(mesh);
        auto T = PolarPatchTableFactory::Create(refiner);
        PolarPatchMap map(*T);
        std::vector<double> pts = T->ComputePoints(mesh.positions);
        std::vector<float> fp(pts.begin(), pts.end());
        int np = T->GetNumPoints();
        // Random points on every ptex face (pole corners, rings, cap, Far's).
        CoordBuffer coords;
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> U(0.0, 1.0);
        for (int F = 0; F < T->GetNumPtexFaces(); ++F)
            for (int i = 0; i < 4; ++i)
                coords.c.push_back(map.FindPatch(F, U(rng), U(rng)).GetOsdPatchCoord());
        int n = (int)coords.c.size();
        OsdNS::BufferDescriptor src(0, 3, 3), dst(0, 3, 3);
        // CPU.
        std::unique_ptr<OsdNS::CpuVertexBuffer> csrc(OsdNS::CpuVertexBuffer::Create(3, np)),
            cP(OsdNS::CpuVertexBuffer::Create(3, n)), cU(OsdNS::CpuVertexBuffer::Create(3, n)),
            cV(OsdNS::CpuVertexBuffer::Create(3, n));
        csrc->UpdateData(fp.data(), 0, np);
        ASSERT_TRUE(OsdNS::CpuEvaluator::EvalPatches(csrc.get(), src, cP.get(), dst, cU.get(), dst,
                                                     cV.get(), dst, n, &coords, T.get()));
        // GPU.
        GLPolarPatchTable G;
        G.arrays = T->GetPatchArrays();
        G.indices = upload(T->GetPatchIndices(), 1);
        G.params = upload(T->GetPatchParams(), 3);
        std::unique_ptr<OsdNS::GLVertexBuffer> gsrc(OsdNS::GLVertexBuffer::Create(3, np));
        gsrc->UpdateData(fp.data(), 0, np);
        auto gcoords = upload(coords.c, 5);
        std::unique_ptr<OsdNS::GLVertexBuffer> gP(OsdNS::GLVertexBuffer::Create(3, n)),
            gU(OsdNS::GLVertexBuffer::Create(3, n)), gV(OsdNS::GLVertexBuffer::Create(3, n));
        std::unique_ptr<OsdNS::GLComputeEvaluator> ev(
            OsdNS::GLComputeEvaluator::Create(src, dst, dst, dst));
        ASSERT_NE(ev, nullptr) << "Osd::GLComputeEvaluator::Create failed";
        ASSERT_TRUE(OsdNS::GLComputeEvaluator::EvalPatches(gsrc.get(), src, gP.get(), dst, gU.get(),
                                                           dst, gV.get(), dst, n, gcoords.get(), &G,
                                                           ev.get()));
        barrier(0xFFFFFFFFu);
        // Float rounding: differences in units of eps_float * sum |w| |P| (the
        // size of the rounding of each basis sum; the two evaluators sum in
        // different orders and the GPU may fuse multiply-adds).
        double worst[3] = {0, 0, 0}, worstPos = 0.0;
        double const eps = std::ldexp(1.0, -24);
        OsdNS::CpuVertexBuffer* cpu[3] = {cP.get(), cU.get(), cV.get()};
        OsdNS::GLVertexBuffer* gpu[3] = {gP.get(), gU.get(), gV.get()};
        std::vector<std::vector<float>> back(3, std::vector<float>(3 * (size_t)n));
        for (int k = 0; k < 3; ++k) {
            bind(0x8892 /* GL_ARRAY_BUFFER */, gpu[k]->BindVBO());
            getSub(0x8892, 0, (GLsizeiptr)(back[k].size() * sizeof(float)), back[k].data());
        }
        for (int i = 0; i < n; ++i) {
            Osd::PatchCoord const& pc = coords.c[i];
            double w[3][20];
            int nw = T->EvaluateBasisAtPatchCoord(pc.handle, pc.s, pc.t, w[0], w[1], w[2]);
            int cnt = 0;
            int const* cv = T->GetPatchVertices(pc.handle, &cnt);
            for (int k = 0; k < 3; ++k) {
                double scale = 0.0;
                for (int q = 0; q < nw; ++q) {
                    double const* P = &pts[3 * (size_t)cv[q]];
                    scale += std::fabs(w[k][q]) *
                             std::max({std::fabs(P[0]), std::fabs(P[1]), std::fabs(P[2])});
                }
                float const* c = cpu[k]->BindCpuBuffer() + 3 * i;
                double d = 0.0;
                for (int j = 0; j < 3; ++j)
                    d = std::max(d, (double)std::fabs(back[k][3 * i + j] - c[j]));
                worst[k] = std::max(worst[k], d / (eps * scale));
                if (k == 0)
                    worstPos = std::max(worstPos, d / 2.0);  // the unit globe: size 2
            }
        }
        std::printf(
            "globe: %d points, GLComputeEvaluator vs CpuEvaluator: position %.1e of "
            "size; in units of eps_float sum|w||P|: P %.1f, du %.1f, dv %.1f\n",
            n, worstPos, worst[0], worst[1], worst[2]);
        EXPECT_LT(worstPos, 1e-6);
        for (int k = 0; k < 3; ++k)
            EXPECT_LT(worst[k], 64.0) << "output " << k;
    }
    glfwDestroyWindow(w);
    glfwTerminate();
}

}  // namespace
}  // namespace far_polar

int main(int argc, char** argv) {
    far_polar::g_self = argv[0];
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
#endif
