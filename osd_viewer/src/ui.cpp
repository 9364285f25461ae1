//
// far_polar osd_viewer -- keys and mouse turned into state edits.
//
// Letters arrive through OnChar (layout-aware, case-sensitive); keys without a
// character (Esc, F1..F8, arrows) through OnKey. See KeyHelp() in hud.cpp.
//
#include "ui.h"
#include "camera.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cmath>

namespace far_polar {
namespace viewer {

void Ui::setLevel(int level) {
    if (level < kMinLevel || level > kMaxLevel || level == _state->level)
        return;
    _state->level = level;
    _state->levelDirty = true;
}

void Ui::OnKey(int key, int /*mods*/) {
    ViewerState& s = *_state;
    if (key == GLFW_KEY_ESCAPE)
        s.quit = true;
    if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F8)
        s.display = DisplayMode(key - GLFW_KEY_F1);
    if (key == GLFW_KEY_RIGHT)
        OnChar('n');
    if (key == GLFW_KEY_LEFT)
        OnChar('p');
    if (key == GLFW_KEY_UP)
        OnChar('+');
    if (key == GLFW_KEY_DOWN)
        OnChar('-');
}

void Ui::OnChar(unsigned c) {
    ViewerState& s = *_state;
    int const numMeshes = (int)s.meshPaths.size();
    switch (c) {
        case 'q':
            s.quit = true;
            break;
        case 'n':
        case 'p':
            if (numMeshes > 1) {
                s.meshIndex = (s.meshIndex + (c == 'n' ? 1 : numMeshes - 1)) % numMeshes;
                s.meshDirty = true;
                s.frameRequested = true;
            }
            break;
        case 's':
            s.scheme = SchemeMode((int(s.scheme) + 2) % 3);  // split -> c2ps -> catmark
            s.levelDirty = true;
            s.frameRequested = true;
            break;
        case '+':
        case '=':
            setLevel(s.level + 1);
            break;
        case '-':
        case '_':
            setLevel(s.level - 1);
            break;
        case 'd':
            s.display = DisplayMode((int(s.display) + 1) % kNumDisplayModes);
            break;
        case 'D':
            s.display = DisplayMode((int(s.display) + kNumDisplayModes - 1) % kNumDisplayModes);
            break;
        case 'l':
            s.display = DisplayMode::Limit;
            break;
        case 't':
            s.display = DisplayMode::Texture;
            break;
        case 'T':  // the texture display on the refined mesh <-> the limit surface
            s.display = DisplayMode::Texture;
            s.textureOnLimit = !s.textureOnLimit;
            break;
        case 'v':  // the file's (or none) -> none -> ... -> all -> the file's
            s.fvarInterpolation = (s.fvarInterpolation + 2) % (kNumFVarModes + 1) - 1;
            s.levelDirty = true;
            break;
        case 'g':
            s.limitDraw = s.limitDraw == LimitDraw::Cpu ? LimitDraw::Glsl : LimitDraw::Cpu;
            break;
        case 'k':
            s.limitColor = LimitColor((int(s.limitColor) + 1) % 3);  // gauss -> mean -> shaded
            break;
        case 'c':
            s.showCageOverlay = !s.showCageOverlay;
            break;
        case 'r':  // --prepare-poles on the C2PS side
            s.preparePoles = !s.preparePoles;
            s.levelDirty = true;
            break;
        case 'a':
            s.animate = !s.animate;
            break;
        case 'e':
            s.evaluator =
                s.evaluator == EvaluatorKind::Cpu ? EvaluatorKind::GLCompute : EvaluatorKind::Cpu;
            break;
        case 'f':
            s.frameRequested = true;
            break;
        case 'o':  // next pole, then the whole mesh again
            s.focusPole = s.focusPole + 1;
            s.frameRequested = true;
            break;
        case 'u':
            s.camera.upAxis = s.camera.upAxis == 1 ? 2 : 1;
            s.frameRequested = true;
            break;
        case 'x':
            s.screenshotRequested = true;
            break;
        case 'h':
            s.showHud = !s.showHud;
            break;
        case '?':
            s.showHelp = !s.showHelp;
            break;
        default:
            if (c >= '0' && c <= '0' + kMaxLevel)
                setLevel(int(c - '0'));
    }
}

void Ui::OnMouseButton(int button, bool pressed, int mods, double x, double y) {
    _x = x, _y = y;
    if (!pressed) {
        _drag = Drag::None;
        return;
    }
    if (button == GLFW_MOUSE_BUTTON_LEFT)
        _drag = (mods & GLFW_MOD_SHIFT) ? Drag::Pan : Drag::Orbit;
    else if (button == GLFW_MOUSE_BUTTON_MIDDLE)
        _drag = Drag::Pan;
    else if (button == GLFW_MOUSE_BUTTON_RIGHT)
        _drag = Drag::Zoom;
}

void Ui::OnMouseMove(double x, double y) {
    float dx = float(x - _x), dy = float(y - _y);
    _x = x, _y = y;
    Camera* cam = &_state->camera;
    if (_drag == Drag::Orbit)
        Orbit(cam, dx, dy);
    if (_drag == Drag::Pan)
        Pan(cam, dx, dy, float(_height));
    if (_drag == Drag::Zoom)
        Zoom(cam, std::exp(0.005f * dy));
}

void Ui::OnScroll(double dy) {
    Zoom(&_state->camera, std::exp(-0.1f * float(dy)));
}

}  // namespace viewer
}  // namespace far_polar
