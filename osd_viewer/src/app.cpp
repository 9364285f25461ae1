//
// far_polar osd_viewer -- the frame loop, windowed or offscreen, over the same
// Scene (far_polar + Osd evaluation), MeshBuffers (uploads) and Renderer.
//
#include "app.h"
#include "backend.h"
#include "camera.h"
#include "meshBuffers.h"
#include "pngImage.h"
#include "renderer.h"
#include "scene.h"
#include "ui.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace far_polar {
namespace viewer {

namespace {

// Frames the mesh in one viewport (half the width in split mode), keeping the
// angles, then applies the --zoom factor.
void frameCamera(ViewerState& s, Scene const& scene, int width, int height, float zoom) {
    int n = s.scheme == SchemeMode::Split ? 2 : 1;
    FrameBounds(&s.camera, scene.GetBounds(), float(width) / float(n * height));
    int const numPoles = (int)scene.GetPoles().size();
    if (s.focusPole >= numPoles)
        s.focusPole = -1;
    if (s.focusPole >= 0) {
        // Look down the pole's normal, tilted by 25 degrees, at its 2-link disk.
        Scene::PoleView const& p = scene.GetPoles()[s.focusPole];
        Vec3f nrm = ToViewWorld(s.camera, p.normal);
        s.camera.target = ToViewWorld(s.camera, p.position);
        s.camera.pitch = std::clamp(std::asin(std::clamp(nrm[1], -1.0f, 1.0f)) * 57.29578f - 25.0f,
                                    -89.0f, 89.0f);
        s.camera.yaw = std::atan2(nrm[0], nrm[2]) * 57.29578f;
        s.camera.distance = 1.5f * p.radius / std::sin(s.camera.fovY * 0.5f / 57.29578f);
    }
    s.camera.distance *= zoom;
    s.frameRequested = false;
}

// One frame: the one place that applies the state (rebuild, evaluate, upload), then draws.
void drawFrame(ViewerState& s, Scene& scene, MeshBuffers& buffers, Renderer& renderer,
               HudTimings timings, int width, int height, float uiScale, float zoom) {
    scene.Update(s);
    if (s.frameRequested)
        frameCamera(s, scene, width, height, zoom);
    buffers.Update(scene, s);
    timings.cpuEvalMs = scene.GetEvalMs();
    timings.buildMs = scene.GetBuildMs();
    timings.gpuEvalMs = buffers.GetGpuEvalMs();
    renderer.Draw(s, scene, buffers, timings, width, height, uiScale);
}

}  // namespace

void RunOffscreen(AppOptions o) {
    ViewerState& s = o.state;
    Scene scene;
    scene.Update(s);  // read and refine first: bad input fails before any GL or file work
    int const ss = o.supersample;
    auto backend = CreateOsmesaBackend(o.width * ss, o.height * ss);
    {
        Renderer renderer;
        MeshBuffers buffers(backend->SupportsOsdGL());
        int const frames = o.frames > 0 ? o.frames : 1;
        for (int f = 0; f < frames; ++f) {
            s.frame = f;
            drawFrame(s, scene, buffers, renderer, HudTimings{}, o.width * ss, o.height * ss,
                      float(ss), o.zoom);
            backend->Present();
        }
        Image image = Downsample(ReadFramebuffer(o.width * ss, o.height * ss), ss);
        WritePng(o.offscreen, image);
    }
}

void RunWindow(AppOptions o) {
    ViewerState& s = o.state;
    Scene scene;
    scene.Update(s);  // a refused first mesh ends the viewer (exit 2), as offscreen
    s.interactive = true;
    auto backend = CreateGlfwBackend(o.width, o.height, "osd_viewer - far_polar C2PS");
    Ui ui(&s);
    Renderer renderer;
    MeshBuffers buffers(backend->SupportsOsdGL());
    HudTimings timings;
    double previous = backend->GetTime();
    int screenshots = 0;
    while (!s.quit && backend->PollEvents(&ui)) {
        int w = backend->GetWidth(), h = backend->GetHeight();
        ui.SetWindow(backend->GetWindowWidth(), backend->GetWindowHeight());
        if (w <= 0 || h <= 0)
            continue;  // minimised
        float uiScale = float(w) / float(std::max(backend->GetWindowWidth(), 1));
        std::string const pending = scene.PendingBuild(s);
        if (!pending.empty() && buffers.GetNumSurfaces() == scene.GetNumSurfaces()) {
            // A big rebuild blocks for seconds: show the last frame saying so
            // first (the terminal gets the per-scheme lines of Scene).
            HudTimings t = timings;
            t.status = pending;
            renderer.Draw(s, scene, buffers, t, w, h, uiScale);
            backend->Present();
        }
        drawFrame(s, scene, buffers, renderer, timings, w, h, uiScale, o.zoom);
        bool last = o.frames > 0 && s.frame + 1 >= o.frames;
        if (last && !o.screenshot.empty())
            WritePng(o.screenshot, ReadFramebuffer(w, h));
        if (s.screenshotRequested) {
            s.screenshotRequested = false;
            char name[64];
            std::snprintf(name, sizeof name, "osd_viewer_%03d.png", screenshots++);
            WritePng(name, ReadFramebuffer(w, h));
            std::fprintf(stderr, "osd_viewer: wrote %s\n", name);
        }
        backend->Present();
        double now = backend->GetTime();
        timings.fps = 0.9 * timings.fps + 0.1 / std::max(now - previous, 1e-6);
        previous = now;
        ++s.frame;
        if (o.frames > 0 && s.frame >= o.frames)
            break;
    }
}

}  // namespace viewer
}  // namespace far_polar
