// Scripted interaction through the shared UI, each frame rendered off-screen:
// every gesture asserts the scene and the solution, then that the frame draws
// them (each route in its colour along its new path, the handle where the
// point now is), so an edit that draws wrong fails too.
#include <doctest/doctest.h>

#include <cmath>

#include "canvas/tools/calibration_tools.h"
#include "document/route_colours.h"
#include "panels/site_canvas.h"
#include "widgets/colours.h"
#include "render_support.h"

namespace {

namespace ui = haulpath::ui;
using haulpath::bearing_deg_from_heading;
using haulpath::Pose;
using haulpath::test::bearingKnobOf;
using haulpath::test::colourNear;
using haulpath::test::HarnessRenderer;
using haulpath::test::Rgba8Image;
using haulpath::test::screenOf;
using haulpath::test::SmallSite;
using haulpath::test::UiHarness;

// The frame shows the solution: each route's path points, away from other
// marks, in the route's colour.
void checkFrameShowsSolution(UiHarness& h, const Rgba8Image& image) {
    ui::AppState& state = h.state;
    const ui::View& view = state.ui.view;
    std::vector<ImVec2> marks = haulpath::test::markPositions(view, state.doc.scene(), state.doc.solution());
    const auto overlay = haulpath::test::canvasOverlayMarks(view, state.doc.solution().routes.size());
    marks.insert(marks.end(), overlay.begin(), overlay.end());
    std::vector<ImU32> colours;
    for (int index : ui::routeColourIndices(state.ui.route_colours, state.doc.solution())) colours.push_back(ui::colours::route(index));
    const ImVec2 end(view.origin().x + view.size().x, view.origin().y + view.size().y);
    const auto checks = haulpath::test::checkRouteColours(image, view, state.doc.solution(), colours, state.ui.variant, marks,
                                                          view.origin(), end);
    for (std::size_t r = 0; r < checks.size(); ++r) {
        CAPTURE(r);
        CHECK(checks[r].probed >= 20);
        CHECK(checks[r].fraction() >= 0.9);
    }
}

// A point's knob is drawn where the point is.
void checkKnobAt(const Rgba8Image& image, ImVec2 at, ImU32 colour) { CHECK(colourNear(image, at, colour, 2, 30)); }

// Types a value and confirms it with Enter, as a user keys in a coordinate.
void enterInto(UiHarness& h, const std::string& field, const std::string& text) {
    h.typeInto(field, text);
}

}  // namespace

TEST_CASE("dragging a dump's position knob and its bearing knob, rendered") {
    SmallSite site;
    UiHarness h(site.path);
    HarnessRenderer renderer(h);
    const Pose before = h.state.doc.scene().dumps[0].pose;
    const double px_per_m = h.state.ui.view.pixelsPerMetre();
    const ImVec2 from = screenOf(h, before);
    h.drag(from, ImVec2(from.x + 60.0f, from.y + 30.0f));
    const Pose moved = h.state.doc.scene().dumps[0].pose;
    CHECK(moved.x_m - before.x_m == doctest::Approx(60.0 / px_per_m).epsilon(1e-9));
    CHECK(moved.y_m - before.y_m == doctest::Approx(-30.0 / px_per_m).epsilon(1e-9));
    const auto& inbound = h.state.doc.solution().routes.at(0).turntable.sections.at(0).path;
    CHECK(inbound.end_pose().x_m == doctest::Approx(moved.x_m).epsilon(1e-6));
    Rgba8Image image = renderer.frame();
    checkKnobAt(image, screenOf(h, moved), ui::colours::kDump);
    checkFrameShowsSolution(h, image);

    // Turn it to face east: the turntable now turns the truck another way.
    const double rotation_before_s = h.state.doc.solution().routes.at(0).turntable.rotation_s;
    const ImVec2 centre = screenOf(h, moved);
    h.setShift(true);  // snapped, so the cursor's whole-pixel rounding does not matter
    h.drag(bearingKnobOf(h, moved), ImVec2(centre.x + 80.0f, centre.y + 3.0f));
    h.setShift(false);
    const Pose turned = h.state.doc.scene().dumps[0].pose;
    CHECK(bearing_deg_from_heading(turned.heading_rad) == doctest::Approx(90.0).epsilon(1e-6));
    CHECK(turned.x_m == moved.x_m);
    CHECK(h.state.doc.solution().routes.at(0).turntable.rotation_s != doctest::Approx(rotation_before_s));
    image = renderer.frame();
    // The arrowhead at the end of the arm points east now.
    checkKnobAt(image, bearingKnobOf(h, turned), ui::colours::kDump);
    checkFrameShowsSolution(h, image);
}

TEST_CASE("double-clicking a path inserts a waypoint; the frame draws it on the path") {
    SmallSite site;
    UiHarness h(site.path);
    HarnessRenderer renderer(h);
    h.state.ui.variant = ui::VariantShown::Turntable;
    h.frame();
    const haulpath::Section inbound = h.state.doc.solution().routes.at(0).turntable.sections.at(0);
    const auto samples = inbound.path.sample(1.0);
    const Pose on_path = samples[samples.size() / 2];
    h.click(screenOf(h, on_path));
    h.click(screenOf(h, on_path));
    const auto* settings = h.state.doc.scene().route_settings("West", "Front");
    REQUIRE(settings);
    REQUIRE(settings->waypoints.inbound_turntable.size() == 1);
    const Pose waypoint = settings->waypoints.inbound_turntable[0];
    CHECK(h.state.doc.solution().routes.at(0).turntable.sections.at(0).form.find('+') != std::string::npos);
    const Rgba8Image image = renderer.frame();
    checkKnobAt(image, screenOf(h, waypoint), ui::colours::route(0));
    checkFrameShowsSolution(h, image);
}

TEST_CASE("pinning a reverse point by dragging it, then resetting it to optimal, rendered") {
    SmallSite site;
    UiHarness h(site.path);
    HarnessRenderer renderer(h);
    h.state.ui.variant = ui::VariantShown::Reverse;
    h.frame();
    const Pose optimal = h.state.doc.solution().routes.at(0).reverse.reverse_point;
    const double optimal_length_m = h.state.doc.solution().routes.at(0).reverse.length_m;
    const ImVec2 from = screenOf(h, optimal);
    h.drag(from, ImVec2(from.x - 40.0f, from.y + 20.0f));
    const auto& pinned_route = h.state.doc.solution().routes.at(0).reverse;
    REQUIRE(pinned_route.reverse_point_pinned);
    const Pose pinned = pinned_route.reverse_point;
    CHECK(pinned.x_m == doctest::Approx(optimal.x_m - 40.0 / h.state.ui.view.pixelsPerMetre()));
    CHECK(pinned_route.length_m >= optimal_length_m - 1e-6);
    Rgba8Image image = renderer.frame();
    // A pinned reverse point is a filled diamond in the route's colour.
    checkKnobAt(image, screenOf(h, pinned), ui::colours::route(0));
    checkFrameShowsSolution(h, image);

    h.click(screenOf(h, pinned));
    REQUIRE(h.state.ui.selection.kind == ui::ItemKind::ReversePoint);
    h.frame();
    h.click(h.widgetCentre("inspector.reset_reverse_point"));
    CHECK_FALSE(h.state.doc.scene().route_settings("West", "Front")->reverse_point.has_value());
    const auto& reset = h.state.doc.solution().routes.at(0).reverse;
    CHECK_FALSE(reset.reverse_point_pinned);
    CHECK(reset.reverse_point.x_m == doctest::Approx(optimal.x_m));
    CHECK(reset.length_m == doctest::Approx(optimal_length_m));
    image = renderer.frame();
    checkFrameShowsSolution(h, image);
}

TEST_CASE("setting the scale with two clicks redraws the site image at its new size") {
    UiHarness h(std::string(HAULPATH_ASSETS_DIR) + "/demo/demo.json");
    HarnessRenderer renderer(h);
    REQUIRE(h.state.site_image.texture != nullptr);
    const haulpath::Calibration before = h.state.doc.scene().site.calibration;
    const haulpath::Solution solution_before = h.state.doc.solution();
    ui::beginSetScale(h.state.ui, h.state.ui.scale_tool);
    // Two clicks on open ground in the image, clear of every handle and path.
    // On whole pixels, as ImGui floors the cursor position.
    const ImVec2 a_px = h.state.ui.view.worldToScreen({40.0, 95.0});
    const ImVec2 a(std::round(a_px.x), std::round(a_px.y)), b(a.x + 190.0f, a.y);
    const double clicked_px = haulpath::norm(haulpath::image_pixel_from_world(before, h.state.ui.view.screenToWorld(b)) -
                                   haulpath::image_pixel_from_world(before, h.state.ui.view.screenToWorld(a)));
    h.click(a);
    h.click(b);
    REQUIRE(h.state.ui.scale_tool.stage == ui::ScaleTool::Stage::Distance);
    h.frame();
    h.typeWithoutApplying("set_scale.distance", "50");
    h.click(h.widgetCentre("set_scale.apply"));
    const haulpath::Calibration& after = h.state.doc.scene().site.calibration;
    CHECK(after.metres_per_pixel() == doctest::Approx(50.0 / clicked_px));
    // The points are in metres: the paths stay as they were.
    CHECK(h.state.doc.solution().routes.at(0).turntable.length_m ==
          doctest::Approx(solution_before.routes.at(0).turntable.length_m));

    const Rgba8Image image = renderer.frame();
    const ui::View& view = h.state.ui.view;
    const ImVec2 corner = view.worldToScreen(
        haulpath::world_from_image_pixel(after, h.state.site_image.width_px, h.state.site_image.height_px));
    const ImVec2 origin = view.worldToScreen(haulpath::world_from_image_pixel(after, 0.0, 0.0));
    REQUIRE(corner.x < view.origin().x + view.size().x - 10.0f);
    REQUIRE(corner.y < view.origin().y + view.size().y - 10.0f);
    // Inside the new bottom-right corner the photograph; just outside, the canvas.
    const ImU32 background = ui::colours::kCanvasBackground;
    CHECK_FALSE(colourNear(image, ImVec2(corner.x - 4.0f, corner.y - 4.0f), background, 0, 50));
    CHECK(colourNear(image, ImVec2(corner.x + 4.0f, corner.y + 4.0f), background, 0, 50));
    CHECK_FALSE(colourNear(image, ImVec2(origin.x + 4.0f, origin.y + 40.0f), background, 0, 50));
    CHECK(colourNear(image, ImVec2(origin.x - 4.0f, origin.y + 40.0f), background, 0, 50));
}

TEST_CASE("a coordinate typed in the inspector, then undo and redo, each rendered") {
    SmallSite site;
    UiHarness h(site.path);
    HarnessRenderer renderer(h);
    const Pose before = h.state.doc.scene().dumps[0].pose;
    h.click(screenOf(h, before));
    REQUIRE(h.state.ui.selection.kind == ui::ItemKind::Dump);
    h.frame();
    enterInto(h, "inspector.x", "-30");
    enterInto(h, "inspector.y", "25");
    const Pose typed = h.state.doc.scene().dumps[0].pose;
    CHECK(typed.x_m == doctest::Approx(-30.0));
    CHECK(typed.y_m == doctest::Approx(25.0));
    const Pose reached = h.state.doc.solution().routes.at(0).turntable.sections.at(0).path.end_pose();
    CHECK(reached.x_m == doctest::Approx(-30.0).epsilon(1e-6));
    CHECK(reached.y_m == doctest::Approx(25.0).epsilon(1e-6));
    Rgba8Image image = renderer.frame();
    checkKnobAt(image, screenOf(h, typed), ui::colours::kDump);
    checkFrameShowsSolution(h, image);

    h.moveTo(ImVec2(5.0f, 500.0f));
    h.setCtrl(true);
    h.tapKey(ui::keys::kZ);
    h.tapKey(ui::keys::kZ);
    h.setCtrl(false);
    CHECK(h.state.doc.scene().dumps[0].pose.x_m == before.x_m);
    CHECK(h.state.doc.scene().dumps[0].pose.y_m == before.y_m);
    image = renderer.frame();
    checkKnobAt(image, screenOf(h, before), ui::colours::kDump);
    checkFrameShowsSolution(h, image);

    h.setCtrl(true);
    h.setShift(true);
    h.tapKey(ui::keys::kZ);
    h.tapKey(ui::keys::kZ);
    h.setShift(false);
    h.setCtrl(false);
    CHECK(h.state.doc.scene().dumps[0].pose.x_m == doctest::Approx(-30.0));
    CHECK(h.state.doc.scene().dumps[0].pose.y_m == doctest::Approx(25.0));
    image = renderer.frame();
    checkKnobAt(image, screenOf(h, typed), ui::colours::kDump);
    checkFrameShowsSolution(h, image);
}
