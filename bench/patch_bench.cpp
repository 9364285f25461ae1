//
// far_polar -- polar_bench: the patch table cases on generated globes
// (registered by polar_bench.cpp's registerAll()).
//
//   BuildPatches/c2ps/<mesh>/<D>   PolarRefiner + PolarPatchTableFactory::Create
//                                  (Far's patches off the poles, rings 1..D, cap)
//   BuildPatches/catmark/<mesh>    Far alone: TopologyRefiner, RefineAdaptive,
//                                  PatchTableFactory, StencilTableFactory +
//                                  AppendLocalPointStencilTable (Gregory end caps)
//   EvalPatches/c2ps/<mesh>        Osd::CpuEvaluator::EvalPatches (position, du, dv)
//   EvalPatches/catmark/<mesh>     the same on Osd::CpuPatchTable of Far's table,
//                                  at the same random ptex points; counter ns/point
//
// Meshes: globes of valence 16, 64, 256, and catmark_bishop (FAR_POLAR_SHAPES_DIR;
// creases passed to Far too) at the default D = 6: its pole 838 has an
// irregular 2-link, whose 1-2 quads are Far's patches over C^2PS level-1 points.
//
#include "benchMeshes.h"
#include "far_polar/error.h"
#include "far_polar/farDescriptor.h"
#include "far_polar/objIO.h"
#include "far_polar/polarPatchMap.h"
#include "far_polar/polarPatchTableFactory.h"

#include <benchmark/benchmark.h>
#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/ptexIndices.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/osd/cpuEvaluator.h>
#include <opensubdiv/osd/cpuPatchTable.h>
#include <opensubdiv/osd/cpuVertexBuffer.h>

#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace far_polar;
namespace Far = OpenSubdiv::Far;
namespace Osd = OpenSubdiv::Osd;

constexpr int kIsolation = 4;
constexpr int kPoints = 100000;

std::unique_ptr<Far::TopologyRefiner> farRefiner(ControlMesh const& m) {
    return CreateFarTopologyRefiner(m, false);
}

struct FarPatches {
    std::unique_ptr<Far::TopologyRefiner> refiner;
    std::unique_ptr<Far::PatchTable> table;
    std::unique_ptr<Far::StencilTable const> stencils;  // refined + local points
};

FarPatches buildFar(ControlMesh const& m) {
    FarPatches f;
    f.refiner = farRefiner(m);
    Far::PatchTableFactory::Options po(kIsolation);
    po.SetEndCapType(Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
    po.generateVaryingTables = false;
    f.refiner->RefineAdaptive(po.GetRefineAdaptiveOptions());
    f.table.reset(Far::PatchTableFactory::Create(*f.refiner, po));
    Far::StencilTableFactory::Options so;
    so.generateIntermediateLevels = true;
    f.stencils.reset(Far::StencilTableFactory::Create(*f.refiner, so));
    if (Far::StencilTable const* lp = f.table->GetLocalPointStencilTable())
        f.stencils.reset(Far::StencilTableFactory::AppendLocalPointStencilTable(
            *f.refiner, f.stencils.get(), lp));
    return f;
}

struct CoordBuffer {
    std::vector<Osd::PatchCoord> c;
    Osd::PatchCoord* BindCpuBuffer() { return c.data(); }
};

// The same random ptex points for both schemes.
std::vector<PtexLocation> randomPoints(int numPtex) {
    std::mt19937 rng(42);
    std::uniform_int_distribution<int> F(0, numPtex - 1);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    std::vector<PtexLocation> p(kPoints);
    for (auto& x : p)
        x = PtexLocation{F(rng), U(rng), U(rng)};
    return p;
}

void BuildPatchesC2ps(benchmark::State& state, ControlMesh const* m, int D) {
    PolarPatchTableFactory::Options o;
    o.polarDepth = D;
    o.isolationLevel = kIsolation;
    int patches = 0;
    for (auto _ : state) {
        PolarRefiner refiner(*m);
        auto t = PolarPatchTableFactory::Create(refiner, o);
        patches = t->GetNumPatches();
        benchmark::DoNotOptimize(t.get());
    }
    state.counters["patches"] = patches;
}

void BuildPatchesFar(benchmark::State& state, ControlMesh const* m) {
    int patches = 0;
    for (auto _ : state) {
        FarPatches f = buildFar(*m);
        patches = f.table->GetNumPatchesTotal();
        benchmark::DoNotOptimize(f.table.get());
    }
    state.counters["patches"] = patches;
}

template <class Table>
void runEval(benchmark::State& state, Osd::CpuVertexBuffer* src, CoordBuffer* coords,
             Table const* table) {
    int n = (int)coords->c.size();
    std::unique_ptr<Osd::CpuVertexBuffer> P(Osd::CpuVertexBuffer::Create(3, n)),
        Du(Osd::CpuVertexBuffer::Create(3, n)), Dv(Osd::CpuVertexBuffer::Create(3, n));
    Osd::BufferDescriptor s(0, 3, 3), d(0, 3, 3);
    for (auto _ : state) {
        Osd::CpuEvaluator::EvalPatches(src, s, P.get(), d, Du.get(), d, Dv.get(), d, n, coords,
                                       table);
        benchmark::DoNotOptimize(P->BindCpuBuffer());
        benchmark::ClobberMemory();
    }
    // (n * 1e-9) per iteration, as an inverted rate: seconds / (n * 1e-9) = ns per point.
    state.counters["ns_per_point"] = benchmark::Counter(
        n * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void EvalPatchesC2ps(benchmark::State& state, ControlMesh const* m) {
    PolarRefiner refiner(*m);
    auto t = PolarPatchTableFactory::Create(refiner);
    std::vector<double> pts = t->ComputePoints(m->positions);
    std::vector<float> fp(pts.begin(), pts.end());
    std::unique_ptr<Osd::CpuVertexBuffer> src(Osd::CpuVertexBuffer::Create(3, t->GetNumPoints()));
    src->UpdateData(fp.data(), 0, t->GetNumPoints());
    PolarPatchMap map(*t);
    CoordBuffer coords;
    for (PtexLocation const& p : randomPoints(t->GetNumPtexFaces()))
        coords.c.push_back(map.FindPatch(p.face, p.u, p.v).GetOsdPatchCoord());
    runEval(state, src.get(), &coords, t.get());
}

void EvalPatchesFar(benchmark::State& state, ControlMesh const* m) {
    FarPatches f = buildFar(*m);
    int V0 = m->numVertices, NR = f.stencils->GetNumStencils();
    std::unique_ptr<Osd::CpuVertexBuffer> src(Osd::CpuVertexBuffer::Create(3, V0 + NR));
    std::vector<float> control(m->positions.begin(), m->positions.end());
    src->UpdateData(control.data(), 0, V0);
    Osd::CpuEvaluator::EvalStencils(src.get(), Osd::BufferDescriptor(0, 3, 3), src.get(),
                                    Osd::BufferDescriptor(3 * V0, 3, 3), f.stencils.get());
    std::unique_ptr<Osd::CpuPatchTable> pt(Osd::CpuPatchTable::Create(f.table.get()));
    Far::PatchMap map(*f.table);
    CoordBuffer coords;
    for (PtexLocation const& p : randomPoints(Far::PtexIndices(*f.refiner).GetNumFaces())) {
        auto const* h = map.FindPatch(p.face, p.u, p.v);
        coords.c.push_back(Osd::PatchCoord(*h, (float)p.u, (float)p.v));
    }
    runEval(state, src.get(), &coords, pt.get());
}

std::vector<std::unique_ptr<ControlMesh>> g_patchMeshes;

}  // namespace

namespace far_polar {
namespace bench {

/// Registers the patch cases (called from polar_bench.cpp's registerAll();
/// --smoke: the valence-16 globe at D = 4 only).
void RegisterPatchBenchmarks(bool smoke) {
    std::vector<int> valences = smoke ? std::vector<int>{16} : std::vector<int>{16, 64, 256};
    std::vector<int> depths = smoke ? std::vector<int>{4} : std::vector<int>{4, 6, 8};
    for (int n : valences) {
        g_patchMeshes.push_back(std::make_unique<ControlMesh>(MakeGlobe(n, smoke ? 512 : 2048)));
        ControlMesh const* m = g_patchMeshes.back().get();
        std::string name = "globe" + std::to_string(n);
        auto reg = [](std::string const& s, auto fn) {
            benchmark::RegisterBenchmark(s.c_str(), fn)->Unit(benchmark::kMillisecond);
        };
        for (int D : depths)
            reg("BuildPatches/c2ps/" + name + "/" + std::to_string(D),
                [=](benchmark::State& s) { BuildPatchesC2ps(s, m, D); });
        reg("BuildPatches/catmark/" + name, [=](benchmark::State& s) { BuildPatchesFar(s, m); });
        reg("EvalPatches/c2ps/" + name, [=](benchmark::State& s) { EvalPatchesC2ps(s, m); });
        reg("EvalPatches/catmark/" + name, [=](benchmark::State& s) { EvalPatchesFar(s, m); });
    }
    if (smoke)
        return;
#ifdef FAR_POLAR_SHAPES_DIR
    try {
        g_patchMeshes.push_back(std::make_unique<ControlMesh>(
            ReadObj(std::string(FAR_POLAR_SHAPES_DIR) + "/catmark_bishop.obj")));
    } catch (Error const& e) {
        std::fprintf(stderr, "polar_bench: no patch cases for the bishop: %s\n", e.what());
        return;
    }
    ControlMesh const* m = g_patchMeshes.back().get();
    auto reg = [](std::string const& s, auto fn) {
        benchmark::RegisterBenchmark(s.c_str(), fn)->Unit(benchmark::kMillisecond);
    };
    reg("BuildPatches/c2ps/bishop/6", [=](benchmark::State& s) { BuildPatchesC2ps(s, m, 6); });
    reg("BuildPatches/catmark/bishop", [=](benchmark::State& s) { BuildPatchesFar(s, m); });
    reg("EvalPatches/c2ps/bishop", [=](benchmark::State& s) { EvalPatchesC2ps(s, m); });
    reg("EvalPatches/catmark/bishop", [=](benchmark::State& s) { EvalPatchesFar(s, m); });
#endif
}

}  // namespace bench
}  // namespace far_polar
