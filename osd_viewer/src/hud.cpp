//
// far_polar osd_viewer -- HUD text, help and the colour bar as overlay quads.
//
#include "hud.h"
#include "colormap.h"
#include "fontData.h"
#include "glApi.h"
#include "scene.h"
#include "state.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace far_polar {
namespace viewer {

namespace {
float const kWhite[4] = {1, 1, 1, 1};
float const kDim[4] = {0.75f, 0.8f, 0.85f, 1};
float const kPanel[4] = {0, 0, 0, 0.45f};
float const kYellow[4] = {1, 0.9f, 0.4f, 1};

std::string format(char const* fmt, double a, double b = 0) {
    char buf[160];
    std::snprintf(buf, sizeof buf, fmt, a, b);
    return buf;
}
// Polar configurations detected (also reported with Catmull-Clark rules).
int countPoles(Surface const& s) {
    int n = 0;
    for (auto const& c : s.GetRefiner().GetCandidates())
        n += c.accepted ? 1 : 0;
    return n;
}
}  // namespace

float Overlay::LineHeight() const {
    return (kFontHeight + 2) * _scale;
}
float Overlay::CharWidth() const {
    return kFontWidth * _scale;
}

void Overlay::quad(float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1,
                   float const c[4], float kind) {
    OverlayVertex a{x0, y0, u0, v0, c[0], c[1], c[2], c[3], kind};
    OverlayVertex b{x1, y0, u1, v0, c[0], c[1], c[2], c[3], kind};
    OverlayVertex d{x1, y1, u1, v1, c[0], c[1], c[2], c[3], kind};
    OverlayVertex e{x0, y1, u0, v1, c[0], c[1], c[2], c[3], kind};
    _vertices.insert(_vertices.end(), {a, b, d, a, d, e});
}

float Overlay::AddText(float x, float y, std::string const& text, float const rgba[4]) {
    float const cw = CharWidth(), ch = kFontHeight * _scale;
    float const atlasW = 95.0f * kFontWidth;
    // Whole pixels, so the nearest-sampled glyphs stay crisp.
    x = std::floor(x), y = std::floor(y);
    float cx = x;
    for (char c : text) {
        int g = (unsigned char)c;
        if (g < 32 || g > 126)
            g = '?';
        if (g != ' ') {
            float u0 = float((g - 32) * kFontWidth) / atlasW;
            float u1 = float((g - 31) * kFontWidth) / atlasW;
            quad(cx, y, cx + cw, y + ch, u0, 0, u1, 1, rgba, 1);
        }
        cx += cw;
    }
    return cx - x;
}

void Overlay::AddRect(float x0, float y0, float x1, float y1, float const rgba[4]) {
    quad(x0, y0, x1, y1, 0, 0, 0, 0, rgba, 0);
}

void Overlay::AddRamp(float x0, float y0, float x1, float y1) {
    quad(x0, y0, x1, y1, -1, 0, 1, 0, kWhite, 2);
}

std::vector<ViewportRect> LayoutViewports(int n, int width, int height) {
    std::vector<ViewportRect> out;
    for (int i = 0; i < n; ++i) {
        int x0 = width * i / n, x1 = width * (i + 1) / n;
        out.push_back({x0, 0, x1 - x0, height});
    }
    return out;
}

std::vector<std::string> const& KeyHelp() {
    static std::vector<std::string> const lines = {
        "n / p        next / previous mesh (data/*.obj or the command line)",
        "s            scheme: split (C2PS | Catmull-Clark) -> c2ps -> catmark",
        "0 .. 6       refinement level; + / - one up / down",
        "d / D        display: cage, wire, shaded, gauss, mean, lines, limit, texture (next / "
        "previous)",
        "F1 .. F8     display cage / wire / shaded / gauss / mean / lines / limit / texture",
        "l            limit display: the patch table's limit surface",
        "t            texture display: a checker through the UVs (face-varying channel 0)",
        "T            texture display on the refined mesh <-> on the limit surface",
        "v            UV interpolation: the file's -> none -> corners-only -> ... -> all",
        "k            limit display colouring: gauss -> mean -> shaded",
        "g            limit display drawing: CPU tessellation <-> GLSL tessellation shaders",
        "c            control cage over any display",
        "r            C2PS side: prepare the poles (--prepare-poles) on / off",
        "a            animate the control points (re-evaluated through Osd every frame)",
        "e            evaluator: Osd::CpuEvaluator <-> Osd::GLComputeEvaluator (GL 4.3)",
        "f            frame the mesh;  u  up axis y <-> z",
        "o            frame the next pole (after the last: the whole mesh)",
        "x            screenshot (osd_viewer_NNN.png in the working folder)",
        "h            HUD on / off;  ?  this help",
        "mouse        left: orbit, middle or shift+left: pan, right or wheel: zoom",
        "q / Esc      quit",
    };
    return lines;
}

std::vector<std::string> HudLines(ViewerState const& state, Scene const& scene, HudTimings const& t,
                                  std::string const& gpuNote) {
    std::vector<std::string> lines;
    lines.push_back(scene.GetMeshName() + "  (" + std::to_string(state.meshIndex + 1) + "/" +
                    std::to_string(state.meshPaths.size()) + ")");
    lines.push_back(std::string("scheme ") + ToString(state.scheme) + "  level " +
                    std::to_string(state.level) + "  display " + ToString(state.display) +
                    (state.display == DisplayMode::Limit
                         ? std::string(" (") + ToString(state.limitColor) + ")"
                         : std::string()));
    bool limit = false;
    for (int i = 0; i < scene.GetNumSurfaces(); ++i) {
        Surface const& s = scene.GetSurface(i);
        if (s.IsLimit()) {
            limit = true;
            lines.push_back(std::string(scene.GetSurfaceLabel(i)) + ": " +
                            std::to_string(s.GetPatchTable()->GetNumPatches()) + " patches, " +
                            std::to_string(s.GetNumFaces()) + " grid quads, " +
                            std::to_string(countPoles(s)) + " polar configs");
            continue;
        }
        lines.push_back(std::string(scene.GetSurfaceLabel(i)) + ": " +
                        std::to_string(s.GetNumVertices()) + " verts, " +
                        std::to_string(s.GetNumFaces()) + " faces, " +
                        std::to_string(countPoles(s)) + " polar configs");
    }
    if (scene.GetNumPreparedPoles() >= 0)
        lines.push_back("C2PS: poles prepared: " + std::to_string(scene.GetNumPreparedPoles()) +
                        " (of " + std::to_string(scene.GetNumPoleSpots()) +
                        " pole-like spots); Catmull-Clark: the original cage");
    if (limit && scene.GetNumSurfaces() > 0) {
        double N = scene.GetSurface(0).GetTessellationRate();
        // (the texture display on the limit surface draws the CPU tessellation)
        bool const glsl = state.limitDraw == LimitDraw::Glsl && state.display == DisplayMode::Limit;
        if (glsl && gl.HasTessellation() && !t.glslLimitRefused)
            lines.push_back(
                format("GLSL tessellation shaders (Osd patch basis, float), "
                       "%.0fx%.0f per ptex face",
                       N, N));
        else
            lines.push_back(format(glsl && !gl.HasTessellation()
                                       ? "CPU tessellation %.0fx%.0f per ptex face (no "
                                         "tessellation shaders in this context)"
                                       : "CPU tessellation %.0fx%.0f per ptex face (Osd::"
                                         "CpuEvaluator::EvalPatches; polar patches' "
                                         "derivatives in double)",
                                   N, N));
        if (glsl && !t.limitDrawNote.empty())
            lines.push_back(t.limitDrawNote);
    }
    if (state.display == DisplayMode::Texture) {
        if (!scene.HasUVs()) {
            lines.push_back("no UVs (channel 0 missing): shaded display instead");
        } else {
            lines.push_back(std::string("UVs: channel 0, fvar interpolation ") +
                            FVarInterpolationName(scene.GetFVarInterpolation()) + " (" +
                            scene.GetFVarSource() + "); checker of 1/16 squares");
            for (int i = 0; i < scene.GetNumSurfaces(); ++i) {
                Surface const& s = scene.GetSurface(i);
                if (!s.HasUVs())
                    continue;
                internal::PolarLevel const& base = s.GetRefiner().GetLevelData(0);
                int continuous = base.fvar.empty() ? 0 : (int)base.fvar[0].configs.size();
                std::string rule = base.poles.empty()
                                       ? std::string("Far's face-varying rules")
                                       : "C2PS on the UVs at " + std::to_string(continuous) +
                                             " of " + std::to_string(base.poles.size()) +
                                             " poles (continuous there), linear seam fans "
                                             "at the others, Far's rules elsewhere";
                if (s.IsLimit())
                    rule =
                        "limit UVs: the face-varying patches (Osd::CpuEvaluator::"
                        "EvalPatchesFaceVarying); " +
                        rule;
                lines.push_back(std::string(scene.GetSurfaceLabel(i)) + ": " +
                                std::to_string(s.GetNumUVValues()) +
                                (s.IsLimit() ? " control UV values, " : " UV values, ") +
                                std::to_string(s.GetCornerVertices().size()) + " corners; " + rule);
            }
        }
    }
    lines.push_back(format(limit ? "Osd::CpuEvaluator %.2f ms (points + patches)"
                                 : "Osd::CpuEvaluator %.2f ms (refine + limit)",
                           t.cpuEvalMs));
    if (t.buildMs > 0)
        lines.push_back(
            format("built in %.2f s (refiners, tables, first evaluation)", t.buildMs / 1000.0));
    if (t.gpuEvalMs >= 0)
        lines.push_back(format("Osd::GLComputeEvaluator %.2f ms (refine)", t.gpuEvalMs));
    else if (!gpuNote.empty())
        lines.push_back(gpuNote);
    if (t.fps > 0)
        lines.push_back(format("%.0f fps", t.fps) + (state.animate ? "  animated" : ""));
    return lines;
}

void BuildHud(Overlay* o, ViewerState const& state, Scene const& scene, HudTimings const& t,
              int width, int height, std::string const& gpuNote) {
    float const lh = o->LineHeight(), cw = o->CharWidth(), pad = 0.5f * lh;
    auto views = LayoutViewports(scene.GetNumSurfaces(), width, height);
    // Scheme labels centred at the top of each viewport.
    for (int i = 0; i < scene.GetNumSurfaces(); ++i) {
        std::string label = scene.GetSurfaceLabel(i);
        float w = cw * label.size();
        float x = views[i].x + 0.5f * (views[i].width - w);
        o->AddText(x, pad, label, kYellow);
    }
    if (scene.GetNumSurfaces() == 2)
        o->AddRect(width * 0.5f - 0.5f, 0, width * 0.5f + 0.5f, height, kDim);
    if (state.showHud) {
        std::vector<std::string> const lines = HudLines(state, scene, t, gpuNote);
        float y = pad + 1.5f * lh, w = 0;
        for (auto const& line : lines)
            w = std::max(w, cw * line.size());
        o->AddRect(0, y - 0.3f * pad, w + 2 * pad, y + lh * lines.size() + 0.3f * pad, kPanel);
        for (auto const& line : lines) {
            o->AddText(pad, y, line, kWhite);
            y += lh;
        }
    }
    bool const limitMap =
        state.display == DisplayMode::Limit && state.limitColor != LimitColor::Shaded;
    if (state.display == DisplayMode::Gauss || state.display == DisplayMode::Mean || limitMap) {
        bool gauss = state.display == DisplayMode::Gauss ||
                     (limitMap && state.limitColor == LimitColor::Gauss);
        float s = gauss ? scene.GetGaussScale() : scene.GetMeanScale();
        float x0 = width * 0.2f, x1 = width * 0.8f;
        float y1 = height - pad - lh, y0 = y1 - lh;
        o->AddRect(x0 - 1, y0 - 1, x1 + 1, y1 + 1, kWhite);
        o->AddRamp(x0, y0, x1, y1);
        for (int k = -2; k <= 2; ++k) {
            std::string label = FormatTick(RampValue(0.5f * k, s));
            float x = x0 + (x1 - x0) * (k + 2) / 4.0f;
            o->AddRect(x - 0.5f, y1, x + 0.5f, y1 + 0.3f * lh, kWhite);
            o->AddText(x - 0.5f * cw * label.size(), y1 + 0.3f * lh, label, kWhite);
        }
        std::string title = gauss ? "Gaussian curvature K (limit surface)"
                                  : "mean curvature H (limit surface, convex > 0)";
        if (limitMap)
            title += ";  from the patches' second derivatives";
        else
            title += ";  grey: no curvature (Catmull-Clark extraordinary)";
        o->AddText(0.5f * (width - cw * title.size()), y0 - lh, title, kWhite);
    }
    if (!t.status.empty()) {
        float const w = cw * t.status.size(), x = 0.5f * (width - w), y = 0.5f * (height - lh);
        o->AddRect(x - pad, y - pad, x + w + pad, y + lh + pad, kPanel);
        o->AddText(x, y, t.status, kYellow);
    }
    if (state.showHelp) {
        auto const& keys = KeyHelp();
        float w = 0;
        for (auto const& k : keys)
            w = std::max(w, cw * k.size());
        float x = 0.5f * (width - w), y = 3 * lh;
        o->AddRect(x - pad, y - pad, x + w + pad, y + lh * keys.size() + pad, kPanel);
        for (auto const& k : keys) {
            o->AddText(x, y, k, kWhite);
            y += lh;
        }
    }
}

}  // namespace viewer
}  // namespace far_polar
