//
// far_polar -- surface_bench: PolarSurfaceFactory + Surface<double> against
// Bfr::RefinerSurfaceFactory + Bfr::Surface<double> on the same meshes.
//
//   SurfaceInit/<c2ps|bfr>/<mesh>   the factory, then every face's vertex
//                                   surface and its patch points; ns_per_face
//   SurfaceFaces/<c2ps|bfr>/<mesh>  the same without the factory (made once)
//   SurfaceEval/<c2ps|bfr>/<mesh>   Evaluate (P, Du, Dv) at the same random
//                                   (face, u, v), surfaces made beforehand;
//                                   ns_per_point
//   SurfaceInitEval/<c2ps|bfr>/<mesh> the factory, every face's surface and
//                                   patch points, then Evaluate at the same
//                                   random points: ns_per_point (the cost
//                                   per evaluated point, initialisation
//                                   included)
//
// Meshes: generated globes of valence 16, 64, 256 (about 2048 faces; also at
// polar depth 3, suffix _D3, Bfr's rows being the same mesh again), the
// same valence-16 globe with SubdivisionScheme::Catmark (no polar face: the
// wrapper's overhead alone), and catmark_bishop (FAR_POLAR_SHAPES_DIR).
//
#include "benchMeshes.h"
#include "far_polar/farDescriptor.h"
#include "far_polar/objIO.h"
#include "far_polar/polarSurfaceFactory.h"

#include <benchmark/benchmark.h>
#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace far_polar;
namespace Far = OpenSubdiv::Far;

constexpr int kPoints = 100000;

std::unique_ptr<Far::TopologyRefiner> farRefiner(ControlMesh const& m) {
    return CreateFarTopologyRefiner(m, false);
}

struct Case {
    std::string name;
    ControlMesh mesh;
    PolarRefiner::Options options;
    int depth = 6;  // PolarSurfaceFactory's polar depth
};

PolarSurfaceFactory::Options factoryOptions(Case const* c) {
    return PolarSurfaceFactory::Options().SetPolarDepth(c->depth);
}

// The same random (face, u, v) for both: u, v in the face's parameterization.
struct Point {
    int face;
    double uv[2];
};

std::vector<Point> randomPoints(Bfr::SurfaceFactory const& f, int numFaces) {
    std::mt19937 rng(42);
    std::uniform_int_distribution<int> F(0, numFaces - 1);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    std::vector<Point> p(kPoints);
    for (auto& x : p) {
        x.face = F(rng);
        Bfr::Parameterization param = f.GetFaceParameterization(x.face);
        double st[2] = {U(rng), U(rng)};
        if (param.HasSubFaces()) {
            int sub = std::uniform_int_distribution<int>(0, param.GetFaceSize() - 1)(rng);
            param.ConvertNormalizedSubFaceToCoord(sub, st, x.uv);
        } else {
            x.uv[0] = st[0], x.uv[1] = st[1];
        }
    }
    return p;
}

// Every face's surface and patch points.
template <class Factory, class SurfaceT>
void initAll(Factory const& f, int numFaces, std::vector<double> const& pos,
             std::vector<SurfaceT>* s, std::vector<std::vector<double>>* pp) {
    s->resize(numFaces);
    pp->resize(numFaces);
    for (int i = 0; i < numFaces; ++i) {
        if (!f.InitVertexSurface(i, &(*s)[i]))
            continue;
        (*pp)[i].resize(3 * (size_t)(*s)[i].GetNumPatchPoints());
        (*s)[i].PreparePatchPoints(pos.data(), 3, (*pp)[i].data(), 3);
    }
}

void perItem(benchmark::State& state, int n, char const* counter) {
    state.counters[counter] = benchmark::Counter(
        n * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void InitC2ps(benchmark::State& state, Case const* c, bool withFactory) {
    PolarRefiner refiner(c->mesh, c->options);
    std::unique_ptr<PolarSurfaceFactory> once(
        withFactory ? nullptr : new PolarSurfaceFactory(refiner, factoryOptions(c)));
    std::vector<Surface<double>> s;
    std::vector<std::vector<double>> pp;
    int nf = c->mesh.GetNumFaces();
    for (auto _ : state) {
        std::unique_ptr<PolarSurfaceFactory> f(
            withFactory ? new PolarSurfaceFactory(refiner, factoryOptions(c)) : nullptr);
        initAll(withFactory ? *f : *once, nf, c->mesh.positions, &s, &pp);
        benchmark::DoNotOptimize(pp.data());
    }
    perItem(state, nf, "ns_per_face");
}

void InitBfr(benchmark::State& state, Case const* c, bool withFactory) {
    auto far = farRefiner(c->mesh);
    std::unique_ptr<Bfr::RefinerSurfaceFactory<>> once(
        withFactory ? nullptr : new Bfr::RefinerSurfaceFactory<>(*far));
    std::vector<Bfr::Surface<double>> s;
    std::vector<std::vector<double>> pp;
    int nf = c->mesh.GetNumFaces();
    for (auto _ : state) {
        std::unique_ptr<Bfr::RefinerSurfaceFactory<>> f(
            withFactory ? new Bfr::RefinerSurfaceFactory<>(*far) : nullptr);
        initAll(withFactory ? *f : *once, nf, c->mesh.positions, &s, &pp);
        benchmark::DoNotOptimize(pp.data());
    }
    perItem(state, nf, "ns_per_face");
}

// Evaluate(P, Du, Dv) at every point (a sum, so nothing is optimized away).
template <class SurfaceT>
double evalAll(std::vector<SurfaceT> const& s, std::vector<std::vector<double>> const& pp,
               std::vector<Point> const& pts) {
    double P[3], Du[3], Dv[3], acc = 0.0;
    for (Point const& p : pts) {
        if (!s[p.face].IsValid())
            continue;
        s[p.face].Evaluate(p.uv, pp[p.face].data(), 3, P, Du, Dv);
        acc += P[0] + Du[1] + Dv[2];
    }
    return acc;
}

template <class SurfaceT>
void runEval(benchmark::State& state, std::vector<SurfaceT> const& s,
             std::vector<std::vector<double>> const& pp, std::vector<Point> const& pts) {
    for (auto _ : state)
        benchmark::DoNotOptimize(evalAll(s, pp, pts));
    perItem(state, (int)pts.size(), "ns_per_point");
}

void EvalC2ps(benchmark::State& state, Case const* c) {
    PolarRefiner refiner(c->mesh, c->options);
    PolarSurfaceFactory f(refiner, factoryOptions(c));
    std::vector<Surface<double>> s;
    std::vector<std::vector<double>> pp;
    initAll(f, c->mesh.GetNumFaces(), c->mesh.positions, &s, &pp);
    runEval(state, s, pp, randomPoints(f.GetBfrFactory(), c->mesh.GetNumFaces()));
}

void EvalBfr(benchmark::State& state, Case const* c) {
    auto far = farRefiner(c->mesh);
    Bfr::RefinerSurfaceFactory<> f(*far);
    std::vector<Bfr::Surface<double>> s;
    std::vector<std::vector<double>> pp;
    initAll(f, c->mesh.GetNumFaces(), c->mesh.positions, &s, &pp);
    runEval(state, s, pp, randomPoints(f, c->mesh.GetNumFaces()));
}

// Init (factory, every face) and Eval in one timed loop: ns per evaluated point.
template <class Factory, class SurfaceT, class MakeFactory>
void runInitEval(benchmark::State& state, Case const* c, std::vector<Point> const& pts,
                 MakeFactory make) {
    std::vector<SurfaceT> s;
    std::vector<std::vector<double>> pp;
    int nf = c->mesh.GetNumFaces();
    for (auto _ : state) {
        std::unique_ptr<Factory> f = make();
        initAll(*f, nf, c->mesh.positions, &s, &pp);
        benchmark::DoNotOptimize(evalAll(s, pp, pts));
    }
    perItem(state, (int)pts.size(), "ns_per_point");
}

void InitEvalC2ps(benchmark::State& state, Case const* c) {
    PolarRefiner refiner(c->mesh, c->options);
    auto make = [&] { return std::make_unique<PolarSurfaceFactory>(refiner, factoryOptions(c)); };
    std::vector<Point> pts = randomPoints(make()->GetBfrFactory(), c->mesh.GetNumFaces());
    runInitEval<PolarSurfaceFactory, Surface<double>>(state, c, pts, make);
}

void InitEvalBfr(benchmark::State& state, Case const* c) {
    auto far = farRefiner(c->mesh);
    auto make = [&] { return std::make_unique<Bfr::RefinerSurfaceFactory<>>(*far); };
    std::vector<Point> pts = randomPoints(*make(), c->mesh.GetNumFaces());
    runInitEval<Bfr::RefinerSurfaceFactory<>, Bfr::Surface<double>>(state, c, pts, make);
}

std::vector<std::unique_ptr<Case>> g_cases;

}  // namespace

int main(int argc, char** argv) {
    bool smoke = false;
    for (int i = 1; i < argc; ++i)
        smoke = smoke || std::string(argv[i]) == "--smoke";
    std::vector<int> valences = smoke ? std::vector<int>{16} : std::vector<int>{16, 64, 256};
    for (int n : valences) {
        g_cases.push_back(std::make_unique<Case>(
            Case{"globe" + std::to_string(n), bench::MakeGlobe(n, smoke ? 512 : 2048), {}}));
        if (!smoke) {  // polar depth 3: end cap inside radius 1/4 (error ~1e-6 of the size)
            g_cases.push_back(std::make_unique<Case>(*g_cases.back()));
            g_cases.back()->name += "_D3";
            g_cases.back()->depth = 3;
        }
    }
    if (!smoke) {
        auto cat = std::make_unique<Case>(Case{"globe16_catmark", bench::MakeGlobe(16, 2048), {}});
        cat->options.scheme = SubdivisionScheme::Catmark;
        g_cases.push_back(std::move(cat));
        g_cases.push_back(std::make_unique<Case>(Case{
            "bishop", ReadObj(std::string(FAR_POLAR_SHAPES_DIR) + "/catmark_bishop.obj"), {}}));
    }
    for (auto const& c : g_cases) {
        Case const* p = c.get();
        auto reg = [](std::string const& s, auto fn) {
            benchmark::RegisterBenchmark(s.c_str(), fn)->Unit(benchmark::kMillisecond);
        };
        reg("SurfaceInit/c2ps/" + p->name, [p](benchmark::State& s) { InitC2ps(s, p, true); });
        reg("SurfaceInit/bfr/" + p->name, [p](benchmark::State& s) { InitBfr(s, p, true); });
        reg("SurfaceFaces/c2ps/" + p->name, [p](benchmark::State& s) { InitC2ps(s, p, false); });
        reg("SurfaceFaces/bfr/" + p->name, [p](benchmark::State& s) { InitBfr(s, p, false); });
        reg("SurfaceEval/c2ps/" + p->name, [p](benchmark::State& s) { EvalC2ps(s, p); });
        reg("SurfaceEval/bfr/" + p->name, [p](benchmark::State& s) { EvalBfr(s, p); });
        reg("SurfaceInitEval/c2ps/" + p->name, [p](benchmark::State& s) { InitEvalC2ps(s, p); });
        reg("SurfaceInitEval/bfr/" + p->name, [p](benchmark::State& s) { InitEvalBfr(s, p); });
    }
    std::vector<char*> args;
    for (int i = 0; i < argc; ++i)
        if (std::string(argv[i]) != "--smoke")
            args.push_back(argv[i]);
    int n = (int)args.size();
    benchmark::Initialize(&n, args.data());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
