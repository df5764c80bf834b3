#pragma once
// What the file actions have to say and are waiting on: an error to show, the
// load's warnings, an action held back by the "unsaved changes" prompt, and
// when the last recovery copy was written.
#include <string>
#include <vector>

namespace haulpath::ui {

enum class PendingAction { None, New, Open, Quit };

struct FileState {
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
