#include "widgets/key_taps.h"

#include <algorithm>

#include "widgets/keys.h"

namespace haulpath::ui {

bool KeyTaps::fitsThisFrame(const Event& event) const {
    const bool went_down =
        std::find(down_this_frame_.begin(), down_this_frame_.end(), event.key) != down_this_frame_.end();
    // The frame must see a key that went down during it, down.
    if (went_down) return false;
    // After a key press, the modifiers stay as they were for it, and the next
    // press takes the next frame with its own.
    if (key_pressed_this_frame_ && (keys::isModifier(event.key) || event.down)) return false;
    return true;
}

void KeyTaps::take(const Event& event) {
    if (!event.down) return;
    down_this_frame_.push_back(event.key);
    if (!keys::isModifier(event.key)) key_pressed_this_frame_ = true;
}

bool KeyTaps::pass(const Event& event) {
    // Behind one that waits, every event waits, so that the order holds.
    if (!waiting_.empty() || !fitsThisFrame(event)) {
        waiting_.push_back(event);
        return false;
    }
    take(event);
    return true;
}

std::vector<KeyTaps::Event> KeyTaps::takeDue() {
    down_this_frame_.clear();
    key_pressed_this_frame_ = false;
    std::vector<Event> due;
    while (!waiting_.empty() && fitsThisFrame(waiting_.front())) {
        take(waiting_.front());
        due.push_back(waiting_.front());
        waiting_.pop_front();
    }
    return due;
}

}  // namespace haulpath::ui
