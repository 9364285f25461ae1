//
// far_polar osd_viewer -- draws the scene's buffers in one or two viewports
// with one shared camera, then the HUD. The same code runs in the window and
// offscreen; it only reads state and buffers.
//
#ifndef FAR_POLAR_VIEWER_RENDERER_H
#define FAR_POLAR_VIEWER_RENDERER_H

#include "camera.h"
#include "hud.h"
#include "state.h"

namespace far_polar {
namespace viewer {

class Scene;
class MeshBuffers;
class Surface;
struct SurfaceBuffers;

class Renderer {
public:
    /// \brief Compiles the programs and uploads the font (a GL context must be current).
    /// \note Throws std::runtime_error with the compiler log when a shader fails.
    Renderer();
    ~Renderer();
    Renderer(Renderer const&) = delete;
    Renderer& operator=(Renderer const&) = delete;

    /// \brief Draws a frame of \p width x \p height pixels; \p uiScale scales the HUD.
    void Draw(ViewerState const& state, Scene const& scene, MeshBuffers const& buffers,
              HudTimings const& timings, int width, int height, float uiScale);

    /// \brief Whether surface \p i is drawn by the GLSL patch shaders (limit
    /// display, --limit-draw glsl, a context with tessellation shaders).
    bool UsesGlslPatches(ViewerState const& state, Scene const& scene, MeshBuffers const& buffers,
                         int i) const;
    /// \brief Whether this context can draw the limit display with GLSL patch shaders.
    bool HasGlslPatches() const { return _limitProgram != 0; }

private:
    void drawPatches(ViewerState const& state, Surface const& surface, SurfaceBuffers const& b,
                     Mat4 const& view, Mat4 const& proj, int mode, float scale);
    void drawOverlay(Overlay const& overlay, int width, int height);

    unsigned _surfaceProgram = 0, _lineProgram = 0, _overlayProgram = 0, _limitProgram = 0;
    unsigned _patchVao = 0;
    bool _warnedNoTessellation = false;
    unsigned _fontTexture = 0, _overlayVao = 0, _overlayVbo = 0;
};

}  // namespace viewer
}  // namespace far_polar

#endif  // FAR_POLAR_VIEWER_RENDERER_H
