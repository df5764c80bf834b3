#include "panels/crossing_actions.h"

#include <imgui.h>

#include "haulpath/report/reduction_report.h"
#include "haulpath/scene/reduce_crossings.h"
#include "widgets/wrapped_text.h"

namespace haulpath::ui {

void reduceCrossings(AppState& state) {
    const CrossingReduction reduction = reduce_crossings(state.doc.scene());
    state.ui.reduction_report = reduction_text(reduction);
    state.ui.show_reduction = true;
    if (reduction.changes.empty()) {
        state.ui.status = "Reduce crossings: no change lowers them";
        return;
    }
    // Waypoints and reverse points are the routes' settings: nothing else moves.
    state.doc.edit(kRoutesPart, [&](Scene& scene) { scene.routes = reduction.scene.routes; });
    state.ui.status = "Reduce crossings: " + std::to_string(reduction.changes.size()) + " change" +
                      (reduction.changes.size() == 1 ? "" : "s") + ", " +
                      std::to_string(crossing_problems(reduction.before)) + " -> " +
                      std::to_string(crossing_problems(reduction.after)) +
                      " flagged crossings and shared stretches (Ctrl+Z undoes)";
}

void drawReductionWindow(AppState& state) {
    if (!state.ui.show_reduction) return;
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowSize(ImVec2(display.x * 0.6f, display.y * 0.45f), ImGuiCond_Appearing);
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.4f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::Begin("Reduce crossings", &state.ui.show_reduction)) {
        textWrapped(state.ui.reduction_report);
    }
    ImGui::End();
}

}  // namespace haulpath::ui
