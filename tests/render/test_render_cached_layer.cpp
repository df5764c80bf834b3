// The canvas's cached layer (canvas/route_layer.h) through the off-screen GL:
// with it the canvas is drawn pixel for pixel as without it, on the frame
// that fills it and on the frames drawn from it; while a dump is dragged its
// routes are drawn over the layer and nothing of where they were shows; once
// let go the frame is again the uncached one; a barrier added, with every
// route unmoved, draws it again.
#include <doctest/doctest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "gl_renderer.h"
#include "haulpath/io/project_file.h"
#include "render_support.h"
#include "test_scenes.h"

namespace {

namespace ui = haulpath::ui;
using haulpath::test::HarnessRenderer;
using haulpath::test::Rgba8Image;
using haulpath::test::screenOf;
using haulpath::test::UiHarness;

// The canvas's pixels that differ between two frames.
std::vector<ImVec2> canvasDifferences(const UiHarness& h, const Rgba8Image& a, const Rgba8Image& b) {
    std::vector<ImVec2> differ;
    const ui::View& view = h.state.ui.view;
    const int x0 = static_cast<int>(std::ceil(view.origin().x)), y0 = static_cast<int>(std::ceil(view.origin().y));
    const int x1 = static_cast<int>(view.origin().x + view.size().x), y1 = static_cast<int>(view.origin().y + view.size().y);
    REQUIRE(a.width_px == b.width_px);
    REQUIRE(a.height_px == b.height_px);
    for (int y = std::max(y0, 0); y < std::min(y1, a.height_px); ++y)
        for (int x = std::max(x0, 0); x < std::min(x1, a.width_px); ++x) {
            const std::uint8_t* p = a.pixel(x, y);
            const std::uint8_t* q = b.pixel(x, y);
            if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2]) differ.emplace_back(static_cast<float>(x), static_cast<float>(y));
        }
    return differ;
}

// The frame's pixels with and without the layer, each one frame further on.
struct Frames {
    Rgba8Image cached, plain;
};

Frames bothWays(UiHarness& h, HarnessRenderer& renderer) {
    Frames f;
    f.cached = renderer.frame();
    const ui::LayerPainter painter = h.state.layer_painter;
    h.state.layer_painter = {};
    f.plain = renderer.frame();
    h.state.layer_painter = painter;
    return f;
}

// Eighteen routes: three pairs under six dumps. A dump dragged moves a sixth
// of them, few enough to be drawn over the layer.
struct EighteenRoutes {
    std::string path = (std::filesystem::temp_directory_path() /
                        ("haulpath_cached_layer_" + std::to_string(getpid()) + ".json")).string();
    EighteenRoutes() {
        haulpath::Scene scene = haulpath::test::nine_route_scene();
        for (int d = 0; d < 3; ++d) {
            haulpath::DumpPoint dump = scene.dumps[static_cast<std::size_t>(d)];
            dump.name = "D" + std::to_string(d + 4);
            dump.pose.y_m += 160.0;
            scene.dumps.push_back(dump);
        }
        haulpath::save_project(scene, path);
    }
    ~EighteenRoutes() { std::filesystem::remove(path); }
};

}  // namespace

TEST_CASE("the canvas drawn through its cached layer is the canvas drawn without it, and a dragged dump's routes show "
          "only where they are") {
    EighteenRoutes site;
    UiHarness h(site.path);
    REQUIRE(h.state.doc.solution().routes.size() == 18);
    HarnessRenderer renderer(h);
    const Rgba8Image plain = renderer.frame();
    h.state.layer_painter = haulpath::shell::glLayerPainter();

    // The frame that fills the layer, and one drawn from it.
    CHECK(canvasDifferences(h, renderer.frame(), plain).empty());
    CHECK(h.state.route_layer.cached.painted);
    CHECK(h.state.route_layer.cached.texture != 0);
    CHECK(canvasDifferences(h, renderer.frame(), plain).empty());
    CHECK_FALSE(h.state.route_layer.cached.redraw);

    // A dump held and moved: the layer is drawn again without its routes,
    // which are drawn over it; where the frame differs from the uncached
    // one (which draws them among the others) is on them alone.
    const haulpath::Pose before = h.state.doc.scene().dumps[0].pose;
    const ImVec2 from = screenOf(h, before);
    h.moveTo(from);
    h.press();
    for (int step = 1; step <= 4; ++step) {
        h.moveTo(ImVec2(from.x + 15.0f * step, from.y + 10.0f * step));
        const Frames f = bothWays(h, renderer);
        CAPTURE(step);
        const ui::View& view = h.state.ui.view;
        const haulpath::Solution& solution = h.state.doc.solution();
        const auto& scene = h.state.doc.scene();
        REQUIRE(scene.dumps[0].pose.x_m != before.x_m);
        // Every pixel within reach of a moved route's path (its stroke, its
        // halo and arrowheads) or of the dragged dump's turntable.
        std::vector<ImVec2> near;
        for (const haulpath::RouteResult& route : solution.routes) {
            if (route.dump != scene.dumps[0].name) continue;
            const auto points = haulpath::test::routeScreenPoints(view, route, h.state.ui.variant, view.metresFromPixels(1.0));
            near.insert(near.end(), points.begin(), points.end());
        }
        const ImVec2 dump_at = screenOf(h, scene.dumps[0].pose);
        const float turntable_px = static_cast<float>(view.pixelsFromMetres(0.5 * scene.turntable.diameter_m)) + 4.0f;
        const std::vector<ImVec2> differ = canvasDifferences(h, f.cached, f.plain);
        std::size_t stray = 0;
        for (const ImVec2& p : differ) {
            if (haulpath::test::distancePx(p, dump_at) <= turntable_px) continue;
            const bool on_route = std::any_of(near.begin(), near.end(), [&](ImVec2 q) { return haulpath::test::distancePx(p, q) <= 10.0f; });
            if (!on_route) ++stray;
        }
        CHECK(stray == 0);
        // The layer holds the other routes, unmoved, and is drawn from.
        const auto& held = h.state.route_layer.routes;
        CHECK(std::count(held.begin(), held.end(), std::uint64_t{0}) == 3);
        CHECK_FALSE(h.state.route_layer.cached.redraw);
    }
    // Let go: the layer takes the routes back, and the frame is the uncached one.
    h.release();
    const Frames after = bothWays(h, renderer);
    CHECK(canvasDifferences(h, after.cached, after.plain).empty());
    CHECK(h.state.doc.scene().dumps[0].pose.x_m != before.x_m);

    // A barrier added away from the paths, and then a second: the second
    // leaves every route as it was, and draws the picture again with it.
    const auto add_block = [&](double x_m) {
        h.state.doc.edit(ui::kBarriersPart, [&](haulpath::Scene& scene) {
            haulpath::Barrier block;
            block.name = "Block " + std::to_string(scene.barriers.size() + 1);
            block.vertices = {{x_m, -260.0}, {x_m + 30.0, -260.0}, {x_m + 30.0, -230.0}, {x_m, -230.0}};
            scene.barriers.push_back(block);
        });
    };
    add_block(20.0);
    const Frames one = bothWays(h, renderer);
    CHECK(canvasDifferences(h, one.cached, one.plain).empty());
    const std::vector<std::uint64_t> looks_before = h.state.route_layer.routes;
    add_block(70.0);
    const Frames two = bothWays(h, renderer);
    CHECK(h.state.route_layer.routes == looks_before);
    CHECK(canvasDifferences(h, two.cached, two.plain).empty());
    CHECK_FALSE(canvasDifferences(h, two.cached, one.cached).empty());
}
