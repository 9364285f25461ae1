//
// far_polar osd_viewer -- a GL context and its events, behind one interface.
//
// backend_glfw.cpp opens a window (events go to an InputSink); backend_osmesa.cpp
// renders into memory with no display. Both hand the drawing code a loaded GlApi.
//
#ifndef FAR_POLAR_VIEWER_BACKEND_H
#define FAR_POLAR_VIEWER_BACKEND_H

#include <memory>
#include <string>

namespace far_polar {
namespace viewer {

/// \brief Receives input events (implemented by ui.*).
class InputSink {
public:
    virtual ~InputSink() = default;
    virtual void OnKey(int key, int mods) = 0;  ///< key: GLFW key code
    virtual void OnChar(unsigned codepoint) = 0;
    virtual void OnMouseButton(int button, bool pressed, int mods, double x, double y) = 0;
    virtual void OnMouseMove(double x, double y) = 0;
    virtual void OnScroll(double dy) = 0;
};

class Backend {
public:
    virtual ~Backend() = default;
    /// Framebuffer size in pixels.
    virtual int GetWidth() const = 0;
    virtual int GetHeight() const = 0;
    /// Window size in screen units (mouse coordinates); equals the framebuffer offscreen.
    virtual int GetWindowWidth() const { return GetWidth(); }
    virtual int GetWindowHeight() const { return GetHeight(); }
    /// True for a window whose GL context libosdGPU can use (GLX), so Osd's
    /// GL classes (GLVertexBuffer, GLComputeEvaluator) work.
    virtual bool SupportsOsdGL() const = 0;
    /// Polls events into the sink (nothing offscreen). False when the window closed.
    virtual bool PollEvents(InputSink* sink) = 0;
    /// Shows the frame (window) or finishes it (offscreen).
    virtual void Present() = 0;
    virtual double GetTime() const = 0;
    virtual std::string Describe() const = 0;
};

/// \brief A GLFW window with a GL 4.5..3.3 core context; throws std::runtime_error.
std::unique_ptr<Backend> CreateGlfwBackend(int width, int height, std::string const& title);

/// \brief An OSMesa GL core context drawing into memory; throws std::runtime_error.
std::unique_ptr<Backend> CreateOsmesaBackend(int width, int height);

}  // namespace viewer
}  // namespace far_polar

#endif  // FAR_POLAR_VIEWER_BACKEND_H
