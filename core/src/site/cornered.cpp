#include "haulpath/site/cornered.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "haulpath/geom/distance.h"

namespace haulpath {
namespace {

constexpr int kBisectionSteps = 40;
// The line between the traces' meeting points is sampled this finely to see
// that the obstacle covers it.
constexpr double kCoverStepM = 0.05;
constexpr int kMaxCoverSamples = 4000;

struct Meeting {
    int obstacle = kNoObstacle;
    double along_m = 0.0;
    Vec2 at;
};

Path trace_of(const Pose& pose, Steer steer, Gear gear, double length_m, double r) {
    Path path;
    path.start = pose;
    path.turning_radius_m = r;
    path.push(steer, gear, length_m);
    return path;
}

// Which obstacle a trace from `pose` comes within the margin of, if any.
int obstacle_met(const Pose& pose, Steer steer, Gear gear, double limit_m, const Obstacles& obstacles, double r,
                 double margin_m) {
    // The pose itself is known clear (the planner checks it first).
    return first_conflict(trace_of(pose, steer, gear, limit_m, r), BodyShape{}, obstacles, margin_m, true);
}

// Where a trace from `pose` first comes within the margin of `obstacle`,
// which obstacle_met gave for it.
Meeting first_meeting(const Pose& pose, Steer steer, Gear gear, double limit_m, const Obstacles& obstacles,
                      double r, double margin_m, int obstacle) {
    const BodyShape point;
    const auto trace = [&](double length_m) { return trace_of(pose, steer, gear, length_m, r); };
    Meeting meeting;
    meeting.obstacle = obstacle;
    double clear_m = 0.0, met_m = limit_m;
    for (int i = 0; i < kBisectionSteps; ++i) {
        const double mid_m = 0.5 * (clear_m + met_m);
        if (first_conflict(trace(mid_m), point, obstacles, margin_m, true) == kNoObstacle)
            clear_m = mid_m;
        else
            met_m = mid_m;
    }
    meeting.along_m = met_m;
    meeting.at = trace(met_m).end_pose().position();
    return meeting;
}

// Within the margin of the obstacle, or on its far side (inside a barrier,
// outside the boundary); `near` holds the outline's edges that come within
// the margin of the line sampled.
bool covered(Vec2 p, const Obstacles::Item& item, const std::vector<std::size_t>& near, double margin_m) {
    const Polygon& outline = *item.outline;
    for (std::size_t j : near)
        if (point_segment(p, outline[j], outline[(j + 1) % outline.size()]).distance_m < margin_m) return true;
    return point_in_polygon(p, outline) != item.keep_inside;
}

std::vector<std::size_t> edges_near(const Obstacles::Item& item, Vec2 a, Vec2 b, double margin_m) {
    Box line;
    line.add(a);
    line.add(b);
    const Box grown = line.grown(margin_m);
    const Polygon& outline = *item.outline;
    std::vector<std::size_t> near;
    for (std::size_t j = 0; j < outline.size(); ++j) {
        Box edge;
        edge.add(outline[j]);
        edge.add(outline[(j + 1) % outline.size()]);
        if (box_distance(edge, grown) == 0.0) near.push_back(j);
    }
    return near;
}

}  // namespace

Cornered cornered_at(const Pose& pose, bool arriving, const Obstacles& obstacles, double turning_radius_m,
                     double margin_m) {
    Cornered result;
    const double limit_m = kHalfPi * turning_radius_m;
    const Gear gear = arriving ? Gear::Reverse : Gear::Forward;
    constexpr std::array<Steer, 3> kSteers = {Steer::Left, Steer::Straight, Steer::Right};
    // Cornered only by one obstacle that all three traces meet: where they
    // meet it is found only then.
    int obstacle = kNoObstacle;
    for (Steer steer : kSteers) {
        const int met = obstacle_met(pose, steer, gear, limit_m, obstacles, turning_radius_m, margin_m);
        if (met == kNoObstacle || (steer != kSteers[0] && met != obstacle)) return result;
        obstacle = met;
    }
    std::array<Meeting, 3> meetings;
    for (std::size_t k = 0; k < kSteers.size(); ++k)
        meetings[k] = first_meeting(pose, kSteers[k], gear, limit_m, obstacles, turning_radius_m, margin_m, obstacle);
    const Obstacles::Item* item = nullptr;
    for (const Obstacles::Item& candidate : obstacles.items())
        if (candidate.barrier == obstacle) item = &candidate;
    if (!item) return result;
    for (int k = 0; k < 2; ++k) {
        const Vec2 a = meetings[static_cast<std::size_t>(k)].at, b = meetings[static_cast<std::size_t>(k) + 1].at;
        const double within_m = margin_m * (1.0 + 1e-6) + 1e-9;
        const std::vector<std::size_t> near = edges_near(*item, a, b, within_m);
        const int samples = std::clamp(static_cast<int>(std::ceil(norm(b - a) / kCoverStepM)), 1, kMaxCoverSamples);
        for (int i = 0; i <= samples; ++i)
            if (!covered(a + (static_cast<double>(i) / samples) * (b - a), *item, near, within_m)) return result;
    }
    result.cornered = true;
    result.obstacle = obstacle;
    for (const Meeting& m : meetings) result.within_m = std::max(result.within_m, m.along_m);
    return result;
}

}  // namespace haulpath
