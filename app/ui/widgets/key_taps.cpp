#include "widgets/key_taps.h"

#include <algorithm>

namespace haulpath::ui {

bool KeyTaps::pass(const Event& event, bool down) {
    const auto held = [&](int key) {
        return std::any_of(held_.begin(), held_.end(), [&](const Event& e) { return e.key == key; });
    };
    if (down) {
        // Down again before its held release went out: the frame will see it
        // down either way, and the release stays held after it.
        if (!held(event.key)) down_this_frame_.push_back(event.key);
        return !held(event.key);
    }
    const bool new_this_frame =
        std::find(down_this_frame_.begin(), down_this_frame_.end(), event.key) != down_this_frame_.end();
    if (!new_this_frame && !held(event.key)) return true;
    if (!held(event.key)) held_.push_back(event);
    return false;
}

std::vector<KeyTaps::Event> KeyTaps::takeHeld() {
    down_this_frame_.clear();
    std::vector<Event> out;
    out.swap(held_);
    return out;
}

}  // namespace haulpath::ui
