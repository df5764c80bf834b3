#include "files.h"

#include <imgui.h>

#include <filesystem>

#include "haulpath/io/dxf_outlines.h"
#include "haulpath/io/image_path.h"
#include "haulpath/io/project_file.h"
#include "haulpath/scene/ignored_entities.h"
#include "calibration_tools.h"
#include "exports.h"
#include "image_export.h"
#include "keys.h"
#include "recovery.h"

namespace haulpath::ui {

namespace {

namespace fs = std::filesystem;

constexpr const char* kPromptName = "Unsaved changes###unsaved";
constexpr const char* kErrorName = "Haulpath###file_error";
constexpr const char* kImportName = "Import barriers###barrier_import";

void adoptScene(AppState& state, Scene scene, const std::string& path) {
    state.doc.reset(std::move(scene));
    state.doc.path = path;
    state.ui.selection = Selection{};
    const Solution& solution = state.doc.solution();
    state.ui.selected_route =
        solution.routes.empty() ? RouteKey{} : RouteKey{solution.routes[0].pair, solution.routes[0].dump};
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

// `dir` as an absolute folder without ".", ".." or a trailing separator.
std::string absoluteFolder(const std::string& dir) {
    fs::path folder = fs::absolute(dir).lexically_normal();
    if (folder.filename().empty() && folder != folder.root_path()) folder = folder.parent_path();
    return folder.string();
}

// Settings are a convenience: a failure to write them is told on the status
// line, after what was done.
std::string settingsNote(AppState& state) {
    std::string error;
    if (state.config_dir.empty() || saveSettings(state.settings, state.config_dir, &error)) return "";
    return "; settings not saved: " + error;
}

// The layers a drawing's outlines and problems lie on, each once (any case), in
// the order the drawing first uses them.
std::vector<std::string> drawingLayers(const CadOutlines& outlines) {
    std::vector<std::string> layers;
    const auto add = [&](const std::string& layer) {
        for (const std::string& known : layers)
            if (same_layer(known, layer)) return;
        layers.push_back(layer);
    };
    for (const CadOutline& outline : outlines.outlines) add(outline.source.layer);
    for (const CadProblem& problem : outlines.problems) add(problem.source.layer);
    return layers;
}

// The entities a drawing holds that are not outlines, on every layer.
std::size_t otherEntities(const CadOutlines& outlines) {
    std::size_t count = outlines.ignored_unsorted;
    for (const CadIgnored& group : outlines.ignored) count += group.count;
    return count;
}

// What the Messages say of an import, whether it was done or refused: a
// refusal ("no closed outline to import") is often explained by them.
void warnOfImport(AppState& state, const std::string& name, const std::vector<CadProblem>& problems,
                  const std::vector<std::string>& notes) {
    for (const CadProblem& problem : problems) state.files.warnings.push_back(name + ": " + problem.text());
    for (const std::string& note : notes) state.files.warnings.push_back(name + ": " + note);
}

// The chooser after File > Import barriers: which layer gives the barriers
// (all but the boundary's by default) and which the boundary (none by default).
void drawBarrierImportChoice(AppState& state, ImVec2 centre) {
    BarrierImportChoice& choice = state.files.barrier_import;
    if (choice.open && !ImGui::IsPopupOpen(kImportName)) ImGui::OpenPopup(kImportName);
    ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(kImportName, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::Text("%s: %zu closed outlines, %zu with problems, %zu other entities",
                fs::path(choice.path).filename().string().c_str(), choice.outlines.outlines.size(),
                choice.outlines.problems.size(), otherEntities(choice.outlines));
    const auto layerCombo = [&](const char* label, const char* none, int& chosen) {
        const std::string shown = chosen == 0 ? none : choice.layers[static_cast<std::size_t>(chosen - 1)];
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 18.0f);
        if (!ImGui::BeginCombo(label, shown.c_str())) return;
        if (ImGui::Selectable(none, chosen == 0)) chosen = 0;
        for (std::size_t i = 0; i < choice.layers.size(); ++i) {
            const int index = static_cast<int>(i) + 1;
            if (ImGui::Selectable(choice.layers[i].c_str(), chosen == index)) chosen = index;
        }
        ImGui::EndCombo();
    };
    layerCombo("Barriers from", "every layer but the boundary's", choice.barrier_layer);
    layerCombo("Boundary from", "no layer (keep the boundary)", choice.boundary_layer);
    const bool same = choice.barrier_layer != 0 && choice.barrier_layer == choice.boundary_layer;
    if (same) ImGui::TextColored(ImVec4(1.0f, 0.5f, 0.45f, 1.0f), "One layer cannot give both.");
    ImGui::Spacing();
    const auto close = [&] {
        choice = BarrierImportChoice{};
        ImGui::CloseCurrentPopup();
    };
    ImGui::BeginDisabled(same);
    if (ImGui::Button("Import", ImVec2(110, 0))) {
        BarrierImportOptions options;
        if (choice.barrier_layer != 0) options.barrier_layer = choice.layers[static_cast<std::size_t>(choice.barrier_layer - 1)];
        if (choice.boundary_layer != 0)
            options.boundary_layer = choice.layers[static_cast<std::size_t>(choice.boundary_layer - 1)];
        const std::string path = choice.path;
        const CadOutlines outlines = std::move(choice.outlines);
        close();
        applyBarrierImport(state, path, outlines, options);
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(110, 0))) close();
    ImGui::EndPopup();
}

}  // namespace

bool beginBarrierImport(AppState& state, const std::string& path) {
    try {
        CadOutlines outlines = read_dxf_outlines(path);
        BarrierImportChoice& choice = state.files.barrier_import;
        choice = BarrierImportChoice{};
        choice.layers = drawingLayers(outlines);
        if (choice.layers.empty()) {
            warnOfImport(state, fs::path(path).filename().string(), {}, ignored_entity_notes(outlines, {}).lines);
            state.files.error = path + ": no closed outline to import";
            return false;
        }
        choice.path = path;
        choice.outlines = std::move(outlines);
        choice.open = true;
        return true;
    } catch (const std::exception& error) {
        state.files.error = error.what();
    }
    return false;
}

bool applyBarrierImport(AppState& state, const std::string& path, const CadOutlines& outlines,
                        const BarrierImportOptions& options) {
    // Worked on a copy, so a refused import leaves the scene and the history alone.
    Scene imported = state.doc.scene();
    BarrierImportSummary summary;
    const std::string name = fs::path(path).filename().string();
    try {
        summary = import_barriers(imported, outlines, options);
    } catch (const BarrierImportError& error) {
        std::vector<CadProblem> problems;
        for (const CadProblem& problem : outlines.problems)
            if (import_reads_layer(options, problem.source.layer)) problems.push_back(problem);
        warnOfImport(state, name, problems, ignored_entity_notes(outlines, options).lines);
        state.files.error = path + ": " + error.what();
        return false;
    }
    state.doc.edit(kBarriersPart | kSitePart, [&](Scene& scene) {
        scene.barriers = imported.barriers;
        scene.site.boundary = imported.site.boundary;
    });
    warnOfImport(state, name, summary.problems, summary.notes);
    std::string said = "Imported " + std::to_string(summary.barriers_added) +
                       (summary.barriers_added == 1 ? " barrier" : " barriers");
    if (summary.barriers_replaced > 0) said += " (replacing " + std::to_string(summary.barriers_replaced) + ")";
    if (summary.boundary_set) said += " and the boundary";
    said += " from " + name;
    std::vector<std::string> told;
    if (!summary.problems.empty()) told.push_back(std::to_string(summary.problems.size()) + " left out");
    if (summary.entities_not_read > 0)
        told.push_back(std::to_string(summary.entities_not_read) +
                       (summary.entities_not_read == 1 ? " other entity not read" : " other entities not read"));
    if (!told.empty()) said += "; " + told[0] + (told.size() > 1 ? ", " + told[1] : "") + ", see Messages";
    state.ui.status = said;
    return true;
}

bool importBarriers(AppState& state, const std::string& path, const BarrierImportOptions& options) {
    try {
        return applyBarrierImport(state, path, read_dxf_outlines(path), options);
    } catch (const DxfError& error) {
        state.files.error = error.what();
    }
    return false;
}

std::string projectDirectory(const AppState& state) { return project_directory(state.doc.path); }

bool openProject(AppState& state, const std::string& path) {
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

void drawFileMenu(AppState& state) {
    if (!ImGui::BeginMenu("File")) return;
    if (ImGui::MenuItem("New", "Ctrl+N")) requestAction(state, PendingAction::New);
    if (ImGui::MenuItem("Open...", "Ctrl+O")) requestAction(state, PendingAction::Open);
    if (ImGui::BeginMenu("Open recent", !state.settings.recent_files.empty())) {
        bool any_missing = false;
        for (const auto& file : state.settings.recent_files) {
            std::error_code error;
            const bool missing = !fs::is_regular_file(file, error);
            any_missing |= missing;
            // Still listed, so the user sees what went; it no longer opens.
            if (ImGui::MenuItem(file.c_str(), missing ? "missing" : nullptr, false, !missing))
                requestAction(state, PendingAction::Open, file);
        }
        if (any_missing) {
            ImGui::Separator();
            if (ImGui::MenuItem("Remove missing files")) {
                const std::size_t removed = removeMissingRecentFiles(state.settings);
                state.ui.status = "Removed " + std::to_string(removed) + " missing file" + (removed == 1 ? "" : "s") +
                                  " from the recent files" + settingsNote(state);
            }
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
    if (ImGui::MenuItem("Print report...")) printReport(state);
    ImGui::Separator();
    if (ImGui::MenuItem("Locate site image...")) {
        openFileBrowser(state.ui.browser, BrowsePurpose::LocateImage, projectDirectory(state));
    }
    if (!state.doc.scene().site.image.empty() && ImGui::MenuItem("Remove site image")) {
        state.doc.edit(kSitePart, [](Scene& s) { s.site.image.clear(); });
    }
    if (ImGui::MenuItem("Import barriers...")) {
        openFileBrowser(state.ui.browser, BrowsePurpose::ImportBarriers, projectDirectory(state));
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) requestAction(state, PendingAction::Quit);
    ImGui::EndMenu();
}

void handleFileShortcuts(AppState& state) {
    const ImGuiIO& io = ImGui::GetIO();
    if (!io.KeyCtrl || state.ui.browser.open || state.files.prompt_open) return;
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
            setSiteImage(state, image_path_for_project(path, projectDirectory(state)), path);
        } else {
            requestAction(state, PendingAction::Open, path);
            return;
        }
    }
}

void drawFileDialogs(AppState& state) {
    FileState& doc = state.files;
    if (doc.prompt_open && !ImGui::IsPopupOpen(kPromptName)) ImGui::OpenPopup(kPromptName);
    const ImVec2 centre(0.5f * ImGui::GetIO().DisplaySize.x, 0.5f * ImGui::GetIO().DisplaySize.y);
    ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal(kPromptName, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        const std::string& project = state.doc.path;
        ImGui::Text("%s has unsaved changes.", project.empty() ? "This project" : project.c_str());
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
            if (!project.empty() && saveProjectTo(state, project)) runAction(state, action, path);
            if (state.doc.path.empty()) {
                doc.after_save = action;
                doc.after_save_path = path;
                openFileBrowser(state.ui.browser, BrowsePurpose::SaveProject, "", "site.json");
            }
        }
        ImGui::SameLine();
        if (ImGui::Button("Discard", ImVec2(110, 0))) {
            close();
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

    drawBarrierImportChoice(state, centre);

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
            case BrowsePurpose::LocateImage:
                setSiteImage(state, image_path_for_project(chosen, projectDirectory(state)), chosen);
                break;
            case BrowsePurpose::ImportBarriers: beginBarrierImport(state, chosen); break;
            case BrowsePurpose::ExportImage: exportImage(state, chosen); break;
            default:
                if (isExport(purpose)) exportTo(state, purpose, chosen);
                break;
        }
    } else if (browsing && !state.ui.browser.open) {
        doc.after_save = PendingAction::None;  // cancelled: the action goes with the save
    }
}

}  // namespace haulpath::ui
