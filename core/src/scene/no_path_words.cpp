#include "haulpath/scene/no_path_words.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

#include "haulpath/geom/distance.h"
#include "haulpath/geom/outline_gap.h"
#include "haulpath/site/walled_apart.h"

namespace haulpath {
namespace {

std::string one_decimal(double value) {
    std::array<char, 64> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, std::chars_format::fixed, 1);
    return std::string(buffer.data(), result.ptr);
}

double distance_to_path(Vec2 p, const std::vector<Pose>& samples) {
    double best_m = INFINITY;
    for (const Pose& s : samples) best_m = std::min(best_m, norm(p - s.position()));
    return best_m;
}

constexpr double kPathSampleStepM = 2.0;

}  // namespace

std::string obstacle_words(const Scene& scene, int obstacle) {
    if (obstacle == kBoundary) return "the boundary";
    if (obstacle >= 0 && obstacle < static_cast<int>(scene.barriers.size()))
        return scene.barriers[static_cast<std::size_t>(obstacle)].name;
    return "a barrier";
}

std::string no_clear_reverse_words(const Scene& scene, const std::string& from_name, const std::string& dump_name,
                                   int blocked_by, int candidates_clear) {
    const std::string head = "no clear path from " + from_name + " to " + dump_name + ": ";
    if (candidates_clear == 0)
        return head + "every reverse into " + dump_name + " the rule allows runs within " +
               one_decimal(scene.truck.clearance_m) + " m of " + obstacle_words(scene, blocked_by);
    return head + "none of the " + std::to_string(candidates_clear) +
           " reverse points it could reverse in from clear is reached clear";
}

std::string pinned_reverse_blocked_words(const Scene& scene, const std::string& dump_name, int obstacle) {
    return "no clear path from the pinned reverse point to " + dump_name + ": the reverse into it runs within " +
           one_decimal(scene.truck.clearance_m) + " m of " + obstacle_words(scene, obstacle);
}

NarrowGap narrow_gap_near(const Obstacles& obstacles, const Path& path, double needed_m, double near_m) {
    NarrowGap best;
    const std::vector<Pose> samples = path.sample(kPathSampleStepM);
    double best_distance_m = INFINITY;
    const std::vector<Obstacles::Item>& items = obstacles.items();
    for (std::size_t i = 0; i < items.size(); ++i)
        for (std::size_t j = i + 1; j < items.size(); ++j) {
            // Boxes farther apart than the body needs leave room between them.
            if (!items[i].keep_inside && !items[j].keep_inside && box_distance(items[i].box, items[j].box) >= needed_m)
                continue;
            const Polygon& a = *items[i].outline;
            const Polygon& b = *items[j].outline;
            // Outlines that cross, touch, or lie one inside the other leave
            // no gap between them.
            const OutlineGap gap = outline_gap(a, b);
            if (!(gap.width_m < needed_m) || !(gap.width_m > 0.0)) continue;
            if (!items[i].keep_inside && !items[j].keep_inside && (point_in_polygon(a[0], b) || point_in_polygon(b[0], a)))
                continue;
            const double from_path_m = distance_to_path(gap.middle(), samples);
            if (from_path_m > near_m) continue;
            if (from_path_m < best_distance_m) {
                best_distance_m = from_path_m;
                best = {true, items[i].barrier, items[j].barrier, gap.width_m, needed_m};
            }
        }
    return best;
}

namespace {

// How the body placed at a point stands to the obstacle it is not clear of:
// "is outside the boundary, 12.5 m beyond it" when the point itself is out,
// "reaches outside the boundary", "overlaps Stockpile", or "" when it is only
// nearer than the margin.
std::string placed_words(const Scene& scene, int obstacle, const Pose& at, const std::string& what) {
    const std::array<Vec2, 4> corners = body_corners(body_shape(scene.truck), at);
    const Polygon body(corners.begin(), corners.end());
    if (obstacle == kBoundary && scene.site.boundary) {
        const Polygon& boundary = *scene.site.boundary;
        if (!point_in_polygon(at.position(), boundary)) {
            double beyond_m = INFINITY;
            for (std::size_t j = 0; j < boundary.size(); ++j)
                beyond_m = std::min(beyond_m,
                                    point_segment(at.position(), boundary[j], boundary[(j + 1) % boundary.size()]).distance_m);
            return "is outside the boundary, " + one_decimal(beyond_m) + " m beyond it";
        }
        for (Vec2 corner : body)
            if (!point_in_polygon(corner, boundary)) return "reaches outside the boundary";
        return "";
    }
    if (obstacle >= 0 && static_cast<std::size_t>(obstacle) < scene.barriers.size() &&
        polygons_overlap(body, scene.barriers[static_cast<std::size_t>(obstacle)].vertices))
        return "overlaps " + what;
    return "";
}

}  // namespace

std::string end_not_clear_words(const Scene& scene, const LegPlan& plan, const std::string& from_name,
                                const std::string& to_name) {
    const bool start = plan.cause == NoPathCause::StartNotClear;
    const std::string what = obstacle_words(scene, plan.obstacle);
    const std::string placed = placed_words(scene, plan.obstacle, start ? plan.plain.start : plan.plain.end_pose(), what);
    return "the body at " + (start ? from_name : to_name) + " " +
           (placed.empty() ? "is within " + one_decimal(scene.truck.clearance_m) + " m of " + what : placed);
}

std::string no_path_words(const Scene& scene, const Obstacles& obstacles, const LegPlan& plan,
                          const std::string& from_name, const std::string& to_name) {
    const std::string head = "no clear path from " + from_name + " to " + to_name + ": ";
    const double margin_m = std::max(scene.truck.clearance_m, kMinPlannedClearanceM);
    const std::string margin = one_decimal(scene.truck.clearance_m) + " m";
    const std::string what = obstacle_words(scene, plan.obstacle);
    switch (plan.cause) {
        case NoPathCause::StartNotClear:
        case NoPathCause::GoalNotClear: return head + end_not_clear_words(scene, plan, from_name, to_name);
        case NoPathCause::StartCornered:
            return head + "every way out of " + from_name + " runs within " + margin + " of " + what + " in its first " +
                   one_decimal(plan.within_m) + " m (turning radius " + one_decimal(scene.truck.turning_radius_m) + " m)";
        case NoPathCause::GoalCornered:
            return head + "every way into " + to_name + " runs within " + margin + " of " + what + " in its last " +
                   one_decimal(plan.within_m) + " m (turning radius " + one_decimal(scene.truck.turning_radius_m) + " m)";
        case NoPathCause::None:
        case NoPathCause::WalledApart:
        case NoPathCause::SearchExhausted:
        case NoPathCause::BudgetSpent: break;
    }
    const BodyShape body = body_shape(scene.truck);
    const double needed_m = 2.0 * (body.half_width_m + margin_m);
    const WalledApart walled =
        walled_apart(obstacles, body, margin_m, plan.plain.start.position(), plan.plain.end_pose().position());
    if (walled.walled == Walled::Apart)
        return head + (scene.site.boundary ? "the barriers and the boundary wall " : "the barriers wall ") + from_name +
               " apart from " + to_name +
               ": no way between them is even " + one_decimal(walled.disc_m) + " m wide (the body needs " +
               one_decimal(needed_m) + " m)";
    const NarrowGap gap = narrow_gap_near(obstacles, plan.plain, needed_m, 2.0 * scene.truck.turning_radius_m);
    if (gap.found)
        return head + "the gap between " + obstacle_words(scene, gap.first) + " and " + obstacle_words(scene, gap.second) +
               " is " + one_decimal(gap.gap_m) + " m, the body needs " + one_decimal(gap.needed_m) + " m";
    if (plan.cause == NoPathCause::BudgetSpent)
        return head + "the search stopped at its limit of work (" + std::to_string(plan.checks) +
               " clearance checks over " + std::to_string(plan.nodes) +
               " via points) before it had tried every path it can build; the plain path runs into " + what;
    return head + "every path the search can build runs within " + margin + " of a barrier or leaves the boundary;"
                  " the plain path runs into " + what;
}

}  // namespace haulpath
