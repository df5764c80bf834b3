#pragma once
// Key taps shorter than a frame. ImGui 1.86 reads keys as held or not at each
// frame, so a key pressed and released between two frames (a quick Ctrl+Z)
// is never seen. A shell passes its key events through KeyTaps: a release of
// a key that went down since the last frame is held back until that frame has
// seen it down.
#include <vector>

namespace haulpath::ui {

class KeyTaps {
public:
    struct Event {
        int key = 0;
        int scancode = 0;
        int mods = 0;
    };

    // A key going down or up. True: hand it to ImGui now; false: it is a
    // release held for the next frame (see takeHeld).
    bool pass(const Event& event, bool down);

    // Call once a frame has been drawn: the releases held back, to hand to
    // ImGui now, in the order they came.
    std::vector<Event> takeHeld();

private:
    std::vector<int> down_this_frame_;
    std::vector<Event> held_;
};

}  // namespace haulpath::ui
