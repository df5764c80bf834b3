#include "files/recovery.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "haulpath/io/atomic_file.h"
#include "haulpath/io/project_file.h"

namespace haulpath::ui {

namespace {

constexpr const char* kPopupName = "Recover unsaved work?###recovery";

std::string copyPath(const AppState& state) { return state.config_dir + "/recovery.json"; }
std::string sourcePath(const AppState& state) { return state.config_dir + "/recovery-source.txt"; }

// "" stays "" (untitled); a path the working folder cannot complete stays as given.
std::string absoluteProjectPath(const std::string& path) {
    if (path.empty()) return "";
    std::error_code error;
    const std::filesystem::path absolute = std::filesystem::absolute(path, error);
    return error ? path : absolute.lexically_normal().string();
}

}  // namespace

void updateRecovery(AppState& state, double now_s) {
    if (state.config_dir.empty()) return;
    if (!state.doc.dirty()) {
        state.files.last_recovery_s = now_s;
        return;
    }
    if (now_s - state.files.last_recovery_s < kRecoveryIntervalS) return;
    state.files.last_recovery_s = now_s;
    try {
        // The copy and the project it belongs to, both or neither; the project
        // as an absolute path, so a later session started elsewhere finds it.
        write_files_atomically({{copyPath(state), serialize_project(state.doc.scene())},
                                {sourcePath(state), absoluteProjectPath(state.doc.path) + "\n"}},
                               "write");
    } catch (const std::exception& error) {
        state.ui.status = std::string("Recovery copy not written: ") + error.what();
    }
}

double secondsUntilRecovery(const AppState& state, double now_s) {
    if (state.config_dir.empty() || !state.doc.dirty()) return INFINITY;
    return std::max(0.0, state.files.last_recovery_s + kRecoveryIntervalS - now_s);
}

void clearRecovery(const AppState& state) {
    if (state.config_dir.empty()) return;
    std::error_code ignored;
    std::filesystem::remove(copyPath(state), ignored);
    std::filesystem::remove(sourcePath(state), ignored);
}

bool recoveryAvailable(const AppState& state) {
    if (state.config_dir.empty()) return false;
    std::error_code ignored;
    return std::filesystem::exists(copyPath(state), ignored);
}

bool recoverProject(AppState& state) {
    std::string source;
    std::getline(std::ifstream(sourcePath(state)), source);
    // The image path in the copy is relative to the original project's folder.
    const std::string base_dir = source.empty() ? "" : std::filesystem::path(source).parent_path().string();
    try {
        std::ifstream in(copyPath(state));
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        LoadedProject loaded = parse_project(text, "recovered project", base_dir);
        state.doc.reset(std::move(loaded.scene));
    } catch (const std::exception& error) {
        state.files.error = error.what();
        return false;
    }
    state.doc.path = source;
    state.doc.markUnsaved();  // unsaved until the user saves it
    state.ui.view_fitted = false;
    state.ui.selection = Selection{};
    state.ui.status = "Recovered unsaved work" + (source.empty() ? std::string() : " of " + source);
    return true;
}

void drawRecoveryOffer(AppState& state) {
    if (!state.ui.recovery_offered) return;
    if (!ImGui::IsPopupOpen(kPopupName)) ImGui::OpenPopup(kPopupName);
    const ImVec2 centre(0.5f * ImGui::GetIO().DisplaySize.x, 0.5f * ImGui::GetIO().DisplaySize.y);
    ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(kPopupName, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::TextUnformatted("Haulpath did not close cleanly last time.");
    ImGui::TextUnformatted("A copy of the unsaved project was kept. Open it?");
    if (ImGui::Button("Recover", ImVec2(120, 0))) {
        recoverProject(state);
        clearRecovery(state);
        state.ui.recovery_offered = false;
        ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard", ImVec2(120, 0))) {
        clearRecovery(state);
        state.ui.recovery_offered = false;
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

}  // namespace haulpath::ui
