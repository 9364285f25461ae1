//
// far_polar -- polar_bench: far_polar C^2PS against OpenSubdiv Far's
// Catmull-Clark (and OpenMesh's CatmullClarkT) on the same control meshes.
//
// Cases (names are read by bench/ratios.py and by other programs: keep them):
//   Build/c2ps/<mesh>/<L>       PolarRefiner + RefineUniform(L) + the Fourier and
//                               per-level tables (all Evaluate/c2ps/per-level needs)
//   BuildComposed/c2ps/<mesh>/<L>  the same + the composed table (all that
//                               Evaluate/c2ps/composed needs; Far's build is the
//                               like of this one: its table is composed too)
//   Build/catmark/<mesh>/<L>    Far: TopologyRefinerFactory + RefineUniform(L) +
//                               StencilTableFactory (last level only)
//   Build/openmesh/<mesh>/<L>   OpenMesh CatmullClarkT on a PolyMesh copy (a peer
//                               that refines positions and topology at once)
//   Evaluate/c2ps/per-level/<mesh>/<L>     Fourier table, then one table per level
//   Evaluate/c2ps/composed/<mesh>/<L>      Fourier table, then the composed table
//   Evaluate/catmark/per-level/<mesh>/<L>  far_polar's stage with Scheme::Catmark
//   Evaluate/catmark/composed/<mesh>/<L>   (Far's rules, far_polar's tables)
//   Evaluate/catmark/far/<mesh>/<L>        Far's own table
//   EvaluateOmp<T>/c2ps/per-level/<mesh>/<L>   the same tables with
//   EvaluateOmp<T>/c2ps/composed/<mesh>/<L>    Osd::OmpEvaluator::EvalStencils
//   EvaluateOmp<T>/catmark/far/<mesh>/<L>      on T threads (--omp-threads)
// Every Evaluate case moves the control points each iteration (UpdateData of
// the control buffer) and runs Osd::CpuEvaluator::EvalStencils in float (the
// EvaluateOmp cases Osd::OmpEvaluator, timed by the wall clock: their
// ns_per_vertex is real time, since CPU time would count one thread only).
//
// Counters: ns_per_vertex (time / level-L vertices), vertices, weights_per_vertex
// (stencil weights of the tables used / level-L vertices), table_bytes,
// peak_rss_mb (getrusage ru_maxrss: process-wide, since start) and
// case_peak_rss_mb (VmHWM after resetting it through /proc/self/clear_refs at
// the start of the case: still process-wide, includes the meshes kept).
//
#include "benchMeshes.h"

#include "far_polar/farDescriptor.h"
#include "far_polar/error.h"
#include "far_polar/objIO.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/polarStencilTableFactory.h"

#include <benchmark/benchmark.h>

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/CatmullClarkT.hh>

#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>
#include <opensubdiv/osd/cpuEvaluator.h>
#include <opensubdiv/osd/cpuVertexBuffer.h>
#include <opensubdiv/osd/ompEvaluator.h>

#ifdef FAR_POLAR_BENCH_OPENMP
#include <omp.h>
#endif

#include <sys/resource.h>
#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#ifndef FAR_POLAR_SHAPES_DIR
#define FAR_POLAR_SHAPES_DIR "../shared/data/opensubdiv-shapes"
#endif

namespace {

using namespace far_polar;
namespace Far = OpenSubdiv::Far;
namespace Osd = OpenSubdiv::Osd;
namespace Sdc = OpenSubdiv::Sdc;
using Factory = PolarStencilTableFactory;
using Table = Far::StencilTable;
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<>;

// ---------------------------------------------------------------- options

struct Config {
    std::string shapesDir = FAR_POLAR_SHAPES_DIR;
    std::vector<std::string> meshPaths;  // --mesh PATH.obj (repeatable)
    int minLevel = 1;
    int maxLevel = 4;       // --max-level N
    int globeFaces = 8192;  // --globe-faces N
    std::vector<int> valences{8, 32, 128, 512, 2048};
    bool builtin = true;                // --no-builtin: only the --mesh files
    bool smoke = false;                 // --smoke: level 1, every case kind once
    double farMaxWeights = 2.0e8;       // --far-max-weights: skip larger Far tables
    std::vector<int> ompThreads{1, 2};  // --omp-threads 1,2: EvaluateOmp<T> cases
};
Config g_config;

// ---------------------------------------------------------------- memory

double peakRssMiB() {
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss / 1024.0;  // ru_maxrss is in KiB on Linux
}

void resetPeakRss() {
    // "5" resets VmHWM (Linux >= 4.0); harmless where unsupported.
    std::ofstream f("/proc/self/clear_refs");
    if (f)
        f << "5";
}

double hwmMiB() {
    std::ifstream f("/proc/self/status");
    std::string line;
    while (std::getline(f, line))
        if (line.compare(0, 6, "VmHWM:") == 0)
            return std::atof(line.c_str() + 6) / 1024.0;
    return 0.0;
}

// Process CPU seconds: the phase counters use the clock Google Benchmark's
// CPU time uses, so they add up to it.
double cpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

size_t tableBytes(Table const* t) {
    if (!t)
        return 0;
    return t->GetSizes().size() * sizeof(int) + t->GetOffsets().size() * sizeof(int) +
           t->GetControlIndices().size() * sizeof(int) + t->GetWeights().size() * sizeof(float);
}
size_t tableWeights(Table const* t) {
    return t ? t->GetWeights().size() : 0;
}

void setCounters(benchmark::State& state, double vertices, double weights, double bytes) {
    using C = benchmark::Counter;
    // value / time, inverted: seconds per (vertices * 1e-9) = ns per vertex.
    state.counters["ns_per_vertex"] =
        C(vertices * 1e-9 * (double)state.iterations(), C::kIsRate | C::kInvert);
    state.counters["vertices"] = vertices;
    state.counters["weights_per_vertex"] = vertices > 0 ? weights / vertices : 0.0;
    state.counters["table_bytes"] = bytes;
    state.counters["peak_rss_mb"] = peakRssMiB();
    state.counters["case_peak_rss_mb"] = hwmMiB();
}

// ---------------------------------------------------------------- meshes

struct Mesh {
    std::string name;
    ControlMesh control;             // without face-varying channels (Far's rows have none)
    ControlMesh withUVs;             // with channel 0, when the BuildUV cases run on it
    std::unique_ptr<PolyMesh> poly;  // built on first use
    std::vector<float> positions;    // float control points
};
std::vector<std::unique_ptr<Mesh>> g_meshes;

PolyMesh const& polyOf(Mesh& m) {
    if (!m.poly) {
        m.poly = std::make_unique<PolyMesh>();
        std::vector<PolyMesh::VertexHandle> vh(m.control.numVertices);
        for (int v = 0; v < m.control.numVertices; ++v)
            vh[v] = m.poly->add_vertex(PolyMesh::Point((float)m.control.positions[3 * v],
                                                       (float)m.control.positions[3 * v + 1],
                                                       (float)m.control.positions[3 * v + 2]));
        std::vector<PolyMesh::VertexHandle> face;
        int k = 0;
        for (int s : m.control.faceSizes) {
            face.clear();
            for (int i = 0; i < s; ++i)
                face.push_back(vh[m.control.faceVertices[k++]]);
            m.poly->add_face(face);
        }
    }
    return *m.poly;
}

// Far's refiner of \p mesh (with its face-varying channels, if it has any).
std::unique_ptr<Far::TopologyRefiner> farRefiner(ControlMesh const& mesh) {
    return CreateFarTopologyRefiner(mesh);
}

std::unique_ptr<Table const> farTable(Far::TopologyRefiner const& refiner, int level) {
    Far::StencilTableFactory::Options o;
    o.generateIntermediateLevels = false;
    o.generateOffsets = true;
    o.maxLevel = level;
    return std::unique_ptr<Table const>(Far::StencilTableFactory::Create(refiner, o));
}

// Far's composed stencils near a vertex of valence n > 4 carry O(n) weights,
// and about n * 4^L of them do (the vertex's 1-ring region at level L): an
// estimate of the table's size before building it, so that the default matrix
// skips what would not fit in memory.
double farWeightEstimate(ControlMesh const& mesh, int level) {
    std::vector<int> valence(mesh.numVertices, 0);
    for (int v : mesh.faceVertices)
        ++valence[v];
    double fine = (double)mesh.GetNumFaces() * std::pow(4.0, level);
    double w = 16.0 * fine;
    for (int n : valence)
        if (n > 8)
            w += 2.0 * n * (double)n * std::pow(4.0, level - 1);
    return w;
}

// ---------------------------------------------------------------- prepared tables

PolarRefiner::Options polarOptions(bool c2ps) {
    PolarRefiner::Options o;
    o.scheme = c2ps ? PolarRefiner::Scheme::C2PS : PolarRefiner::Scheme::Catmark;
    o.maxBytes = int64_t(16) << 30;
    return o;
}

struct PolarTables {
    std::unique_ptr<PolarRefiner> refiner;
    PolarStencilChain perLevel, composed;  // composed: built when first asked for
    bool hasComposed = false;
};

// The chain of one layout from the factory's single entry point.
PolarStencilChain makeChain(PolarRefiner const& r, int level, StencilLayout layout) {
    Factory::Options o;
    o.layout = layout;
    o.level = level;
    return Factory::Create(r, o);
}

double chainWeights(PolarStencilChain const& c) {
    double w = 0;
    for (auto const& s : c.stages)
        w += (double)tableWeights(s.table.get());
    return w;
}

double chainBytes(PolarStencilChain const& c) {
    double b = 0;
    for (auto const& s : c.stages)
        b += (double)tableBytes(s.table.get());
    return b;
}

struct FarTables {
    std::unique_ptr<Far::TopologyRefiner> refiner;
    std::unique_ptr<Table const> table;
    int numVertices = 0;
};

// One (mesh, level) at a time: Evaluate cases of the same mesh and level share
// the tables; a new key frees the old ones.
struct Cache {
    std::string key;
    std::map<std::string, std::shared_ptr<void>> items;
    void use(std::string const& k) {
        if (k != key) {
            items.clear();
            key = k;
        }
    }
} g_cache;

std::string keyOf(Mesh const& m, int level) {
    return m.name + "/" + std::to_string(level);
}

PolarTables& polarTables(Mesh& m, int level, bool c2ps, bool composed) {
    g_cache.use(keyOf(m, level));
    std::string k = c2ps ? "c2ps" : "catmark";
    auto& slot = g_cache.items[k];
    if (!slot) {
        auto t = std::make_shared<PolarTables>();
        t->refiner = std::make_unique<PolarRefiner>(m.control, polarOptions(c2ps));
        t->refiner->RefineUniform(level);
        t->perLevel = makeChain(*t->refiner, level, StencilLayout::PerLevel);
        slot = t;
    }
    PolarTables& t = *std::static_pointer_cast<PolarTables>(slot);
    if (composed && !t.hasComposed) {
        t.composed = makeChain(*t.refiner, level, StencilLayout::Composed);
        t.hasComposed = true;
    }
    return t;
}

FarTables& farTables(Mesh& m, int level) {
    g_cache.use(keyOf(m, level));
    auto& slot = g_cache.items["far"];
    if (!slot) {
        auto t = std::make_shared<FarTables>();
        t->refiner = farRefiner(m.control);
        t->refiner->RefineUniform(Far::TopologyRefiner::UniformOptions(level));
        t->numVertices = t->refiner->GetLevel(level).GetNumVertices();
        t->table = farTable(*t->refiner, level);
        slot = t;
    }
    return *std::static_pointer_cast<FarTables>(slot);
}

// The control points of iteration i: the mesh, scaled a little (they move).
void moveControl(Mesh const& m, std::vector<float>& out, long i) {
    float s = 1.0f + 1e-4f * (float)(i & 15);
    size_t n = m.positions.size();
    out.resize(n);
    for (size_t k = 0; k < n; ++k)
        out[k] = s * m.positions[k];
}

Osd::BufferDescriptor desc(int vertexOffset) {
    return Osd::BufferDescriptor(3 * vertexOffset, 3, 3);
}

// ---------------------------------------------------------------- build cases

// The per-level pipeline (what Evaluate/c2ps/per-level needs), and with
// \p composed also the composed table (what Evaluate/c2ps/composed needs).
void BuildC2ps(benchmark::State& state, Mesh* m, int level, bool composed) {
    g_cache.use("");
    resetPeakRss();
    double vertices = 0, weights = 0, bytes = 0, refineSec = 0, composeSec = 0;
    int poles = 0;
    for (auto _ : state) {
        double t0 = cpuSeconds();
        PolarRefiner r(m->control, polarOptions(true));
        r.RefineUniform(level);
        double t1 = cpuSeconds();
        PolarStencilChain perLevel = makeChain(r, level, StencilLayout::PerLevel);
        double t2 = cpuSeconds();
        PolarStencilChain comp;
        if (composed)
            comp = makeChain(r, level, StencilLayout::Composed);
        double t3 = cpuSeconds();
        refineSec += t1 - t0;
        composeSec += t3 - t2;
        benchmark::DoNotOptimize(perLevel.stages.data());
        benchmark::DoNotOptimize(comp.stages.data());
        vertices = r.GetLevelData(level).numVertices;
        poles = r.GetNumPoles();
        // The per-level chain, plus the composed table (its Fourier stage is
        // the per-level chain's own).
        weights = chainWeights(perLevel);
        bytes = chainBytes(perLevel);
        if (composed) {
            weights += (double)tableWeights(comp.stages.back().table.get());
            bytes += (double)tableBytes(comp.stages.back().table.get());
        }
    }
    if (m->name.rfind("globe", 0) == 0 && poles != 2)
        state.SkipWithError("globe: expected two poles");
    setCounters(state, vertices, weights, bytes);
    double it = (double)state.iterations();
    state.counters["refine_ns_per_vertex"] = refineSec * 1e9 / it / vertices;
    if (composed)
        state.counters["composed_ns_per_vertex"] = composeSec * 1e9 / it / vertices;
    state.counters["poles"] = poles;
}

void BuildFar(benchmark::State& state, Mesh* m, int level) {
    g_cache.use("");
    if (farWeightEstimate(m->control, level) > g_config.farMaxWeights) {
        state.SkipWithError("Far's table would exceed --far-max-weights (O(n^2) pole stencils)");
        return;
    }
    resetPeakRss();
    double vertices = 0, weights = 0, bytes = 0, refineSec = 0;
    for (auto _ : state) {
        double t0 = cpuSeconds();
        auto r = farRefiner(m->control);
        r->RefineUniform(Far::TopologyRefiner::UniformOptions(level));
        double t1 = cpuSeconds();
        auto t = farTable(*r, level);
        refineSec += t1 - t0;
        benchmark::DoNotOptimize(t.get());
        vertices = r->GetLevel(level).GetNumVertices();
        weights = (double)tableWeights(t.get());
        bytes = (double)tableBytes(t.get());
    }
    setCounters(state, vertices, weights, bytes);
    state.counters["refine_ns_per_vertex"] =
        refineSec * 1e9 / (double)state.iterations() / vertices;
}

// Refinement with texture coordinates: the vertex chain and channel 0's
// face-varying chain (per level), against Far's refiner with the channel, its
// vertex table and its INTERPOLATE_FACE_VARYING table (both composed).
void BuildUVC2ps(benchmark::State& state, Mesh* m, int level) {
    g_cache.use("");
    resetPeakRss();
    double vertices = 0, values = 0, weights = 0, bytes = 0;
    for (auto _ : state) {
        PolarRefiner r(m->withUVs, polarOptions(true));
        r.RefineUniform(level);
        PolarStencilChain v = makeChain(r, level, StencilLayout::PerLevel);
        Factory::Options o;
        o.layout = StencilLayout::PerLevel;
        o.level = level;
        o.interpolationMode = Factory::Options::Mode::INTERPOLATE_FACE_VARYING;
        PolarStencilChain uv = Factory::Create(r, o);
        benchmark::DoNotOptimize(v.stages.data());
        benchmark::DoNotOptimize(uv.stages.data());
        vertices = r.GetLevelData(level).numVertices;
        values = r.GetLevelData(level).fvar[0].numValues;
        weights = chainWeights(v) + chainWeights(uv);
        bytes = chainBytes(v) + chainBytes(uv);
    }
    setCounters(state, vertices, weights, bytes);
    state.counters["uv_values"] = values;
}

void BuildUVFar(benchmark::State& state, Mesh* m, int level) {
    g_cache.use("");
    if (farWeightEstimate(m->control, level) > g_config.farMaxWeights) {
        state.SkipWithError("Far's table would exceed --far-max-weights (O(n^2) pole stencils)");
        return;
    }
    resetPeakRss();
    ControlMesh const& c = m->withUVs;
    double vertices = 0, values = 0, weights = 0, bytes = 0;
    for (auto _ : state) {
        auto r = farRefiner(c);
        r->RefineUniform(Far::TopologyRefiner::UniformOptions(level));
        auto vt = farTable(*r, level);
        Far::StencilTableFactory::Options o;
        o.generateIntermediateLevels = false;
        o.generateOffsets = true;
        o.maxLevel = level;
        o.interpolationMode = Far::StencilTableFactory::INTERPOLATE_FACE_VARYING;
        o.fvarChannel = 0;
        std::unique_ptr<Table const> ut(Far::StencilTableFactory::Create(*r, o));
        benchmark::DoNotOptimize(vt.get());
        benchmark::DoNotOptimize(ut.get());
        vertices = r->GetLevel(level).GetNumVertices();
        values = r->GetLevel(level).GetNumFVarValues(0);
        weights = (double)(tableWeights(vt.get()) + tableWeights(ut.get()));
        bytes = (double)(tableBytes(vt.get()) + tableBytes(ut.get()));
    }
    setCounters(state, vertices, weights, bytes);
    state.counters["uv_values"] = values;
}

void BuildOpenMesh(benchmark::State& state, Mesh* m, int level) {
    g_cache.use("");
    PolyMesh const& base = polyOf(*m);
    resetPeakRss();
    double vertices = 0;
    for (auto _ : state) {
        state.PauseTiming();
        auto mesh = std::make_unique<PolyMesh>(base);
        state.ResumeTiming();
        OpenMesh::Subdivider::Uniform::CatmullClarkT<PolyMesh> cc;
        cc.attach(*mesh);
        cc(level);
        cc.detach();
        vertices = (double)mesh->n_vertices();
        benchmark::DoNotOptimize(mesh->points());
        state.PauseTiming();
        mesh.reset();
        state.ResumeTiming();
    }
    setCounters(state, vertices, 0.0, 0.0);
}

// ---------------------------------------------------------------- evaluate cases

// Osd::CpuEvaluator, or Osd::OmpEvaluator on a given number of threads: the
// evaluator of an Evaluate case and, for OpenMP, its wall-clock timing.
struct CpuEval {
    using Evaluator = Osd::CpuEvaluator;
    void begin(benchmark::State&) {}
    void end(benchmark::State&, double) {}
};
struct OmpEval {
    using Evaluator = Osd::OmpEvaluator;
    int threads = 1;
    double startNs = 0;
    static double wallNs() {
        timespec ts{};
        clock_gettime(CLOCK_MONOTONIC, &ts);
        return 1e9 * (double)ts.tv_sec + (double)ts.tv_nsec;
    }
    void begin(benchmark::State& state) {
        Osd::OmpEvaluator::SetNumThreads(threads);  // omp_set_num_threads
#ifdef FAR_POLAR_BENCH_OPENMP
        state.counters["omp_threads"] = omp_get_max_threads();
#endif
        state.counters["threads"] = threads;
        startNs = wallNs();
    }
    // Replaces the CPU-time rate by the wall clock of the whole loop (the
    // worker threads' CPU time is not the benchmark thread's).
    void end(benchmark::State& state, double vertices) {
        double ns = wallNs() - startNs;
        if (state.iterations() > 0 && vertices > 0)
            state.counters["ns_per_vertex"] = ns / (double)state.iterations() / vertices;
    }
};

template <typename EVAL = CpuEval>
void EvaluatePolar(benchmark::State& state, Mesh* m, int level, bool c2ps, bool composed,
                   EVAL eval = {}) {
    using E = typename EVAL::Evaluator;
    if (!c2ps && composed && farWeightEstimate(m->control, level) > g_config.farMaxWeights) {
        // Catmull-Clark composed over the control points: Far's O(n^2) rows.
        state.SkipWithError("composed Catmull-Clark table would exceed --far-max-weights");
        return;
    }
    resetPeakRss();
    PolarTables& t = polarTables(*m, level, c2ps, composed);
    if (c2ps && m->name.rfind("globe", 0) == 0 && t.refiner->GetNumPoles() != 2) {
        state.SkipWithError("globe: expected two poles");
        return;
    }
    // Fourier stage, then the composed table or the per-level tables, each at
    // its offsets in one buffer (the composed chain's buffer is [S_0 | level L]).
    PolarStencilChain const& chain = composed ? t.composed : t.perLevel;
    int V0 = chain.numControlVertices, VL = chain.numOutputVertices;
    std::vector<float> control;
    std::unique_ptr<Osd::CpuVertexBuffer> buf(Osd::CpuVertexBuffer::Create(3, chain.bufferSize));
    long i = 0;
    eval.begin(state);
    for (auto _ : state) {
        moveControl(*m, control, i++);
        buf->UpdateData(control.data(), 0, V0);
        for (auto const& st : chain.stages)
            E::EvalStencils(buf.get(), desc(st.srcOffset), buf.get(), desc(st.dstOffset),
                            st.table.get());
        benchmark::DoNotOptimize(buf->BindCpuBuffer());
        benchmark::ClobberMemory();
    }
    double weights = chainWeights(chain), bytes = chainBytes(chain);
    setCounters(state, VL, weights, bytes);
    eval.end(state, VL);
}

template <typename EVAL = CpuEval>
void EvaluateFar(benchmark::State& state, Mesh* m, int level, EVAL eval = {}) {
    using E = typename EVAL::Evaluator;
    if (farWeightEstimate(m->control, level) > g_config.farMaxWeights) {
        state.SkipWithError("Far's table would exceed --far-max-weights (O(n^2) pole stencils)");
        return;
    }
    resetPeakRss();
    FarTables& t = farTables(*m, level);
    int V0 = m->control.numVertices, VL = t.numVertices;
    std::unique_ptr<Osd::CpuVertexBuffer> src(Osd::CpuVertexBuffer::Create(3, V0));
    std::unique_ptr<Osd::CpuVertexBuffer> dst(Osd::CpuVertexBuffer::Create(3, VL));
    std::vector<float> control;
    long i = 0;
    eval.begin(state);
    for (auto _ : state) {
        moveControl(*m, control, i++);
        src->UpdateData(control.data(), 0, V0);
        E::EvalStencils(src.get(), desc(0), dst.get(), desc(0), t.table.get());
        benchmark::DoNotOptimize(dst->BindCpuBuffer());
        benchmark::ClobberMemory();
    }
    setCounters(state, VL, (double)tableWeights(t.table.get()), (double)tableBytes(t.table.get()));
    eval.end(state, VL);
}

// ---------------------------------------------------------------- registration

std::string stem(std::string const& path) {
    size_t s = path.find_last_of('/');
    std::string f = s == std::string::npos ? path : path.substr(s + 1);
    size_t d = f.find_last_of('.');
    return d == std::string::npos ? f : f.substr(0, d);
}

bool addMesh(std::string const& name, ControlMesh mesh) {
    auto m = std::make_unique<Mesh>();
    m->name = name;
    // Vertex data only, as Far's cases: a file's texture coordinates would
    // add face-varying refinement to our side alone.
    mesh.fvarChannels.clear();
    m->control = std::move(mesh);
    m->positions.assign(m->control.positions.begin(), m->control.positions.end());
    g_meshes.push_back(std::move(m));
    return true;
}

void loadMeshes() {
    if (g_config.builtin) {
        for (char const* s : {"bishop", "car"}) {
            std::string path = g_config.shapesDir + "/catmark_" + s + ".obj";
            try {
                addMesh(s, ReadObj(path));
            } catch (Error const& e) {
                std::fprintf(stderr, "polar_bench: skipping %s: %s\n", s, e.what());
            }
        }
        for (int n : g_config.valences) {
            addMesh("globe" + std::to_string(n), bench::MakeGlobe(n, g_config.globeFaces));
            g_meshes.back()->withUVs = g_meshes.back()->control;
            bench::AddGlobeUVs(g_meshes.back()->withUVs, n);
        }
    }
    for (std::string const& p : g_config.meshPaths)
        addMesh(stem(p), ReadObj(p));
}

int maxLevelOf(Mesh const& m) {
    if (g_config.smoke)
        return g_config.minLevel;
    int L = g_config.maxLevel;
    // Far refines a vertex of valence at most 65535, and C^2PS doubles the
    // polar valence per level: refining level m needs n 2^m <= 65535.
    int maxValence = 0;
    std::vector<int> valence(m.control.numVertices, 0);
    for (int v : m.control.faceVertices)
        maxValence = std::max(maxValence, ++valence[v]);
    while (L > 1 && (int64_t)maxValence << (L - 1) > 65535)
        --L;
    return L;
}

void registerAll() {
    using benchmark::RegisterBenchmark;
    bench::RegisterPatchBenchmarks(g_config.smoke);  // bench/patch_bench.cpp
    for (auto& up : g_meshes) {
        Mesh* m = up.get();
        for (int L = g_config.minLevel; L <= maxLevelOf(*m); ++L) {
            std::string tail = "/" + m->name + "/" + std::to_string(L);
            auto reg = [](std::string const& name, auto fn) {
                return RegisterBenchmark(name.c_str(), fn)->Unit(benchmark::kMillisecond);
            };
            reg("Build/c2ps" + tail, [=](benchmark::State& s) { BuildC2ps(s, m, L, false); });
            reg("BuildComposed/c2ps" + tail,
                [=](benchmark::State& s) { BuildC2ps(s, m, L, true); });
            reg("Build/catmark" + tail, [=](benchmark::State& s) { BuildFar(s, m, L); });
            reg("Build/openmesh" + tail, [=](benchmark::State& s) { BuildOpenMesh(s, m, L); });
            if (!m->withUVs.fvarChannels.empty()) {
                reg("BuildUV/c2ps" + tail, [=](benchmark::State& s) { BuildUVC2ps(s, m, L); });
                reg("BuildUV/catmark" + tail, [=](benchmark::State& s) { BuildUVFar(s, m, L); });
            }
            reg("Evaluate/c2ps/per-level" + tail,
                [=](benchmark::State& s) { EvaluatePolar(s, m, L, true, false); });
            reg("Evaluate/c2ps/composed" + tail,
                [=](benchmark::State& s) { EvaluatePolar(s, m, L, true, true); });
            reg("Evaluate/catmark/per-level" + tail,
                [=](benchmark::State& s) { EvaluatePolar(s, m, L, false, false); });
            reg("Evaluate/catmark/composed" + tail,
                [=](benchmark::State& s) { EvaluatePolar(s, m, L, false, true); });
            reg("Evaluate/catmark/far" + tail, [=](benchmark::State& s) { EvaluateFar(s, m, L); });
            for (int T : g_config.ompThreads) {
                std::string omp = "EvaluateOmp" + std::to_string(T);
                OmpEval e;
                e.threads = T;
                auto wall = [&](std::string const& name, auto fn) { reg(name, fn)->UseRealTime(); };
                wall(omp + "/c2ps/per-level" + tail,
                     [=](benchmark::State& s) { EvaluatePolar(s, m, L, true, false, e); });
                wall(omp + "/c2ps/composed" + tail,
                     [=](benchmark::State& s) { EvaluatePolar(s, m, L, true, true, e); });
                wall(omp + "/catmark/far" + tail,
                     [=](benchmark::State& s) { EvaluateFar(s, m, L, e); });
            }
        }
    }
}

void usage() {
    std::printf(
        "polar_bench [benchmark flags] [--mesh PATH.obj]... [--max-level N] [--min-level N]\n"
        "            [--globe-faces N] [--shapes DIR] [--no-builtin] [--smoke]\n"
        "            [--far-max-weights W] [--omp-threads T,T...]\n"
        "  --mesh PATH.obj    add a mesh to every case (repeatable; named by its file stem)\n"
        "  --max-level N      highest level (default 4; globes stop where the polar\n"
        "                     valence would pass Far's limit of 65535)\n"
        "  --min-level N      lowest level (default 1)\n"
        "  --globe-faces N    control faces of each generated globe (default 8192)\n"
        "  --shapes DIR       where catmark_bishop.obj and catmark_car.obj are\n"
        "                     (default " FAR_POLAR_SHAPES_DIR
        ")\n"
        "  --no-builtin       only the --mesh files\n"
        "  --smoke            level 1 only, small globes: one quick run of every case kind\n"
        "  --far-max-weights  skip Far cases whose table is estimated above W weights\n"
        "                     (default 2e8; Far's pole stencils grow as n^2 4^L)\n"
        "  --omp-threads T,..  thread counts of the EvaluateOmp<T> cases (default 1,2;\n"
        "                     an empty list leaves them out)\n");
}

// Removes our flags from argv (benchmark::Initialize sees the rest).
bool parseArgs(int* argc, char** argv) {
    int out = 1;
    for (int i = 1; i < *argc; ++i) {
        std::string a = argv[i];
        auto value = [&](char const* flag) -> char const* {
            std::string f = flag;
            if (a == f && i + 1 < *argc)
                return argv[++i];
            if (a.compare(0, f.size() + 1, f + "=") == 0)
                return argv[i] + f.size() + 1;
            return nullptr;
        };
        char const* v = nullptr;
        if ((v = value("--mesh")))
            g_config.meshPaths.push_back(v);
        else if ((v = value("--max-level")))
            g_config.maxLevel = std::atoi(v);
        else if ((v = value("--min-level")))
            g_config.minLevel = std::atoi(v);
        else if ((v = value("--globe-faces")))
            g_config.globeFaces = std::atoi(v);
        else if ((v = value("--shapes")))
            g_config.shapesDir = v;
        else if ((v = value("--far-max-weights")))
            g_config.farMaxWeights = std::atof(v);
        else if ((v = value("--omp-threads"))) {
            g_config.ompThreads.clear();
            for (char const* p = v; *p;) {
                char* end = nullptr;
                long t = std::strtol(p, &end, 10);
                if (end == p || t < 1 || t > 1024) {
                    std::fprintf(stderr, "polar_bench: bad --omp-threads %s\n", v);
                    std::exit(2);
                }
                g_config.ompThreads.push_back((int)t);
                p = *end == ',' ? end + 1 : end;
                if (*end && *end != ',') {
                    std::fprintf(stderr, "polar_bench: bad --omp-threads %s\n", v);
                    std::exit(2);
                }
            }
        } else if (a == "--no-builtin")
            g_config.builtin = false;
        else if (a == "--smoke")
            g_config.smoke = true;
        else if (a == "--help" || a == "-h") {
            usage();
            return false;
        } else
            argv[out++] = argv[i];
    }
    *argc = out;
    argv[out] = nullptr;
    if (g_config.smoke)
        g_config.globeFaces = std::min(g_config.globeFaces, 1024);
    if (g_config.minLevel < 1 || g_config.maxLevel < g_config.minLevel ||
        g_config.maxLevel > PolarRefiner::kMaxLevel) {
        std::fprintf(stderr, "polar_bench: need 1 <= --min-level <= --max-level <= %d\n",
                     PolarRefiner::kMaxLevel);
        std::exit(2);
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    if (!parseArgs(&argc, argv))
        return 0;
    try {
        loadMeshes();
    } catch (Error const& e) {
        std::fprintf(stderr, "polar_bench: %s\n", e.what());
        return 1;
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    registerAll();
    benchmark::AddCustomContext("globe_faces", std::to_string(g_config.globeFaces));
    benchmark::AddCustomContext(
        "levels", std::to_string(g_config.minLevel) + ".." + std::to_string(g_config.maxLevel));
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
