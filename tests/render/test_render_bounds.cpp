// What one frame draws stays bounded by the screen, whatever the zoom or the
// frame's size: the demo wheel-zoomed from fit to the closest zoom on a dump
// and out to the farthest, and rendered at sizes up to 4096x2160. Every frame
// is checked for draw lists 16-bit indices can reach, and counted.
#include <doctest/doctest.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "widgets/colours.h"
#include "offscreen_app.h"
#include "render_support.h"
#include "canvas/view.h"

namespace {

namespace shell = haulpath::shell;
namespace ui = haulpath::ui;
using haulpath::test::drawDataStats;
using haulpath::test::DrawDataStats;
using haulpath::test::kIndexableVertices;

std::string demoPath() { return std::string(HAULPATH_ASSETS_DIR) + "/demo/demo.json"; }

// Far more than the demo needs at any zoom (about 20,000 at fit), far fewer
// than the hundreds of thousands per list that drawing whole arcs at every
// two pixels made at the closest zoom.
constexpr long kMaxFrameVertices = 150000;

// The frame just rendered: whole, within reach of 16-bit indices without
// splitting, and bounded in all.
DrawDataStats checkFrame() {
    const ImDrawData* data = ImGui::GetDrawData();
    REQUIRE(data != nullptr);
    haulpath::test::checkDrawable(data);
    const DrawDataStats stats = drawDataStats(data);
    CHECK(stats.largest_list <= kIndexableVertices);
    CHECK(stats.vertices < kMaxFrameVertices);
    return stats;
}

// Pixels of `colour`, give or take a little.
long pixelsOf(const shell::Rgba8Image& image, ImU32 colour) {
    long count = 0;
    for (int y = 0; y < image.height_px; ++y) {
        for (int x = 0; x < image.width_px; ++x) count += haulpath::test::colourDistance(image.pixel(x, y), colour) <= 30;
    }
    return count;
}

// Pixels of any of the demo's four route colours.
long routePixels(const shell::Rgba8Image& image) {
    long count = 0;
    for (int route = 0; route < 4; ++route) count += pixelsOf(image, ui::colours::route(route));
    return count;
}

// Wheel notches at `at` and the frame they give.
DrawDataStats wheel(shell::OffscreenApp& app, ImVec2 at, float notches) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = at;
    io.MouseWheel = notches;
    app.render(shell::FrameKind::App, 1);
    return checkFrame();
}

}  // namespace

TEST_CASE("wheel-zooming the demo from fit to the closest zoom on a dump and out to the farthest keeps every frame bounded") {
    shell::OffscreenApp app(1600, 1000);
    app.open(demoPath());
    app.state.ui.variant = ui::VariantShown::Both;
    app.render(shell::FrameKind::App);
    const DrawDataStats fit = checkFrame();
    const ui::View& view = app.state.ui.view;
    const double fit_px_per_m = view.pixelsPerMetre();
    // The cursor rests on the Rear dump, as a user zooms in on it.
    // ImGui floors the cursor to whole pixels: pan the dump onto one.
    const haulpath::Pose dump = app.state.doc.scene().dumps.at(1).pose;
    const ImVec2 on = view.worldToScreen(dump.position());
    const ImVec2 at(std::round(on.x), std::round(on.y));
    app.state.ui.view.panByPixels(ImVec2(at.x - on.x, at.y - on.y));
    REQUIRE(at.x > view.origin().x);
    REQUIRE(at.x < view.origin().x + view.size().x);

    long most = fit.vertices;
    int notches_in = 0;
    while (view.pixelsPerMetre() < ui::kMaxPixelsPerMetre && notches_in < 200) {
        CAPTURE(view.pixelsPerMetre());
        most = std::max(most, wheel(app, at, 1.0f).vertices);
        ++notches_in;
    }
    CHECK(view.pixelsPerMetre() == ui::kMaxPixelsPerMetre);
    CHECK(notches_in >= 14);
    // The dump stays under the cursor, and the paths that end there show.
    const ImVec2 still = view.worldToScreen(dump.position());
    CHECK(std::fabs(still.x - at.x) < 1.0f);
    CHECK(std::fabs(still.y - at.y) < 1.0f);
    const shell::Rgba8Image closest = app.render(shell::FrameKind::App, 1);
    checkFrame();
    CHECK(routePixels(closest) > 1000);

    int notches_out = 0;
    while (view.pixelsPerMetre() > ui::kMinPixelsPerMetre && notches_out < 400) {
        CAPTURE(view.pixelsPerMetre());
        most = std::max(most, wheel(app, at, -1.0f).vertices);
        ++notches_out;
    }
    CHECK(view.pixelsPerMetre() == ui::kMinPixelsPerMetre);
    CHECK(notches_out > notches_in);
    MESSAGE("vertices a frame: " << fit.vertices << " at fit (" << fit_px_per_m << " px/m), at most " << most);
}

TEST_CASE("the app and canvas views at sizes from 640x480 to 4096x2160, at fit and at the closest zoom") {
    const int sizes[][2] = {{640, 480}, {1024, 768}, {1600, 1000}, {1920, 1080}, {2560, 1440}, {3840, 2160}, {4096, 2160}};
    for (const auto& size : sizes) {
        for (const shell::FrameKind kind : {shell::FrameKind::App, shell::FrameKind::Canvas}) {
            CAPTURE(size[0]);
            CAPTURE(size[1]);
            CAPTURE(kind == shell::FrameKind::App ? "app" : "canvas");
            shell::OffscreenApp app(size[0], size[1]);
            app.open(demoPath());
            app.state.ui.variant = ui::VariantShown::Both;
            const shell::Rgba8Image image = app.render(kind);
            checkFrame();
            CHECK(image.width_px == size[0]);
            CHECK(image.height_px == size[1]);
            // Each route's colour shows.
            for (int route = 0; route < 4; ++route) {
                CAPTURE(route);
                CHECK(pixelsOf(image, ui::colours::route(route)) > 50);
            }

            ui::View& view = app.state.ui.view;
            const ImVec2 dump = view.worldToScreen(app.state.doc.scene().dumps.at(0).pose.position());
            view.zoomAt(dump, ui::kMaxPixelsPerMetre / view.pixelsPerMetre());
            const shell::Rgba8Image closest = app.render(kind, 1);
            checkFrame();
            CHECK(routePixels(closest) > 1000);
        }
    }
}
