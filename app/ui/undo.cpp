#include "undo.h"

#include <utility>

#include "haulpath/project_file.h"

namespace haulpath::ui {

void UndoStack::reset(const Scene& scene) {
    undo_.clear();
    redo_.clear();
    frame_start_ = scene;
    current_text_ = serialize_project(scene);
    gesture_open_ = false;
    active_item_ = 0;
}

const std::string& UndoStack::endFrame(const Scene& scene, unsigned active_item) {
    std::string text = serialize_project(scene);
    const auto push = [this](const Scene& before) {
        undo_.push_back(before);
        if (undo_.size() > kMaxUndoSteps) undo_.erase(undo_.begin());
        redo_.clear();
    };

    if (active_item != active_item_) {
        // The previous gesture (if any) ends: one step if it changed anything.
        if (gesture_open_ && gesture_text_ != text) push(gesture_start_);
        gesture_open_ = false;
        if (active_item != 0) {
            // The edit of the activation frame itself belongs to the new gesture.
            gesture_start_ = frame_start_;
            gesture_text_ = current_text_;
            gesture_open_ = true;
        }
        active_item_ = active_item;
    } else if (active_item == 0 && text != current_text_) {
        // An edit with nothing held: a menu item, a key, a click's release.
        push(frame_start_);
    }
    current_text_ = std::move(text);
    frame_start_ = scene;
    return current_text_;
}

void UndoStack::restore(Scene& scene, std::vector<Scene>& from, std::vector<Scene>& to) {
    if (from.empty()) return;
    to.push_back(scene);
    scene = std::move(from.back());
    from.pop_back();
    frame_start_ = scene;
    current_text_ = serialize_project(scene);
    gesture_open_ = false;
}

void UndoStack::undo(Scene& scene) { restore(scene, undo_, redo_); }
void UndoStack::redo(Scene& scene) { restore(scene, redo_, undo_); }

}  // namespace haulpath::ui
