// Barriers and the boundary edited on the canvas with no display: the
// "+ Barrier" tool's clicks and keys, a vertex dragged, inserted and deleted,
// a barrier moved whole, each one undo step, and a conflict found on the frame.
#include <doctest/doctest.h>

#include "haulpath/scene/outline_edits.h"
#include "canvas/tools/outline_editing.h"
#include <algorithm>
#include <cmath>
#include <vector>

#include "ui_harness.h"

namespace {

using haulpath::Polygon;
using haulpath::Vec2;
using haulpath::test::SmallSite;
using haulpath::test::UiHarness;
namespace ui = haulpath::ui;
namespace keys = haulpath::ui::keys;

ImVec2 screen(const UiHarness& h, Vec2 p) { return h.state.ui.view.worldToScreen(p); }
Vec2 world(const UiHarness& h, ImVec2 p) { return h.state.ui.view.screenToWorld(p); }

// A spot of the canvas away from the small site's points and paths: of a
// grid over the canvas's right half, the one farthest from every knob and
// every path point, whatever the fitted view.
Vec2 freeSpot(UiHarness& h) {
    std::vector<Vec2> taken;
    const haulpath::Scene& scene = h.state.doc.scene();
    for (const auto& pair : scene.pairs) taken.insert(taken.end(), {pair.entry.position(), pair.exit.position()});
    for (const auto& dump : scene.dumps) taken.push_back(dump.pose.position());
    for (const auto& route : h.state.doc.solution().routes) {
        taken.push_back(route.reverse.reverse_point.position());
        for (const auto* variant : {&route.turntable, &route.reverse})
            for (const auto& section : variant->sections)
                for (const auto& p : section.path.sample(2.0)) taken.push_back(p.position());
    }
    const ImVec2 o = h.state.ui.view.origin(), size = h.state.ui.view.size();
    Vec2 best;
    double best_px = -1.0;
    for (float fx = 0.55f; fx <= 0.86f; fx += 0.05f) {
        for (float fy = 0.2f; fy <= 0.81f; fy += 0.05f) {
            // Whole pixels: ImGui rounds the mouse position to them.
            const ImVec2 at(std::round(o.x + fx * size.x), std::round(o.y + fy * size.y));
            double nearest_px = 1e30;
            for (const Vec2& t : taken) {
                const ImVec2 s = screen(h, t);
                nearest_px = std::min(nearest_px, static_cast<double>(std::hypot(s.x - at.x, s.y - at.y)));
            }
            if (nearest_px > best_px) {
                best_px = nearest_px;
                best = world(h, at);
            }
        }
    }
    return best;
}

// Two clicks within the double-click time, as a user's double click.
void doubleClick(UiHarness& h, ImVec2 p) {
    h.click(p);
    h.click(p);
}

// A square barrier drawn with the tool, 2 x 40 px wide.
std::vector<ImVec2> drawSquare(UiHarness& h, Vec2 centre_m) {
    const double half_m = h.state.ui.view.metresFromPixels(40.0);
    ui::beginOutline(h.state.ui, h.state.ui.outline_tool, false);
    h.frame();
    std::vector<ImVec2> corners;
    for (Vec2 c : {Vec2{-1, -1}, Vec2{1, -1}, Vec2{1, 1}, Vec2{-1, 1}}) {
        corners.push_back(screen(h, {centre_m.x_m + c.x_m * half_m, centre_m.y_m + c.y_m * half_m}));
    }
    for (std::size_t i = 0; i + 1 < corners.size(); ++i) h.click(corners[i]);
    doubleClick(h, corners.back());
    return corners;
}

}  // namespace

TEST_CASE("+ Barrier: each click a vertex, a double click closes it, one undo step") {
    SmallSite site;
    UiHarness h(site.path);
    const std::size_t steps = h.state.doc.undoCount();
    const std::vector<ImVec2> corners = drawSquare(h, freeSpot(h));
    const auto& barriers = h.state.doc.scene().barriers;
    REQUIRE(barriers.size() == 1);
    CHECK(barriers[0].name == "Barrier 1");
    REQUIRE(barriers[0].vertices.size() == 4);
    for (std::size_t i = 0; i < 4; ++i) {
        CHECK(barriers[0].vertices[i].x_m == doctest::Approx(world(h, corners[i]).x_m));
        CHECK(barriers[0].vertices[i].y_m == doctest::Approx(world(h, corners[i]).y_m));
    }
    CHECK_FALSE(h.state.ui.outline_tool.active);
    CHECK(h.state.ui.selection.kind == ui::ItemKind::Outline);
    CHECK(h.state.ui.selection.index == 0);
    CHECK(h.state.doc.undoCount() == steps + 1);
    // Now every route is checked against it.
    CHECK(h.state.doc.solution().routes.at(0).turntable.clearance.checked);
    h.state.doc.undo();
    CHECK(h.state.doc.scene().barriers.empty());
}

TEST_CASE("the tool: Esc drops the outline, Backspace takes a vertex back, a crossing outline is refused") {
    SmallSite site;
    UiHarness h(site.path);
    ui::beginOutline(h.state.ui, h.state.ui.outline_tool, false);
    h.frame();
    const Vec2 c = freeSpot(h);
    const double d = h.state.ui.view.metresFromPixels(40.0);
    h.click(screen(h, c));
    h.click(screen(h, {c.x_m + d, c.y_m}));
    h.tapKey(keys::kBackspace);
    CHECK(h.state.ui.outline_tool.vertices.size() == 1);
    h.tapKey(keys::kEscape);
    CHECK_FALSE(h.state.ui.outline_tool.active);
    CHECK(h.state.doc.scene().barriers.empty());

    // A bow tie: Enter does not close it, and says why.
    ui::beginOutline(h.state.ui, h.state.ui.outline_tool, false);
    h.frame();
    for (Vec2 p : {Vec2{0, 0}, Vec2{d, d}, Vec2{d, 0}, Vec2{0, d}}) h.click(screen(h, {c.x_m + p.x_m, c.y_m + p.y_m}));
    h.tapKey(keys::kEnter);
    CHECK(h.state.ui.outline_tool.active);
    CHECK(h.state.doc.scene().barriers.empty());
    CHECK(h.state.ui.status.find("Not closed") == 0);
    CHECK(h.state.ui.status.find("cross") != std::string::npos);
    // Two vertices are not an outline either.
    h.tapKey(keys::kBackspace);
    h.tapKey(keys::kBackspace);
    h.tapKey(keys::kEnter);
    CHECK(h.state.ui.status.find("three vertices") != std::string::npos);
    CHECK(h.state.ui.outline_tool.active);
}

TEST_CASE("a vertex dragged moves by the cursor's metres; across the outline it stays and says why") {
    SmallSite site;
    UiHarness h(site.path);
    drawSquare(h, freeSpot(h));
    const double px_per_m = h.state.ui.view.pixelsPerMetre();
    const Vec2 before = h.state.doc.scene().barriers[0].vertices[2];
    const std::size_t steps = h.state.doc.undoCount();
    const ImVec2 from = screen(h, before);
    h.drag(from, ImVec2(from.x + 30.0f, from.y - 15.0f));
    const Vec2 after = h.state.doc.scene().barriers[0].vertices[2];
    CHECK(after.x_m - before.x_m == doctest::Approx(30.0 / px_per_m).epsilon(1e-6));
    CHECK(after.y_m - before.y_m == doctest::Approx(15.0 / px_per_m).epsilon(1e-6));
    CHECK(h.state.doc.undoCount() == steps + 1);
    CHECK(h.state.ui.selection.vertex == 2);

    // Dragged past the opposite edge, level with its middle: the edge from
    // vertex 1 would cross it.
    const Vec2 opposite = h.state.doc.scene().barriers[0].vertices[0];
    const double side_m = h.state.doc.scene().barriers[0].vertices[1].x_m - opposite.x_m;
    const ImVec2 target = screen(h, {opposite.x_m - side_m, opposite.y_m + 0.5 * side_m});
    h.drag(screen(h, after), target, 24);
    const Polygon& now = h.state.doc.scene().barriers[0].vertices;
    CHECK_FALSE(haulpath::polygon_problem(now).has_value());
    CHECK(h.state.ui.status.find("would cross itself") != std::string::npos);
}

TEST_CASE("a double click on an edge inserts a vertex there; Delete removes it, then the barrier") {
    SmallSite site;
    UiHarness h(site.path);
    drawSquare(h, freeSpot(h));
    const Polygon square = h.state.doc.scene().barriers[0].vertices;
    const Vec2 mid{0.5 * (square[0].x_m + square[1].x_m), 0.5 * (square[0].y_m + square[1].y_m)};
    // Past the double-click time since the last click of the drawing.
    h.moveTo(ImVec2(5.0f, 500.0f));
    for (int i = 0; i < 30; ++i) h.frame();
    doubleClick(h, screen(h, mid));
    const Polygon& grown = h.state.doc.scene().barriers[0].vertices;
    REQUIRE(grown.size() == 5);
    CHECK(grown[1].x_m == doctest::Approx(mid.x_m).epsilon(1e-3));
    CHECK(grown[1].y_m == doctest::Approx(mid.y_m).epsilon(1e-3));
    CHECK(h.state.ui.selection.vertex == 1);

    h.tapKey(keys::kDelete);
    CHECK(h.state.doc.scene().barriers[0].vertices == square);
    CHECK(h.state.ui.selection.kind == ui::ItemKind::Outline);
    CHECK(h.state.ui.selection.vertex == -1);
    h.tapKey(keys::kDelete);
    CHECK(h.state.doc.scene().barriers.empty());
    CHECK(h.state.ui.selection.kind == ui::ItemKind::None);
}

TEST_CASE("a barrier dragged by its inside moves whole, in one undo step") {
    SmallSite site;
    UiHarness h(site.path);
    drawSquare(h, freeSpot(h));
    const Polygon before = h.state.doc.scene().barriers[0].vertices;
    const std::size_t steps = h.state.doc.undoCount();
    const double px_per_m = h.state.ui.view.pixelsPerMetre();
    const ImVec2 from = screen(h, {0.5 * (before[0].x_m + before[2].x_m), 0.5 * (before[0].y_m + before[2].y_m)});
    h.drag(from, ImVec2(from.x - 40.0f, from.y + 20.0f), 10);
    const Polygon& after = h.state.doc.scene().barriers[0].vertices;
    for (std::size_t i = 0; i < before.size(); ++i) {
        CHECK(after[i].x_m - before[i].x_m == doctest::Approx(-40.0 / px_per_m).epsilon(1e-6));
        CHECK(after[i].y_m - before[i].y_m == doctest::Approx(-20.0 / px_per_m).epsilon(1e-6));
    }
    CHECK(h.state.doc.undoCount() == steps + 1);
}

TEST_CASE("a barrier drawn across a path is a conflict on that frame, the costs still given") {
    SmallSite site;
    UiHarness h(site.path);
    // The paths as the rules draw them, barriers or not.
    h.state.doc.edit(ui::kAllParts, [](haulpath::Scene& s) { s.solver.avoid_barriers = false; });
    h.frame();
    const auto& route = h.state.doc.solution().routes.at(0);
    const double time_s = route.turntable.time_s;
    // Across the turntable path's inbound section, halfway.
    const haulpath::Path& inbound = route.turntable.sections.at(0).path;
    const haulpath::Pose mid = inbound.pose_at(0.5 * inbound.length_m());
    drawSquare(h, mid.position());
    const auto& solved = h.state.doc.solution().routes.at(0);
    CHECK_FALSE(solved.turntable.clearance.ok());
    CHECK(solved.turntable.clearance.min_m == 0.0);
    CHECK(solved.turntable.clearance.conflicts.at(0).obstacle_name == "Barrier 1");
    CHECK(solved.turntable.time_s == doctest::Approx(time_s));
}

TEST_CASE("a barrier drawn across a path: by default the path goes round it on that frame") {
    SmallSite site;
    UiHarness h(site.path);
    const auto& route = h.state.doc.solution().routes.at(0);
    const double length_m = route.turntable.length_m;
    const haulpath::Path& inbound = route.turntable.sections.at(0).path;
    const haulpath::Pose mid = inbound.pose_at(0.5 * inbound.length_m());
    drawSquare(h, mid.position());
    REQUIRE(h.state.doc.scene().barriers.size() == 1);
    const auto& solved = h.state.doc.solution().routes.at(0);
    CHECK(solved.error.empty());
    CHECK(solved.turntable.planning.status == haulpath::PlanStatus::Planned);
    CHECK(solved.turntable.clearance.ok());
    CHECK(solved.turntable.length_m > length_m);
}
