// Site images through every reader users have: the app (the UI harness drawn
// by the off-screen shell's renderer), and `haulpath-cli render` (the
// off-screen shell's program) and `report`.
// A 20,000 px orthophoto opens, downsampled to the texture limit and drawn
// exactly over the image's rectangle; crafted files that lie about their size
// or end early leave the project loading, each command saying why, and the
// report without an image.
#include <doctest/doctest.h>
#include <imgui.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "canvas/tools/calibration_tools.h"
#include "cli_runner.h"
#include "geotiff_writer.h"
#include "widgets/colours.h"
#include "haulpath/io/image_pixels.h"
#include "haulpath/io/project_file.h"
#include "render_support.h"
#include "canvas/site_image.h"
#include "temp_dir.h"
#include "test_images.h"

namespace {

namespace fs = std::filesystem;
namespace shell = haulpath::shell;
namespace ui = haulpath::ui;
using haulpath::test::colourNear;
using haulpath::test::HarnessRenderer;
using haulpath::test::read_file;
using haulpath::test::Rgba8Image;
using haulpath::test::run_cli;
using haulpath::test::TempDir;
using haulpath::test::UiHarness;

// The demo's routes over `image`, the image 600 m square centred on the origin.
std::string writeProject(const TempDir& dir, const std::string& image, int width_px = 20000, int height_px = 20000) {
    haulpath::Scene scene = haulpath::load_project(std::string(HAULPATH_ASSETS_DIR) + "/demo/demo.json").scene;
    scene.site.image = image;
    haulpath::Calibration& c = scene.site.calibration;
    c.ax_px = 0.0;
    c.ay_px = 0.0;
    c.bx_px = width_px;
    c.by_px = 0.0;
    c.distance_m = 600.0;
    c.origin_x_px = 0.5 * width_px;
    c.origin_y_px = 0.5 * height_px;
    const std::string path = dir / "site.json";
    haulpath::save_project(scene, path);
    return path;
}

ImU32 rgb(int r, int g, int b) { return IM_COL32(r, g, b, 255); }

// The colours of tests/support/test_images.h's quadrants.
const ImU32 kTopLeft = rgb(200, 60, 50), kTopRight = rgb(60, 170, 70), kBottomLeft = rgb(50, 80, 190),
            kBottomRight = rgb(230, 200, 40);

struct DrawnImage {
    bool found = false;
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // the quad on screen
    double u0 = 0, v0 = 0, u1 = 0, v1 = 0;  // its texture coordinates
    // The whole texture's rectangle on screen, from the quad and its coordinates.
    double fullX0() const { return x0 - u0 * (x1 - x0) / (u1 - u0); }
    double fullX1() const { return fullX0() + (x1 - x0) / (u1 - u0); }
    double fullY0() const { return y0 - v0 * (y1 - y0) / (v1 - v0); }
    double fullY1() const { return fullY0() + (y1 - y0) / (v1 - v0); }
};

// The draw command of `texture` in the frame last rendered.
DrawnImage drawnImage(ImTextureID texture) {
    DrawnImage drawn;
    const ImDrawData* data = ImGui::GetDrawData();
    REQUIRE(data != nullptr);
    for (int l = 0; l < data->CmdListsCount; ++l) {
        const ImDrawList* list = data->CmdLists[l];
        for (const ImDrawCmd& cmd : list->CmdBuffer) {
            if (cmd.UserCallback || cmd.TextureId != texture) continue;
            drawn.found = true;
            drawn.x0 = drawn.y0 = drawn.u0 = drawn.v0 = 1e30;
            drawn.x1 = drawn.y1 = drawn.u1 = drawn.v1 = -1e30;
            for (unsigned i = 0; i < cmd.ElemCount; ++i) {
                const ImDrawVert& v = list->VtxBuffer[static_cast<int>(cmd.VtxOffset + list->IdxBuffer[static_cast<int>(cmd.IdxOffset + i)])];
                drawn.x0 = std::min<double>(drawn.x0, v.pos.x);
                drawn.x1 = std::max<double>(drawn.x1, v.pos.x);
                drawn.y0 = std::min<double>(drawn.y0, v.pos.y);
                drawn.y1 = std::max<double>(drawn.y1, v.pos.y);
                drawn.u0 = std::min<double>(drawn.u0, v.uv.x);
                drawn.u1 = std::max<double>(drawn.u1, v.uv.x);
                drawn.v0 = std::min<double>(drawn.v0, v.uv.y);
                drawn.v1 = std::max<double>(drawn.v1, v.uv.y);
            }
        }
    }
    return drawn;
}

// The texture spans the whole image's rectangle in the world, and the frame
// shows each quadrant in its colour with the boundary between them in place.
void checkPlacedExactly(const ui::AppState& state, const Rgba8Image& frame) {
    const ui::SiteImage& image = state.site_image;
    const haulpath::Calibration& c = state.doc.scene().site.calibration;
    const ui::View& view = state.ui.view;
    const DrawnImage drawn = drawnImage(image.texture);
    REQUIRE(drawn.found);
    CHECK(drawn.u0 >= 0.0);
    CHECK(drawn.u1 <= 1.0);
    const ui::ScreenPoint a = view.worldToScreenExact(haulpath::world_from_image_pixel(c, 0.0, 0.0));
    const ui::ScreenPoint b =
        view.worldToScreenExact(haulpath::world_from_image_pixel(c, image.width_px, image.height_px));
    CHECK(drawn.fullX0() == doctest::Approx(a.x_px).epsilon(1e-5));
    CHECK(drawn.fullY0() == doctest::Approx(a.y_px).epsilon(1e-5));
    CHECK(drawn.fullX1() == doctest::Approx(b.x_px).epsilon(1e-5));
    CHECK(drawn.fullY1() == doctest::Approx(b.y_px).epsilon(1e-5));

    // Quadrant centres in their colours (paths may cross them: any pixel near).
    const auto at = [&](double x_px, double y_px) {
        return view.worldToScreen(haulpath::world_from_image_pixel(c, x_px, y_px));
    };
    const double w = image.width_px, h = image.height_px;
    CHECK(colourNear(frame, at(0.2 * w, 0.2 * h), kTopLeft, 6, 40));
    CHECK(colourNear(frame, at(0.8 * w, 0.2 * h), kTopRight, 6, 40));
    CHECK(colourNear(frame, at(0.2 * w, 0.8 * h), kBottomLeft, 6, 40));
    CHECK(colourNear(frame, at(0.8 * w, 0.8 * h), kBottomRight, 6, 40));
    // The boundary between the top quadrants, two pixels either side of where
    // the full image puts it, near the top edge and clear of the paths.
    const ImVec2 boundary = at(0.5 * w, 0.03 * h);
    CHECK(colourNear(frame, ImVec2(boundary.x - 2.0f, boundary.y), kTopLeft, 0, 40));
    CHECK(colourNear(frame, ImVec2(boundary.x + 2.0f, boundary.y), kTopRight, 0, 40));
    // Just outside the bottom-right corner, when on screen, the canvas.
    const ImVec2 corner = at(w, h);
    if (corner.x + 4.0f < view.origin().x + view.size().x && corner.y + 4.0f < view.origin().y + view.size().y)
        CHECK(colourNear(frame, ImVec2(corner.x + 4.0f, corner.y + 4.0f), ui::colours::kCanvasBackground, 0, 50));
}

}  // namespace

TEST_CASE("a 20,000 px orthophoto opens in the app at the texture limit, placed exactly") {
    TempDir dir;
    const std::string project = writeProject(dir, haulpath::test::orthophoto_20000());
    UiHarness h(project);
    // With no GL to show it on, the app reads the header alone.
    CHECK(h.state.site_image.width_px == 20000);
    CHECK(h.state.site_image.texture == nullptr);
    CHECK_FALSE(h.state.site_image.missing);
    HarnessRenderer renderer(h);
    const ui::SiteImage& image = h.state.site_image;
    REQUIRE(image.texture != nullptr);
    CHECK_FALSE(image.missing);
    CHECK(image.width_px == 20000);
    CHECK(image.height_px == 20000);
    const int limit_px = std::min(h.state.textures.max_size_px, ui::kMaxSiteTexturePx);
    CHECK(image.texture_width_px == haulpath::fitted_size({20000, 20000}, limit_px).width_px);
    CHECK(image.texture_width_px <= limit_px);
    CHECK(image.texture_height_px <= limit_px);
    CHECK(image.notice.find("shown at") != std::string::npos);
    const Rgba8Image frame = renderer.frame();
    checkPlacedExactly(h.state, frame);
}

TEST_CASE("haulpath-cli render draws the orthophoto too") {
    TempDir dir;
    const std::string project = writeProject(dir, haulpath::test::orthophoto_20000());
    const std::string out = dir / "site.png";
    const auto result = run_cli({"render", project, "-o", out, "--size", "800x600", "--view", "canvas"});
    CHECK(result.exit_code == 0);
    CHECK(result.err.find("warning") == std::string::npos);
    Rgba8Image image;
    REQUIRE(shell::readImage(out, image));
    // The quadrants clear of the legend, the paths and the scale bar.
    CHECK(colourNear(image, ImVec2(600, 150), kTopRight, 8, 40));
    CHECK(colourNear(image, ImVec2(250, 470), kBottomLeft, 8, 40));
    CHECK(colourNear(image, ImVec2(600, 450), kBottomRight, 8, 40));
}

TEST_CASE("crafted images: the project loads, each command warns by name and goes on without the image") {
    for (const haulpath::test::CraftedImage& file : haulpath::test::crafted_site_images()) {
        CAPTURE(file.name);
        TempDir dir;
        std::ofstream(dir / file.name, std::ios::binary) << file.bytes;
        const std::string project = writeProject(dir, file.name);
        const std::string warning =
            "warning: " + project + ": /site/image: \"" + std::string(file.name) + "\" " + file.problem + "\n";

        const haulpath::LoadedProject loaded = haulpath::load_project(project);
        REQUIRE(loaded.warnings.size() == 1);
        CHECK("warning: " + loaded.warnings[0] + "\n" == warning);

        const std::string report = dir / "report.html";
        const auto reported = run_cli({"report", project, "-o", report});
        CHECK(reported.exit_code == 0);
        CHECK(reported.err == warning + "wrote " + report + "\n");
        const std::string html = read_file(report);
        CHECK(html.find("<svg class=\"map\"") != std::string::npos);
        CHECK(html.find("data:") == std::string::npos);

        const std::string png = dir / "render.png";
        const auto rendered = run_cli({"render", project, "-o", png, "--size", "320x200"});
        CHECK(rendered.exit_code == 0);
        CHECK(rendered.err == warning + "wrote " + png + " (320x200)\n");
        CHECK(fs::exists(png));

        // The app shows the notice it shows for a missing image.
        UiHarness h(project);
        HarnessRenderer renderer(h);
        CHECK(h.state.site_image.missing);
        CHECK(h.state.site_image.rejected);
        CHECK(h.state.site_image.texture == nullptr);
        CHECK(h.state.site_image.error == file.problem);
        CHECK(h.state.site_image.width_px == 0);
        renderer.frame();
    }
}

TEST_CASE("haulpath-cli report embeds a 4096 px photograph at 2400 px, a few MB") {
    TempDir dir;
    const std::string project = writeProject(dir, haulpath::test::photo_4096(), 4096, 4096);
    const std::string report = dir / "report.html";
    const auto result = run_cli({"report", project, "-o", report});
    REQUIRE(result.exit_code == 0);
    CHECK(result.err == "wrote " + report + "\n");
    CHECK(fs::file_size(report) < 4u * 1024 * 1024);
    const std::string html = read_file(report);
    CHECK(html.find("href=\"data:image/jpeg;base64,/9j/") != std::string::npos);  // base64 of FF D8 FF
}

namespace {

// A 400 px GeoTIFF in the four quadrant colours, 600 m square centred on the
// origin (1.5 m pixels from the corner (-300, 300)), named in MGA zone 50.
std::string writeGeoTiff(const TempDir& dir) {
    haulpath::test::GeoTiffSpec spec;
    spec.width_px = spec.height_px = 400;
    spec.corner_x_m = -300.0;
    spec.corner_y_m = 300.0;
    spec.pixel_x_m = spec.pixel_y_m = 1.5;
    spec.pixel = [](int x, int y, std::uint8_t rgb[3]) {
        const ImU32 c = y < 200 ? (x < 200 ? kTopLeft : kTopRight) : (x < 200 ? kBottomLeft : kBottomRight);
        rgb[0] = static_cast<std::uint8_t>(c & 0xFF);
        rgb[1] = static_cast<std::uint8_t>((c >> 8) & 0xFF);
        rgb[2] = static_cast<std::uint8_t>((c >> 16) & 0xFF);
    };
    return dir.write("ortho.tif", haulpath::test::geotiff_bytes(spec));
}

}  // namespace

TEST_CASE("a GeoTIFF orthophoto: chosen in the app it is placed by its geotransform, drawn exactly, and rendered") {
    TempDir dir;
    const std::string tif = writeGeoTiff(dir);
    // A project of the demo's routes with no image yet; the image chosen as
    // the user would, its placement taken from the file.
    const std::string project = writeProject(dir, "", 400, 400);
    UiHarness h(project);
    HarnessRenderer renderer(h);
    ui::setSiteImage(h.state.doc, h.state.ui, "ortho.tif", tif);
    renderer.frame();
    CHECK(h.state.ui.status == "Scale and placement from the image's geotransform (GDA94 / MGA zone 50 (EPSG:28350))");
    const haulpath::Calibration& c = h.state.doc.scene().site.calibration;
    CHECK(c.metres_per_pixel() == doctest::Approx(1.5));
    CHECK(c.origin_x_px == doctest::Approx(200.0));
    CHECK(c.origin_y_px == doctest::Approx(200.0));
    const ui::SiteImage& image = h.state.site_image;
    REQUIRE(image.texture != nullptr);
    CHECK(image.format == "GeoTIFF");
    CHECK(image.crs == "GDA94 / MGA zone 50 (EPSG:28350)");
    checkPlacedExactly(h.state, renderer.frame());

    // Saved, the project renders the orthophoto from the command line.
    haulpath::save_project(h.state.doc.scene(), project);
    const std::string out = dir / "site.png";
    const auto result = run_cli({"render", project, "-o", out, "--size", "800x600", "--view", "canvas"});
    CHECK(result.exit_code == 0);
    CHECK(result.err.find("warning") == std::string::npos);
    Rgba8Image shot;
    REQUIRE(shell::readImage(out, shot));
    CHECK(colourNear(shot, ImVec2(600, 150), kTopRight, 8, 40));
    CHECK(colourNear(shot, ImVec2(250, 470), kBottomLeft, 8, 40));
    CHECK(colourNear(shot, ImVec2(600, 450), kBottomRight, 8, 40));
}
