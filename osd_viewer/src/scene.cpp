//
// far_polar osd_viewer -- the mesh, its surfaces and the shared curvature scale.
//
#include "scene.h"
#include "colormap.h"

#include <far_polar/error.h>
#include <far_polar/objIO.h>
#include <far_polar/polePreparation.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace far_polar {
namespace viewer {

char const* Scene::GetSurfaceLabel(int i) const {
    return _labels[i];
}

namespace {

// Whether the OBJ has a `t facevaryinginterpolateboundary` tag (ReadObj sets
// the mode, but Far's default FVAR_LINEAR_ALL and a tag of 5 look the same).
bool hasFVarTag(std::string const& path) {
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string t, name;
        if (words >> t >> name && t == "t" && name == "facevaryinginterpolateboundary")
            return true;
    }
    return false;
}

}  // namespace

void Scene::load(std::string const& path) {
    _mesh = ReadObj(path);
    _fvarTagged = hasFVarTag(path);
    _warnedNoUVs = false;
    _fileFVar = int(_mesh.sdcOptions.GetFVarLinearInterpolation());
    _name = path.substr(path.find_last_of('/') + 1);
    _base.assign(_mesh.positions.begin(), _mesh.positions.end());
    _control = _base;
    _bounds = ComputeBounds(_base.data(), _mesh.numVertices);
    std::vector<std::pair<uint32_t, uint32_t>> edges;
    int at = 0;
    for (int n : _mesh.faceSizes) {
        for (int k = 0; k < n; ++k) {
            uint32_t a = _mesh.faceVertices[at + k], b = _mesh.faceVertices[at + (k + 1) % n];
            edges.emplace_back(std::min(a, b), std::max(a, b));
        }
        at += n;
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    _cageEdges.clear();
    for (auto const& e : edges)
        _cageEdges.insert(_cageEdges.end(), {e.first, e.second});
}

long long Scene::EstimateFaces(ControlMesh const& mesh, int level) {
    long long faces = 0;
    for (int n : mesh.faceSizes)
        faces += level == 0 ? 1 : (long long)std::max(n, 4) << (2 * level - 2);
    return faces;
}

std::string Scene::PendingBuild(ViewerState const& state) const {
    bool const limit = ShowsLimitSurfaces(state);
    bool const rebuild = state.levelDirty || limit != _limitShown ||
                         (state.display == DisplayMode::Texture) != _textureShown;
    if (state.meshDirty || !rebuild || _mesh.numVertices == 0)
        return "";  // (a new mesh: its size is known once it is read)
    int const rate = LimitTessellationRate(state.level);
    long long const size =
        limit ? EstimateFaces(_mesh, 0) * rate * rate : EstimateFaces(_mesh, state.level);
    if (size < kReportBuildFaces)
        return "";
    char buf[160];
    std::snprintf(buf, sizeof buf, "building %s level %d (~%lld %s a scheme)...",
                  limit ? "the limit surfaces" : "the surfaces", state.level, size,
                  limit ? "grid quads" : "faces");
    return buf;
}

std::unique_ptr<Surface> Scene::makeSurface(ViewerState const& state, PolarRefiner::Scheme scheme,
                                            bool shown) {
    // Big builds take seconds (a 64 x 32 UV sphere at level 4: ~10 s a
    // scheme): say so on the terminal rather than freeze silently.
    bool const limit = ShowsLimitSurfaces(state);
    int const rate = LimitTessellationRate(state.level);
    long long const size =
        limit ? EstimateFaces(_mesh, 0) * rate * rate : EstimateFaces(_mesh, state.level);
    bool const report = size >= kReportBuildFaces;
    auto t0 = std::chrono::steady_clock::now();
    char const* name = scheme == PolarRefiner::Scheme::C2PS ? "C2PS" : "Catmull-Clark";
    if (report) {
        std::fprintf(stderr, "osd_viewer: %s: building %s %s level %d (~%lld %s)...\n",
                     _name.c_str(), name, limit ? "limit surface" : "surface", state.level, size,
                     limit ? "grid quads" : "faces");
        std::fflush(stderr);
    }
    // --prepare-poles: the C2PS side only (Catmull-Clark stays the modeller's cage).
    bool const prepare = state.preparePoles && scheme == PolarRefiner::Scheme::C2PS;
    std::unique_ptr<Surface> s =
        limit ? Surface::CreateLimit(_mesh, scheme, rate, prepare,
                                     shown && state.display == DisplayMode::Texture)
              : std::make_unique<Surface>(_mesh, scheme, state.level,
                                          shown && state.display == DisplayMode::Texture, prepare);
    if (report)
        std::fprintf(stderr, "osd_viewer: %s %s built in %.1f s\n", name,
                     limit ? "limit surface" : "surface", MsSince(t0) / 1000.0);
    return s;
}

void Scene::rebuild(ViewerState const& state) {
    auto t0 = std::chrono::steady_clock::now();
    _limitShown = ShowsLimitSurfaces(state);
    _textureShown = state.display == DisplayMode::Texture;
    // The UVs' face-varying interpolation (positions do not depend on it).
    if (state.fvarInterpolation != kFVarFromFile) {
        _fvarMode = state.fvarInterpolation;
        _fvarSource = "--fvar-interpolation";
    } else if (_fvarTagged) {
        _fvarMode = _fileFVar;
        _fvarSource = "the file's tag";
    } else {
        _fvarMode = int(OpenSubdiv::Sdc::Options::FVAR_LINEAR_NONE);
        _fvarSource = "no tag in the file";
    }
    _mesh.sdcOptions.SetFVarLinearInterpolation(
        OpenSubdiv::Sdc::Options::FVarLinearInterpolation(_fvarMode));
    if (_textureShown && !HasUVs() && !_warnedNoUVs) {
        std::fprintf(stderr,
                     "osd_viewer: %s: no UVs (channel 0 missing): the texture display shows the "
                     "shaded one\n",
                     _name.c_str());
        _warnedNoUVs = true;
    }
    _surfaces.clear();
    _labels.clear();
    if (state.scheme != SchemeMode::Catmark) {
        _surfaces.push_back(makeSurface(state, PolarRefiner::Scheme::C2PS, true));
        _labels.push_back("C2PS");
    }
    if (state.scheme != SchemeMode::C2PS) {
        _surfaces.push_back(makeSurface(state, PolarRefiner::Scheme::Catmark, true));
        _labels.push_back("Catmull-Clark");
    }
    // The colour scale comes from the rest shape, so it stays put while animating,
    // and from both schemes (even in a single-scheme view: same colours either way).
    std::vector<std::unique_ptr<Surface>> others;
    std::vector<Surface*> all;
    for (auto& s : _surfaces)
        all.push_back(s.get());
    if (_surfaces.size() == 1) {
        auto other = state.scheme == SchemeMode::C2PS ? PolarRefiner::Scheme::Catmark
                                                      : PolarRefiner::Scheme::C2PS;
        others.push_back(makeSurface(state, other, false));
        all.push_back(others.back().get());
    }
    std::vector<std::vector<float> const*> gauss, mean;
    std::vector<std::vector<unsigned char> const*> valid;
    for (Surface* s : all) {
        s->Evaluate(_base.data());
        gauss.push_back(&s->GetValues().gaussian);
        mean.push_back(&s->GetValues().mean);
        valid.push_back(&s->GetValues().hasCurvature);
    }
    Surface const* framed = all[0];  // with a preparation, the prepared (C2PS) surface's poles
    for (Surface const* s : all)
        if (s->GetRefiner().GetPreparation())
            framed = s;
    findPoles(*framed);
    reportPreparation(state, all);
    _gaussScale = ChooseScale(gauss, valid);
    _meanScale = ChooseScale(mean, valid);
    ++_topologyVersion;
    _buildMs = MsSince(t0);
}

void Scene::reportPreparation(ViewerState const& state, std::vector<Surface*> const& all) {
    _preparedPoles = -1;
    _preparedSpots = 0;
    if (!state.preparePoles)
        return;
    for (Surface const* s : all)
        if (PreparedCage const* p = s->GetRefiner().GetPreparation()) {
            _preparedPoles = p->GetNumPolarSpots();
            _preparedSpots = (int)p->spots.size();
        }
    if (_preparedPoles < 0)
        return;  // (no C2PS surface: cannot happen, one is built for the colour scale)
    std::fprintf(stderr, "osd_viewer: %s: poles prepared: %d (of %d pole-like spots)\n",
                 _name.c_str(), _preparedPoles, _preparedSpots);
}

void Scene::findPoles(Surface const& surface) {
    // Poles to frame, from the C2PS refiner's detection at level 0 (with a
    // preparation: the prepared cage, its points from the original ones).
    _poles.clear();
    PolarRefiner const& refiner = surface.GetRefiner();
    internal::PolarLevel const& base = refiner.GetLevelData(0);
    std::vector<double> const level0 =
        PrepareControlPoints(refiner, std::vector<double>(_base.begin(), _base.end()));
    for (PolarConfig const& pc : base.poles) {
        auto P = [&](int v) {
            return Vec3f{float(level0[3 * v]), float(level0[3 * v + 1]), float(level0[3 * v + 2])};
        };
        Vec3f q = P(pc.pole), n{0, 0, 0};
        float r = 0;
        for (int h = 0; h < pc.GetValence(); ++h) {
            Vec3f a = P(pc.link1[h]), b = P(pc.link1[(h + 1) % pc.GetValence()]);
            float u[3] = {a[0] - q[0], a[1] - q[1], a[2] - q[2]};
            float w[3] = {b[0] - q[0], b[1] - q[1], b[2] - q[2]};
            n[0] += u[1] * w[2] - u[2] * w[1];
            n[1] += u[2] * w[0] - u[0] * w[2];
            n[2] += u[0] * w[1] - u[1] * w[0];
            Vec3f c = P(pc.link2[h]);
            r = std::max(r,
                         std::sqrt((c[0] - q[0]) * (c[0] - q[0]) + (c[1] - q[1]) * (c[1] - q[1]) +
                                   (c[2] - q[2]) * (c[2] - q[2])));
        }
        float l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (l > 0)
            n = {n[0] / l, n[1] / l, n[2] / l};
        _poles.push_back({q, n, r});
    }
}

void Scene::animate(int frame) {
    // As glViewer's "animate vertices": a slow twist about the vertical axis,
    // growing with height, so poles and their 1-links move.
    float t = float(frame) / 60.0f;
    Vec3f c = _bounds.Center();
    float r = _bounds.Radius();
    float amp = 0.6f * std::sin(1.5f * t);
    for (int i = 0; i < _mesh.numVertices; ++i) {
        float const* p = &_base[3 * i];
        float a = amp * (p[1] - c[1]) / r;
        float ca = std::cos(a), sa = std::sin(a);
        float x = p[0] - c[0], z = p[2] - c[2];
        _control[3 * i + 0] = c[0] + ca * x + sa * z;
        _control[3 * i + 1] = p[1];
        _control[3 * i + 2] = c[2] - sa * x + ca * z;
    }
}

void Scene::Update(ViewerState& state) {
    bool evaluate = false;
    if (state.meshDirty) {
        state.meshDirty = false;
        load(state.meshPaths.at(state.meshIndex));
        state.levelDirty = true;
    }
    if (ShowsLimitSurfaces(state) != _limitShown ||
        (state.display == DisplayMode::Texture) != _textureShown)
        state.levelDirty = true;  // into or out of the limit / texture display: other surfaces
    if (state.levelDirty) {
        state.levelDirty = false;
        if (state.interactive && ShowsLimitSurfaces(state)) {
            try {
                rebuild(state);
            } catch (Error const& e) {
                std::fprintf(stderr, "osd_viewer: %s (limit display off)\n", e.what());
                if (state.display == DisplayMode::Limit)
                    state.display = DisplayMode::Gauss;
                state.textureOnLimit = false;
                rebuild(state);
            }
        } else {
            rebuild(state);
        }
        evaluate = true;
    }
    if (state.animate) {
        animate(state.frame);
        evaluate = true;
        _wasAnimated = true;
    } else if (_wasAnimated) {
        _control = _base;
        _wasAnimated = false;
        evaluate = true;
    }
    if (evaluate) {
        _evalMs = 0;
        for (auto& s : _surfaces) {
            s->Evaluate(_control.data());
            _evalMs += s->GetRefineMs() + s->GetLimitMs();
        }
        ++_positionsVersion;
    }
}

}  // namespace viewer
}  // namespace far_polar
