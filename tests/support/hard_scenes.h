#pragma once
// Sites made to be hard for a planner that bends paths round corners, each
// with a clear path for every route by construction (the comment of each says
// why), for the demo's truck (turning radius 28.4 m, body 7.6 m wide, 1 m of
// clearance: a gap must be 9.6 m wide to pass). The tests hold the planner to
// finding every route of them; the bench times it on them.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "haulpath/io/project_file.h"

namespace haulpath::test {

inline Barrier hard_box(const std::string& name, double x0, double y0, double x1, double y1) {
    return {name, BarrierKind::Other, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

// A slab `length_m` by `width_m` centred at (x, y), its length along `deg`
// (counter-clockwise from east).
inline Barrier hard_slab(const std::string& name, double x, double y, double length_m, double width_m, double deg) {
    const Vec2 along = direction(rad_from_deg(deg)), across = perp(along);
    const Vec2 c{x, y};
    const double a = 0.5 * length_m, b = 0.5 * width_m;
    return {name, BarrierKind::Other, {c - a * along - b * across, c + a * along - b * across, c + a * along + b * across,
                                       c - a * along + b * across}};
}

// A star of `points` points, tips `outer_m` from its centre and notches
// `inner_m`, the first tip at `first_deg` (counter-clockwise from east).
inline Barrier hard_star(const std::string& name, double x, double y, double outer_m, double inner_m, double first_deg) {
    constexpr int points = 5;
    Barrier star{name, BarrierKind::Stockpile, {}};
    for (int i = 0; i < 2 * points; ++i) {
        const double r_m = i % 2 == 0 ? outer_m : inner_m;
        const Vec2 d = direction(rad_from_deg(first_deg + 180.0 * i / points));
        star.vertices.push_back({x + r_m * d.x_m, y + r_m * d.y_m});
    }
    return star;
}

inline Polygon hard_rectangle(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

inline EntryExitPair hard_pair(const std::string& name, double x, double y, double bearing_deg, double exit_dx_m,
                               double exit_dy_m) {
    return {name, {x, y, heading_from_bearing_rad(bearing_deg)},
            {x + exit_dx_m, y + exit_dy_m, heading_from_bearing_rad(bearing_deg + 180.0)}};
}

inline DumpPoint hard_dump(const std::string& name, double x, double y, double bearing_deg) {
    return {name, {x, y, heading_from_bearing_rad(bearing_deg)}};
}

struct HardScene {
    std::string name;
    Scene scene;
};

// The demo's truck, costs and solver settings on an empty site.
inline Scene hard_base(const std::string& demo_path) {
    Scene scene = load_project(demo_path).scene;
    scene.site.image.clear();
    scene.site.boundary.reset();
    scene.pairs.clear();
    scene.dumps.clear();
    scene.routes.clear();
    scene.barriers.clear();
    return scene;
}

inline std::vector<HardScene> hard_scenes(const std::string& demo_path) {
    std::vector<HardScene> scenes;
    const auto add = [&](const std::string& name, std::vector<EntryExitPair> pairs, std::vector<DumpPoint> dumps,
                         std::vector<Barrier> barriers, std::optional<Polygon> boundary) {
        Scene scene = hard_base(demo_path);
        scene.pairs = std::move(pairs);
        scene.dumps = std::move(dumps);
        scene.barriers = std::move(barriers);
        scene.site.boundary = std::move(boundary);
        scenes.push_back({name, std::move(scene)});
    };
    // Four blocks 30 to 40 m across in a 400 x 300 m yard, never nearer
    // than 10 m to each other or 60 m to the yard's edge.
    add("rectangles", {hard_pair("SW", -150, -100, 45, -10, 10), hard_pair("NW", -150, 100, 135, -10, -10)},
        {hard_dump("E1", 150, 0, 270), hard_dump("E2", 120, 80, 0), hard_dump("E3", 100, -80, 180)},
        {hard_box("R1", -80, -40, -40, 0), hard_box("R2", -20, 20, 20, 60), hard_box("R3", 30, -50, 70, -20),
         hard_box("R4", -60, 50, -30, 90)},
        hard_rectangle(-200, -150, 200, 150));
    // Three thin slabs turned across the way in a 400 x 300 m yard, with
    // open ground round their ends.
    add("rotated slabs", {hard_pair("W", -150, 0, 90, 0, -15)},
        {hard_dump("E1", 150, 0, 270), hard_dump("E2", 140, 60, 0)},
        {hard_slab("Slab 1", -60, 0, 80, 6, 60), hard_slab("Slab 2", 20, 10, 90, 6, -50),
         hard_slab("Slab 3", 80, -40, 60, 6, 20)},
        hard_rectangle(-200, -150, 200, 150));
    // Three star-shaped stockpiles 50 m across with no boundary at all: the
    // open ground round them is a way past.
    add("stars", {hard_pair("West", -150, 0, 90, 0, -15)},
        {hard_dump("East dump", 150, 0, 270), hard_dump("North dump", 60, 110, 180)},
        {hard_star("Star 1", -40, 5, 25, 10, 90), hard_star("Star 2", 30, -20, 25, 10, 60),
         hard_star("Star 3", 55, 40, 25, 10, 30)},
        std::nullopt);
    // Fins across a 120 m wide yard from alternate sides, each leaving 45 m
    // at its open end, 60 m apart: a slalom.
    add("staggered fins", {hard_pair("West", -170, 0, 90, 0, -15)},
        {hard_dump("East dump", 175, 0, 270), hard_dump("East reverse", 175, 20, 90)},
        {hard_box("Fin 1", -63, -60, -57, 15), hard_box("Fin 2", -3, -15, 3, 60), hard_box("Fin 3", 57, -60, 63, 15)},
        hard_rectangle(-220, -60, 240, 60));
    // Two rooms 160 x 140 m joined by a corridor 80 m long and 24 m wide,
    // the boundary itself; the dumps in the far room, reversed into from
    // every side.
    add("corridor between rooms", {hard_pair("A", -150, 0, 90, 0, -20)},
        {hard_dump("B east", 150, 0, 90), hard_dump("B west", 150, 0, 270), hard_dump("B north", 120, 30, 0)},
        {},
        Polygon{{-200, -70}, {-40, -70}, {-40, -12}, {40, -12}, {40, -70}, {200, -70},
                {200, 70}, {40, 70}, {40, 12}, {-40, 12}, {-40, 70}, {-200, 70}});
    // A wall across a 400 x 200 m yard with one gap 10.6 m wide, 1 m more
    // than the body needs, square to the way through, which runs straight.
    add("gap just wider than the body", {hard_pair("West", -150, 0, 90, 0, -20)},
        {hard_dump("Beyond", 100, 0, 90), hard_dump("Beyond rev", 100, -30, 270)},
        {hard_box("Wall north", -3, 5.3, 3, 100), hard_box("Wall south", -3, -100, 3, -5.3)},
        hard_rectangle(-200, -100, 200, 100));
    // The entry inside a U 140 m wide, 40 m from its closed end and facing
    // it: a half turn to the left keeps clear of the U (the test checks it)
    // and leads out of its open end.
    add("U-trap", {hard_pair("Inside", 0, 0, 90, 0, -15)},
        {hard_dump("East", 200, 0, 270), hard_dump("East 2", 200, 60, 0)},
        {hard_box("U base", 40, -76, 46, 76), hard_box("U north", -100, 70, 46, 76),
         hard_box("U south", -100, -76, 46, -70)},
        std::nullopt);
    return scenes;
}

}  // namespace haulpath::test
