//
// far_polar -- primvar_bench: far_polar's Far-interface front ends against
// OpenSubdiv Far's own on the same control meshes, in one run.
//
// Cases (mesh: catmark_pole64, globe, mushroom from data/; L = 1..4):
//   Interpolate/c2ps/<mesh>/<L>   far_polar::PrimvarRefiner::Interpolate, levels 1..L,
//                                 Far tutorial Vertex (3 floats), one buffer
//   Interpolate/far/<mesh>/<L>    Far::PrimvarRefiner::Interpolate, the same loop
//   StencilTable/c2ps/<mesh>/<L>  far_polar::StencilTableFactory::Create, Far's
//                                 default options (all levels, factorized)
//   StencilTable/far/<mesh>/<L>   Far::StencilTableFactory::Create, the same options
//   StencilTableLast/{c2ps,far}/<mesh>/<L>  generateIntermediateLevels = false
// Refiners are built before timing (both sides). Counters: ns_per_vertex (time
// / vertices of levels 1..L), vertices, weights_per_vertex (tables).
//
#include "far_polar/farDescriptor.h"
#include "far_polar/objIO.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/primvarRefiner.h"
#include "far_polar/stencilTableFactory.h"

#include <benchmark/benchmark.h>

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <memory>
#include <string>
#include <vector>

#ifndef FAR_POLAR_DATA_DIR
#define FAR_POLAR_DATA_DIR "data"
#endif

namespace {

namespace Far = OpenSubdiv::Far;
using far_polar::ControlMesh;
using far_polar::PolarRefiner;

struct Vertex {  // as Far's tutorials'
    Vertex() {}
    void Clear(void* = 0) { p[0] = p[1] = p[2] = 0.0f; }
    void AddWithWeight(Vertex const& s, float w) {
        p[0] += w * s.p[0];
        p[1] += w * s.p[1];
        p[2] += w * s.p[2];
    }
    float p[3];
};

std::unique_ptr<Far::TopologyRefiner> farRefiner(ControlMesh const& m, int level) {
    std::unique_ptr<Far::TopologyRefiner> r = CreateFarTopologyRefiner(m, false);
    r->RefineUniform(Far::TopologyRefiner::UniformOptions(level));
    return r;
}

std::vector<Vertex> controlBuffer(ControlMesh const& m, int total) {
    std::vector<Vertex> v(total);
    for (int i = 0; i < m.numVertices; ++i)
        for (int c = 0; c < 3; ++c)
            v[i].p[c] = (float)m.positions[3 * i + c];
    return v;
}

void counters(benchmark::State& state, double vertices, double weights = 0.0) {
    state.counters["vertices"] = vertices;
    state.counters["ns_per_vertex"] =
        benchmark::Counter(vertices * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                                benchmark::Counter::kInvert);
    if (weights > 0.0)
        state.counters["weights_per_vertex"] = weights / vertices;
}

template <class Refiner, class Primvar>
void interpolateLoop(benchmark::State& state, Refiner const& r, Primvar const& pr,
                     ControlMesh const& m, int level) {
    std::vector<Vertex> buf = controlBuffer(m, r.GetNumVerticesTotal());
    for (auto _ : state) {
        Vertex* src = buf.data();
        for (int l = 1; l <= level; ++l) {
            Vertex* dst = src + r.GetLevel(l - 1).GetNumVertices();
            pr.Interpolate(l, src, dst);
            src = dst;
        }
        benchmark::DoNotOptimize(buf.data());
    }
    counters(state, r.GetNumVerticesTotal() - m.numVertices);
}

void InterpolatePolar(benchmark::State& state, std::string path, int level) {
    PolarRefiner r(far_polar::ReadObj(path));
    r.RefineUniform(level);
    interpolateLoop(state, r, far_polar::PrimvarRefiner(r), r.GetControlMesh(), level);
}

void InterpolateFar(benchmark::State& state, std::string path, int level) {
    ControlMesh m = far_polar::ReadObj(path);
    auto r = farRefiner(m, level);
    interpolateLoop(state, *r, Far::PrimvarRefiner(*r), m, level);
}

void TablePolar(benchmark::State& state, std::string path, int level, bool all) {
    PolarRefiner r(far_polar::ReadObj(path));
    r.RefineUniform(level);
    far_polar::StencilTableFactory::Options o;
    o.generateIntermediateLevels = all;
    double weights = 0.0, stencils = 0.0;
    for (auto _ : state) {
        std::unique_ptr<Far::StencilTable const> t(far_polar::StencilTableFactory::Create(r, o));
        weights = (double)t->GetWeights().size();
        stencils = t->GetNumStencils();
    }
    counters(state, stencils, weights);
}

void TableFar(benchmark::State& state, std::string path, int level, bool all) {
    ControlMesh m = far_polar::ReadObj(path);
    auto r = farRefiner(m, level);
    Far::StencilTableFactory::Options o;
    o.generateIntermediateLevels = all;
    double weights = 0.0, stencils = 0.0;
    for (auto _ : state) {
        std::unique_ptr<Far::StencilTable const> t(Far::StencilTableFactory::Create(*r, o));
        weights = (double)t->GetWeights().size();
        stencils = t->GetNumStencils();
    }
    counters(state, stencils, weights);
}

void registerAll() {
    for (char const* mesh : {"catmark_pole64", "globe", "mushroom"}) {
        std::string path = std::string(FAR_POLAR_DATA_DIR) + "/" + mesh + ".obj";
        for (int L = 1; L <= 4; ++L) {
            std::string tail = std::string("/") + mesh + "/" + std::to_string(L);
            benchmark::RegisterBenchmark(("Interpolate/c2ps" + tail).c_str(), InterpolatePolar,
                                         path, L);
            benchmark::RegisterBenchmark(("Interpolate/far" + tail).c_str(), InterpolateFar, path,
                                         L);
            for (bool all : {true, false}) {
                std::string kind = all ? "StencilTable" : "StencilTableLast";
                benchmark::RegisterBenchmark((kind + "/c2ps" + tail).c_str(), TablePolar, path, L,
                                             all);
                benchmark::RegisterBenchmark((kind + "/far" + tail).c_str(), TableFar, path, L,
                                             all);
            }
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    registerAll();
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
