#pragma once
// The project file behind the scene: its path, whether the scene differs from
// it, and the file actions waiting on an "unsaved changes" answer.
#include <string>
#include <vector>

namespace haulpath::ui {

enum class PendingAction { None, New, Open, Quit };

struct Document {
    std::string path;            // empty: untitled
    std::string saved_text;      // project-file text of the scene as last loaded or saved
    bool dirty = false;
    std::string error;           // shown in a dialog until dismissed
    std::vector<std::string> warnings;
    PendingAction pending = PendingAction::None;
    std::string pending_path;    // for PendingAction::Open
    bool prompt_open = false;    // the unsaved-changes dialog is showing
    // "Save" in the prompt of an untitled project asks for a file first; the
    // action waits here until that save succeeds.
    PendingAction after_save = PendingAction::None;
    std::string after_save_path;
    double last_recovery_s = 0.0;  // ImGui time of the last recovery copy
};

}  // namespace haulpath::ui
