#include "canvas/tools/outline_editing.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "widgets/colours.h"
#include "haulpath/geom/distance.h"
#include "haulpath/scene/limits.h"
#include "haulpath/scene/outline_edits.h"
#include "widgets/keys.h"
#include "canvas/tools/multi_select.h"
#include "canvas/outline_drawing.h"

namespace haulpath::ui {

namespace {

// A press this close to an edge or a vertex picks it.
constexpr double kPickPx = 7.0;
constexpr float kKnobPx = 4.5f;


std::string outlineName(const Scene& scene, int which) {
    if (which == kBoundary) return "the boundary";
    return which >= 0 && which < static_cast<int>(scene.barriers.size()) ? scene.barriers[which].name : "";
}

Vec2 clampToSite(Vec2 p) {
    return {std::clamp(p.x_m, limits::kCoordinateM.min, limits::kCoordinateM.max),
            std::clamp(p.y_m, limits::kCoordinateM.min, limits::kCoordinateM.max)};
}

bool selectedOutline(const CanvasState& ui) { return ui.selection.kind == ItemKind::Outline; }

// The edge of `vertices` nearest `p` and the distance to it.
int nearestEdge(const Polygon& vertices, Vec2 p, double& distance_m, Vec2& on_edge) {
    int best = -1;
    distance_m = INFINITY;
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        const Vec2 a = vertices[i], b = vertices[(i + 1) % vertices.size()];
        const Closest near = point_segment(p, a, b);
        if (near.distance_m < distance_m) {
            distance_m = near.distance_m;
            on_edge = near.on_second;
            best = static_cast<int>(i);
        }
    }
    return best;
}

}  // namespace

void beginOutline(CanvasState& ui, OutlineTool& tool, bool boundary) {
    tool = OutlineTool{};
    tool.active = true;
    tool.boundary = boundary;
    ui.selection = Selection{};
    ui.status = std::string(boundary ? "Boundary" : "Barrier") +
                      ": click each vertex; double-click or Enter closes it, Backspace takes one back, Esc drops it";
}

void cancelOutline(CanvasState& ui, OutlineTool& tool) {
    if (!tool.active) return;
    tool = OutlineTool{};
    ui.status = "Outline dropped";
}

void finishOutline(Document& doc, CanvasState& ui, OutlineTool& tool) {
    if (!tool.active) return;
    if (tool.vertices.size() < 3) {
        ui.status = "An outline needs three vertices at least: click more, or Esc to drop it";
        return;
    }
    if (const std::optional<std::string> problem = outline_problem(tool.vertices)) {
        ui.status = "Not closed: " + *problem + ". Move on, Backspace, or Esc";
        return;
    }
    if (tool.boundary) {
        doc.edit(kSitePart, [&](Scene& s) { set_boundary(s, tool.vertices); });
        ui.selection = outlineSelection(kBoundary);
        ui.status = "Boundary set: the body must keep within it";
    } else {
        int index = -1;
        doc.edit(kBarriersPart, [&](Scene& s) { index = add_barrier(s, "Barrier", BarrierKind::Other, tool.vertices); });
        if (index < 0) {
            ui.status = "A project holds at most " + std::to_string(limits::kMaxBarriers) + " barriers";
        } else {
            ui.selection = outlineSelection(index);
            ui.status = doc.scene().barriers[index].name + " added: name it and set its kind in Details";
        }
    }
    tool = OutlineTool{};
}

bool outlineToolInput(Document& doc, CanvasState& ui, OutlineTool& tool, bool background_hovered) {
    if (!tool.active) return false;
    const ImGuiIO& io = ImGui::GetIO();
    if (!io.WantTextInput) {
        if (ImGui::IsKeyPressed(keys::kEscape, false)) {
            cancelOutline(ui, tool);
            return true;
        }
        if (ImGui::IsKeyPressed(keys::kEnter, false)) {
            finishOutline(doc, ui, tool);
            return true;
        }
        if (ImGui::IsKeyPressed(keys::kBackspace) && !tool.vertices.empty()) tool.vertices.pop_back();
    }
    if (!background_hovered) return true;
    if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
        finishOutline(doc, ui, tool);
    } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        const Vec2 p = clampToSite(ui.view.screenToWorld(io.MousePos));
        if (tool.vertices.size() >= limits::kMaxOutlineVertices) {
            ui.status = "An outline holds at most " + std::to_string(limits::kMaxOutlineVertices) + " vertices";
        } else if (tool.vertices.empty() || !(tool.vertices.back() == p)) {
            tool.vertices.push_back(p);
        }
    }
    return true;
}

void drawOutlineTool(ImDrawList* draw, const CanvasState& ui, const OutlineTool& tool) {
    if (!tool.active) return;
    const Vec2 cursor_m = ui.view.screenToWorld(ImGui::GetIO().MousePos);
    drawOutlineInProgress(draw, ui.view, tool.vertices, cursor_m, tool.boundary);
}

void outlineVertexHandles(ImDrawList* draw, Document& doc, CanvasState& ui, bool interactive) {
    if (!selectedOutline(ui)) return;
    const int which = ui.selection.index;
    const Polygon* current = outline(doc.scene(), which);
    if (current == nullptr) return;
    const Polygon vertices = *current;
    const ImVec2 lo = ui.view.origin();
    const ImVec2 hi(lo.x + ui.view.size().x, lo.y + ui.view.size().y);
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::PushID("outline_vertices");
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        const ScreenPoint at = ui.view.worldToScreenExact(vertices[i]);
        if (at.x_px < lo.x - 10 || at.x_px > hi.x + 10 || at.y_px < lo.y - 10 || at.y_px > hi.y + 10) continue;
        const ImVec2 p(static_cast<float>(at.x_px), static_cast<float>(at.y_px));
        const int vertex = static_cast<int>(i);
        bool hot = false;
        if (interactive) {
            ImGui::PushID(vertex);
            const float hit = static_cast<float>(kPickPx);
            ImGui::SetCursorScreenPos(ImVec2(p.x - hit, p.y - hit));
            ImGui::InvisibleButton("vertex", ImVec2(2 * hit, 2 * hit));
            hot = ImGui::IsItemHovered() || ImGui::IsItemActive();
            if (ImGui::IsItemActivated()) {
                ui.selection.vertex = vertex;
                ui.drag.grab_offset_m = vertices[i] - ui.view.screenToWorld(io.MousePos);
            }
            if (ImGui::IsItemActive()) {
                const Vec2 target = clampToSite(ui.view.screenToWorld(io.MousePos) + ui.drag.grab_offset_m);
                const Polygon* now = outline(doc.scene(), which);
                if (now && !((*now)[i] == target)) {
                    bool moved = false;
                    doc.edit(outlinePart(which), [&](Scene& s) { moved = move_vertex(s, which, vertex, target); });
                    if (!moved) {
                        ui.status =
                            "A vertex cannot go there: " + outlineName(doc.scene(), which) + " would cross itself";
                    }
                }
            }
            if (ImGui::IsItemHovered() && !ImGui::IsItemActive()) {
                ImGui::SetTooltip("Drag to move, Delete to remove; double-click an edge to add a vertex");
            }
            ImGui::PopID();
        }
        const Polygon* now = outline(doc.scene(), which);
        const ImVec2 q = now && i < now->size() ? ui.view.worldToScreen((*now)[i]) : p;
        const bool picked = ui.selection.vertex == vertex;
        const float r = kKnobPx + (hot ? 1.5f : 0.0f);
        draw->AddRectFilled(ImVec2(q.x - r - 1.5f, q.y - r - 1.5f), ImVec2(q.x + r + 1.5f, q.y + r + 1.5f), colours::kHalo);
        draw->AddRectFilled(ImVec2(q.x - r, q.y - r), ImVec2(q.x + r, q.y + r),
                            picked ? IM_COL32(255, 214, 90, 255) : IM_COL32(255, 255, 255, 255));
    }
    ImGui::PopID();
}

bool outlineClick(Document& doc, CanvasState& ui, OutlineMove& move, Vec2 world_m, bool double_click) {
    const Scene& scene = doc.scene();
    const double pick_m = ui.view.metresFromPixels(kPickPx);
    if (double_click) {
        if (!selectedOutline(ui)) return false;
        const int which = ui.selection.index;
        const Polygon* vertices = outline(scene, which);
        if (vertices == nullptr) return false;
        double distance_m = 0.0;
        Vec2 on_edge;
        const int edge = nearestEdge(*vertices, world_m, distance_m, on_edge);
        if (edge < 0 || distance_m > pick_m) return false;
        bool inserted = false;
        doc.edit(outlinePart(which), [&](Scene& s) { inserted = insert_vertex(s, which, edge + 1, on_edge); });
        if (inserted) {
            ui.selection.vertex = edge + 1;
        } else {
            ui.status = "No vertex added: " + outlineName(scene, which) + " holds its most vertices or would cross itself";
        }
        return true;
    }
    // A barrier under the cursor, the last drawn (on top) first; a press on one
    // selects it and may drag it.
    for (int i = static_cast<int>(scene.barriers.size()) - 1; i >= 0; --i) {
        if (!point_in_polygon(world_m, scene.barriers[i].vertices)) continue;
        pickItem(ui, outlineSelection(i), ImGui::GetIO().KeyShift);
        // Shift+click may have taken it out of the selection: then no drag.
        if (ui.selection.kind == ItemKind::Outline && ui.selection.index == i) {
            move = {true, world_m};
        } else {
            move = OutlineMove{};
        }
        return true;
    }
    if (scene.site.boundary) {
        double distance_m = 0.0;
        Vec2 on_edge;
        if (nearestEdge(*scene.site.boundary, world_m, distance_m, on_edge) >= 0 && distance_m <= pick_m) {
            ui.selection = outlineSelection(kBoundary);
            return true;
        }
    }
    return false;
}

void outlineDrag(Document& doc, CanvasState& ui, OutlineMove& move, bool background_active) {
    if (!move.active) return;
    if (!background_active || !ImGui::IsMouseDown(ImGuiMouseButton_Left) || !selectedOutline(ui) ||
        ui.selection.index == kBoundary) {
        move = OutlineMove{};
        return;
    }
    const Vec2 cursor_m = ui.view.screenToWorld(ImGui::GetIO().MousePos);
    const Vec2 by_m = cursor_m - move.last_m;
    if (by_m.x_m == 0.0 && by_m.y_m == 0.0) return;
    const int which = ui.selection.index;
    bool moved = false;
    doc.edit(kBarriersPart, [&](Scene& s) { moved = move_outline(s, which, by_m); });
    if (!moved) return;
    move.last_m = cursor_m;
    moveOthersBy(doc, ui, ui.selection, by_m);
}

}  // namespace haulpath::ui
