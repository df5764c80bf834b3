// The arrow keys on the selection, and Ctrl snapping a dragged point, through
// the UI with no display: the moves in metres and degrees a planner types
// with, one undo step each.
#include <doctest/doctest.h>

#include <cmath>

#include "haulpath/scene/calibration.h"
#include "haulpath/scene/outline_edits.h"
#include "haulpath/scene/scene_edits.h"
#include "canvas/tools/multi_select.h"
#include "ui_harness.h"

namespace {

using namespace haulpath;
using haulpath::test::screenOf;
using haulpath::test::SmallSite;
using haulpath::test::UiHarness;
namespace keys = haulpath::ui::keys;

const Pose& dumpPose(const UiHarness& h) { return h.state.doc.scene().dumps.at(0).pose; }

}  // namespace

TEST_CASE("arrows move the selected point 0.1 m, 1 m with Shift, 10 m with Ctrl; Alt turns it 1 or 15 degrees") {
    SmallSite site;
    UiHarness h(site.path);
    h.click(screenOf(h, dumpPose(h)));
    REQUIRE(h.state.ui.selection.kind == ui::ItemKind::Dump);
    const Pose start = dumpPose(h);
    const std::size_t steps = h.state.doc.undoCount();

    h.tapKey(keys::kRight);
    CHECK(dumpPose(h).x_m == start.x_m + 0.1);
    CHECK(dumpPose(h).y_m == start.y_m);
    h.setShift(true);
    h.tapKey(keys::kUp);
    h.setShift(false);
    CHECK(dumpPose(h).y_m == start.y_m + 1.0);
    h.setCtrl(true);
    h.tapKey(keys::kLeft);
    h.tapKey(keys::kDown);
    h.setCtrl(false);
    CHECK(dumpPose(h).x_m == doctest::Approx(start.x_m + 0.1 - 10.0).epsilon(1e-12));
    CHECK(dumpPose(h).y_m == doctest::Approx(start.y_m + 1.0 - 10.0).epsilon(1e-12));
    CHECK(dumpPose(h).heading_rad == start.heading_rad);

    // Bearings: Right turns clockwise.
    const double bearing_deg = bearing_deg_from_heading(start.heading_rad);
    h.setAlt(true);
    h.tapKey(keys::kRight);
    CHECK(bearing_deg_from_heading(dumpPose(h).heading_rad) == doctest::Approx(bearing_deg + 1.0).epsilon(1e-9));
    h.setShift(true);
    h.tapKey(keys::kLeft);
    h.tapKey(keys::kLeft);
    h.setShift(false);
    h.setAlt(false);
    CHECK(bearing_deg_from_heading(dumpPose(h).heading_rad) == doctest::Approx(bearing_deg + 1.0 - 30.0).epsilon(1e-9));
    CHECK(dumpPose(h).x_m == doctest::Approx(start.x_m - 9.9).epsilon(1e-12));

    // One undo step a press: seven presses, seven undos back to the start.
    CHECK(h.state.doc.undoCount() == steps + 7);
    for (int i = 0; i < 7; ++i) h.state.doc.undo();
    CHECK(dumpPose(h) == start);
}

TEST_CASE("arrows move a selected barrier, or one of its vertices; nothing moves while a field is typed in") {
    SmallSite site;
    UiHarness h(site.path);
    h.state.doc.edit(ui::kBarriersPart, [](Scene& s) {
        add_barrier(s, "Bund", BarrierKind::Berm, {{50, 50}, {70, 50}, {70, 60}, {50, 60}});
    });
    h.state.ui.selection = ui::outlineSelection(0);
    h.frame();
    h.setShift(true);
    h.tapKey(keys::kRight);
    h.setShift(false);
    const Polygon& moved = h.state.doc.scene().barriers.at(0).vertices;
    CHECK(moved[0] == Vec2{51.0, 50.0});
    CHECK(moved[2] == Vec2{71.0, 60.0});

    h.state.ui.selection = ui::outlineSelection(0, 2);
    h.frame();
    h.tapKey(keys::kDown);
    CHECK(h.state.doc.scene().barriers.at(0).vertices[2].y_m == doctest::Approx(59.9).epsilon(1e-12));
    CHECK(h.state.doc.scene().barriers.at(0).vertices[1] == Vec2{71.0, 50.0});

    // A typed field takes the arrows for its caret.
    h.state.ui.selection = ui::Selection{};
    h.click(screenOf(h, dumpPose(h)));
    const Pose before = dumpPose(h);
    h.click(h.widgetCentre("inspector.x"));
    h.tapKey(keys::kLeft);
    CHECK(dumpPose(h) == before);
}

TEST_CASE("an arrow on the rule's reverse point pins it, moved, facing as the rule would there") {
    SmallSite site;  // the dump at the origin, trucks leaving it southward
    UiHarness h(site.path);
    const Pose optimal = h.state.doc.solution().routes.at(0).reverse.reverse_point;
    h.click(screenOf(h, optimal));
    REQUIRE(h.state.ui.selection.kind == ui::ItemKind::ReversePoint);
    REQUIRE_FALSE(h.state.doc.scene().route_settings("West", "Front"));
    h.setCtrl(true);
    h.tapKey(keys::kDown);
    h.setCtrl(false);
    const RouteSettings* route = h.state.doc.scene().route_settings("West", "Front");
    REQUIRE(route);
    REQUIRE(route->reverse_point.has_value());
    CHECK(route->reverse_point->x_m == doctest::Approx(optimal.x_m).epsilon(1e-12));
    CHECK(route->reverse_point->y_m == doctest::Approx(optimal.y_m - 10.0).epsilon(1e-12));
    const std::optional<Pose> rule =
        reverse_point_following_rule(h.state.doc.scene(), "West", "Front", route->reverse_point->position());
    REQUIRE(rule);
    CHECK(route->reverse_point->heading_rad == rule->heading_rad);
}

TEST_CASE("Ctrl while dragging puts the point onto another point nearby, or else onto the grid") {
    SmallSite site;
    UiHarness h(site.path);
    const Pose entry = h.state.doc.scene().pairs.at(0).entry;
    // Dragged into open ground: onto the grid's finest step as drawn.
    const ImVec2 from = screenOf(h, dumpPose(h));
    h.moveTo(from);
    h.press();
    h.setCtrl(true);
    h.moveTo(ImVec2(from.x + 150.0f, from.y - 120.0f));
    h.moveTo(ImVec2(from.x + 157.0f, from.y - 113.0f));
    h.release();
    h.setCtrl(false);
    const double step_m = h.state.ui.drag.grid_step_m;
    REQUIRE(step_m > 0.0);
    const Pose snapped = dumpPose(h);
    CHECK(std::fabs(std::remainder(snapped.x_m, step_m)) < 1e-9 * step_m);
    CHECK(std::fabs(std::remainder(snapped.y_m, step_m)) < 1e-9 * step_m);

    // Dragged to 4 px from the entry: onto it, exactly.
    const ImVec2 near_entry = screenOf(h, entry);
    h.moveTo(screenOf(h, dumpPose(h)));
    h.press();
    h.setCtrl(true);
    h.moveTo(ImVec2(near_entry.x + 3.0f, near_entry.y - 2.5f));
    h.moveTo(ImVec2(near_entry.x + 4.0f, near_entry.y - 2.0f));
    h.release();
    h.setCtrl(false);
    CHECK(dumpPose(h).x_m == entry.x_m);
    CHECK(dumpPose(h).y_m == entry.y_m);
}

TEST_CASE("clicking the same spot again picks the next knob stacked there, then the first again") {
    SmallSite site;
    UiHarness h(site.path);
    // The dump put exactly on the entry: two knobs under one cursor.
    const Pose entry = h.state.doc.scene().pairs.at(0).entry;
    h.state.doc.edit(ui::kDumpsPart, [&](Scene& s) { s.dumps[0].pose = Pose{entry.x_m, entry.y_m, s.dumps[0].pose.heading_rad}; });
    h.frame();
    const ImVec2 at = screenOf(h, entry);
    h.moveTo(at);
    h.click(at);
    const ui::ItemKind first = h.state.ui.selection.kind;
    CHECK((first == ui::ItemKind::Entry || first == ui::ItemKind::Dump));
    h.click(at);
    const ui::ItemKind second = h.state.ui.selection.kind;
    CHECK((second == ui::ItemKind::Entry || second == ui::ItemKind::Dump));
    CHECK(second != first);
    h.click(at);
    CHECK(h.state.ui.selection.kind == first);
    // Nothing moved: clicks, not drags.
    CHECK(h.state.doc.scene().pairs.at(0).entry == entry);
    CHECK(h.state.doc.scene().dumps.at(0).pose.position() == entry.position());

    // Their names are stacked, not drawn over each other.
    const auto& labels = h.state.ui.labels_placed;
    for (std::size_t i = 0; i < labels.size(); ++i)
        for (std::size_t j = i + 1; j < labels.size(); ++j) {
            const bool overlap = labels[i].min.x < labels[j].max.x && labels[j].min.x < labels[i].max.x &&
                                 labels[i].min.y < labels[j].max.y && labels[j].min.y < labels[i].max.y;
            CHECK_FALSE(overlap);
        }
}

TEST_CASE("Ctrl+D duplicates the selected dump or barrier beside it, selects the copy, one undo step") {
    SmallSite site;
    UiHarness h(site.path);
    h.click(screenOf(h, dumpPose(h)));
    REQUIRE(h.state.ui.selection.kind == ui::ItemKind::Dump);
    const std::size_t steps = h.state.doc.undoCount();
    h.setCtrl(true);
    h.tapKey(keys::kD);
    h.setCtrl(false);
    const auto& dumps = h.state.doc.scene().dumps;
    REQUIRE(dumps.size() == 2);
    CHECK(h.state.ui.selection.kind == ui::ItemKind::Dump);
    CHECK(h.state.ui.selection.index == 1);
    // 40 px south-east of the original, on the screen as drawn.
    const double d_m = h.state.ui.view.metresFromPixels(40.0);
    CHECK(dumps[1].pose.x_m == doctest::Approx(dumps[0].pose.x_m + d_m));
    CHECK(dumps[1].pose.y_m == doctest::Approx(dumps[0].pose.y_m - d_m));
    CHECK(h.state.doc.undoCount() == steps + 1);
    // A route to the copy is solved on the same frame.
    CHECK(h.state.doc.solution().routes.size() == 2);
    h.state.doc.undo();
    CHECK(h.state.doc.scene().dumps.size() == 1);

    h.state.doc.edit(ui::kBarriersPart, [](Scene& s) {
        add_barrier(s, "Bund", BarrierKind::Berm, {{50, 50}, {70, 50}, {70, 60}, {50, 60}});
    });
    h.state.ui.selection = ui::outlineSelection(0);
    h.frame();
    h.setCtrl(true);
    h.tapKey(keys::kD);
    h.setCtrl(false);
    REQUIRE(h.state.doc.scene().barriers.size() == 2);
    CHECK(h.state.ui.selection.kind == ui::ItemKind::Outline);
    CHECK(h.state.ui.selection.index == 1);
    // Nothing to copy: a message, no change.
    h.state.ui.selection = ui::Selection{};
    h.setCtrl(true);
    h.tapKey(keys::kD);
    h.setCtrl(false);
    CHECK(h.state.doc.scene().barriers.size() == 2);
    CHECK(h.state.ui.status.rfind("Nothing to duplicate", 0) == 0);
}

TEST_CASE("F zooms to the selection, with room round a point; Home fits the site again") {
    SmallSite site;
    UiHarness h(site.path);
    const double fitted = h.state.ui.view.pixelsPerMetre();
    h.click(screenOf(h, dumpPose(h)));
    h.tapKey(keys::kF);
    const ui::View& view = h.state.ui.view;
    CHECK(view.pixelsPerMetre() > fitted);
    const ImVec2 at = view.worldToScreen(dumpPose(h).position());
    CHECK(at.x == doctest::Approx(view.origin().x + 0.5f * view.size().x).epsilon(0.01));
    // Two turning radii either way stay in view.
    const double room_m = 2.0 * h.state.doc.scene().truck.turning_radius_m;
    CHECK(view.pixelsFromMetres(2.0 * room_m) <= std::min(view.size().x, view.size().y));
    h.tapKey(keys::kHome);
    CHECK(view.pixelsPerMetre() == doctest::Approx(fitted));
}

TEST_CASE("Shift+click selects several points; a drag of one moves them all, as one undo step") {
    SmallSite site;
    UiHarness h(site.path);
    const Pose entry = h.state.doc.scene().pairs.at(0).entry;
    const Pose dump = dumpPose(h);
    h.click(screenOf(h, entry));
    h.setShift(true);
    h.click(screenOf(h, dump));
    h.setShift(false);
    REQUIRE(h.state.ui.selection.kind == ui::ItemKind::Dump);
    REQUIRE(h.state.ui.group.size() == 1);
    CHECK(h.state.ui.group[0].kind == ui::ItemKind::Entry);

    const std::size_t steps = h.state.doc.undoCount();
    const ImVec2 from = screenOf(h, dump);
    h.drag(from, ImVec2(from.x + 30.0f, from.y - 12.0f));
    const double px_m = 1.0 / h.state.ui.view.pixelsPerMetre();
    const Pose moved_dump = dumpPose(h), moved_entry = h.state.doc.scene().pairs.at(0).entry;
    CHECK(moved_dump.x_m - dump.x_m == doctest::Approx(30.0 * px_m).epsilon(1e-6));
    CHECK(moved_entry.x_m - entry.x_m == doctest::Approx(moved_dump.x_m - dump.x_m).epsilon(1e-9));
    CHECK(moved_entry.y_m - entry.y_m == doctest::Approx(moved_dump.y_m - dump.y_m).epsilon(1e-9));
    CHECK(moved_entry.heading_rad == entry.heading_rad);
    CHECK(h.state.doc.undoCount() == steps + 1);
    h.state.doc.undo();
    CHECK(h.state.doc.scene().pairs.at(0).entry == entry);
    CHECK(dumpPose(h) == dump);

    // Shift+click on one of them takes it out again.
    h.frame();
    h.setShift(true);
    h.click(screenOf(h, entry));
    h.setShift(false);
    CHECK(h.state.ui.group.empty());
    CHECK(h.state.ui.selection.kind == ui::ItemKind::Dump);
}

TEST_CASE("a box dragged over empty canvas selects the points inside; the arrows move them together") {
    SmallSite site;
    UiHarness h(site.path);
    const Pose entry = h.state.doc.scene().pairs.at(0).entry, exit = h.state.doc.scene().pairs.at(0).exit;
    // Zoomed out, so that open ground lies round the site.
    ui::View& view = h.state.ui.view;
    view.zoomAt(ImVec2(view.origin().x + 0.5f * view.size().x, view.origin().y + 0.5f * view.size().y), 0.5);
    h.frame();
    // A box round the West pair (entry and exit), starting in open ground
    // south-west of them, clear of the dump and the paths.
    const ImVec2 a = screenOf(h, Pose{std::min(entry.x_m, exit.x_m) - 25.0, std::min(entry.y_m, exit.y_m) - 25.0, 0.0});
    const ImVec2 b = screenOf(h, Pose{std::max(entry.x_m, exit.x_m) + 12.0, std::max(entry.y_m, exit.y_m) + 12.0, 0.0});
    h.drag(a, b);
    const std::size_t selected = 1 + h.state.ui.group.size();
    CHECK(selected == 2);
    CHECK(ui::isInSelection(h.state.ui, ui::pointSelection(ui::ItemKind::Entry, 0)));
    const std::size_t steps = h.state.doc.undoCount();
    h.setShift(true);
    h.tapKey(keys::kUp);
    h.setShift(false);
    CHECK(h.state.doc.scene().pairs.at(0).entry.y_m == entry.y_m + 1.0);
    CHECK(h.state.doc.scene().pairs.at(0).exit.y_m == exit.y_m + 1.0);
    CHECK(dumpPose(h).y_m == 0.0);
    CHECK(h.state.doc.undoCount() == steps + 1);
}

TEST_CASE("Home fits the layout as well as the site image: a dump placed far off the image is in view") {
    UiHarness h(std::string(HAULPATH_ASSETS_DIR) + "/demo/demo.json");
    REQUIRE(h.state.site_image.width_px > 0);
    h.state.doc.edit(ui::kAllParts, [](Scene& s) { s.dumps[0].pose.x_m = 900.0; s.dumps[0].pose.y_m = -700.0; });
    h.frame();
    h.tapKey(keys::kHome);
    const ui::View& view = h.state.ui.view;
    const auto inView = [&](Vec2 p) {
        const ImVec2 at = view.worldToScreen(p);
        return at.x >= view.origin().x && at.x <= view.origin().x + view.size().x && at.y >= view.origin().y &&
               at.y <= view.origin().y + view.size().y;
    };
    CHECK(inView(dumpPose(h).position()));
    // The image's four corners too.
    const Calibration& c = h.state.doc.scene().site.calibration;
    const double w = h.state.site_image.width_px, ih = h.state.site_image.height_px;
    for (const auto& [x, y] : {std::pair{0.0, 0.0}, std::pair{w, 0.0}, std::pair{w, ih}, std::pair{0.0, ih}})
        CHECK(inView(world_from_image_pixel(c, x, y)));
    for (const RouteResult& r : h.state.doc.solution().routes)
        for (const Section& s : r.turntable.sections) CHECK(inView(s.path.end_pose().position()));
}

TEST_CASE("the status line no longer speaks of an edit once it is undone, and says what is left") {
    SmallSite site;
    UiHarness h(site.path);
    h.click(screenOf(h, dumpPose(h)));
    h.setCtrl(true);
    h.tapKey(keys::kD);
    h.setCtrl(false);
    REQUIRE(h.state.doc.scene().dumps.size() == 2);
    const std::string said = h.state.ui.status;
    REQUIRE_FALSE(said.empty());
    const std::size_t steps = h.state.doc.undoCount();
    h.setCtrl(true);
    h.tapKey(keys::kZ);
    h.setCtrl(false);
    CHECK(h.state.doc.scene().dumps.size() == 1);
    REQUIRE(steps == 1);  // the duplicate was the site's only edit
    CHECK(h.state.ui.status == "Undone; nothing more to undo");
    CHECK(h.state.ui.status.find(said) == std::string::npos);
    h.setCtrl(true);
    h.setShift(true);
    h.tapKey(keys::kZ);
    h.setShift(false);
    h.setCtrl(false);
    CHECK(h.state.doc.scene().dumps.size() == 2);
    CHECK(h.state.ui.status == "Redone; nothing more to redo");
}
