#include "delete_action.h"
#include "toolbar.h"

#include <imgui.h>

#include "calibration_tools.h"
#include "canvas.h"
#include "measure_tool.h"
#include "outline_editing.h"
#include "selection_edits.h"

namespace haulpath::ui {

void drawToolbar(AppState& state) {
    UiState& ui = state.ui;
    if (ImGui::Button("+ Pair")) ui.selection = addPair(state.doc, ui.view.centre());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Add an entry/exit pair at the centre of the view");
    ImGui::SameLine();
    if (ImGui::Button("+ Dump")) ui.selection = addDump(state.doc, ui.view.centre());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Add a dump point at the centre of the view");
    ImGui::SameLine();
    if (ImGui::Button("+ Barrier")) beginOutline(state, false);
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("Draw a barrier: click each vertex, double-click or Enter to close, Esc to cancel");
    }
    ImGui::SameLine();
    if (ImGui::Button("+ Boundary")) beginOutline(state, true);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Draw the site's drivable area, replacing any: the body must keep within it");
    ImGui::SameLine();
    const bool can_delete = ui.selection.kind != ItemKind::None;
    if (!can_delete) ImGui::BeginDisabled();
    if (ImGui::Button("Delete")) {
        deleteSelection(state);
    }
    if (!can_delete) ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Fit site")) fitSite(state);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Home");
    ImGui::SameLine();
    const bool measuring = ui.measure.active;
    if (measuring) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::Button("Measure")) toggleMeasure(state);
    if (measuring) ImGui::PopStyleColor();
    recordWidget(ui, "toolbar.measure");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Distance and bearing between two points: click both, or drag (M)");
    ImGui::SameLine();
    // Scale is the image's: without one there is nothing to calibrate.
    const bool has_image = state.site_image.texture != nullptr || state.site_image.width_px > 0;
    if (!has_image) ImGui::BeginDisabled();
    if (ImGui::Button("Set scale")) beginSetScale(state);
    if (!has_image) ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
        ImGui::SetTooltip(has_image ? "Click two points on the image, then type the distance between them"
                                    : "Needs a site image (File \xe2\x86\x92 Locate site image)");
    }
    ImGui::SameLine(0.0f, 24.0f);
    ImGui::TextDisabled("Show:");
    int variant = static_cast<int>(ui.variant);
    ImGui::SameLine();
    ImGui::RadioButton("Both", &variant, static_cast<int>(VariantShown::Both));
    ImGui::SameLine();
    ImGui::RadioButton("Turntable", &variant, static_cast<int>(VariantShown::Turntable));
    ImGui::SameLine();
    ImGui::RadioButton("Reversing", &variant, static_cast<int>(VariantShown::Reverse));
    ui.variant = static_cast<VariantShown>(variant);
    ImGui::SameLine(0.0f, 24.0f);
    ImGui::Checkbox("Grid", &ui.show_grid);
    ImGui::SameLine();
    ImGui::Checkbox("Arrows", &ui.show_arrows);
    ImGui::SameLine();
    ImGui::Checkbox("Envelope", &ui.show_envelope);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The region each route's body sweeps, forwards and in reverse");
    ImGui::SameLine();
    ImGui::Checkbox("Plain", &ui.show_plain);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Beside each planned path, the path it would take with no barriers");
}

}  // namespace haulpath::ui
