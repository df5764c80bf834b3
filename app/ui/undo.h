#pragma once
// Undo and redo of whole scenes, one step per gesture.
//
// Rather than every widget reporting its edits, the stack compares the scene at
// the end of each frame with the scene at its start (by their project-file
// text, so a field added to the core is covered without touching this file).
// While an item is active (a handle held, a number being typed) the change is
// deferred, and the scene as it was when the item was activated is pushed once
// the item is released: a whole drag, or a whole typed value, is one step.
#include <string>
#include <vector>

#include "haulpath/scene.h"

namespace haulpath::ui {

class UndoStack {
public:
    // Takes `scene` as the base state without recording a step (after a load).
    void reset(const Scene& scene);

    // Call after each frame's edits; `active_item` is ImGui's active id (0 when
    // nothing is held). Returns the scene's project-file text.
    const std::string& endFrame(const Scene& scene, unsigned active_item);

    bool canUndo() const { return !undo_.empty(); }
    bool canRedo() const { return !redo_.empty(); }
    // Replace `scene` with the previous (next) state.
    void undo(Scene& scene);
    void redo(Scene& scene);

    std::size_t undoCount() const { return undo_.size(); }
    // The text of the current scene as of the last endFrame or reset.
    const std::string& currentText() const { return current_text_; }

private:
    void restore(Scene& scene, std::vector<Scene>& from, std::vector<Scene>& to);

    std::vector<Scene> undo_;
    std::vector<Scene> redo_;
    Scene frame_start_;             // the scene at the end of the last frame
    Scene gesture_start_;           // the scene when the active item was activated
    bool gesture_open_ = false;
    unsigned active_item_ = 0;
    std::string current_text_;      // text of frame_start_
    std::string gesture_text_;      // text of gesture_start_
};

// Each step keeps a whole scene; this bounds the memory a long session takes.
constexpr std::size_t kMaxUndoSteps = 500;

}  // namespace haulpath::ui
