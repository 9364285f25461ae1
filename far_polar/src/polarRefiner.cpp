//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// The refiner stage: validation, detection (polarDetection.cpp), the size
// estimate, and level after level of polarStep.cpp.
//
#include "far_polar/polarRefiner.h"

#include "farLevel.h"
#include "far_polar/error.h"
#include "far_polar/polarScheme.h"
#include "polarDetection.h"
#include "polarRows.h"
#include "polarStep.h"

#include <opensubdiv/far/topologyLevel.h>
#include <opensubdiv/far/types.h>
#include <opensubdiv/sdc/crease.h>

#include <algorithm>

namespace far_polar {

namespace Far = OpenSubdiv::Far;

PolarRefiner::PolarRefiner(ControlMesh const& mesh, Options options)
    : _mesh(mesh), _options(options) {
    if (_mesh.name.empty())
        _mesh.name = "mesh";
    ValidateControlMesh(_mesh);
    if (_options.minValence < 3)
        throw Error("PolarRefiner: Options::minValence must be at least 3");
    if (_options.preparePoles) {
        PolePreparationOptions prep = _options.preparation;
        prep.minValence = _options.minValence;
        _preparation = std::make_shared<PreparedCage const>(PreparePoles(_mesh, prep));
    }
    buildBaseLevel();
    detectPoles();
}

PolarRefiner::~PolarRefiner() = default;

void PolarRefiner::buildBaseLevel() {
    // Level 0 is the control mesh, or the prepared cage (Options::preparePoles).
    ControlMesh const& base = _preparation ? _preparation->mesh : _mesh;
    internal::PolarLevel level;
    level.numVertices = base.numVertices;
    level.faceSizes = base.faceSizes;
    level.faceVertices = base.faceVertices;
    level.poleTriangle.assign(level.faceSizes.size(), 0);
    level.faceHole.assign(level.faceSizes.size(), 0);
    for (int f : base.holeFaces)
        level.faceHole[f] = 1;
    level.creaseVertexPairs = base.creaseVertexPairs;
    level.creaseSharpness = base.creaseSharpness;
    level.cornerVertices = base.cornerVertices;
    level.cornerSharpness = base.cornerSharpness;
    for (FVarChannel const& ch : base.fvarChannels) {
        internal::PolarFVarLevel fl;
        fl.numValues = ch.numValues;
        fl.valueIndices = ch.valueIndices;
        level.fvar.push_back(std::move(fl));
    }
    _levels.clear();
    _views.clear();
    appendLevel(std::move(level));
}

namespace {
std::string str(int i) {
    return std::to_string(i);
}
}  // namespace

namespace {

// OpenSubdiv 3.5.0's Far gives a vertex whose faces repeat it on a boundary
// (a face visiting it twice) the smooth or dart rule with more edges than
// faces; its vertex mask then reads weights it never wrote (its debug build
// asserts "vertex.GetNumFaces() == vertex.GetNumEdges()" in
// Sdc::Scheme::assignSmoothMaskForVertex): no refinement of such a mesh is
// defined, so it is refused here.
void checkFarVertexRules(Far::TopologyLevel const& L, std::string const& name) {
    for (int v = 0; v < L.GetNumVertices(); ++v) {
        OpenSubdiv::Sdc::Crease::Rule rule = L.GetVertexRule(v);
        bool smooth = rule == OpenSubdiv::Sdc::Crease::RULE_SMOOTH ||
                      rule == OpenSubdiv::Sdc::Crease::RULE_DART;
        int faces = L.GetVertexFaces(v).size(), edges = L.GetVertexEdges(v).size();
        if (smooth && faces != edges)
            throw Error(name, 0,
                        "vertex " + str(v + 1) + " (" + str(faces) + " face corners, " +
                            str(edges) +
                            " edge ends, a face visits it twice): OpenSubdiv's Far "
                            "gives it the " +
                            (rule == OpenSubdiv::Sdc::Crease::RULE_DART ? "dart" : "smooth") +
                            " rule and its weights are undefined there; split the face");
    }
}

}  // namespace

void PolarRefiner::detectPoles() {
    _farBase = internal::CreateFarRefiner(_levels[0], _mesh.sdcOptions, _mesh.name);
    checkFarVertexRules(_farBase->GetLevel(0), _mesh.name);
    // Far adds holes of its own (the faces at the boundary with VTX_BOUNDARY_NONE).
    for (int f = 0; f < _levels[0].GetNumFaces(); ++f)
        _levels[0].faceHole[f] |= (uint8_t)_farBase->GetLevel(0).IsFaceHole(f);
    internal::DetectionResult found = internal::DetectPoles(
        _farBase->GetLevel(0), _options.minValence, _options.scheme == Scheme::C2PS);
    _candidates = std::move(found.candidates);
    _levels[0].poles = std::move(found.poles);
    for (PolarConfig const& c : _levels[0].poles)
        for (int f : c.fanFaces)
            _levels[0].poleTriangle[f] = 1;

    // The Fourier operator: control vertices -> five moments per pole.
    _fourier = SparseRows();
    _fourier.numColumns = _levels[0].numVertices;
    for (PolarConfig const& c : _levels[0].poles) {
        int n = c.GetValence();
        for (int k = 0; k < kNumMoments; ++k) {
            for (int h = 0; h < n; ++h)
                _fourier.Add(c.link1[h], PolarScheme::MomentWeight(Moment(k), n, h));
            _fourier.EndRow();
        }
    }

    // Each face-varying channel: its continuous poles and their moments.
    internal::FindFVarConfigs(_farBase->GetLevel(0), _mesh.sdcOptions, _levels[0]);
    _fvarFourier.assign(_levels[0].fvar.size(), SparseRows());
    _fvarOperators.assign(_levels[0].fvar.size(), std::vector<SparseRows>());
    for (size_t ch = 0; ch < _levels[0].fvar.size(); ++ch) {
        SparseRows& F = _fvarFourier[ch];
        F.numColumns = _levels[0].fvar[ch].numValues;
        for (PolarConfig const& c : _levels[0].fvar[ch].configs) {
            int n = c.GetValence();
            for (int k = 0; k < kNumMoments; ++k) {
                for (int h = 0; h < n; ++h)
                    F.Add(c.link1[h], PolarScheme::MomentWeight(Moment(k), n, h));
                F.EndRow();
            }
        }
    }
}

SparseRows const& PolarRefiner::GetVaryingLevelOperator(int m) const {
    if (!_options.varying)
        throw Error(_mesh.name, 0,
                    "varying data needs a PolarRefiner built with Options::varying = true");
    return at(_varyingOperators, m, "varying level operator");
}

RefinementEstimate PolarRefiner::EstimateRefinement(int level) const {
    internal::PolarLevel const& base = _levels[0];
    // Counts of the base level: V vertices, F faces, C face corners, T fan
    // triangles. Edges are bounded by the corners (every edge has a face;
    // closed meshes have C/2), so the estimate errs high.
    int64_t V = base.numVertices, F = base.GetNumFaces(), C = 0, sumSq = 0;
    for (int s : base.faceSizes)
        C += s, sumSq += int64_t(s) * s;
    int64_t E = C;
    int64_t T = 0;
    for (PolarConfig const& c : base.poles)
        T += c.GetValence();
    RefinementEstimate est;
    int64_t weights = 0, bytes = 0;
    for (int m = 0; m < level; ++m) {
        int64_t V1 = V + E + F, F1 = C + T, E1 = 2 * E + C + T, C1 = 4 * C + 2 * T;
        // Far's rows: face points sum of sizes, edge points <= 2 + two faces,
        // vertex points <= 1 + 2 * valence (+ faces); bounded by sumSq-based terms.
        int64_t w = C + 2 * E + 2 * sumSq + V + 2 * C + 12 * T;
        weights += w;
        bytes += w * 12 + (V1 + E1 + F1) * 96 + C1 * 16;
        V = V1;
        F = F1;
        E = E1;
        C = C1;
        sumSq = 16 * F1;
        T *= 2;
        if (V > (int64_t(1) << 40))
            break;
    }
    est.vertices = V;
    est.faces = F;
    est.weights = weights;
    est.bytes = bytes + V * 3 * 8;
    // Each face-varying channel refines as the vertices do, scaled by its
    // values per vertex (seams split values, at most one per face-vertex).
    for (FVarChannel const& ch : _mesh.fvarChannels) {
        double ratio = std::max(1.0, (double)ch.numValues / std::max(1, base.numVertices));
        est.weights += (int64_t)(ratio * (double)weights);
        est.bytes += (int64_t)(ratio * (double)(bytes + V * ch.width * 8));
    }
    return est;
}

void PolarRefiner::RefineUniform(int level) {
    if (level < 0)
        throw Error(_mesh.name, 0, "level " + str(level) + " is negative");
    if (level > kMaxLevel)
        throw Error(_mesh.name, 0,
                    "level " + str(level) + " is above the maximum " + str(kMaxLevel));
    // C^2PS doubles the polar valence each level; every level must stay
    // within what Far can represent (its valence limit).
    for (PolarConfig const& c : _levels[0].poles) {
        int64_t valence = int64_t(c.GetValence()) << level;
        if (valence > Far::VALENCE_LIMIT)
            throw Error(_mesh.name, 0,
                        "level " + str(level) + " would raise the valence of pole " + str(c.pole) +
                            " from " + str(c.GetValence()) + " to " + std::to_string(valence) +
                            ", above OpenSubdiv's valence limit of " + str(Far::VALENCE_LIMIT));
    }
    RefinementEstimate est = EstimateRefinement(level);
    if (est.bytes > _options.maxBytes)
        throw Error(_mesh.name, 0,
                    "level " + str(level) + " would need about " + std::to_string(est.bytes >> 20) +
                        " MiB (" + std::to_string(est.vertices) + " vertices, " +
                        std::to_string(est.weights) + " stencil weights), above the limit of " +
                        std::to_string(_options.maxBytes >> 20) + " MiB");
    _refineTarget = level;
    while (GetMaxLevel() < level)
        refineOneLevel();
}

void PolarRefiner::refineOneLevel() {
    int m = GetMaxLevel();
    internal::StepOptions step;
    step.uniform2Link = _options.uniformFirstStep && m == 0;
    // Sharpness only needs carrying when the control mesh has tags: boundary
    // edges and corners Far marks sharp itself, again at every rebuilt level.
    step.carryTags = !_mesh.creaseSharpness.empty() || !_mesh.cornerSharpness.empty();
    step.varying = _options.varying;
    // Each level hands Far its full topology, derived from its parent's Far
    // level (farTopology.h), instead of a face list for Far to rebuild.
    step.deriveTopology = true;
    // Without configurations every level is Far's own, read from a
    // multi-level Far refiner (a rebuild from the face list can differ from it
    // on non-manifold input, see StepFarLevel): the control mesh's own refiner
    // (the one detection ran on), refined at once to the level asked for, or,
    // when a later call asks for more, a new one.
    if (_levels[0].poles.empty()) {
        if (m == 0 && _farBase && _farBase->GetMaxLevel() == 0) {
            Far::TopologyRefiner::UniformOptions uo(std::max(1, _refineTarget));
            uo.fullTopologyInLastLevel = step.fullTopology;
            _farBase->RefineUniform(uo);
        }
        Far::TopologyRefiner const* far = _farBase.get();
        if (!far || far->GetMaxLevel() <= m) {
            if (!_farMulti || _farMulti->GetMaxLevel() <= m) {
                _farMulti = internal::CreateFarRefiner(_levels[0], _mesh.sdcOptions, _mesh.name);
                Far::TopologyRefiner::UniformOptions uo(std::max(m + 1, _refineTarget));
                uo.fullTopologyInLastLevel = step.fullTopology;
                _farMulti->RefineUniform(uo);
            }
            far = _farMulti.get();
        }
        internal::StepResult result = internal::StepFarLevel(_levels[m], *far, m, step);
        keepStep(result);
        return;
    }
    // With configurations, the first step refines the control mesh's own Far
    // refiner and keeps it; later levels are rebuilt from faces.
    internal::StepResult result =
        m == 0 ? internal::StepLevel(_levels[0], std::move(_farBase), step)
               : internal::StepLevel(_levels[m], _mesh.sdcOptions, _mesh.name, step);
    if (m == 0)
        _farBase = std::move(result.refiner);
    keepStep(result);
}

void PolarRefiner::keepStep(internal::StepResult& result) {
    _operators.push_back(std::move(result.op));
    for (size_t c = 0; c < result.fvarOps.size(); ++c)
        _fvarOperators[c].push_back(std::move(result.fvarOps[c]));
    if (_options.varying)
        _varyingOperators.push_back(std::move(result.varyingOp));
    appendLevel(std::move(result.next));
}

void PolarRefiner::RefineUniform(Far::TopologyRefiner::UniformOptions const& options) {
    if (options.orderVerticesFromFacesFirst)
        throw Error(
            "PolarRefiner::RefineUniform: orderVerticesFromFacesFirst is not supported "
            "(far_polar numbers the vertices of a level in Far's default order)");
    RefineUniform((int)options.refinementLevel);
}

Far::TopologyRefiner const& PolarRefiner::GetBaseFarRefiner() const {
    return internal::RefinerAccess::BaseRefiner(*this);
}

void PolarRefiner::appendLevel(internal::PolarLevel level) {
    internal::IndexFaces(level);
    _levels.push_back(std::move(level));
    _views.clear();  // _levels may have moved
    for (internal::PolarLevel const& l : _levels)
        _views.emplace_back(&l);
}

int PolarRefiner::GetNumVerticesTotal() const {
    int n = 0;
    for (internal::PolarLevel const& l : _levels)
        n += l.numVertices;
    return n;
}

int PolarRefiner::GetNumFacesTotal() const {
    int n = 0;
    for (internal::PolarLevel const& l : _levels)
        n += l.GetNumFaces();
    return n;
}

int PolarRefiner::GetNumFVarValuesTotal(int channel) const {
    if (channel < 0 || channel >= GetNumFVarChannels())
        throw Error("PolarRefiner::GetNumFVarValuesTotal: no face-varying channel " +
                    std::to_string(channel));
    int n = 0;
    for (internal::PolarLevel const& l : _levels)
        n += l.fvar[channel].numValues;
    return n;
}

}  // namespace far_polar
