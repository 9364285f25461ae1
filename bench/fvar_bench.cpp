//
// far_polar -- fvar_bench: texture coordinates on the limit surface, against
// OpenSubdiv on the same meshes in the same run.
//
//   FVarEvalPatches/c2ps/<mesh>     Osd::CpuEvaluator::EvalPatchesFaceVarying on
//                                   PolarPatchTable's face-varying channel 0
//   FVarEvalPatches/catmark/<mesh>  the same on Osd::CpuPatchTable of Far's table
//                                   (generateFVarTables, Far's refined and local
//                                   values by its face-varying stencils), at the
//                                   same random ptex points; counter ns/point
//   FVarSurfaces/c2ps/<mesh>        PolarSurfaceFactory: every face's
//                                   face-varying surface (Init + PreparePatchPoints)
//                                   and Evaluate at the same random (face, u, v)
//   FVarSurfaces/bfr/<mesh>         the same with Bfr::RefinerSurfaceFactory;
//                                   counter ns/point (Init spread over the points)
//
// Meshes: globes of valence 16 and 64 (about 2048 faces) with Blender's UV
// sphere layout (a seam through each pole: the linear fan rule there), and
// the same globes with UVs projected from above (x, y: continuous at the
// poles, C^2PS face-varying patches), FVAR_LINEAR_CORNERS_PLUS1.
//
#include "benchMeshes.h"
#include "far_polar/farDescriptor.h"
#include "far_polar/polarPatchMap.h"
#include "far_polar/polarPatchTableFactory.h"
#include "far_polar/polarSurfaceFactory.h"

#include <benchmark/benchmark.h>
#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/ptexIndices.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/osd/cpuEvaluator.h>
#include <opensubdiv/osd/cpuPatchTable.h>
#include <opensubdiv/osd/cpuVertexBuffer.h>

#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace far_polar;
namespace Far = OpenSubdiv::Far;
namespace Osd = OpenSubdiv::Osd;
namespace Sdc = OpenSubdiv::Sdc;

constexpr int kIsolation = 4;
int g_points = 100000;

struct CoordBuffer {
    std::vector<Osd::PatchCoord> c;
    Osd::PatchCoord* BindCpuBuffer() { return c.data(); }
};

struct Sample {
    int face;  // ptex face (FVarEvalPatches) or control face (FVarSurfaces)
    double u, v;
};

std::vector<Sample> randomSamples(int count) {
    std::mt19937 rng(42);
    std::uniform_int_distribution<int> F(0, count - 1);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    std::vector<Sample> p(g_points);
    for (auto& x : p)
        x = Sample{F(rng), U(rng), U(rng)};
    return p;
}

// A globe whose channel 0 is its (x, y): one value per vertex.
ControlMesh projectedGlobe(int n, int faces) {
    ControlMesh m = bench::MakeGlobe(n, faces);
    FVarChannel uv;
    uv.numValues = m.numVertices;
    uv.valueIndices = m.faceVertices;
    for (int v = 0; v < m.numVertices; ++v)
        uv.values.insert(uv.values.end(), {m.positions[3 * v], m.positions[3 * v + 1]});
    m.fvarChannels.assign(1, uv);
    m.sdcOptions.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_CORNERS_PLUS1);
    return m;
}

template <class Table>
void runEval(benchmark::State& state, Osd::CpuVertexBuffer* src, CoordBuffer* coords,
             Table const* table) {
    int n = (int)coords->c.size();
    std::unique_ptr<Osd::CpuVertexBuffer> uv(Osd::CpuVertexBuffer::Create(2, n));
    Osd::BufferDescriptor s(0, 2, 2), d(0, 2, 2);
    for (auto _ : state) {
        Osd::CpuEvaluator::EvalPatchesFaceVarying(src, s, uv.get(), d, n, coords, table, 0);
        benchmark::DoNotOptimize(uv->BindCpuBuffer());
        benchmark::ClobberMemory();
    }
    state.counters["ns_per_point"] = benchmark::Counter(
        n * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void FVarEvalPatchesC2ps(benchmark::State& state, ControlMesh const* m) {
    PolarRefiner refiner(*m);
    PolarPatchTableFactory::Options o;
    o.generateFVarTables = true;
    o.isolationLevel = kIsolation;
    auto t = PolarPatchTableFactory::Create(refiner, o);
    std::vector<double> pts = t->ComputeFVarPoints(m->fvarChannels[0].values, 0);
    std::vector<float> fp(pts.begin(), pts.end());
    int np = t->GetNumFVarPoints(0);
    std::unique_ptr<Osd::CpuVertexBuffer> src(Osd::CpuVertexBuffer::Create(2, np));
    src->UpdateData(fp.data(), 0, np);
    PolarPatchMap map(*t);
    CoordBuffer coords;
    for (Sample const& p : randomSamples(t->GetNumPtexFaces()))
        coords.c.push_back(map.FindPatch(p.face, p.u, p.v).GetOsdPatchCoord());
    runEval(state, src.get(), &coords, t.get());  // the table has Osd::CpuPatchTable's buffers
}

void FVarEvalPatchesFar(benchmark::State& state, ControlMesh const* m) {
    std::unique_ptr<Far::TopologyRefiner> far = CreateFarTopologyRefiner(*m);
    Far::PatchTableFactory::Options po(kIsolation);
    po.SetEndCapType(Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
    po.generateFVarTables = true;
    po.generateFVarLegacyLinearPatches = false;
    far->RefineAdaptive(po.GetRefineAdaptiveOptions());
    std::unique_ptr<Far::PatchTable> table(Far::PatchTableFactory::Create(*far, po));
    Far::StencilTableFactory::Options so;
    so.interpolationMode = Far::StencilTableFactory::INTERPOLATE_FACE_VARYING;
    so.generateIntermediateLevels = true;
    std::unique_ptr<Far::StencilTable const> st(Far::StencilTableFactory::Create(*far, so));
    if (Far::StencilTable const* lp = table->GetLocalPointFaceVaryingStencilTable())
        st.reset(
            Far::StencilTableFactory::AppendLocalPointStencilTableFaceVarying(*far, st.get(), lp));
    int V0 = m->fvarChannels[0].numValues, NR = st->GetNumStencils();
    std::unique_ptr<Osd::CpuVertexBuffer> src(Osd::CpuVertexBuffer::Create(2, V0 + NR));
    std::vector<float> control(m->fvarChannels[0].values.begin(), m->fvarChannels[0].values.end());
    src->UpdateData(control.data(), 0, V0);
    Osd::CpuEvaluator::EvalStencils(src.get(), Osd::BufferDescriptor(0, 2, 2), src.get(),
                                    Osd::BufferDescriptor(2 * V0, 2, 2), st.get());
    std::unique_ptr<Osd::CpuPatchTable> pt(Osd::CpuPatchTable::Create(table.get()));
    Far::PatchMap map(*table);
    CoordBuffer coords;
    for (Sample const& p : randomSamples(Far::PtexIndices(*far).GetNumFaces())) {
        auto const* h = map.FindPatch(p.face, p.u, p.v);
        coords.c.push_back(Osd::PatchCoord(*h, (float)p.u, (float)p.v));
    }
    runEval(state, src.get(), &coords, pt.get());
}

// The factory, every face's face-varying surface, then Evaluate at the
// samples: the Init counts, spread over the points. Ours or Bfr's.
template <class Factory, class Surface, class Refiner>
void runSurfaces(benchmark::State& state, ControlMesh const* m, Refiner const& refiner) {
    int nf = (int)m->faceSizes.size();
    std::vector<Sample> samples = randomSamples(nf);
    std::mt19937 rng(7);
    for (Sample& x : samples) {  // (u, v) of a random sub-face of a non-quad
        OpenSubdiv::Bfr::Parameterization param(Sdc::SCHEME_CATMARK, m->faceSizes[x.face]);
        if (!param.HasSubFaces())
            continue;
        double st[2] = {x.u, x.v}, uv[2];
        param.ConvertNormalizedSubFaceToCoord((int)(rng() % m->faceSizes[x.face]), st, uv);
        x.u = uv[0], x.v = uv[1];
    }
    std::vector<Surface> surfaces(nf);
    std::vector<std::vector<double>> points(nf);
    double const* values = m->fvarChannels[0].values.data();
    for (auto _ : state) {
        Factory factory(refiner);
        for (int f = 0; f < nf; ++f) {
            factory.InitFaceVaryingSurface(f, &surfaces[f], 0);
            points[f].resize(2 * (size_t)surfaces[f].GetNumPatchPoints());
            surfaces[f].PreparePatchPoints(values, 2, points[f].data(), 2);
        }
        double acc = 0.0;
        for (Sample const& s : samples) {
            double uv[2] = {s.u, s.v}, out[2];
            surfaces[s.face].Evaluate(uv, points[s.face].data(), 2, out);
            acc += out[0];
        }
        benchmark::DoNotOptimize(acc);
    }
    state.counters["ns_per_point"] =
        benchmark::Counter(samples.size() * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                                      benchmark::Counter::kInvert);
}

void FVarSurfacesC2ps(benchmark::State& state, ControlMesh const* m) {
    PolarRefiner refiner(*m);
    runSurfaces<PolarSurfaceFactory, Surface<double>>(state, m, refiner);
}

void FVarSurfacesBfr(benchmark::State& state, ControlMesh const* m) {
    std::unique_ptr<Far::TopologyRefiner> far = CreateFarTopologyRefiner(*m);
    runSurfaces<OpenSubdiv::Bfr::RefinerSurfaceFactory<>, OpenSubdiv::Bfr::Surface<double>>(
        state, m, *far);
}

std::vector<std::unique_ptr<ControlMesh>> g_meshes;

void registerAll(bool smoke) {
    for (int n : smoke ? std::vector<int>{8} : std::vector<int>{16, 64}) {
        int faces = smoke ? 256 : 2048;
        for (int layout = 0; layout < 2; ++layout) {
            g_meshes.push_back(std::make_unique<ControlMesh>(
                layout == 0 ? bench::MakeGlobe(n, faces) : projectedGlobe(n, faces)));
            if (layout == 0)
                bench::AddGlobeUVs(*g_meshes.back(), n);
            ControlMesh const* m = g_meshes.back().get();
            std::string name = "globe" + std::to_string(n) + (layout == 0 ? "_seam" : "_projected");
            auto reg = [](std::string const& s, auto fn) {
                benchmark::RegisterBenchmark(s.c_str(), fn)->Unit(benchmark::kMillisecond);
            };
            reg("FVarEvalPatches/c2ps/" + name,
                [=](benchmark::State& s) { FVarEvalPatchesC2ps(s, m); });
            reg("FVarEvalPatches/catmark/" + name,
                [=](benchmark::State& s) { FVarEvalPatchesFar(s, m); });
            reg("FVarSurfaces/c2ps/" + name, [=](benchmark::State& s) { FVarSurfacesC2ps(s, m); });
            reg("FVarSurfaces/bfr/" + name, [=](benchmark::State& s) { FVarSurfacesBfr(s, m); });
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    bool smoke = false;
    for (int i = 1; i < argc; ++i)
        if (!std::strcmp(argv[i], "--smoke")) {
            smoke = true;
            g_points = 1000;
            for (int j = i; j + 1 < argc; ++j)
                argv[j] = argv[j + 1];
            --argc;
            break;
        }
    registerAll(smoke);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
