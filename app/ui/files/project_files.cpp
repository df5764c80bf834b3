#include "files/project_files.h"

#include <imgui.h>

#include <filesystem>

#include "haulpath/io/image_path.h"
#include "haulpath/io/project_file.h"
#include "canvas/tools/calibration_tools.h"
#include "files/project_inputs.h"
#include "files/recovery.h"

namespace haulpath::ui {

namespace {

namespace fs = std::filesystem;

void adoptScene(AppState& state, Scene scene, const std::string& path) {
    state.doc.reset(std::move(scene));
    state.doc.path = path;
    state.ui.selection = Selection{};
    // The first route, as the solution lists them (pairs in order, dumps in
    // order within each), named without solving: a large site's first solve
    // is spread over the window's first frames.
    const Scene& now = state.doc.scene();
    state.ui.selected_route = now.pairs.empty() || now.dumps.empty() ? RouteKey{}
                                                                     : RouteKey{now.pairs[0].name, now.dumps[0].name};
    state.ui.view_fitted = false;
    state.files.imported_drawings.clear();
    releaseSiteImage(state.site_image, state.textures);
}

// `dir` as an absolute folder without ".", ".." or a trailing separator.
std::string absoluteFolder(const std::string& dir) {
    fs::path folder = fs::absolute(dir).lexically_normal();
    if (folder.filename().empty() && folder != folder.root_path()) folder = folder.parent_path();
    return folder.string();
}

}  // namespace

// Settings are a convenience: a failure to write them is told on the status
// line, after what was done.
std::string settingsNote(AppState& state) {
    std::string error;
    if (state.config_dir.empty() || saveSettings(state.settings, state.config_dir, &error)) return "";
    return "; settings not saved: " + error;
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

std::string projectDirectory(const AppState& state) { return project_directory(state.doc.path); }

bool openProject(AppState& state, const std::string& given_path) {
    // Absolute from here on: the project's folder then means the same however
    // the working folder changes, and whatever reads a copy of the scene.
    std::error_code ignored;
    const fs::path absolute = fs::absolute(given_path, ignored);
    const std::string path = absolute.empty() ? given_path : absolute.lexically_normal().string();
    try {
        LoadedProject loaded = load_project(path);
        adoptScene(state, std::move(loaded.scene), path);
        state.files.warnings = std::move(loaded.warnings);
        addRecentFile(state.settings, path);
        state.ui.status = "Opened " + fs::path(path).filename().string() + settingsNote(state);
        return true;
    } catch (const ProjectError& error) {
        state.files.error = error.what();
    } catch (const std::exception& error) {
        state.files.error = path + ": " + error.what();
    }
    return false;
}

bool saveProjectTo(AppState& state, const std::string& path) {
    if (const std::string input = inputAt(state, BrowsePurpose::SaveProject, path); !input.empty()) {
        state.files.error = path + ": cannot save: it is " + input;
        return false;
    }
    try {
        // A relative image path follows the project to its new folder: the
        // scene is saved with the path as the new folder sees it, and takes it
        // only once saved. The folders are made absolute first, the one step
        // that needs the working folder, so the rewrite after the save cannot
        // fail.
        const std::string old_dir = projectDirectory(state);  // "" when untitled
        const std::string old_abs = old_dir.empty() ? "" : absoluteFolder(old_dir);
        const std::string new_abs = absoluteFolder(project_directory(path));
        const auto moved = [&](const std::string& image) {
            return image_path_for_project(resolve_image_path(image, old_abs), new_abs);
        };
        Scene saved = state.doc.scene();
        if (!saved.site.image.empty() && new_abs != old_abs) saved.site.image = moved(saved.site.image);
        save_project(saved, path);
        if (saved.site.image != state.doc.scene().site.image) {
            // Every state in the history stored the path as the old folder saw it.
            state.doc.rewrite(kSitePart, [&](Scene& s) {
                if (!s.site.image.empty()) s.site.image = moved(s.site.image);
            });
        }
    } catch (const fs::filesystem_error& error) {
        state.files.error = path + ": cannot save: " + error.code().message();
        return false;
    } catch (const std::exception& error) {
        state.files.error = error.what();
        return false;
    }
    state.doc.path = path;
    state.doc.markSaved();
    addRecentFile(state.settings, path);
    clearRecovery(state);
    state.ui.status = "Saved " + fs::path(path).filename().string() + settingsNote(state);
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
    state.files.warnings.clear();
    state.ui.status = "New project: add pairs and dumps from the toolbar";
}

void requestAction(AppState& state, PendingAction action, const std::string& path) {
    if (!state.doc.dirty()) {
        runAction(state, action, path);
        return;
    }
    state.files.pending = action;
    state.files.pending_path = path;
    state.files.prompt_open = true;
}

std::string windowTitle(const AppState& state) {
    const std::string name = state.doc.path.empty() ? "Untitled" : fs::path(state.doc.path).filename().string();
    const bool dirty = state.doc.dirty();
    return (dirty ? "\xe2\x80\xa2 " : "") + name + (dirty ? " (unsaved)" : "") + " \xe2\x80\x94 Haulpath";
}

}  // namespace haulpath::ui
