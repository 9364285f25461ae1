//
// far_polar -- farTopology_bench: what building the refined levels costs per
// vertex as the polar valence grows, with each level handed to Far as its full
// topology (far_polar/src/farTopology.*) or as a face list that Far rebuilds
// its edges from, against Far's own uniform refinement of the same globe.
//
// Cases (globes of about --globe-faces faces, valence n, level L):
//   RefineLevels/c2ps/globe<n>/<L>           PolarRefiner(mesh) + RefineUniform(L)
//   RefineLevels/c2ps-steps/globe<n>/<L>     the same steps one by one, each level's
//                                            Far refiner given its full topology
//   RefineLevels/c2ps-facelist/globe<n>/<L>  the same steps, every level rebuilt
//                                            by Far from its face list (the former path)
//   RefineLevels/catmark/globe<n>/<L>        Far: TopologyRefinerFactory +
//                                            RefineUniform(L) + PrimvarRefiner weights
//                                            of every level (what a step records)
// Counter ns_per_vertex: time / level-L vertices.
//
#include "benchMeshes.h"

#include "farLevel.h"
#include "far_polar/farDescriptor.h"
#include "far_polar/polarRefiner.h"
#include "polarStep.h"

#include <benchmark/benchmark.h>

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace far_polar;
namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

void setCounters(benchmark::State& state, int vertices) {
    using C = benchmark::Counter;
    // value / time, inverted: seconds per (vertices * 1e-9) = ns per vertex.
    state.counters["ns_per_vertex"] =
        C(vertices * 1e-9 * (double)state.iterations(), C::kIsRate | C::kInvert);
    state.counters["vertices"] = vertices;
}

/// The polar path as PolarRefiner takes it (levels 1.. derive their Far topology).
void RefineC2ps(benchmark::State& state, ControlMesh const* mesh, int L) {
    int V = 0;
    for (auto _ : state) {
        PolarRefiner r(*mesh);
        r.RefineUniform(L);
        V = r.GetLevel(L).GetNumVertices();
        benchmark::DoNotOptimize(V);
    }
    setCounters(state, V);
}

/// The same steps one by one, each level's Far refiner given its full
/// topology (\p derive) or rebuilt by Far from its face list.
void RefineSteps(benchmark::State& state, ControlMesh const* mesh, int L, bool derive) {
    int V = 0;
    for (auto _ : state) {
        PolarRefiner r(*mesh);  // detection, as in RefineC2ps
        std::vector<internal::PolarLevel> levels{r.GetLevelData(0)};
        for (int m = 0; m < L; ++m) {
            internal::StepOptions o;
            o.uniform2Link = m == 0;
            o.deriveTopology = derive;
            internal::StepResult s =
                internal::StepLevel(levels[m], mesh->sdcOptions, mesh->name, o);
            levels.push_back(std::move(s.next));
        }
        V = levels[L].numVertices;
        benchmark::DoNotOptimize(V);
    }
    setCounters(state, V);
}

/// Records nothing: PrimvarRefiner's weights summed into one double per row.
struct Sink {
    double w = 0.0;
    void Clear() { w = 0.0; }
    void AddWithWeight(Sink const&, double x) { w += x; }
};

/// Far's own uniform refinement of the same mesh, with the weights of every level.
void RefineFar(benchmark::State& state, ControlMesh const* mesh, int L) {
    int V = 0;
    for (auto _ : state) {
        std::unique_ptr<Far::TopologyRefiner> r = CreateFarTopologyRefiner(*mesh, false);
        r->RefineUniform(Far::TopologyRefiner::UniformOptions(L));
        Far::PrimvarRefinerReal<double> primvar(*r);
        std::vector<Sink> src(mesh->numVertices), dst;
        for (int l = 1; l <= L; ++l) {
            dst.assign(r->GetLevel(l).GetNumVertices(), Sink());
            primvar.Interpolate(l, src, dst);
            src.swap(dst);
        }
        V = r->GetLevel(L).GetNumVertices();
        benchmark::DoNotOptimize(src.data());
    }
    setCounters(state, V);
}

std::vector<std::unique_ptr<ControlMesh>> g_meshes;

}  // namespace

int main(int argc, char** argv) {
    int faces = 4096, L = 3;
    std::vector<int> valences{8, 32, 128, 512, 2048};
    bool smoke = false;
    std::vector<char*> rest{argv[0]};
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--globe-faces") && i + 1 < argc)
            faces = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--level") && i + 1 < argc)
            L = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--smoke"))
            smoke = true;
        else
            rest.push_back(argv[i]);
    }
    if (smoke)
        faces = 256, L = 2, valences = {8, 64};
    for (int n : valences) {
        g_meshes.push_back(std::make_unique<ControlMesh>(bench::MakeGlobe(n, faces)));
        ControlMesh const* m = g_meshes.back().get();
        std::string tail = "/globe" + std::to_string(n) + "/" + std::to_string(L);
        auto reg = [](std::string const& s, auto fn) {
            benchmark::RegisterBenchmark(s.c_str(), fn)->Unit(benchmark::kMillisecond);
        };
        reg("RefineLevels/c2ps" + tail, [=](benchmark::State& s) { RefineC2ps(s, m, L); });
        reg("RefineLevels/c2ps-steps" + tail,
            [=](benchmark::State& s) { RefineSteps(s, m, L, true); });
        reg("RefineLevels/c2ps-facelist" + tail,
            [=](benchmark::State& s) { RefineSteps(s, m, L, false); });
        reg("RefineLevels/catmark" + tail, [=](benchmark::State& s) { RefineFar(s, m, L); });
    }
    int n = (int)rest.size();
    benchmark::Initialize(&n, rest.data());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
