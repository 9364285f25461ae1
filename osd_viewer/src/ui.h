//
// far_polar osd_viewer -- keys and mouse turned into state edits (nothing else).
//
#ifndef FAR_POLAR_VIEWER_UI_H
#define FAR_POLAR_VIEWER_UI_H

#include "backend.h"
#include "state.h"

namespace far_polar {
namespace viewer {

class Ui : public InputSink {
public:
    explicit Ui(ViewerState* state) : _state(state) {}
    /// The window height in screen units (for pan speed) and the split count.
    void SetWindow(int width, int height) { _width = width, _height = height; }

    void OnKey(int key, int mods) override;
    void OnChar(unsigned codepoint) override;
    void OnMouseButton(int button, bool pressed, int mods, double x, double y) override;
    void OnMouseMove(double x, double y) override;
    void OnScroll(double dy) override;

private:
    void setLevel(int level);
    ViewerState* _state;
    int _width = 1, _height = 1;
    enum class Drag { None, Orbit, Pan, Zoom } _drag = Drag::None;
    double _x = 0, _y = 0;
};

}  // namespace viewer
}  // namespace far_polar

#endif  // FAR_POLAR_VIEWER_UI_H
