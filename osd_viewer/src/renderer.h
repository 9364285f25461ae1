//
// far_polar osd_viewer -- draws the scene's buffers in one or two viewports
// with one shared camera, then the HUD. The same code runs in the window and
// offscreen; it only reads state and buffers.
//
#ifndef FAR_POLAR_VIEWER_RENDERER_H
#define FAR_POLAR_VIEWER_RENDERER_H

#include "hud.h"
#include "state.h"

namespace far_polar {
namespace viewer {

class Scene;
class MeshBuffers;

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

private:
    void drawOverlay(Overlay const& overlay, int width, int height);

    unsigned _surfaceProgram = 0, _lineProgram = 0, _overlayProgram = 0;
    unsigned _fontTexture = 0, _overlayVao = 0, _overlayVbo = 0;
};

}  // namespace viewer
}  // namespace far_polar

#endif  // FAR_POLAR_VIEWER_RENDERER_H
