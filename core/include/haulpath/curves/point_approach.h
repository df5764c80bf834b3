#pragma once
// Paths from a directed point to a point whose arrival heading is free:
// an arc then a straight (LS, RS), or, when the point lies inside the turning
// circle on one side, an arc then an arc of the other hand (RL, LR).
#include <optional>

#include "haulpath/geom/path.h"

namespace haulpath {

// Such a path without its Path: the two pieces' lengths and the direction of
// travel on arrival (unit length). Searches cost candidates with these and
// build a Path only for the one they keep.
struct PointApproach {
    double first_m = 0.0;   // the arc
    double second_m = 0.0;  // the straight, or the arc of the other hand
    Vec2 arrival;
};

// Arc on the `side` circle of `from`, then straight to `target`. Empty when the
// target lies strictly inside that circle.
std::optional<PointApproach> arc_line_solution(const Pose& from, Vec2 target, double turning_radius_m,
                                               Steer side);

// Arc on the `first` circle, then the opposite hand, ending at `target`: the
// second circle touches the first and passes through the target, which gives
// two solutions or none. Returns how many were written to `out`.
int arc_arc_solutions(const Pose& from, Vec2 target, double turning_radius_m, Steer first,
                      PointApproach out[2]);

std::optional<Path> arc_line_to_point(const Pose& from, Vec2 target, double turning_radius_m,
                                      Steer side);

// The shorter of the two arc-arc paths, if they exist.
std::optional<Path> arc_arc_to_point(const Pose& from, Vec2 target, double turning_radius_m,
                                     Steer first);

// The Path of a solution.
Path point_approach_path(const Pose& from, double turning_radius_m, Steer first, Steer second,
                         const PointApproach& a);

}  // namespace haulpath
