// The canvas's path drawing with no display: the pick finds the nearest point
// of a section exactly, and what is drawn stays near the viewport, finite and
// few, at the closest zoom a million metres from the origin.
#include <doctest/doctest.h>
#include <imgui.h>

#include <cmath>
#include <functional>
#include <vector>

#include "canvas/backdrop.h"
#include "canvas/ground_drawing.h"
#include "haulpath/scene/solve.h"
#include "canvas/path_drawing.h"
#include "widgets/theme.h"

namespace {

namespace ui = haulpath::ui;
using haulpath::Pose;
using haulpath::Vec2;

constexpr float kWidthPx = 1600.0f;
constexpr float kHeightPx = 1000.0f;

class ImGuiFrames {
public:
    ImGuiFrames() {
        ImGui::CreateContext();
        ui::applyTheme();
        unsigned char* pixels = nullptr;
        int width = 0, height = 0;
        ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
        ImGui::GetIO().DisplaySize = ImVec2(kWidthPx, kHeightPx);
        ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
    }
    ~ImGuiFrames() { ImGui::DestroyContext(); }
    ImGuiFrames(const ImGuiFrames&) = delete;
    ImGuiFrames& operator=(const ImGuiFrames&) = delete;

    // Runs `draw` into a full-screen window's list; returns the vertices it added.
    std::vector<ImDrawVert> frame(const std::function<void(ImDrawList*)>& draw) {
        ImGui::NewFrame();
        ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f));
        ImGui::SetNextWindowSize(ImVec2(kWidthPx, kHeightPx));
        ImGui::Begin("paths", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground);
        ImDrawList* list = ImGui::GetWindowDrawList();
        const int before = list->VtxBuffer.Size;
        draw(list);
        const std::vector<ImDrawVert> drawn(list->VtxBuffer.begin() + before, list->VtxBuffer.end());
        ImGui::End();
        ImGui::Render();
        return drawn;
    }
};

// One pair south-west of one dump, like the editing tests' small site, moved
// by `offset`.
haulpath::Scene smallSite(Vec2 offset) {
    haulpath::Scene scene;
    haulpath::EntryExitPair pair;
    pair.name = "West";
    pair.entry = {offset.x_m - 200.0, offset.y_m - 120.0, haulpath::heading_from_bearing_rad(60.0)};
    pair.exit = {offset.x_m - 210.0, offset.y_m - 100.0, haulpath::heading_from_bearing_rad(240.0)};
    scene.pairs.push_back(pair);
    haulpath::DumpPoint dump;
    dump.name = "Front";
    dump.pose = {offset.x_m, offset.y_m, haulpath::heading_from_bearing_rad(180.0)};
    scene.dumps.push_back(dump);
    return scene;
}

ui::View viewAt(Vec2 centre, double px_per_m) {
    ui::View view;
    view.setViewport(ImVec2(0.0f, 0.0f), ImVec2(kWidthPx, kHeightPx));
    view.setCentre(centre);
    view.setPixelsPerMetre(px_per_m);
    return view;
}

ui::PathHit pick(ImGuiFrames& frames, const ui::View& view, const haulpath::RouteResult& route, ui::VariantShown shown,
                 ImVec2 cursor) {
    ui::PathHit hit;
    frames.frame([&](ImDrawList* draw) { ui::drawRoute(draw, view, route, 0, shown, ui::RouteDrawStyle{}, cursor, hit); });
    return hit;
}

}  // namespace

TEST_CASE("the path pick finds the nearest point of a section: the pose there and the distance along it") {
    ImGuiFrames frames;
    const haulpath::Scene scene = smallSite({0.0, 0.0});
    const haulpath::Solution solution = haulpath::solve(scene);
    REQUIRE(solution.routes.size() == 1);
    const haulpath::RouteResult& route = solution.routes[0];
    for (const double px_per_m : {3.0, ui::kMaxPixelsPerMetre}) {
        CAPTURE(px_per_m);
        const haulpath::Section& section = route.turntable.sections.at(0);
        const haulpath::Path& path = section.path;
        int checked = 0;
        Pose pose = path.start;
        double along_m = 0.0;
        for (const haulpath::Segment& segment : path.segments) {
            for (int i = 1; i <= 4; ++i) {
                haulpath::Segment part = segment;
                part.length_m = segment.length_m * i / 5.0;
                const Pose expected = haulpath::advance(pose, part, path.turning_radius_m);
                CAPTURE(along_m + part.length_m);
                const ui::View view = viewAt(expected.position(), px_per_m);
                const ImVec2 on = view.worldToScreen(expected.position());
                ui::PathHit hit = pick(frames, view, route, ui::VariantShown::Turntable, on);
                REQUIRE(hit.found);
                CHECK(hit.reverse_variant == false);
                CHECK(hit.section == 0);
                CHECK(hit.distance_px < 0.01);
                CHECK(hit.along_m == doctest::Approx(along_m + part.length_m).epsilon(1e-6));
                CHECK(std::hypot(hit.pose.x_m - expected.x_m, hit.pose.y_m - expected.y_m) < 1e-3 / px_per_m);
                CHECK(std::fabs(haulpath::wrap_pi(hit.pose.heading_rad - expected.heading_rad)) < 1e-6);

                // Five pixels to one side: found, five pixels away, at the same place along.
                const ImVec2 side = view.screenDirection(expected.heading_rad + 0.5 * haulpath::kPi);
                hit = pick(frames, view, route, ui::VariantShown::Turntable, ImVec2(on.x + 5.0f * side.x, on.y + 5.0f * side.y));
                REQUIRE(hit.found);
                CHECK(hit.distance_px == doctest::Approx(5.0).epsilon(0.01));
                CHECK(hit.along_m == doctest::Approx(along_m + part.length_m).epsilon(0.01));
                // Past the pick radius on the open side of a section: nothing.
                if (px_per_m == ui::kMaxPixelsPerMetre) {
                    const float far = static_cast<float>(ui::kPathPickRadiusPx) + 2.0f;
                    hit = pick(frames, view, route, ui::VariantShown::Turntable, ImVec2(on.x + far * side.x, on.y + far * side.y));
                    CHECK_FALSE(hit.found);
                }
                ++checked;
            }
            pose = haulpath::advance(pose, segment, path.turning_radius_m);
            along_m += segment.length_m;
        }
        CHECK(checked >= 8);
    }
}

TEST_CASE("at the closest and farthest zooms a million metres out, what is drawn is finite, near the viewport and bounded") {
    ImGuiFrames frames;
    const Vec2 offset{1.0e6, -1.0e6};
    const haulpath::Scene scene = smallSite(offset);
    const haulpath::Solution solution = haulpath::solve(scene);
    REQUIRE(solution.routes.size() == 1);
    const haulpath::RouteResult& route = solution.routes[0];
    REQUIRE(route.error.empty());
    // Views centred on the dump, on the paths' arcs and straights, and beside them.
    std::vector<Vec2> centres{offset, {offset.x_m + 30.0, offset.y_m + 30.0}};
    for (const auto* variant : {&route.turntable, &route.reverse}) {
        for (const haulpath::Section& section : variant->sections) {
            for (const Pose& pose : section.path.sample(7.0)) centres.push_back(pose.position());
        }
    }
    constexpr float kNearPx = 40.0f;
    for (const double px_per_m : {ui::kMaxPixelsPerMetre, 20.0, ui::kMinPixelsPerMetre}) {
        for (const Vec2 centre : centres) {
            CAPTURE(px_per_m);
            CAPTURE(centre.x_m - offset.x_m);
            CAPTURE(centre.y_m - offset.y_m);
            const ui::View view = viewAt(centre, px_per_m);
            ui::PathHit hit;
            const std::vector<ImDrawVert> drawn = frames.frame([&](ImDrawList* draw) {
                ui::drawGrid(draw, view, Vec2{});
                ui::RouteDrawStyle style;
                style.selected = true;
                ui::drawRoute(draw, view, route, 0, ui::VariantShown::Both, style, ImVec2(800.0f, 500.0f), hit);
            });
            CHECK(drawn.size() < 20000);
            int outside = 0;
            for (const ImDrawVert& v : drawn) {
                outside += !(std::isfinite(v.pos.x) && std::isfinite(v.pos.y) && v.pos.x > -kNearPx && v.pos.y > -kNearPx &&
                             v.pos.x < kWidthPx + kNearPx && v.pos.y < kHeightPx + kNearPx);
            }
            CHECK(outside == 0);

            // The turntable may be larger than the view, but no larger than itself.
            const std::vector<ImDrawVert> table =
                frames.frame([&](ImDrawList* draw) { ui::drawTurntable(draw, view, scene.dumps[0], scene.turntable); });
            const ImVec2 dump = view.worldToScreen(scene.dumps[0].pose.position());
            const double reach_px = view.pixelsFromMetres(0.5 * scene.turntable.diameter_m) + 2.0;
            const bool shows = std::fabs(dump.x - 0.5f * kWidthPx) < 0.5 * kWidthPx + reach_px &&
                               std::fabs(dump.y - 0.5f * kHeightPx) < 0.5 * kHeightPx + reach_px;
            CHECK(table.empty() != shows);
            CHECK(table.size() < 3000);
            int beyond = 0;
            for (const ImDrawVert& v : table) {
                beyond += !(std::isfinite(v.pos.x) && std::isfinite(v.pos.y) &&
                            std::hypot(v.pos.x - dump.x, v.pos.y - dump.y) < reach_px + 2.0);
            }
            CHECK(beyond == 0);
        }
    }
}

TEST_CASE("the ground drawn a million metres out: each variant in its colour, finite, near the viewport and bounded") {
    ImGuiFrames frames;
    const Vec2 offset{1.0e6, -1.0e6};
    const haulpath::Scene scene = smallSite(offset);
    const haulpath::Solution solution = haulpath::solve(scene);
    ui::GroundSet set;
    set.ground = haulpath::ground_freed(scene, solution);
    REQUIRE(set.ground.dumps_measured == 1);
    for (const haulpath::DumpGround& d : set.ground.dumps) {
        set.turntable_fill.push_back(haulpath::trapezoids(d.turntable.outlines));
        set.reverse_fill.push_back(haulpath::trapezoids(d.reverse.outlines));
    }
    const auto has = [](const std::vector<ImDrawVert>& drawn, ImU32 colour) {
        for (const ImDrawVert& v : drawn)
            if (v.col == colour) return true;
        return false;
    };
    // Without a hatch texture (as here), each variant's ground is a plain fill.
    const ImU32 turntable = ui::groundColour(true, 60), reverse = ui::groundColour(false, 60);
    const ui::View fitted = viewAt(offset, 4.0);
    const std::vector<ImDrawVert> one =
        frames.frame([&](ImDrawList* draw) { ui::drawGround(draw, fitted, set, ui::VariantShown::Turntable, nullptr); });
    CHECK(has(one, turntable));
    CHECK_FALSE(has(one, reverse));
    const std::vector<ImDrawVert> both =
        frames.frame([&](ImDrawList* draw) { ui::drawGround(draw, fitted, set, ui::VariantShown::Both, nullptr); });
    CHECK(has(both, turntable));
    CHECK(has(both, reverse));
    constexpr float kNearPx = 40.0f;
    for (const double px_per_m : {ui::kMaxPixelsPerMetre, 20.0, ui::kMinPixelsPerMetre}) {
        for (const Vec2 centre : {offset, Vec2{offset.x_m + 20.0, offset.y_m + 5.0}, Vec2{offset.x_m - 49.0, offset.y_m}}) {
            CAPTURE(px_per_m);
            const ui::View view = viewAt(centre, px_per_m);
            const std::vector<ImDrawVert> drawn =
                frames.frame([&](ImDrawList* draw) { ui::drawGround(draw, view, set, ui::VariantShown::Both, nullptr); });
            CHECK(drawn.size() < 60000);
            int outside = 0;
            for (const ImDrawVert& v : drawn)
                outside += !(std::isfinite(v.pos.x) && std::isfinite(v.pos.y) && v.pos.x > -kNearPx &&
                             v.pos.y > -kNearPx && v.pos.x < kWidthPx + kNearPx && v.pos.y < kHeightPx + kNearPx);
            CHECK(outside == 0);
        }
    }
}
