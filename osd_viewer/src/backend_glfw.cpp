//
// far_polar osd_viewer -- a GLFW window (works under xvfb-run too).
//
#include "backend.h"
#include "glApi.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <stdexcept>

namespace far_polar {
namespace viewer {

namespace {

void* glfwGetProc(char const* name) {
    return reinterpret_cast<void*>(glfwGetProcAddress(name));
}

class GlfwBackend : public Backend {
public:
    GlfwBackend(int width, int height, std::string const& title) {
        glfwSetErrorCallback([](int, char const*) {});
        if (!glfwInit())
            throw std::runtime_error("cannot initialise GLFW (is DISPLAY set?)");
        // Newest core context first; GLFW windows under Mesa stop at 4.5.
        int const versions[][2] = {{4, 5}, {4, 3}, {3, 3}};
        for (auto const& v : versions) {
            glfwDefaultWindowHints();
            glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, v[0]);
            glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, v[1]);
            glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
            glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
            glfwWindowHint(GLFW_SAMPLES, 4);
            _window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
            if (_window)
                break;
        }
        if (!_window) {
            glfwTerminate();
            throw std::runtime_error("GLFW cannot open a window with a GL 3.3+ core context");
        }
        glfwMakeContextCurrent(_window);
        glfwSwapInterval(1);
        LoadGl(&glfwGetProc);
        glfwSetWindowUserPointer(_window, this);
        glfwSetKeyCallback(_window, [](GLFWwindow* w, int key, int, int action, int mods) {
            auto* self = static_cast<GlfwBackend*>(glfwGetWindowUserPointer(w));
            if (self->_sink && action != GLFW_RELEASE)
                self->_sink->OnKey(key, mods);
        });
        glfwSetCharCallback(_window, [](GLFWwindow* w, unsigned c) {
            auto* self = static_cast<GlfwBackend*>(glfwGetWindowUserPointer(w));
            if (self->_sink)
                self->_sink->OnChar(c);
        });
        glfwSetMouseButtonCallback(_window, [](GLFWwindow* w, int button, int action, int mods) {
            auto* self = static_cast<GlfwBackend*>(glfwGetWindowUserPointer(w));
            double x, y;
            glfwGetCursorPos(w, &x, &y);
            if (self->_sink)
                self->_sink->OnMouseButton(button, action == GLFW_PRESS, mods, x, y);
        });
        glfwSetCursorPosCallback(_window, [](GLFWwindow* w, double x, double y) {
            auto* self = static_cast<GlfwBackend*>(glfwGetWindowUserPointer(w));
            if (self->_sink)
                self->_sink->OnMouseMove(x, y);
        });
        glfwSetScrollCallback(_window, [](GLFWwindow* w, double, double dy) {
            auto* self = static_cast<GlfwBackend*>(glfwGetWindowUserPointer(w));
            if (self->_sink)
                self->_sink->OnScroll(dy);
        });
    }
    ~GlfwBackend() override {
        glfwDestroyWindow(_window);
        glfwTerminate();
    }
    int GetWidth() const override {
        int w, h;
        glfwGetFramebufferSize(_window, &w, &h);
        return w;
    }
    int GetHeight() const override {
        int w, h;
        glfwGetFramebufferSize(_window, &w, &h);
        return h;
    }
    int GetWindowWidth() const override {
        int w, h;
        glfwGetWindowSize(_window, &w, &h);
        return w;
    }
    int GetWindowHeight() const override {
        int w, h;
        glfwGetWindowSize(_window, &w, &h);
        return h;
    }
    bool SupportsOsdGL() const override { return gl.HasVersion(4, 3); }
    bool PollEvents(InputSink* sink) override {
        _sink = sink;
        glfwPollEvents();
        return !glfwWindowShouldClose(_window);
    }
    void Present() override { glfwSwapBuffers(_window); }
    double GetTime() const override { return glfwGetTime(); }
    std::string Describe() const override {
        return std::string("GLFW, ") + reinterpret_cast<char const*>(gl.GetString(GL_VERSION));
    }

private:
    GLFWwindow* _window = nullptr;
    InputSink* _sink = nullptr;
};

}  // namespace

std::unique_ptr<Backend> CreateGlfwBackend(int width, int height, std::string const& title) {
    return std::make_unique<GlfwBackend>(width, height, title);
}

}  // namespace viewer
}  // namespace far_polar
