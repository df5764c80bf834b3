#include "haulpath/scene/site_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "haulpath/scene/limits.h"

namespace haulpath {

namespace {

template <class Visit>
void for_each_position(Scene& scene, Visit&& visit) {
    const auto pose = [&](Pose& p) { visit(p.x_m, p.y_m); };
    for (EntryExitPair& pair : scene.pairs) {
        pose(pair.entry);
        pose(pair.exit);
    }
    for (DumpPoint& dump : scene.dumps) pose(dump.pose);
    for (RouteSettings& route : scene.routes) {
        for (WaypointList list : {WaypointList::InboundTurntable, WaypointList::InboundReverse, WaypointList::Outbound})
            for (Pose& p : waypoint_list(route.waypoints, list)) pose(p);
        if (route.reverse_point) pose(*route.reverse_point);
    }
    for (Barrier& barrier : scene.barriers)
        for (Vec2& v : barrier.vertices) visit(v.x_m, v.y_m);
    if (scene.site.boundary)
        for (Vec2& v : *scene.site.boundary) visit(v.x_m, v.y_m);
}

}  // namespace

ValueRange grid_range(double origin_m) {
    return {std::max(limits::kGridCoordinateM.min, origin_m + limits::kCoordinateM.min),
            std::min(limits::kGridCoordinateM.max, origin_m + limits::kCoordinateM.max), false, limits::kCoordinateM.unit};
}

std::string grid_text(Vec2 grid_m) {
    char text[96];
    std::snprintf(text, sizeof text, "(%.3f, %.3f)", grid_m.x_m, grid_m.y_m);
    return text;
}

std::string within_text() {
    return std::to_string(static_cast<long long>(limits::kCoordinateM.max)) + " " + limits::kCoordinateM.unit;
}

Vec2 origin_for(const std::vector<Vec2>& grid_positions_m) {
    // Axis by axis: a survey grid's eastings can be far from zero while its
    // northings are not, or the other way round.
    const auto axis = [&](double Vec2::*member) {
        double lo = INFINITY, hi = -INFINITY;
        for (Vec2 p : grid_positions_m) {
            // One beyond the grid is refused, with its range, where it is read.
            if (!limits::kGridCoordinateM.contains(p.x_m) || !limits::kGridCoordinateM.contains(p.y_m)) continue;
            lo = std::min(lo, p.*member);
            hi = std::max(hi, p.*member);
        }
        if (lo > hi || !(std::max(std::fabs(lo), std::fabs(hi)) > kGridOriginAfterM)) return 0.0;
        const double origin_m = kGridOriginStepM * std::round(0.5 * (lo + hi) / kGridOriginStepM);
        // Every position within a factor of two of the origin, on its side of
        // zero (Sterbenz): else some would not come back as they were read,
        // and the axis is worked from zero as before.
        const double near = std::min(std::fabs(lo), std::fabs(hi)), far = std::max(std::fabs(lo), std::fabs(hi));
        const bool one_side = (lo > 0.0) == (origin_m > 0.0) && (hi > 0.0) == (origin_m > 0.0);
        return one_side && near >= 0.5 * std::fabs(origin_m) && far <= 2.0 * std::fabs(origin_m) ? origin_m : 0.0;
    };
    return {axis(&Vec2::x_m), axis(&Vec2::y_m)};
}

bool translate_positions(Scene& scene, Vec2 by_m) {
    bool fits = true;
    for_each_position(scene, [&](double& x_m, double& y_m) {
        x_m += by_m.x_m;
        y_m += by_m.y_m;
        fits = fits && limits::kCoordinateM.contains(x_m) && limits::kCoordinateM.contains(y_m);
    });
    return fits;
}

Scene scene_in_grid(const Scene& scene) {
    Scene grid = scene;
    translate_positions(grid, scene.site.origin);
    const Vec2 zero_px = image_pixel_from_world(scene.site.calibration, Vec2{-scene.site.origin.x_m, -scene.site.origin.y_m});
    grid.site.calibration.origin_x_px = zero_px.x_m;
    grid.site.calibration.origin_y_px = zero_px.y_m;
    grid.site.origin = {};
    return grid;
}

Solution solution_in_grid(const Solution& solution) {
    Solution grid = solution;
    const Vec2 by = solution.origin;
    const auto move = [&](Vec2& p) { p = p + by; };
    const auto move_pose = [&](Pose& p) {
        p.x_m += by.x_m;
        p.y_m += by.y_m;
    };
    for (RouteResult& route : grid.routes) {
        for (VariantResult* v : {&route.turntable, &route.reverse}) {
            for (Section& section : v->sections) move_pose(section.path.start);
            move_pose(v->reverse_point);
            move(v->clearance.at);
            for (Conflict& c : v->clearance.conflicts) move(c.at);
            for (PlannedVia& via : v->planning.via) move_pose(via.pose);
            for (Path& plain : v->planning.plain) move_pose(plain.start);
            for (Conflict& c : v->planning.plain_conflicts) move(c.at);
        }
    }
    for (RouteCrossings* c : {&grid.turntable_crossings, &grid.reverse_crossings}) {
        for (RouteCrossing& x : c->crossings) move(x.at);
        for (SharedStretch& s : c->shared) {
            move(s.from);
            move(s.to);
        }
    }
    grid.origin = {};
    return grid;
}

std::optional<std::string> set_site_origin(Scene& scene, Vec2 origin_m) {
    if (!limits::kGridCoordinateM.contains(origin_m.x_m) || !limits::kGridCoordinateM.contains(origin_m.y_m))
        return "an origin outside the grid positions a project may hold (" + limits::kGridCoordinateM.text() + ")";
    Scene moved = scene;
    const Vec2 by_m = scene.site.origin - origin_m;
    if (!translate_positions(moved, by_m))
        return "a position of the site would lie more than " + within_text() + " from that origin";
    // The pixel at the new origin, as the image lies now.
    const Vec2 origin_px = image_pixel_from_world(scene.site.calibration, Vec2{-by_m.x_m, -by_m.y_m});
    moved.site.calibration.origin_x_px = origin_px.x_m;
    moved.site.calibration.origin_y_px = origin_px.y_m;
    moved.site.origin = origin_m;
    scene = std::move(moved);
    return std::nullopt;
}

std::optional<std::string> place_in_grid(Scene& scene, Vec2 at_m, Vec2 grid_m) {
    if (!limits::kGridCoordinateM.contains(grid_m.x_m) || !limits::kGridCoordinateM.contains(grid_m.y_m))
        return "east and north must each be " + limits::kGridCoordinateM.text();
    if (!std::isfinite(at_m.x_m) || !std::isfinite(at_m.y_m)) return "the point is not on the site";
    Scene placed = scene;
    // Only the map from the scene to the grid changes: positions, and the
    // image's origin pixel (the pixel at the scene's zero), stay.
    placed.site.origin = grid_m - at_m;
    const auto base = [](double origin_m) {
        return std::fabs(origin_m) > kGridOriginAfterM ? std::round(origin_m / kGridOriginStepM) * kGridOriginStepM
                                                       : 0.0;
    };
    if (const auto problem = set_site_origin(placed, {base(placed.site.origin.x_m), base(placed.site.origin.y_m)}))
        return problem;
    bool in_grid = true;
    const Vec2 origin_m = placed.site.origin;
    for_each_position(placed, [&](double& x_m, double& y_m) {
        in_grid = in_grid && limits::kGridCoordinateM.contains(x_m + origin_m.x_m) &&
                  limits::kGridCoordinateM.contains(y_m + origin_m.y_m);
    });
    if (!in_grid) return "a position of the site would lie outside the grid a project may hold (" +
                         limits::kGridCoordinateM.text() + ")";
    scene = std::move(placed);
    return std::nullopt;
}

}  // namespace haulpath
