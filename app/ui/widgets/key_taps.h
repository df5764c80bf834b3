#pragma once
// Key events sorted into frames. ImGui 1.86 reads keys as held or not at each
// frame, so what happens between two frames is seen as one state: a key
// pressed and released there (a quick Ctrl+Z) is never seen, a key pressed
// twice is seen once, and a modifier released just after a key (Ctrl let go
// right after Z) makes the frame see the key without it. A shell passes its
// key events through KeyTaps, which hands ImGui at most one key press a
// frame, with the modifiers held when it came, and keeps the rest, in order,
// for the frames after.
#include <cstddef>
#include <deque>
#include <vector>

namespace haulpath::ui {

class KeyTaps {
public:
    struct Event {
        int key = 0;
        int scancode = 0;
        int mods = 0;
        bool down = false;
    };

    // A key going down or up. True: hand it to ImGui now; false: it waits
    // for a later frame (see takeDue).
    bool pass(const Event& event);

    // Call once a frame has been drawn: the events due before the next frame,
    // to hand to ImGui now, in the order they came.
    std::vector<Event> takeDue();

    // Events still wait: the shell draws another frame rather than sleep.
    bool waiting() const { return !waiting_.empty(); }

private:
    bool fitsThisFrame(const Event& event) const;
    void take(const Event& event);

    std::vector<int> down_this_frame_;
    bool key_pressed_this_frame_ = false;  // a key other than a modifier
    std::deque<Event> waiting_;
};

}  // namespace haulpath::ui
