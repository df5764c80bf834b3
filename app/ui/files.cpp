#include "files.h"

#include <imgui.h>

#include <filesystem>

#include "haulpath/project_file.h"
#include "haulpath/solve.h"
#include "calibration_tools.h"
#include "exports.h"
#include "keys.h"
#include "recovery.h"

namespace haulpath::ui {

namespace {

namespace fs = std::filesystem;

constexpr const char* kPromptName = "Unsaved changes###unsaved";
constexpr const char* kErrorName = "Haulpath###file_error";

void adoptScene(AppState& state, Scene scene, const std::string& path) {
    state.scene = std::move(scene);
    state.solution = solve(state.scene);
    state.doc.path = path;
    state.undo.reset(state.scene);
    state.doc.saved_text = state.undo.currentText();
    state.doc.dirty = false;
    state.ui.selection = Selection{};
    state.ui.selected_route = state.solution.routes.empty()
                                  ? RouteKey{}
                                  : RouteKey{state.solution.routes[0].pair, state.solution.routes[0].dump};
    state.ui.view_fitted = false;
    releaseSiteImage(state.site_image, state.textures);
}

void runAction(AppState& state, PendingAction action, const std::string& path) {
    switch (action) {
        case PendingAction::New: newProject(state); break;
        case PendingAction::Open:
            if (path.empty()) {
                openFileBrowser(state.ui.browser, BrowsePurpose::OpenProject, projectDirectory(state));
            } else {
                openProject(state, path);
            }
            break;
        case PendingAction::Quit:
            clearRecovery(state);
            state.quit_confirmed = true;
            break;
        case PendingAction::None: break;
    }
}

bool isImage(const fs::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}

// The image path as the project stores it: relative to the project when it can be.
std::string imagePathForProject(const AppState& state, const std::string& image_path) {
    const std::string dir = projectDirectory(state);
    if (dir.empty()) return fs::absolute(image_path).lexically_normal().string();
    return fs::absolute(image_path).lexically_normal().lexically_relative(fs::absolute(dir).lexically_normal()).string();
}

}  // namespace

std::string projectDirectory(const AppState& state) {
    if (state.doc.path.empty()) return "";
    const std::string dir = fs::path(state.doc.path).parent_path().string();
    return dir.empty() ? "." : dir;
}

bool openProject(AppState& state, const std::string& path) {
    try {
        LoadedProject loaded = load_project(path);
        adoptScene(state, std::move(loaded.scene), path);
        state.doc.warnings = std::move(loaded.warnings);
        addRecentFile(state.settings, path);
        saveSettings(state.settings, state.config_dir);
        state.ui.status = "Opened " + path;
        return true;
    } catch (const ProjectError& error) {
        state.doc.error = error.what();
    } catch (const std::exception& error) {
        state.doc.error = path + ": " + error.what();
    }
    return false;
}

bool saveProjectTo(AppState& state, const std::string& path) {
    try {
        save_project(state.scene, path);
    } catch (const std::exception& error) {
        state.doc.error = error.what();
        return false;
    }
    const std::string old_dir = projectDirectory(state);
    state.doc.path = path;
    // A relative image path follows the project to its new folder.
    if (!state.scene.site.image.empty() && projectDirectory(state) != old_dir) {
        const std::string image = resolveImagePath(state.scene.site.image, old_dir);
        state.scene.site.image = imagePathForProject(state, image);
        save_project(state.scene, path);
    }
    state.undo.reset(state.scene);
    state.doc.saved_text = state.undo.currentText();
    state.doc.dirty = false;
    addRecentFile(state.settings, path);
    saveSettings(state.settings, state.config_dir);
    clearRecovery(state);
    state.ui.status = "Saved " + path;
    return true;
}

void saveOrAsk(AppState& state) {
    if (state.doc.path.empty()) {
        openFileBrowser(state.ui.browser, BrowsePurpose::SaveProject, "", "site.json");
    } else {
        saveProjectTo(state, state.doc.path);
    }
}

void newProject(AppState& state) {
    adoptScene(state, Scene{}, "");
    state.doc.warnings.clear();
    state.ui.status = "New project: add pairs and dumps from the toolbar";
}

void requestAction(AppState& state, PendingAction action, const std::string& path) {
    if (!state.doc.dirty) {
        runAction(state, action, path);
        return;
    }
    state.doc.pending = action;
    state.doc.pending_path = path;
    state.doc.prompt_open = true;
}

std::string windowTitle(const AppState& state) {
    const std::string name = state.doc.path.empty() ? "Untitled" : fs::path(state.doc.path).filename().string();
    return (state.doc.dirty ? "\xe2\x80\xa2 " : "") + name + (state.doc.dirty ? " (unsaved)" : "") + " \xe2\x80\x94 Haulpath";
}

void drawFileMenu(AppState& state) {
    if (!ImGui::BeginMenu("File")) return;
    if (ImGui::MenuItem("New", "Ctrl+N")) requestAction(state, PendingAction::New);
    if (ImGui::MenuItem("Open...", "Ctrl+O")) requestAction(state, PendingAction::Open);
    if (ImGui::BeginMenu("Open recent", !state.settings.recent_files.empty())) {
        for (const auto& file : state.settings.recent_files) {
            if (ImGui::MenuItem(file.c_str())) requestAction(state, PendingAction::Open, file);
        }
        ImGui::EndMenu();
    }
    if (!state.demo_project_path.empty() && ImGui::MenuItem("Open the demo site")) {
        requestAction(state, PendingAction::Open, state.demo_project_path);
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Save", "Ctrl+S")) saveOrAsk(state);
    if (ImGui::MenuItem("Save as...", "Ctrl+Shift+S")) {
        openFileBrowser(state.ui.browser, BrowsePurpose::SaveProject, projectDirectory(state),
                        state.doc.path.empty() ? "site.json" : fs::path(state.doc.path).filename().string());
    }
    drawExportMenu(state);
    ImGui::Separator();
    if (ImGui::MenuItem("Locate site image...")) {
        openFileBrowser(state.ui.browser, BrowsePurpose::LocateImage, projectDirectory(state));
    }
    if (!state.scene.site.image.empty() && ImGui::MenuItem("Remove site image")) state.scene.site.image.clear();
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) requestAction(state, PendingAction::Quit);
    ImGui::EndMenu();
}

void handleFileShortcuts(AppState& state) {
    const ImGuiIO& io = ImGui::GetIO();
    if (!io.KeyCtrl || state.ui.browser.open || state.doc.prompt_open) return;
    if (ImGui::IsKeyPressed(keys::kN, false)) requestAction(state, PendingAction::New);
    if (ImGui::IsKeyPressed(keys::kO, false)) requestAction(state, PendingAction::Open);
    if (ImGui::IsKeyPressed(keys::kS, false)) {
        if (io.KeyShift) {
            openFileBrowser(state.ui.browser, BrowsePurpose::SaveProject, projectDirectory(state), "site.json");
        } else {
            saveOrAsk(state);
        }
    }
    if (ImGui::IsKeyPressed('Q', false)) requestAction(state, PendingAction::Quit);
}

void handleDroppedFiles(AppState& state) {
    std::vector<std::string> dropped;
    dropped.swap(state.dropped_paths);
    for (const auto& path : dropped) {
        if (isImage(path)) {
            setSiteImage(state, imagePathForProject(state, path), path);
        } else {
            requestAction(state, PendingAction::Open, path);
            return;
        }
    }
}

void drawFileDialogs(AppState& state) {
    Document& doc = state.doc;
    if (doc.prompt_open && !ImGui::IsPopupOpen(kPromptName)) ImGui::OpenPopup(kPromptName);
    const ImVec2 centre(0.5f * ImGui::GetIO().DisplaySize.x, 0.5f * ImGui::GetIO().DisplaySize.y);
    ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal(kPromptName, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::Text("%s has unsaved changes.", doc.path.empty() ? "This project" : doc.path.c_str());
        ImGui::Text("Save them first?");
        ImGui::Spacing();
        const PendingAction action = doc.pending;
        const std::string path = doc.pending_path;
        const auto close = [&] {
            doc.prompt_open = false;
            doc.pending = PendingAction::None;
            ImGui::CloseCurrentPopup();
        };
        if (ImGui::Button("Save", ImVec2(110, 0))) {
            close();
            if (!doc.path.empty() && saveProjectTo(state, doc.path)) runAction(state, action, path);
            if (doc.path.empty()) {
                doc.after_save = action;
                doc.after_save_path = path;
                openFileBrowser(state.ui.browser, BrowsePurpose::SaveProject, "", "site.json");
            }
        }
        ImGui::SameLine();
        if (ImGui::Button("Discard", ImVec2(110, 0))) {
            close();
            doc.dirty = false;
            runAction(state, action, path);
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel", ImVec2(110, 0))) {
            close();
        }
        ImGui::EndPopup();
    }

    if (!doc.error.empty() && !ImGui::IsPopupOpen(kErrorName)) ImGui::OpenPopup(kErrorName);
    ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal(kErrorName, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::TextColored(ImVec4(1.0f, 0.5f, 0.45f, 1.0f), "That did not work; the project in the window is unchanged.");
        ImGui::PushTextWrapPos(ImGui::GetFontSize() * 40.0f);
        ImGui::TextUnformatted(doc.error.c_str());
        ImGui::PopTextWrapPos();
        if (ImGui::Button("OK", ImVec2(110, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter))) {
            doc.error.clear();
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }

    std::string chosen;
    const BrowsePurpose purpose = state.ui.browser.purpose;
    const bool browsing = state.ui.browser.open;
    if (drawFileBrowser(state.ui.browser, state.ui, chosen)) {
        switch (purpose) {
            case BrowsePurpose::OpenProject: openProject(state, chosen); break;
            case BrowsePurpose::SaveProject:
                if (saveProjectTo(state, chosen) && doc.after_save != PendingAction::None) {
                    runAction(state, doc.after_save, doc.after_save_path);
                }
                doc.after_save = PendingAction::None;
                break;
            case BrowsePurpose::LocateImage: setSiteImage(state, imagePathForProject(state, chosen), chosen); break;
            default:
                if (isExport(purpose)) exportTo(state, purpose, chosen);
                break;
        }
    } else if (browsing && !state.ui.browser.open) {
        doc.after_save = PendingAction::None;  // cancelled: the action goes with the save
    }
}

}  // namespace haulpath::ui
