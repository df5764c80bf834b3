// What the rendered image must show whatever the goldens say: each route in
// its colour along its solved path, the turntable at its scaled diameter, and
// a moved layout moved in the image by the right number of pixels.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "document/route_colours.h"
#include "haulpath/io/project_file.h"
#include "panels/site_canvas.h"
#include "widgets/colours.h"
#include "offscreen_app.h"
#include "render_support.h"
#include "temp_dir.h"
#include "test_scenes.h"

namespace {

namespace shell = haulpath::shell;
namespace ui = haulpath::ui;
using haulpath::Pose;
using haulpath::test::Rgba8Image;

std::string demoPath() { return std::string(HAULPATH_ASSETS_DIR) + "/demo/demo.json"; }

std::vector<ImU32> routeColours(ui::AppState& state) {
    std::vector<ImU32> colours;
    for (int index : ui::routeColourIndices(state.ui.route_colours, state.doc.solution())) colours.push_back(ui::colours::route(index));
    return colours;
}

// The rim is a 2 px stroke centred on the radius: its outermost pixel lies
// within a pixel and a half of it.
constexpr double kRimTolerancePx = 1.5;

// The outermost pixel of the turntable's rim from `centre` along `angle_rad`,
// looked for between half and one and a half times the expected radius; -1
// where a path or a label covers it.
double rimDistancePx(const Rgba8Image& image, ImVec2 centre, double angle_rad, double expected_px) {
    double outermost = -1.0;
    for (int step = static_cast<int>(0.5 * expected_px); step <= static_cast<int>(1.5 * expected_px) + 2; ++step) {
        const ImVec2 p(centre.x + static_cast<float>(step * std::cos(angle_rad)),
                       centre.y + static_cast<float>(step * std::sin(angle_rad)));
        if (haulpath::test::colourNear(image, p, ui::colours::kTurntableEdge, 0, 60)) outermost = step;
    }
    return outermost;
}

// The rim's radius: the median over 24 directions of those where it shows.
double rimRadiusPx(const Rgba8Image& image, ImVec2 centre, double expected_px, int& directions_seen) {
    std::vector<double> found;
    for (int i = 0; i < 24; ++i) {
        const double r = rimDistancePx(image, centre, i * 2.0 * 3.14159265358979 / 24.0, expected_px);
        if (r > 0.0) found.push_back(r);
    }
    directions_seen = static_cast<int>(found.size());
    if (found.empty()) return -1.0;
    std::sort(found.begin(), found.end());
    return found[found.size() / 2];
}

// Pixels near `colour`, as points, inside the frame minus the legend corner.
std::vector<ImVec2> colourMask(const Rgba8Image& image, ImU32 colour, float skip_corner_px) {
    std::vector<ImVec2> mask;
    for (int y = 0; y < image.height_px; ++y) {
        for (int x = 0; x < image.width_px; ++x) {
            if (x < skip_corner_px && y < skip_corner_px) continue;
            if (haulpath::test::colourDistance(image.pixel(x, y), colour) <= 30) mask.push_back(ImVec2(float(x), float(y)));
        }
    }
    return mask;
}

// The whole-pixel shift that lays the most of `before` onto `after`.
ImVec2 bestShift(const std::vector<ImVec2>& before, const std::vector<ImVec2>& after, const Rgba8Image& frame,
                 int search_px, double& overlap) {
    std::vector<char> lit(static_cast<std::size_t>(frame.width_px) * frame.height_px, 0);
    for (const ImVec2 p : after) lit[static_cast<std::size_t>(p.y) * frame.width_px + static_cast<std::size_t>(p.x)] = 1;
    int best = -1;
    ImVec2 best_shift;
    for (int dy = -search_px; dy <= search_px; ++dy) {
        for (int dx = -search_px; dx <= search_px; ++dx) {
            int hits = 0;
            for (const ImVec2 p : before) {
                const int x = int(p.x) + dx, y = int(p.y) + dy;
                if (x >= 0 && y >= 0 && x < frame.width_px && y < frame.height_px &&
                    lit[static_cast<std::size_t>(y) * frame.width_px + x]) {
                    ++hits;
                }
            }
            if (hits > best) {
                best = hits;
                best_shift = ImVec2(float(dx), float(dy));
            }
        }
    }
    overlap = before.empty() ? 0.0 : double(best) / before.size();
    return best_shift;
}

}  // namespace

TEST_CASE("each route's sampled path points are drawn in that route's colour") {
    for (ui::VariantShown shown : {ui::VariantShown::Turntable, ui::VariantShown::Reverse, ui::VariantShown::Both}) {
        CAPTURE(static_cast<int>(shown));
        shell::OffscreenApp app(1200, 800);
        app.open(demoPath());
        app.state.ui.variant = shown;
        app.state.ui.selected_route = {};  // no route dimmed
        const Rgba8Image image = app.render(shell::FrameKind::Canvas);
        const ui::View& view = app.state.ui.view;
        std::vector<ImVec2> marks = haulpath::test::markPositions(view, app.state.doc.scene(), app.state.doc.solution());
        const auto legend = haulpath::test::canvasOverlayMarks(view, app.state.doc.solution().routes.size());
        marks.insert(marks.end(), legend.begin(), legend.end());
        const ImVec2 end(view.origin().x + view.size().x, view.origin().y + view.size().y);
        const auto checks = haulpath::test::checkRouteColours(image, view, app.state.doc.solution(), routeColours(app.state),
                                                              shown, marks, view.origin(), end);
        REQUIRE(checks.size() == 4);
        for (std::size_t r = 0; r < checks.size(); ++r) {
            CAPTURE(r);
            CHECK(checks[r].probed >= 40);
            CHECK(checks[r].fraction() >= 0.95);
        }
    }
}

TEST_CASE("the turntable is drawn at its diameter on the view's scale") {
    for (double diameter_m : {15.0, 40.0}) {
        CAPTURE(diameter_m);
        shell::OffscreenApp app(1200, 800);
        app.open(demoPath());
        app.state.doc.edit(ui::kAllParts, [&](haulpath::Scene& s) { s.turntable.diameter_m = diameter_m; });
        app.state.ui.variant = ui::VariantShown::Turntable;
        const Rgba8Image image = app.render(shell::FrameKind::Canvas);
        const ui::View& view = app.state.ui.view;
        const double expected_px = view.pixelsFromMetres(0.5 * diameter_m);
        REQUIRE(expected_px > 14.0);
        for (const auto& dump : app.state.doc.scene().dumps) {
            CAPTURE(dump.name);
            const ImVec2 centre = view.worldToScreen(dump.pose.position());
            int seen = 0;
            const double radius_px = rimRadiusPx(image, centre, expected_px, seen);
            CHECK(seen >= 12);
            CHECK(std::fabs(radius_px - expected_px) <= kRimTolerancePx);
        }
    }
}

TEST_CASE("moving the layout by 10 m east and 6 m north moves the drawn path 25 px right and 15 px up") {
    const std::string path = (std::filesystem::temp_directory_path() /
                             ("haulpath_render_moved_site_" + std::to_string(getpid()) + ".json")).string();
    haulpath::test::writeSmallProject(path);
    shell::OffscreenApp app(800, 500);
    app.open(path);
    app.state.ui.variant = ui::VariantShown::Both;
    // A fixed scale, so metres become whole pixels.
    app.render(shell::FrameKind::Canvas, 1);
    app.state.ui.view.setPixelsPerMetre(2.5);
    app.state.ui.view.setCentre({-90.0, -40.0});
    const Rgba8Image before = app.render(shell::FrameKind::Canvas);
    const ImU32 red = ui::colours::route(0);

    app.state.doc.edit(ui::kAllParts, [](haulpath::Scene& s) {
        for (Pose* pose : {&s.dumps[0].pose, &s.pairs[0].entry, &s.pairs[0].exit}) {
            pose->x_m += 10.0;
            pose->y_m += 6.0;
        }
    });
    const Rgba8Image after = app.render(shell::FrameKind::Canvas);
    const auto before_mask = colourMask(before, red, 260.0f);
    const auto after_mask = colourMask(after, red, 260.0f);
    REQUIRE(before_mask.size() > 500);
    double overlap = 0.0;
    const ImVec2 shift = bestShift(before_mask, after_mask, before, 40, overlap);
    CHECK(shift.x == 25.0f);
    CHECK(shift.y == -15.0f);
    CHECK(overlap > 0.9);

    // The dump alone: its turntable moves with it.
    app.state.doc.edit(ui::kAllParts, [&](haulpath::Scene& s) { s.dumps[0].pose.x_m += 8.0; });
    const Rgba8Image moved = app.render(shell::FrameKind::Canvas);
    const ui::View& view = app.state.ui.view;
    const double radius_px = view.pixelsFromMetres(0.5 * app.state.doc.scene().turntable.diameter_m);
    const ImVec2 centre = view.worldToScreen(app.state.doc.scene().dumps[0].pose.position());
    int seen = 0;
    CHECK(std::fabs(rimRadiusPx(moved, centre, radius_px, seen) - radius_px) <= kRimTolerancePx);
    CHECK(seen >= 12);
    std::filesystem::remove(path);
}

TEST_CASE("with more routes than colours, each route's number is drawn on its paths in a disc of its colour") {
    using namespace haulpath;
    const std::string path = (std::filesystem::temp_directory_path() /
                             ("haulpath_render_nine_routes_" + std::to_string(getpid()) + ".json")).string();
    save_project(haulpath::test::nine_route_scene(), path);
    shell::OffscreenApp app(1400, 900);
    app.open(path);
    for (ui::VariantShown shown : {ui::VariantShown::Turntable, ui::VariantShown::Reverse}) {
        CAPTURE(static_cast<int>(shown));
        app.state.ui.variant = shown;
        app.state.ui.selected_route = {};
        const Rgba8Image image = app.render(shell::FrameKind::Canvas);
        const ui::View& view = app.state.ui.view;
        const Solution& solution = app.state.doc.solution();
        REQUIRE(solution.routes.size() == 9);
        const std::vector<ImU32> colours = routeColours(app.state);
        // Routes 1 and 9 share red: the numbers tell them apart.
        CHECK(colours[0] == colours[8]);
        int shown_well = 0;
        for (std::size_t r = 0; r < solution.routes.size(); ++r) {
            CAPTURE(r);
            const RouteResult& route = solution.routes[r];
            const VariantResult& variant = shown == ui::VariantShown::Turntable ? route.turntable : route.reverse;
            REQUIRE(variant.solved());
            // The test's own middle of the inbound leg, by sampling it.
            const Path& inbound = variant.sections.front().path;
            const std::vector<Pose> samples = inbound.sample(0.01);
            double along_m = 0.0;
            Pose middle = samples.front();
            for (std::size_t i = 1; i < samples.size(); ++i) {
                along_m += std::hypot(samples[i].x_m - samples[i - 1].x_m, samples[i].y_m - samples[i - 1].y_m);
                middle = samples[i];
                if (along_m >= 0.5 * inbound.length_m()) break;
            }
            const ImVec2 centre = view.worldToScreen(middle.position());
            // The disc's rim, just inside: the route's colour. Its middle: the
            // dark digits.
            int rim = 0;
            for (int i = 0; i < 16; ++i) {
                const double a = i * 2.0 * 3.14159265358979 / 16.0;
                const ImVec2 p(centre.x + 7.0f * static_cast<float>(std::cos(a)),
                               centre.y + 7.0f * static_cast<float>(std::sin(a)));
                if (haulpath::test::colourDistance(image.pixel(int(p.x), int(p.y)), colours[r]) <= 40) ++rim;
            }
            int dark = 0;
            for (int dy = -4; dy <= 4; ++dy)
                for (int dx = -3; dx <= 3; ++dx)
                    if (haulpath::test::colourDistance(image.pixel(int(centre.x) + dx, int(centre.y) + dy),
                                                       IM_COL32(16, 18, 24, 255)) <= 40)
                        ++dark;
            // A later number may cover part of an earlier one.
            if (rim >= 11 && dark >= 3) ++shown_well;
        }
        CHECK(shown_well >= 7);
    }
    std::filesystem::remove(path);
}

TEST_CASE("the north arrow points to true north, turned by its bearing on the grid") {
    // The arrow's direction as drawn: from the middle of its two halves (bright
    // and grey) to the pixel of them farthest from it, the tip.
    const auto arrow_bearing_deg = [](double north_deg) {
        shell::OffscreenApp app(900, 600);
        app.open(demoPath());
        app.state.doc.edit(ui::kSitePart, [&](haulpath::Scene& s) { s.site.north_deg = north_deg; });
        const Rgba8Image image = app.render(shell::FrameKind::Canvas);
        const ui::View& view = app.state.ui.view;
        std::vector<ImVec2> arrow;
        const int x0 = static_cast<int>(view.origin().x + view.size().x) - 90, y0 = static_cast<int>(view.origin().y);
        for (int y = y0; y < y0 + 110; ++y)
            for (int x = x0; x < x0 + 90; ++x)
                if (haulpath::test::colourDistance(image.pixel(x, y), IM_COL32(240, 240, 240, 255)) <= 6 ||
                    haulpath::test::colourDistance(image.pixel(x, y), IM_COL32(150, 155, 165, 255)) <= 6)
                    arrow.push_back(ImVec2(float(x), float(y)));
        REQUIRE(arrow.size() > 40);
        const auto middle = [](const std::vector<ImVec2>& points) {
            ImVec2 m(0, 0);
            for (const ImVec2 p : points) m = ImVec2(m.x + p.x / points.size(), m.y + p.y / points.size());
            return m;
        };
        // Text below the disc (GN) may share the grey at its soft edges:
        // only what lies within the disc's reach of the first middle counts.
        const ImVec2 first = middle(arrow);
        std::vector<ImVec2> inside;
        for (const ImVec2 p : arrow)
            if (haulpath::test::distancePx(p, first) <= 22.0f) inside.push_back(p);
        const ImVec2 mid = middle(inside);
        ImVec2 tip = mid;
        for (const ImVec2 p : inside)
            if (haulpath::test::distancePx(p, mid) > haulpath::test::distancePx(tip, mid)) tip = p;
        // A bearing on the screen: clockwise from up.
        return std::atan2(tip.x - mid.x, mid.y - tip.y) * 180.0 / 3.14159265358979;
    };
    CHECK(std::fabs(arrow_bearing_deg(0.0)) < 8.0);
    CHECK(std::fabs(arrow_bearing_deg(90.0) - 90.0) < 8.0);
    CHECK(std::fabs(arrow_bearing_deg(-45.0) + 45.0) < 8.0);
}

TEST_CASE("a route with no clear path still shows where it would run, as Plain shows it, with Plain off") {
    // The demo with West's entry walled in, closer than the turning radius on
    // every side: West's routes have no clear path; the others are direct,
    // so Plain adds nothing of theirs.
    haulpath::Scene scene = haulpath::load_project(demoPath()).scene;
    const haulpath::Vec2 at = scene.pairs[0].entry.position();
    constexpr double kRoomM = 14.0, kWallM = 1.0;
    const auto wall = [&](const std::string& name, double x0, double y0, double x1, double y1) {
        scene.barriers.push_back({name, haulpath::BarrierKind::Other,
                                  {{at.x_m + x0, at.y_m + y0}, {at.x_m + x1, at.y_m + y0},
                                   {at.x_m + x1, at.y_m + y1}, {at.x_m + x0, at.y_m + y1}}});
    };
    wall("North wall", -kRoomM, kRoomM, kRoomM, kRoomM + kWallM);
    wall("South wall", -kRoomM, -kRoomM - kWallM, kRoomM, -kRoomM);
    wall("West wall", -kRoomM - kWallM, -kRoomM, -kRoomM, kRoomM);
    wall("East wall", kRoomM, -kRoomM, kRoomM + kWallM, kRoomM);
    haulpath::test::TempDir dir;
    const std::string project = dir / "blocked.json";
    scene.site.image.clear();
    haulpath::save_project(scene, project);
    shell::OffscreenApp app(1000, 700);
    app.open(project);
    REQUIRE_FALSE(app.state.doc.solution().routes[0].error.empty());
    for (const haulpath::RouteResult& r : app.state.doc.solution().routes)
        if (r.pair != scene.pairs[0].name) REQUIRE(r.turntable.planning.status == haulpath::PlanStatus::Direct);
    app.state.ui.show_plain = false;
    const Rgba8Image off = app.render(shell::FrameKind::Canvas);
    app.state.ui.show_plain = true;
    const Rgba8Image on = app.render(shell::FrameKind::Canvas);
    CHECK(off.rgba == on.rgba);
}
