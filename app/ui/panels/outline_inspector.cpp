#include "panels/outline_inspector.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <cmath>
#include <string>

#include "canvas/tools/selection_actions.h"
#include "haulpath/scene/limits.h"
#include "haulpath/scene/outline_edits.h"
#include "haulpath/scene/site_grid.h"
#include "widgets/number_field.h"
#include "canvas/outline_drawing.h"

namespace haulpath::ui {

namespace {

constexpr BarrierKind kKinds[] = {BarrierKind::Building, BarrierKind::Stockpile, BarrierKind::Berm, BarrierKind::Other};
constexpr float kVertexListHeightPx = 220.0f;

double perimeterM(const Polygon& p) {
    double total_m = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) total_m += norm(p[(i + 1) % p.size()] - p[i]);
    return total_m;
}

void nameAndKind(AppState& state, int index) {
    const Barrier& barrier = state.doc.scene().barriers[index];
    const std::string current = barrier.name;
    ImGui::InputText("name", &state.ui.name_buffer);
    if (!ImGui::IsItemActive()) {
        if (ImGui::IsItemDeactivatedAfterEdit() && state.ui.name_buffer != current) {
            bool renamed = false;
            state.doc.edit(kBarriersPart, [&](Scene& s) { renamed = rename_barrier(s, index, state.ui.name_buffer); });
            if (!renamed) {
                state.ui.status = "Barrier names must be unique, not empty and at most " +
                                  std::to_string(limits::kMaxNameBytes) + " bytes: kept \"" + current + "\"";
            }
        }
        state.ui.name_buffer = state.doc.scene().barriers[index].name;
    }
    const BarrierKind kind = state.doc.scene().barriers[index].kind;
    if (ImGui::BeginCombo("kind", barrier_kind_name(kind))) {
        for (BarrierKind k : kKinds) {
            ImGui::PushStyleColor(ImGuiCol_Text, barrierColour(k));
            if (ImGui::Selectable(barrier_kind_name(k), k == kind) && k != kind) {
                state.doc.edit(kBarriersPart, [&](Scene& s) { s.barriers[index].kind = k; });
            }
            ImGui::PopStyleColor();
        }
        ImGui::EndCombo();
    }
}

// One vertex's coordinates; a typed move that would make the outline cross
// itself is refused and said.
void vertexRow(AppState& state, int which, int vertex, Vec2 at) {
    ImGui::PushID(vertex);
    const bool picked = state.ui.selection.vertex == vertex;
    char label[16];
    std::snprintf(label, sizeof label, "%d", vertex);
    if (ImGui::Selectable(label, picked, 0, ImVec2(28.0f, 0.0f))) state.ui.selection.vertex = vertex;
    ImGui::SameLine();
    // Shown and typed in the site's grid.
    const Site& site = state.doc.scene().site;
    Vec2 edited = grid_from_site(site, at);
    // Named for the tests only; the rows are told apart by their pushed ID.
    std::string x_name, y_name;
    if (state.ui.record_widgets) {
        x_name = "outline.vertex." + std::to_string(vertex) + ".x";
        y_name = "outline.vertex." + std::to_string(vertex) + ".y";
    }
    const auto nameOf = [](const std::string& name) { return name.empty() ? nullptr : name.c_str(); };
    const bool x_changed =
        numberField(state.ui, {"x", "m", &edited.x_m, grid_range(site.origin.x_m), "%.2f"}, nameOf(x_name));
    ImGui::SameLine();
    const bool y_changed =
        numberField(state.ui, {"y", "m", &edited.y_m, grid_range(site.origin.y_m), "%.2f"}, nameOf(y_name));
    if (x_changed || y_changed) {
        edited = site_from_grid(site, edited);
        bool moved = false;
        state.doc.edit(outlinePart(which), [&](Scene& s) { moved = move_vertex(s, which, vertex, edited); });
        if (!moved) state.ui.status = "Vertex " + std::to_string(vertex) + " not moved: the outline would cross itself";
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("x")) {
        state.ui.selection.vertex = vertex;
        deleteSelection(state.doc, state.ui);
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Delete this vertex");
    ImGui::PopID();
}

}  // namespace

void drawOutlineInspector(AppState& state) {
    const Selection& sel = state.ui.selection;
    const int which = sel.index;
    const Polygon* found = outline(state.doc.scene(), which);
    if (found == nullptr) return;
    const Polygon vertices = *found;
    if (which == kBoundary) {
        ImGui::TextColored(ImVec4(1.0f, 0.84f, 0.35f, 1.0f), "Site boundary");
        ImGui::TextWrapped("The drivable area: every route's body must stay within it.");
    } else {
        ImGui::TextColored(ImVec4(0.55f, 0.75f, 1.0f, 1.0f), "Barrier");
        ImGui::SameLine();
        ImGui::TextDisabled("the body keeps the clearance margin from it");
        nameAndKind(state, which);
    }
    ImGui::TextDisabled("%zu vertices, %.0f m\xc2\xb2, %.0f m around", vertices.size(),
                        0.5 * std::fabs(twice_signed_area(vertices)), perimeterM(vertices));
    ImGui::TextDisabled("Drag a vertex to move it, double-click an edge to add one%s.",
                        which == kBoundary ? "" : ", drag inside to move it all");
    if (ImGui::BeginChild("vertices", ImVec2(0.0f, kVertexListHeightPx), true)) {
        // Each outline's rows their own IDs, so that a value refused in one
        // barrier's vertex is not shown under another's of the same number.
        ImGui::PushID(which);
        for (std::size_t i = 0; i < vertices.size(); ++i) vertexRow(state, which, static_cast<int>(i), vertices[i]);
        ImGui::PopID();
    }
    ImGui::EndChild();
    if (ImGui::Button(which == kBoundary ? "Delete boundary" : "Delete barrier")) {
        state.ui.selection.vertex = -1;
        deleteSelection(state.doc, state.ui);
    }
}

}  // namespace haulpath::ui
