//
// far_polar osd_viewer -- HUD text, help and the colour bar as overlay quads (no GL).
//
// Builds pixel-space triangles; the renderer draws them in one call with
// shaders/overlay.*. Text uses the 6x13 misc-fixed bitmap font (fontData.h).
//
#ifndef FAR_POLAR_VIEWER_HUD_H
#define FAR_POLAR_VIEWER_HUD_H

#include <string>
#include <vector>

namespace far_polar {
namespace viewer {

class Scene;
struct ViewerState;

/// \brief One overlay vertex: pixel position, uv, colour, kind (0 solid, 1 glyph, 2 ramp).
struct OverlayVertex {
    float x, y, u, v, r, g, b, a, kind;
};

class Overlay {
public:
    explicit Overlay(float scale = 1.0f) : _scale(scale) {}
    /// \brief Text with its top-left corner at (x, y); returns the width in pixels.
    float AddText(float x, float y, std::string const& text, float const rgba[4]);
    void AddRect(float x0, float y0, float x1, float y1, float const rgba[4]);
    /// \brief The colour-map ramp from -1 (x0) to +1 (x1).
    void AddRamp(float x0, float y0, float x1, float y1);
    float LineHeight() const;
    float CharWidth() const;
    std::vector<OverlayVertex> const& GetVertices() const { return _vertices; }

private:
    void quad(float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1,
              float const rgba[4], float kind);
    float _scale;
    std::vector<OverlayVertex> _vertices;
};

/// \brief Evaluation timings shown in the HUD (milliseconds).
struct HudTimings {
    double cpuEvalMs = 0;   ///< Osd::CpuEvaluator, refinement + limit stencils
    double gpuEvalMs = -1;  ///< Osd::GLComputeEvaluator, refinement (< 0: not used)
    double fps = 0;         ///< 0 offscreen
    double buildMs = 0;     ///< the last rebuild: refiners, tables, first evaluation
    /// The GLSL limit draw: how it was split, or which GL limit ruled it out.
    std::string limitDrawNote;
    bool glslLimitRefused = false;  ///< a GL limit ruled the GLSL limit draw out
    /// A line shown in the middle of the frame (with or without the HUD):
    /// the window's "building ..." frame before a big rebuild.
    std::string status;
};

/// \brief Viewports of the shown surfaces (pixels, origin bottom left as GL).
struct ViewportRect {
    int x, y, width, height;
};
std::vector<ViewportRect> LayoutViewports(int numSurfaces, int width, int height);

/// \brief The HUD's text lines (mesh, scheme, level, display, surfaces,
/// UVs in the texture display, timings), top to bottom.
std::vector<std::string> HudLines(ViewerState const& state, Scene const& scene,
                                  HudTimings const& timings, std::string const& gpuNote);

/// \brief Fills \p overlay with the HUD, labels and (colour modes) the colour bar.
void BuildHud(Overlay* overlay, ViewerState const& state, Scene const& scene,
              HudTimings const& timings, int width, int height, std::string const& gpuNote);

/// \brief The key list, one line each (also printed by --help).
std::vector<std::string> const& KeyHelp();

}  // namespace viewer
}  // namespace far_polar

#endif  // FAR_POLAR_VIEWER_HUD_H
