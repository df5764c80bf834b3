// A large site as users build them: 50 pairs and 20 dumps over a kilometre,
// 1,000 routes. It opens, takes an edit and renders in the app and canvas
// views at 1600x1000 and 4096x4096, and `haulpath-cli render` draws it at
// 4096x4096. Its draw lists pass 65,536 vertices, which the renderer's
// VtxOffset support splits.
#include <doctest/doctest.h>
#include <imgui.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "cli_runner.h"
#include "document/document.h"
#include "haulpath/io/project_file.h"
#include "offscreen_app.h"
#include "render_support.h"

namespace {

namespace fs = std::filesystem;
namespace shell = haulpath::shell;
namespace ui = haulpath::ui;
using haulpath::test::drawDataStats;

constexpr int kPairs = 50;
constexpr int kDumps = 20;

std::string numbered(const char* prefix, int n) {
    char text[16];
    std::snprintf(text, sizeof text, "%s%02d", prefix, n);
    return text;
}

// Dumps on a 5 x 4 grid 120 m apart at the centre, each exiting its own way;
// pairs round a circle 500 m out, entering towards the centre.
haulpath::Scene largeSite() {
    haulpath::Scene scene;
    for (int k = 0; k < kPairs; ++k) {
        const double angle_rad = 2.0 * haulpath::kPi * k / kPairs;
        haulpath::EntryExitPair pair;
        pair.name = numbered("P", k + 1);
        const double a = angle_rad - 0.02, b = angle_rad + 0.02;
        pair.entry = {500.0 * std::cos(a), 500.0 * std::sin(a), angle_rad + haulpath::kPi};
        pair.exit = {500.0 * std::cos(b), 500.0 * std::sin(b), angle_rad};
        scene.pairs.push_back(pair);
    }
    for (int i = 0; i < kDumps; ++i) {
        haulpath::DumpPoint dump;
        dump.name = numbered("D", i + 1);
        dump.pose = {-240.0 + 120.0 * (i % 5), -180.0 + 120.0 * (i / 5), haulpath::heading_from_bearing_rad(18.0 * i)};
        scene.dumps.push_back(dump);
    }
    return scene;
}

struct LargeSiteFile {
    fs::path dir = fs::temp_directory_path() / ("haulpath_large_site_" + std::to_string(getpid()));
    std::string path = (dir / "large.json").string();
    LargeSiteFile() {
        fs::create_directories(dir);
        haulpath::save_project(largeSite(), path);
    }
    ~LargeSiteFile() { fs::remove_all(dir); }
    LargeSiteFile(const LargeSiteFile&) = delete;
    LargeSiteFile& operator=(const LargeSiteFile&) = delete;
};

// The frame just rendered, checked whole; its statistics.
haulpath::test::DrawDataStats checkFrame(const shell::Rgba8Image& image, int width_px, int height_px) {
    CHECK(image.width_px == width_px);
    CHECK(image.height_px == height_px);
    const ImDrawData* data = ImGui::GetDrawData();
    REQUIRE(data != nullptr);
    haulpath::test::checkDrawable(data);
    return drawDataStats(data);
}

int solvedRoutes(const haulpath::Solution& solution) {
    int solved = 0;
    for (const auto& route : solution.routes) solved += route.error.empty();
    return solved;
}

}  // namespace

TEST_CASE("50 pairs x 20 dumps: opened, a dump moved, rendered at 1600x1000 and 4096x4096") {
    LargeSiteFile site;
    {
        shell::OffscreenApp app(1600, 1000);
        app.open(site.path);
        REQUIRE(app.state.doc.solution().routes.size() == static_cast<std::size_t>(kPairs * kDumps));
        CHECK(solvedRoutes(app.state.doc.solution()) == kPairs * kDumps);
        checkFrame(app.render(shell::FrameKind::App), 1600, 1000);

        app.state.doc.edit(ui::kDumpsPart, [](haulpath::Scene& s) { s.dumps[7].pose.x_m += 40.0; });
        const haulpath::Pose moved = app.state.doc.scene().dumps[7].pose;
        int reaching = 0;
        for (const auto& route : app.state.doc.solution().routes) {
            if (route.dump != "D08" || !route.error.empty()) continue;
            const haulpath::Pose end = route.turntable.sections.at(0).path.end_pose();
            reaching += std::hypot(end.x_m - moved.x_m, end.y_m - moved.y_m) < 1e-6;
        }
        CHECK(reaching == kPairs);
        checkFrame(app.render(shell::FrameKind::App), 1600, 1000);
        const auto canvas = checkFrame(app.render(shell::FrameKind::Canvas), 1600, 1000);
        MESSAGE("canvas at 1600x1000: " << canvas.vertices << " vertices, largest list " << canvas.largest_list);
    }
    {
        shell::OffscreenApp app(4096, 4096);
        app.open(site.path);
        app.state.ui.variant = ui::VariantShown::Both;
        const auto canvas = checkFrame(app.render(shell::FrameKind::Canvas), 4096, 4096);
        // Past what 16-bit indices reach in one go: split, and drawn whole.
        CHECK(canvas.largest_list > haulpath::test::kIndexableVertices);
        CHECK(canvas.split);
        MESSAGE("canvas at 4096x4096: " << canvas.vertices << " vertices, largest list " << canvas.largest_list);
        checkFrame(app.render(shell::FrameKind::App), 4096, 4096);
    }
}

TEST_CASE("haulpath-cli render draws the 50 x 20 site at 4096x4096") {
    LargeSiteFile site;
    const std::string out = (site.dir / "large.png").string();
    const auto result = haulpath::test::run_cli({"render", site.path, "-o", out, "--size", "4096x4096"});
    CHECK(result.exit_code == 0);
    CHECK(result.err.find("wrote " + out) != std::string::npos);
    shell::Rgba8Image image;
    REQUIRE(shell::readImage(out, image));
    CHECK(image.width_px == 4096);
    CHECK(image.height_px == 4096);
}
