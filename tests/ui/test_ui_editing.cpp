// Editing through the UI with no display: drags, snapping, undo and redo,
// typed values, pinned reverse points across a save and a load.
#include <doctest/doctest.h>

#include <cmath>

#include "ui_harness.h"

namespace {

using haulpath::bearing_deg_from_heading;
using haulpath::Pose;
using haulpath::test::bearingKnobOf;
using haulpath::test::screenOf;
using haulpath::test::SmallSite;
using haulpath::test::UiHarness;
namespace ui = haulpath::ui;

}  // namespace

TEST_CASE("dragging a dump's knob moves it by the cursor's distance in world metres") {
    SmallSite site;
    UiHarness h(site.path);
    const Pose before = h.state.doc.scene().dumps[0].pose;
    const double px_per_m = h.state.ui.view.pixelsPerMetre();
    const ImVec2 from = screenOf(h, before);
    // Grab off-centre: the point must not jump to the cursor.
    const ImVec2 grab(from.x + 3.0f, from.y - 2.0f);
    h.drag(grab, ImVec2(grab.x + 80.0f, grab.y - 40.0f));
    const Pose after = h.state.doc.scene().dumps[0].pose;
    CHECK(after.x_m - before.x_m == doctest::Approx(80.0 / px_per_m).epsilon(1e-9));
    CHECK(after.y_m - before.y_m == doctest::Approx(40.0 / px_per_m).epsilon(1e-9));
    CHECK(after.heading_rad == before.heading_rad);
    CHECK(h.state.ui.selection.kind == ui::ItemKind::Dump);
    // The solution follows on the same frame.
    CHECK(h.state.doc.solution().routes.at(0).turntable.sections.at(0).path.end_pose().x_m ==
          doctest::Approx(after.x_m).epsilon(1e-6));
}

TEST_CASE("dragging the bearing knob turns the point; Shift snaps to 15 degrees") {
    SmallSite site;
    UiHarness h(site.path);
    const Pose before = h.state.doc.scene().dumps[0].pose;
    const ImVec2 centre = screenOf(h, before);
    // Towards bearing 37 degrees (clockwise from north, screen y down), on a
    // whole pixel as ImGui floors the cursor position.
    const double b_rad = 37.0 * 3.14159265358979323846 / 180.0;
    const ImVec2 target(std::round(centre.x + static_cast<float>(90.0 * std::sin(b_rad))),
                        std::round(centre.y - static_cast<float>(90.0 * std::cos(b_rad))));
    const double expected_deg =
        std::atan2(target.x - centre.x, -(target.y - centre.y)) * 180.0 / 3.14159265358979323846;

    h.drag(bearingKnobOf(h, before), target);
    const double free_deg = bearing_deg_from_heading(h.state.doc.scene().dumps[0].pose.heading_rad);
    CHECK(free_deg == doctest::Approx(expected_deg).epsilon(1e-4));
    CHECK(free_deg == doctest::Approx(37.0).epsilon(0.02));

    h.setShift(true);
    h.drag(bearingKnobOf(h, h.state.doc.scene().dumps[0].pose), target);
    h.setShift(false);
    CHECK(bearing_deg_from_heading(h.state.doc.scene().dumps[0].pose.heading_rad) == doctest::Approx(30.0).epsilon(1e-9));
    // Position untouched by turning.
    CHECK(h.state.doc.scene().dumps[0].pose.x_m == before.x_m);
    CHECK(h.state.doc.scene().dumps[0].pose.y_m == before.y_m);
}

TEST_CASE("a whole drag is one undo step; undo restores, redo reapplies") {
    SmallSite site;
    UiHarness h(site.path);
    const Pose before = h.state.doc.scene().pairs[0].entry;
    const std::size_t steps_before = h.state.doc.undoCount();
    const ImVec2 from = screenOf(h, before);
    h.drag(from, ImVec2(from.x + 50.0f, from.y + 20.0f), 12);
    const Pose moved = h.state.doc.scene().pairs[0].entry;
    REQUIRE(moved.x_m != before.x_m);
    CHECK(h.state.doc.undoCount() == steps_before + 1);
    CHECK(h.state.doc.dirty());

    h.moveTo(ImVec2(5.0f, 500.0f));
    h.setCtrl(true);
    h.tapKey(ui::keys::kZ);
    CHECK(h.state.doc.scene().pairs[0].entry.x_m == before.x_m);
    CHECK(h.state.doc.scene().pairs[0].entry.y_m == before.y_m);
    CHECK_FALSE(h.state.doc.dirty());

    h.setShift(true);
    h.tapKey(ui::keys::kZ);
    h.setShift(false);
    CHECK(h.state.doc.scene().pairs[0].entry.x_m == moved.x_m);

    h.tapKey(ui::keys::kZ);
    CHECK(h.state.doc.scene().pairs[0].entry.x_m == before.x_m);
    h.tapKey(ui::keys::kY);
    h.setCtrl(false);
    CHECK(h.state.doc.scene().pairs[0].entry.x_m == moved.x_m);
    CHECK(h.state.doc.scene().pairs[0].entry.y_m == moved.y_m);
}

TEST_CASE("a value typed in the inspector changes the scene, as one undo step") {
    SmallSite site;
    UiHarness h(site.path);
    h.click(screenOf(h, h.state.doc.scene().dumps[0].pose));
    REQUIRE(h.state.ui.selection.kind == ui::ItemKind::Dump);
    h.frame();
    const std::size_t steps_before = h.state.doc.undoCount();

    h.typeInto("inspector.x", "12.5");
    CHECK(h.state.doc.scene().dumps[0].pose.x_m == doctest::Approx(12.5));

    h.typeInto("inspector.bearing", "90");
    CHECK(bearing_deg_from_heading(h.state.doc.scene().dumps[0].pose.heading_rad) == doctest::Approx(90.0));
    CHECK(h.state.doc.undoCount() == steps_before + 2);

    h.moveTo(ImVec2(5.0f, 500.0f));
    h.setCtrl(true);
    h.tapKey(ui::keys::kZ);
    h.setCtrl(false);
    CHECK(bearing_deg_from_heading(h.state.doc.scene().dumps[0].pose.heading_rad) == doctest::Approx(180.0));
    CHECK(h.state.doc.scene().dumps[0].pose.x_m == doctest::Approx(12.5));
}

TEST_CASE("a dragged reverse point is pinned, survives save and load, and resets to optimal") {
    SmallSite site;
    UiHarness h(site.path);
    const auto& route = h.state.doc.solution().routes.at(0);
    REQUIRE_FALSE(route.reverse.reverse_point_pinned);
    const Pose optimal = route.reverse.reverse_point;
    const ImVec2 from = screenOf(h, optimal);
    h.drag(from, ImVec2(from.x - 30.0f, from.y + 25.0f));

    const auto* settings = h.state.doc.scene().route_settings("West", "Front");
    REQUIRE(settings);
    REQUIRE(settings->reverse_point.has_value());
    const Pose pinned = *settings->reverse_point;
    const double px_per_m = h.state.ui.view.pixelsPerMetre();
    CHECK(pinned.x_m - optimal.x_m == doctest::Approx(-30.0 / px_per_m).epsilon(1e-9));
    CHECK(pinned.y_m - optimal.y_m == doctest::Approx(-25.0 / px_per_m).epsilon(1e-9));
    CHECK(h.state.doc.solution().routes.at(0).reverse.reverse_point_pinned);

    const std::string saved = h.tempPath("pinned.json");
    REQUIRE(ui::saveProjectTo(h.state, saved));
    CHECK_FALSE(h.state.doc.dirty());
    REQUIRE(ui::openProject(h.state, saved));
    h.frame();
    const auto* loaded = h.state.doc.scene().route_settings("West", "Front");
    REQUIRE(loaded);
    REQUIRE(loaded->reverse_point.has_value());
    CHECK(loaded->reverse_point->x_m == pinned.x_m);
    CHECK(loaded->reverse_point->y_m == pinned.y_m);
    CHECK(loaded->reverse_point->heading_rad == doctest::Approx(pinned.heading_rad).epsilon(1e-12));
    CHECK(h.state.doc.solution().routes.at(0).reverse.reverse_point_pinned);

    // Select it and press "Reset to optimal".
    h.click(screenOf(h, *loaded->reverse_point));
    REQUIRE(h.state.ui.selection.kind == ui::ItemKind::ReversePoint);
    h.frame();
    h.click(h.widgetCentre("inspector.reset_reverse_point"));
    CHECK_FALSE(h.state.doc.scene().route_settings("West", "Front")->reverse_point.has_value());
    CHECK_FALSE(h.state.doc.solution().routes.at(0).reverse.reverse_point_pinned);
}

TEST_CASE("double-clicking a path section inserts a waypoint that the path then runs through") {
    SmallSite site;
    UiHarness h(site.path);
    h.state.ui.variant = ui::VariantShown::Turntable;
    h.frame();
    const haulpath::Section inbound = h.state.doc.solution().routes.at(0).turntable.sections.at(0);
    REQUIRE(inbound.kind == haulpath::SectionKind::Inbound);
    const auto samples = inbound.path.sample(1.0);
    const Pose on_path = samples[samples.size() / 2];
    const ImVec2 at = screenOf(h, on_path);
    h.click(at);
    h.click(at);

    const auto* settings = h.state.doc.scene().route_settings("West", "Front");
    REQUIRE(settings);
    REQUIRE(settings->waypoints.inbound_turntable.size() == 1);
    const Pose waypoint = settings->waypoints.inbound_turntable[0];
    const double tolerance_m = 8.0 / h.state.ui.view.pixelsPerMetre();
    CHECK(std::hypot(waypoint.x_m - on_path.x_m, waypoint.y_m - on_path.y_m) < tolerance_m);
    CHECK(h.state.ui.selection.kind == ui::ItemKind::Waypoint);
    // The waypoint sits on the old path with its heading, so the path is unchanged in shape
    // (the two parts of a shortest path are each the shortest between their ends) and its
    // form gains a '+'.
    const auto& new_inbound = h.state.doc.solution().routes.at(0).turntable.sections.at(0);
    CHECK(new_inbound.form.find('+') != std::string::npos);
    CHECK(new_inbound.path.length_m() == doctest::Approx(inbound.path.length_m()).epsilon(1e-6));
    CHECK(h.state.doc.scene().route_settings("West", "Front")->waypoints.inbound_reverse.empty());
}

TEST_CASE("a dump dragged or turned takes its pinned reverse points along, as one undo step") {
    SmallSite site;
    UiHarness h(site.path);
    // Pin West -> Front's reverse point where the rule put it.
    const Pose optimal = h.state.doc.solution().routes.at(0).reverse.reverse_point;
    const ImVec2 at = screenOf(h, optimal);
    h.drag(at, ImVec2(at.x + 1.0f, at.y));
    REQUIRE(h.state.doc.scene().route_settings("West", "Front")->reverse_point.has_value());
    const Pose pin = *h.state.doc.scene().route_settings("West", "Front")->reverse_point;
    const Pose dump = h.state.doc.scene().dumps[0].pose;
    const double reverse_m = h.state.doc.solution().routes.at(0).reverse.sections.at(1).path.length_m();
    const std::size_t steps = h.state.doc.undoCount();

    // The pin's offset from the dump, in the dump's own frame (ahead, left).
    const auto offset = [](const Pose& of, const Pose& from) {
        const double dx = of.x_m - from.x_m, dy = of.y_m - from.y_m;
        return std::pair{dx * std::cos(from.heading_rad) + dy * std::sin(from.heading_rad),
                         -dx * std::sin(from.heading_rad) + dy * std::cos(from.heading_rad)};
    };
    const auto [ahead_m, left_m] = offset(pin, dump);

    const ImVec2 from = screenOf(h, dump);
    h.drag(ImVec2(from.x + 2.0f, from.y), ImVec2(from.x + 72.0f, from.y - 30.0f));
    const Pose moved = h.state.doc.scene().dumps[0].pose;
    REQUIRE(moved.x_m != dump.x_m);
    const Pose carried = *h.state.doc.scene().route_settings("West", "Front")->reverse_point;
    CHECK(carried.x_m - pin.x_m == doctest::Approx(moved.x_m - dump.x_m).epsilon(1e-9));
    CHECK(carried.y_m - pin.y_m == doctest::Approx(moved.y_m - dump.y_m).epsilon(1e-9));
    CHECK(carried.heading_rad == doctest::Approx(pin.heading_rad).epsilon(1e-12));
    // The reverse in is the same manoeuvre, where the dump now is.
    CHECK(h.state.doc.solution().routes.at(0).reverse.sections.at(1).path.length_m() ==
          doctest::Approx(reverse_m).epsilon(1e-9));
    CHECK(h.state.doc.undoCount() == steps + 1);

    // Turned by its bearing knob: the pin turns about the dump with it.
    h.drag(bearingKnobOf(h, moved), screenOf(h, {moved.x_m + 30.0, moved.y_m, 0.0}));
    const Pose turned = h.state.doc.scene().dumps[0].pose;
    REQUIRE(std::fabs(turned.heading_rad - moved.heading_rad) > 0.1);
    const Pose swung = *h.state.doc.scene().route_settings("West", "Front")->reverse_point;
    const auto [ahead2_m, left2_m] = offset(swung, turned);
    CHECK(ahead2_m == doctest::Approx(ahead_m).epsilon(1e-9));
    CHECK(left2_m == doctest::Approx(left_m).epsilon(1e-9));
    CHECK(std::remainder(swung.heading_rad - turned.heading_rad - (pin.heading_rad - dump.heading_rad),
                         2.0 * 3.14159265358979323846) == doctest::Approx(0.0).epsilon(1e-9));
    CHECK(h.state.doc.solution().routes.at(0).reverse.sections.at(1).path.length_m() ==
          doctest::Approx(reverse_m).epsilon(1e-6));

    // One undo each: the dump and its pin back together.
    h.moveTo(ImVec2(5.0f, 500.0f));
    h.setCtrl(true);
    h.tapKey(ui::keys::kZ);
    h.tapKey(ui::keys::kZ);
    h.setCtrl(false);
    CHECK(h.state.doc.scene().dumps[0].pose.x_m == dump.x_m);
    CHECK(h.state.doc.scene().route_settings("West", "Front")->reverse_point->x_m == pin.x_m);
    CHECK(h.state.doc.scene().route_settings("West", "Front")->reverse_point->y_m == pin.y_m);
}

TEST_CASE("a dragged reverse point faces as the rule would, lined up with the dump, until its arrow is turned") {
    SmallSite site;  // the dump "Front" at the origin, trucks leaving it southward
    UiHarness h(site.path);
    const auto& route = h.state.doc.solution().routes.at(0);
    REQUIRE_FALSE(route.reverse.reverse_point_pinned);
    const double min_straight_m = h.state.doc.scene().solver.effective_min_reverse_straight_m();
    const auto pin = [&] { return *h.state.doc.scene().route_settings("West", "Front")->reverse_point; };
    const auto reverse_leg = [&] {
        for (const auto& section : h.state.doc.solution().routes.at(0).reverse.sections)
            if (section.kind == haulpath::SectionKind::Reverse) return section.path;
        FAIL("no reverse section");
        return haulpath::Path{};
    };

    // 40 m out on the dump's line (to the pixel): facing south within the
    // arc a pixel's offset asks for, and a straight back in.
    h.drag(screenOf(h, route.reverse.reverse_point), screenOf(h, Pose{0.0, -40.0, 0.0}));
    REQUIRE(h.state.doc.scene().route_settings("West", "Front")->reverse_point.has_value());
    CHECK(std::fabs(pin().x_m) <= 1.0 / h.state.ui.view.pixelsPerMetre());
    CHECK(bearing_deg_from_heading(pin().heading_rad) == doctest::Approx(180.0).epsilon(0.02));
    const auto lined = reverse_leg();
    REQUIRE_FALSE(lined.segments.empty());
    CHECK(lined.segments.back().steer == haulpath::Steer::Straight);
    CHECK(lined.length_m() == doctest::Approx(std::hypot(pin().x_m, pin().y_m)).epsilon(0.005));

    // 8 m to the side: turned so that an arc and a straight of at least the
    // minimum bring it in, not the old bearing's long loop.
    const Pose before = pin();
    h.drag(screenOf(h, before), screenOf(h, Pose{8.0, -40.0, 0.0}));
    const auto offset = reverse_leg();
    REQUIRE(offset.segments.size() == 2);
    CHECK(offset.segments[0].steer != haulpath::Steer::Straight);
    CHECK(offset.segments[1].steer == haulpath::Steer::Straight);
    CHECK(offset.segments[1].length_m >= min_straight_m - 1e-9);
    CHECK(offset.length_m() < 50.0);
    // Where the reverse ends, by the path's own geometry: on the dump, facing south.
    const Pose in = offset.end_pose();
    CHECK(std::hypot(in.x_m, in.y_m) < 1e-6);
    CHECK(bearing_deg_from_heading(in.heading_rad) == doctest::Approx(180.0).epsilon(1e-9));

    // The user turns its arrow: from then on a drag keeps their bearing.
    h.drag(bearingKnobOf(h, pin(), 30.0f), screenOf(h, Pose{pin().x_m + 20.0, pin().y_m - 5.0, 0.0}));
    const double turned_rad = pin().heading_rad;
    CHECK(std::fabs(haulpath::wrap_pi(turned_rad - before.heading_rad)) > 0.1);
    h.drag(screenOf(h, pin()), screenOf(h, Pose{pin().x_m - 3.0, pin().y_m - 6.0, 0.0}));
    CHECK(pin().heading_rad == turned_rad);
}
