//
// far_polar fuzzing -- the one input -> checks pipeline, shared by the
// libFuzzer target (polar_fuzz.cpp) and the corpus replay in
// tests/robustness_test.cpp.
//
// OBJ bytes -> ReadObjFromString -> PolarRefiner (detection) -> two levels ->
// positions, Fourier/per-level/composed stencil tables, pole jets, limits.
// far_polar::Error is the expected outcome of bad input; anything else is a
// finding and aborts: another exception, an internal check failing
// (FAR_POLAR_CHECK, whose message names a source file), a non-finite refined
// value from finite input, or tables that disagree with RefinePositions.
//
#ifndef FAR_POLAR_FUZZ_TARGET_H
#define FAR_POLAR_FUZZ_TARGET_H

#include "far_polar/error.h"
#include "far_polar/objIO.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/polarStencilTableFactory.h"
#include "far_polar/primvarRefiner.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace far_polar_fuzz {

/// Bounds that keep one input fast (a few ms under ASan).
constexpr size_t kMaxInputBytes = 1 << 15;
constexpr int kMaxVertices = 160;
constexpr int kMaxFaces = 160;
constexpr int kLevels = 2;
constexpr int64_t kMaxBytes = int64_t(16) << 20;

[[noreturn]] inline void Finding(char const* what, std::string const& detail = std::string()) {
    std::fprintf(stderr, "far_polar fuzz finding: %s %s\n", what, detail.c_str());
    std::abort();
}

inline void CheckFinite(std::vector<double> const& v, char const* what) {
    for (double x : v)
        if (!std::isfinite(x))
            Finding("non-finite value in", what);
}

struct P3 {
    double p[3] = {0, 0, 0};
    void Clear(void* = nullptr) { p[0] = p[1] = p[2] = 0.0; }
    void AddWithWeight(P3 const& s, double w) {
        for (int c = 0; c < 3; ++c)
            p[c] += w * s.p[c];
    }
};

template <class Table>
std::vector<double> Update(Table const& t, std::vector<double> const& src) {
    std::vector<P3> s(src.size() / 3), d(t.GetNumStencils());
    for (size_t i = 0; i < s.size(); ++i)
        for (int c = 0; c < 3; ++c)
            s[i].p[c] = src[3 * i + c];
    if (t.GetNumControlVertices() != (int)s.size())
        Finding("table source size mismatch");
    if (!d.empty())
        t.UpdateValues(s.data(), d.data());
    std::vector<double> out(3 * d.size());
    for (size_t i = 0; i < d.size(); ++i)
        for (int c = 0; c < 3; ++c)
            out[3 * i + c] = d[i].p[c];
    return out;
}

inline void Compare(std::vector<double> const& a, std::vector<double> const& b, double scale,
                    char const* what) {
    if (a.size() != b.size())
        Finding("size mismatch:", what);
    for (size_t i = 0; i < a.size(); ++i)
        if (!(std::fabs(a[i] - b[i]) <= 1e-9 * scale))
            Finding("tables disagree:", what);
}

/// Refines with \p scheme; returns the number of poles detected.
inline int RunScheme(far_polar::ControlMesh const& mesh, far_polar::SubdivisionScheme scheme) {
    using namespace far_polar;
    PolarRefiner::Options o;
    o.scheme = scheme;
    o.maxBytes = kMaxBytes;
    PolarRefiner refiner(mesh, o);
    int const levels = kLevels;
    if (refiner.EstimateRefinement(levels).bytes > kMaxBytes)
        return refiner.GetNumPoles();
    refiner.RefineUniform(levels);
    double scale = 1.0;
    for (double x : mesh.positions)
        scale = std::max(scale, std::fabs(x));

    std::vector<double> ref = RefinePositions(refiner, mesh.positions, levels);
    CheckFinite(ref, "RefinePositions");
    if (ref.size() != 3 * (size_t)refiner.GetLevelData(levels).numVertices)
        Finding("RefinePositions size");

    using F = PolarStencilTableFactoryReal<double>;
    F::Options perLevel, composed;
    perLevel.layout = StencilLayout::PerLevel;
    composed.layout = StencilLayout::Composed;
    Compare(F::Create(refiner, perLevel).EvaluateOutput(mesh.positions), ref, scale,
            "per-level chain vs RefinePositions");
    Compare(F::Create(refiner, composed).EvaluateOutput(mesh.positions), ref, scale,
            "composed chain");

    for (PoleJet const& j : ComputePoleJets(refiner, mesh.positions))
        CheckFinite(std::vector<double>(j.limit.begin(), j.limit.end()), "pole limit");
    LimitRows rows = CreateLimitRows(refiner, levels);
    VertexLimits lim = EvaluateLimits(rows, RefineExtended(refiner, mesh.positions, levels));
    CheckFinite(lim.position, "limit positions");
    CheckFinite(lim.normal, "limit normals");
    return refiner.GetNumPoles();
}

/// One input; always returns 0 (findings abort).
inline int RunOne(uint8_t const* data, size_t size) {
    using namespace far_polar;
    if (size > kMaxInputBytes)
        return 0;
    std::string text(reinterpret_cast<char const*>(data), size);
    try {
        std::vector<std::string> warnings;
        ControlMesh mesh = ReadObjFromString(text, "fuzz.obj", &warnings);
        if (mesh.numVertices > kMaxVertices || mesh.GetNumFaces() > kMaxFaces)
            return 0;
        // Catmark differs from C2PS only where poles were accepted.
        if (RunScheme(mesh, SubdivisionScheme::C2PS) > 0)
            RunScheme(mesh, SubdivisionScheme::Catmark);
    } catch (Error const& e) {
        std::string m = e.what();
        // Errors about the input name it ("fuzz.obj: ..."); internal
        // consistency checks (FAR_POLAR_CHECK) do not: a bug, not bad input.
        if (m.rfind("fuzz.obj", 0) != 0)
            Finding("internal check failed:", m);
        if (m.find('\n') != std::string::npos)
            Finding("multi-line error message:", m);
    } catch (std::exception const& e) {
        Finding("unexpected exception:", e.what());
    }
    return 0;
}

}  // namespace far_polar_fuzz

#endif  // FAR_POLAR_FUZZ_TARGET_H
