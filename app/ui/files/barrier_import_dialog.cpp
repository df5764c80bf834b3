#include "files/barrier_import_dialog.h"

#include <imgui.h>

#include <algorithm>
#include <filesystem>

#include "haulpath/io/dxf_outlines.h"
#include "haulpath/io/geojson_outlines.h"
#include "haulpath/scene/ignored_entities.h"
#include "haulpath/scene/layout_layers.h"
#include "haulpath/scene/site_grid.h"
#include "widgets/number_field.h"

namespace haulpath::ui {

namespace {

namespace fs = std::filesystem;

constexpr const char* kImportName = "Import barriers###barrier_import";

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

// What the drawing's outlines were joined from and the references it
// expanded, as the chooser says it; empty when neither.
std::string joinedLine(const CadOutlines& outlines) {
    std::string line = joining_text(joined_outlines(outlines));
    if (const std::string expanded = expanded_text(outlines); !expanded.empty())
        line += (line.empty() ? "" : "; ") + expanded;
    return line;
}

}  // namespace

bool beginBarrierImport(AppState& state, const std::string& path, double snap_m) {
    try {
        DxfReadOptions reading;
        reading.snap_m = snap_m;
        CadOutlines outlines = read_drawing_outlines(path, reading);
        BarrierImportChoice& choice = state.files.barrier_import;
        // What stays chosen when the same drawing is read again (its layers
        // by name), not its outlines.
        const bool again = choice.open && choice.path == path;
        const std::vector<std::string> layers_before = choice.layers;
        const int barrier_before = choice.barrier_layer, boundary_before = choice.boundary_layer;
        choice = BarrierImportChoice{};
        choice.snap_m = snap_m;
        choice.layers = drawingLayers(outlines);
        if (choice.layers.empty()) {
            warnOfImport(state, fs::path(path).filename().string(), {}, ignored_entity_notes(outlines, {}).lines);
            state.files.error = path + ": no closed outline to import";
            return false;
        }
        // A layer named as the layout drawing names the boundary, holding one
        // closed outline and no problem, is offered as the boundary.
        for (std::size_t i = 0; i < choice.layers.size(); ++i) {
            if (!same_layer(choice.layers[i], kLayoutBoundaryLayer)) continue;
            const auto on = [&](const auto& item) { return same_layer(item.source.layer, choice.layers[i]); };
            const auto outlines_on = std::count_if(outlines.outlines.begin(), outlines.outlines.end(), on);
            const auto problems_on = std::count_if(outlines.problems.begin(), outlines.problems.end(), on);
            if (outlines_on == 1 && problems_on == 0) choice.boundary_layer = static_cast<int>(i) + 1;
        }
        // Read again at another tolerance: the layers chosen stay chosen.
        if (again) {
            const auto index_of = [&](int chosen) {
                if (chosen == 0) return 0;
                const std::string& layer = layers_before[static_cast<std::size_t>(chosen - 1)];
                for (std::size_t i = 0; i < choice.layers.size(); ++i)
                    if (same_layer(choice.layers[i], layer)) return static_cast<int>(i) + 1;
                return 0;
            };
            choice.barrier_layer = index_of(barrier_before);
            choice.boundary_layer = index_of(boundary_before);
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
    if (summary.origin_set) {
        // Every position is held from the new origin: the whole scene changed.
        state.doc.edit(kAllParts, [&](Scene& scene) { scene = imported; });
    } else {
        state.doc.edit(kBarriersPart | kSitePart, [&](Scene& scene) {
            scene.barriers = imported.barriers;
            scene.site.boundary = imported.site.boundary;
        });
    }
    state.files.imported_drawings.push_back(path);
    warnOfImport(state, name, summary.problems, summary.notes);
    std::string said = "Imported " + std::to_string(summary.barriers_added) +
                       (summary.barriers_added == 1 ? " barrier" : " barriers");
    if (summary.barriers_replaced > 0) said += " (replacing " + std::to_string(summary.barriers_replaced) + ")";
    if (summary.barriers_already_there > 0)
        said += " (" + std::to_string(summary.barriers_already_there) + " more already in the project)";
    if (summary.boundary_set) said += " and the boundary";
    said += " from " + name;
    if (!outlines.units.empty()) said += " (" + outlines.units + ")";
    if (summary.origin_set) said += "; the site is worked from an origin near it, " + grid_text(*summary.origin_set);
    if (const std::string expanded = expanded_text(outlines); !expanded.empty()) said += "; " + expanded;
    const std::string joined = joining_text(summary);
    if (!joined.empty()) said += "; " + joined;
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
        return applyBarrierImport(state, path, read_drawing_outlines(path), options);
    } catch (const DxfError& error) {
        state.files.error = error.what();
    }
    return false;
}

// The chooser after File > Import barriers: which layer gives the barriers
// (all but the boundary's by default) and which the boundary (none by default).
void drawBarrierImportChoice(AppState& state) {
    const ImVec2 centre(0.5f * ImGui::GetIO().DisplaySize.x, 0.5f * ImGui::GetIO().DisplaySize.y);
    BarrierImportChoice& choice = state.files.barrier_import;
    if (choice.open && !ImGui::IsPopupOpen(kImportName)) ImGui::OpenPopup(kImportName);
    ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(kImportName, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    const std::size_t closed = choice.outlines.outlines.size(), others = otherEntities(choice.outlines);
    ImGui::Text("%s: %zu closed %s, %zu with problems, %zu other %s", fs::path(choice.path).filename().string().c_str(),
                closed, closed == 1 ? "outline" : "outlines", choice.outlines.problems.size(), others,
                others == 1 ? "entity" : "entities");
    const std::string joined = joinedLine(choice.outlines);
    if (!joined.empty()) ImGui::TextDisabled("%s", joined.c_str());
    if (!choice.outlines.units.empty()) ImGui::TextDisabled("%s", choice.outlines.units.c_str());
    // Lines and arcs whose ends are this near are joined: the drawing is read
    // again at the new tolerance.
    double snap_m = choice.snap_m;
    const Field snap{"Join ends within", "m", &snap_m, limits::kSnapM, "%.3f", kDefaultSnapM, "ours"};
    if (numberField(state.ui, snap, "import.snap")) {
        const std::string path = choice.path;
        if (!beginBarrierImport(state, path, snap_m)) {
            choice = BarrierImportChoice{};
            ImGui::CloseCurrentPopup();
            ImGui::EndPopup();
            return;
        }
    }
    const auto layerCombo = [&](const char* label, const char* none, int& chosen) {
        const std::string shown = chosen == 0 ? none : choice.layers[static_cast<std::size_t>(chosen - 1)];
        // Wide enough for the longest choice, so that none reads cut off.
        float widest = ImGui::CalcTextSize(none).x;
        for (const std::string& layer : choice.layers) widest = std::max(widest, ImGui::CalcTextSize(layer.c_str()).x);
        const float limit = ImGui::GetIO().DisplaySize.x * 0.6f;
        ImGui::SetNextItemWidth(std::min(limit, std::max(ImGui::GetFontSize() * 18.0f,
                                                         widest + ImGui::GetFrameHeight() +
                                                             2.0f * ImGui::GetStyle().FramePadding.x)));
        if (!ImGui::BeginCombo(label, shown.c_str())) return;
        if (ImGui::Selectable(none, chosen == 0)) chosen = 0;
        for (std::size_t i = 0; i < choice.layers.size(); ++i) {
            const int index = static_cast<int>(i) + 1;
            if (ImGui::Selectable(choice.layers[i].c_str(), chosen == index)) chosen = index;
        }
        ImGui::EndCombo();
    };
    layerCombo("Barriers from", "every layer but the boundary's and Haulpath's own", choice.barrier_layer);
    layerCombo("Boundary from", "no layer (keep the boundary)", choice.boundary_layer);
    if (choice.barrier_layer == 0) {
        std::size_t own = 0;
        for (const std::string& layer : choice.layers) own += is_layout_output_layer(layer) ? 1 : 0;
        if (own > 0)
            ImGui::TextDisabled("Left out: %zu %s Haulpath's layout writes its paths, envelopes, points and crossings on.",
                                own, own == 1 ? "layer" : "layers");
    }
    const bool same = choice.barrier_layer != 0 && choice.barrier_layer == choice.boundary_layer;
    if (same) ImGui::TextColored(ImVec4(1.0f, 0.5f, 0.45f, 1.0f), "One layer cannot give both.");
    ImGui::Spacing();
    const auto close = [&] {
        choice = BarrierImportChoice{};
        ImGui::CloseCurrentPopup();
    };
    ImGui::BeginDisabled(same);
    const bool import_clicked = ImGui::Button("Import", ImVec2(110, 0));
    recordWidget(state.ui, "import.do");
    if (import_clicked) {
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

}  // namespace haulpath::ui
