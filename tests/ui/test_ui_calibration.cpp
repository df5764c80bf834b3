// Image scale: the two-click "set scale" tool and ESRI world files.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "canvas/tools/calibration_tools.h"
#include "canvas/tools/measure_tool.h"
#include "haulpath/io/world_file.h"
#include "haulpath/scene/site_grid.h"
#include "ui_harness.h"

namespace {

using haulpath::test::UiHarness;
using haulpath::test::SmallSite;
using haulpath::test::writeSmallProject;
namespace ui = haulpath::ui;

}  // namespace

TEST_CASE("a world file beside the image sets scale and placement") {
    const auto dir = std::filesystem::temp_directory_path() / ("haulpath_world_file_test_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    const std::string image = (dir / "site.png").string();
    // 0.25 m pixels; the top-left pixel's centre at (1000.125, 2000.875).
    std::ofstream((dir / "site.pgw").string()) << "0.25\n0\n0\n-0.25\n1000.125\n2000.875\n";
    const haulpath::WorldFileResult world = haulpath::read_world_file(image);
    const auto& calibration = world.calibration;
    REQUIRE(calibration.has_value());
    CHECK(world.error.empty());
    CHECK(calibration->metres_per_pixel() == doctest::Approx(0.25));
    // The top-left corner of the image, and the centre of pixel (10, 20).
    const haulpath::Vec2 corner = haulpath::world_from_image_pixel(*calibration, 0.0, 0.0);
    CHECK(corner.x_m == doctest::Approx(1000.0));
    CHECK(corner.y_m == doctest::Approx(2001.0));
    const haulpath::Vec2 centre = haulpath::world_from_image_pixel(*calibration, 10.5, 20.5);
    CHECK(centre.x_m == doctest::Approx(1000.125 + 10 * 0.25));
    CHECK(centre.y_m == doctest::Approx(2000.875 - 20 * 0.25));

    std::ofstream((dir / "site.pgw").string(), std::ios::trunc) << "0.25\n0.01\n0.01\n-0.25\n1000\n2000\n";
    const haulpath::WorldFileResult rotated = haulpath::read_world_file(image);
    CHECK_FALSE(rotated.calibration.has_value());
    CHECK(rotated.error.find("rotated") != std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST_CASE("set scale: two clicks and a typed distance calibrate the image") {
    SmallSite project;
    UiHarness h(project.path);
    ui::beginSetScale(h.state.ui, h.state.ui.scale_tool);
    const ImVec2 a(400.0f, 400.0f), b(600.0f, 400.0f);
    const haulpath::Vec2 a_m = h.state.ui.view.screenToWorld(a);
    const haulpath::Vec2 b_m = h.state.ui.view.screenToWorld(b);
    const haulpath::Calibration before = h.state.doc.scene().site.calibration;
    const double clicked_px = haulpath::norm(haulpath::image_pixel_from_world(before, b_m) - haulpath::image_pixel_from_world(before, a_m));
    h.click(a);
    h.click(b);
    CHECK(h.state.ui.scale_tool.stage == ui::ScaleTool::Stage::Distance);
    h.frame();
    h.typeWithoutApplying("set_scale.distance", "50");
    h.click(h.widgetCentre("set_scale.apply"));
    CHECK(h.state.ui.scale_tool.stage == ui::ScaleTool::Stage::Off);
    const haulpath::Calibration& after = h.state.doc.scene().site.calibration;
    CHECK(after.distance_m == doctest::Approx(50.0));
    CHECK(after.metres_per_pixel() == doctest::Approx(50.0 / clicked_px));
    // Nothing else moved: no dump was dragged by the clicks.
    CHECK(h.state.doc.scene().dumps[0].pose.x_m == 0.0);
    // The view is fitted again to the image's new extent on the next frame.
    CHECK_FALSE(h.state.ui.view_fitted);
    h.frame();
    CHECK(h.state.ui.view_fitted);
}

TEST_CASE("set scale: Enter in the distance field applies it, as the button does") {
    SmallSite project;
    UiHarness h(project.path);
    ui::beginSetScale(h.state.ui, h.state.ui.scale_tool);
    h.click(ImVec2(400.0f, 400.0f));
    h.click(ImVec2(500.0f, 450.0f));
    h.frame();
    // A number it cannot read keeps the dialog open and says so.
    h.typeInto("set_scale.distance", "1.234,5");
    CHECK(h.state.ui.scale_tool.stage == ui::ScaleTool::Stage::Distance);
    h.typeInto("set_scale.distance", "80,5");
    CHECK(h.state.ui.scale_tool.stage == ui::ScaleTool::Stage::Off);
    CHECK(h.state.doc.scene().site.calibration.distance_m == 80.5);
}

TEST_CASE("set origin: (0, 0) typed for the point clicked makes it the origin; the layout keeps its place on the site and in the view") {
    SmallSite project;
    UiHarness h(project.path);
    const haulpath::Scene before = h.state.doc.scene();
    const ImVec2 at(420.0f, 380.0f);
    const haulpath::Vec2 clicked_m = h.state.ui.view.screenToWorld(at);
    const ImVec2 dump_on_screen = h.state.ui.view.worldToScreen(before.dumps[0].pose.position());
    const std::size_t steps = h.state.doc.undoCount();
    ui::beginSetOrigin(h.state.ui, h.state.ui.frame_tool);
    h.click(at);
    h.frame();
    // The dialog offers the point as the grid has it now; nothing changed yet.
    REQUIRE(h.state.ui.frame_tool.stage == ui::FrameTool::Stage::Coordinates);
    CHECK(std::stod(h.state.ui.frame_tool.east_text) == doctest::Approx(clicked_m.x_m).epsilon(0.0005 / (1.0 + std::fabs(clicked_m.x_m))));
    CHECK(h.state.doc.undoCount() == steps);
    h.typeWithoutApplying("set_origin.east", "0");
    h.frame();
    h.typeInto("set_origin.north", "0");
    CHECK(h.state.ui.frame_tool.stage == ui::FrameTool::Stage::Off);
    const haulpath::Scene& after = h.state.doc.scene();
    CHECK(after.site.origin == haulpath::Vec2{});
    CHECK(after.dumps[0].pose.x_m == doctest::Approx(before.dumps[0].pose.x_m - clicked_m.x_m));
    CHECK(after.dumps[0].pose.y_m == doctest::Approx(before.dumps[0].pose.y_m - clicked_m.y_m));
    CHECK(after.pairs[0].entry.x_m == doctest::Approx(before.pairs[0].entry.x_m - clicked_m.x_m));
    CHECK(after.dumps[0].pose.heading_rad == before.dumps[0].pose.heading_rad);
    // On the screen nothing moved, and the point clicked reads (0, 0).
    const ImVec2 dump_now = h.state.ui.view.worldToScreen(after.dumps[0].pose.position());
    CHECK(dump_now.x == doctest::Approx(dump_on_screen.x).epsilon(1e-4));
    CHECK(dump_now.y == doctest::Approx(dump_on_screen.y).epsilon(1e-4));
    const haulpath::Vec2 origin_now = h.state.ui.view.screenToWorld(at);
    CHECK(std::fabs(origin_now.x_m) < h.state.ui.view.metresFromPixels(1.0));
    CHECK(std::fabs(origin_now.y_m) < h.state.ui.view.metresFromPixels(1.0));
    // The dump was not picked or dragged by the click, and it is one step.
    CHECK(h.state.doc.undoCount() == steps + 1);
    h.state.doc.undo();
    CHECK(h.state.doc.scene().dumps[0].pose == before.dumps[0].pose);
}

TEST_CASE("set origin: a point's survey coordinates typed put the whole site in the survey's grid, shown and saved there") {
    SmallSite project;
    UiHarness h(project.path);
    const haulpath::Scene before = h.state.doc.scene();
    const haulpath::Vec2 dump_m = before.dumps[0].pose.position();
    ui::beginSetOrigin(h.state.ui, h.state.ui.frame_tool);
    h.click(ImVec2(440.0f, 360.0f));
    h.frame();
    REQUIRE(h.state.ui.frame_tool.stage == ui::FrameTool::Stage::Coordinates);
    // A survey's easting with a comma for the decimal point, as typed in much of the world.
    const haulpath::Vec2 clicked_m = h.state.ui.frame_tool.from_m;
    h.typeWithoutApplying("set_origin.east", "652341,5");
    h.frame();
    // A northing beyond the grid keeps the dialog open and says so.
    h.typeInto("set_origin.north", "7e9");
    CHECK(h.state.ui.frame_tool.stage == ui::FrameTool::Stage::Coordinates);
    h.typeInto("set_origin.north", "7483120.25");
    CHECK(h.state.ui.frame_tool.stage == ui::FrameTool::Stage::Off);
    const haulpath::Scene& after = h.state.doc.scene();
    CHECK(after.site.origin == haulpath::Vec2{652000.0, 7483000.0});
    // The point clicked reads what was typed; the dump beside it is as far from it as it was.
    const haulpath::Vec2 clicked_grid = haulpath::grid_from_site(after.site, clicked_m + (after.dumps[0].pose.position() - dump_m));
    CHECK(clicked_grid.x_m == doctest::Approx(652341.5).epsilon(1e-12));
    CHECK(clicked_grid.y_m == doctest::Approx(7483120.25).epsilon(1e-12));
    CHECK(h.state.ui.status.find("Origin set: the point clicked is (652341.500, 7483120.250)") == 0);
    // Every other position reads in the grid, as far from the point as it was.
    const haulpath::Vec2 pair_grid = haulpath::grid_from_site(after.site, after.pairs[0].entry.position());
    CHECK(pair_grid.x_m - 652341.5 == doctest::Approx(before.pairs[0].entry.x_m - clicked_m.x_m));
    CHECK(pair_grid.y_m - 7483120.25 == doctest::Approx(before.pairs[0].entry.y_m - clicked_m.y_m));
    // Cancelled, the dialog changes nothing.
    const std::size_t steps = h.state.doc.undoCount();
    ui::beginSetOrigin(h.state.ui, h.state.ui.frame_tool);
    h.click(ImVec2(300.0f, 300.0f));
    h.frame();
    h.click(h.widgetCentre("set_origin.cancel"));
    CHECK(h.state.ui.frame_tool.stage == ui::FrameTool::Stage::Off);
    CHECK(h.state.doc.undoCount() == steps);
}

TEST_CASE("set north: two clicks along true north give its bearing on the grid, shown in the measure and the inspector") {
    SmallSite project;
    UiHarness h(project.path);
    ui::beginSetNorth(h.state.ui, h.state.ui.frame_tool);
    // Due east on the screen (the grid's east): true north lies at 90 degrees.
    h.click(ImVec2(420.0f, 600.0f));
    h.click(ImVec2(520.0f, 600.0f));
    CHECK(h.state.ui.frame_tool.stage == ui::FrameTool::Stage::Off);
    CHECK(h.state.doc.scene().site.north_deg == doctest::Approx(90.0));
    // A line at grid bearing 0 runs true west.
    CHECK(ui::measureText({0.0, 0.0}, {0.0, 10.0}, h.state.doc.scene().site.north_deg) ==
          "10.00 m, bearing 0.0\xc2\xb0  (east 0.00 m, north 10.00 m), true bearing 270.0\xc2\xb0");
    CHECK(ui::trueBearingDeg(45.0, -30.0) == doctest::Approx(75.0));
    CHECK(ui::northFromLineDeg({0, 0}, {-1, -1}) == doctest::Approx(-135.0));
    CHECK(ui::northFromLineDeg({0, 0}, {0, -1}) == doctest::Approx(180.0));
    // Typed under Parameters > Project, within its range; beyond it refused.
    h.click(h.widgetCentre("tab.parameters"));
    h.frame();
    h.click(h.widgetCentre("project.header"));
    h.frame();
    h.typeInto("project.north", "-12.5");
    CHECK(h.state.doc.scene().site.north_deg == doctest::Approx(-12.5));
    h.typeInto("project.north", "200");
    CHECK(h.state.doc.scene().site.north_deg == doctest::Approx(-12.5));
}
