#include "canvas/tools/selection_actions.h"
#include "panels/toolbar.h"

#include <imgui.h>

#include "canvas/tools/calibration_tools.h"
#include "panels/site_canvas.h"
#include "widgets/line_wrap.h"
#include "canvas/tools/measure_tool.h"
#include "canvas/tools/outline_editing.h"
#include "document/selection_edits.h"

namespace haulpath::ui {

namespace {

// Below this width the tools go into a menu: wrapped, they would take more
// lines than the canvas can spare.
constexpr float kCompactToolbarW = 720.0f;

// The tools along a wrapping line, or (in the compact toolbar's menu) one
// under another.
void drawTools(AppState& state, bool stacked) {
    UiState& ui = state.ui;
    const auto sameLineOrWrap = [stacked](float width_px, float spacing_px = -1.0f) {
        if (!stacked) ui::sameLineOrWrap(width_px, spacing_px);
    };
    if (ImGui::Button("+ Pair")) ui.selection = addPair(state.doc, ui.view.centre());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Add an entry/exit pair at the centre of the view");
    sameLineOrWrap(buttonWidth("+ Dump"));
    if (ImGui::Button("+ Dump")) ui.selection = addDump(state.doc, ui.view.centre());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Add a dump point at the centre of the view");
    sameLineOrWrap(buttonWidth("+ Barrier"));
    if (ImGui::Button("+ Barrier")) beginOutline(state.ui, state.ui.outline_tool, false);
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("Draw a barrier: click each vertex, double-click or Enter to close, Esc to cancel");
    }
    sameLineOrWrap(buttonWidth("+ Boundary"));
    if (ImGui::Button("+ Boundary")) beginOutline(state.ui, state.ui.outline_tool, true);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Draw the site's drivable area, replacing any: the body must keep within it");
    sameLineOrWrap(buttonWidth("Delete"));
    const bool can_delete = ui.selection.kind != ItemKind::None;
    if (!can_delete) ImGui::BeginDisabled();
    if (ImGui::Button("Delete")) {
        deleteSelection(state.doc, state.ui);
    }
    if (!can_delete) ImGui::EndDisabled();
    sameLineOrWrap(buttonWidth("Fit site"));
    if (ImGui::Button("Fit site")) fitSite(state);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Home");
    sameLineOrWrap(buttonWidth("Measure"));
    const bool measuring = ui.measure.active;
    if (measuring) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::Button("Measure")) toggleMeasure(state.ui, state.ui.measure);
    if (measuring) ImGui::PopStyleColor();
    recordWidget(ui, "toolbar.measure");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Distance and bearing between two points: click both, or drag (M)");
    sameLineOrWrap(buttonWidth("Set scale"));
    // Scale is the image's: without one there is nothing to calibrate.
    const bool has_image = state.site_image.texture != nullptr || state.site_image.width_px > 0;
    if (!has_image) ImGui::BeginDisabled();
    if (ImGui::Button("Set scale")) beginSetScale(state.ui, state.ui.scale_tool);
    if (!has_image) ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
        ImGui::SetTooltip(has_image ? "Click two points on the image, then type the distance between them"
                                    : "Needs a site image (File \xe2\x86\x92 Locate site image)");
    }
    // The label goes with its first choice.
    sameLineOrWrap(ImGui::CalcTextSize("Show:").x + ImGui::GetStyle().ItemSpacing.x + checkWidth("Both"), 24.0f);
    ImGui::TextDisabled("Show:");
    int variant = static_cast<int>(ui.variant);
    sameLineOrWrap(checkWidth("Both"));
    ImGui::RadioButton("Both", &variant, static_cast<int>(VariantShown::Both));
    sameLineOrWrap(checkWidth("Turntable"));
    ImGui::RadioButton("Turntable", &variant, static_cast<int>(VariantShown::Turntable));
    sameLineOrWrap(checkWidth("Reversing"));
    ImGui::RadioButton("Reversing", &variant, static_cast<int>(VariantShown::Reverse));
    ui.variant = static_cast<VariantShown>(variant);
    sameLineOrWrap(checkWidth("Grid"), 24.0f);
    ImGui::Checkbox("Grid", &ui.show_grid);
    sameLineOrWrap(checkWidth("Arrows"));
    ImGui::Checkbox("Arrows", &ui.show_arrows);
    sameLineOrWrap(checkWidth("Envelope"));
    ImGui::Checkbox("Envelope", &ui.show_envelope);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The region each route's body sweeps, forwards and in reverse");
    sameLineOrWrap(checkWidth("Ground"));
    ImGui::Checkbox("Ground", &ui.show_ground);
    recordWidget(ui, "toolbar.ground");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("The ground each variant needs about each dump, within the radius set under Parameters > "
                          "Capital case: with the turntable in blue, reversing in orange (the Decision tab has the areas)");
    sameLineOrWrap(checkWidth("Plain"));
    ImGui::Checkbox("Plain", &ui.show_plain);
    recordWidget(ui, "toolbar.plain");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Beside each planned path, the path it would take with no barriers");
}

}  // namespace

void drawToolbar(AppState& state) {
    if (ImGui::GetContentRegionAvail().x >= kCompactToolbarW) {
        drawTools(state, false);
        return;
    }
    if (ImGui::Button("Tools...")) ImGui::OpenPopup("toolbar.tools");
    recordWidget(state.ui, "toolbar.tools");
    ImGui::SameLine();
    ImGui::TextDisabled("%s", state.ui.variant == VariantShown::Both        ? "both variants"
                              : state.ui.variant == VariantShown::Turntable ? "with turntable"
                                                                            : "reversing in");
    if (ImGui::BeginPopup("toolbar.tools")) {
        drawTools(state, true);
        ImGui::EndPopup();
    }
}

}  // namespace haulpath::ui
