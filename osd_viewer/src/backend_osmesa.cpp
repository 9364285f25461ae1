//
// far_polar osd_viewer -- offscreen rendering through OSMesa.
//
// libOSMesa is opened with dlopen(RTLD_LOCAL), so its gl* symbols never
// interpose on libGL's in the same process (the windowed backend, and
// libosdGPU's own loader, keep talking to GLX). Osd's GL classes do not work
// here (they load GL through libGL/GLX): the app evaluates with Osd's CPU
// evaluator and uploads the buffers itself.
//
#include "backend.h"
#include "glApi.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <chrono>
#include <stdexcept>
#include <vector>

namespace far_polar {
namespace viewer {

namespace {

struct OsmesaLib {
    void* handle = nullptr;
    decltype(&OSMesaCreateContextAttribs) createContextAttribs = nullptr;
    decltype(&OSMesaMakeCurrent) makeCurrent = nullptr;
    decltype(&OSMesaDestroyContext) destroyContext = nullptr;
    decltype(&OSMesaGetProcAddress) getProcAddress = nullptr;

    void Open() {
        for (char const* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}) {
            handle = dlopen(name, RTLD_NOW | RTLD_LOCAL);
            if (handle)
                break;
        }
        if (!handle)
            throw std::runtime_error("cannot load libOSMesa (install libosmesa6)");
        createContextAttribs = reinterpret_cast<decltype(createContextAttribs)>(
            dlsym(handle, "OSMesaCreateContextAttribs"));
        makeCurrent = reinterpret_cast<decltype(makeCurrent)>(dlsym(handle, "OSMesaMakeCurrent"));
        destroyContext =
            reinterpret_cast<decltype(destroyContext)>(dlsym(handle, "OSMesaDestroyContext"));
        getProcAddress =
            reinterpret_cast<decltype(getProcAddress)>(dlsym(handle, "OSMesaGetProcAddress"));
        if (!createContextAttribs || !makeCurrent || !destroyContext || !getProcAddress)
            throw std::runtime_error("libOSMesa lacks OSMesaCreateContextAttribs");
    }
};

OsmesaLib g_lib;  // opened once per process; OSMesa stays loaded until exit

void* osmesaGetProc(char const* name) {
    return reinterpret_cast<void*>(g_lib.getProcAddress(name));
}

class OsmesaBackend : public Backend {
public:
    OsmesaBackend(int width, int height) : _width(width), _height(height) {
        if (!g_lib.handle)
            g_lib.Open();
        _pixels.resize(size_t(width) * height * 4);
        // Ask for the newest core profile first: Mesa returns >= the version asked.
        for (int major : {4, 3}) {
            int attribs[] = {OSMESA_FORMAT,
                             OSMESA_RGBA,
                             OSMESA_DEPTH_BITS,
                             24,
                             OSMESA_PROFILE,
                             OSMESA_CORE_PROFILE,
                             OSMESA_CONTEXT_MAJOR_VERSION,
                             major,
                             OSMESA_CONTEXT_MINOR_VERSION,
                             major == 4 ? 5 : 3,
                             0};
            _ctx = g_lib.createContextAttribs(attribs, nullptr);
            if (_ctx)
                break;
        }
        if (!_ctx)
            throw std::runtime_error("OSMesa cannot create a GL 3.3+ core context");
        if (!g_lib.makeCurrent(_ctx, _pixels.data(), GL_UNSIGNED_BYTE, width, height))
            throw std::runtime_error("OSMesaMakeCurrent failed");
        LoadGl(&osmesaGetProc);
        _start = std::chrono::steady_clock::now();
    }
    ~OsmesaBackend() override {
        if (_ctx)
            g_lib.destroyContext(_ctx);
    }
    int GetWidth() const override { return _width; }
    int GetHeight() const override { return _height; }
    bool SupportsOsdGL() const override { return false; }
    bool PollEvents(InputSink*) override { return true; }
    void Present() override { gl.Finish(); }
    double GetTime() const override {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - _start).count();
    }
    std::string Describe() const override {
        return std::string("OSMesa, ") + reinterpret_cast<char const*>(gl.GetString(GL_VERSION));
    }

private:
    int _width, _height;
    std::vector<unsigned char> _pixels;
    OSMesaContext _ctx = nullptr;
    std::chrono::steady_clock::time_point _start;
};

}  // namespace

std::unique_ptr<Backend> CreateOsmesaBackend(int width, int height) {
    return std::make_unique<OsmesaBackend>(width, height);
}

}  // namespace viewer
}  // namespace far_polar
