#pragma once
// The reverse point a driver would choose: the one that minimises the trip's
// time or money, with the reverse into the dump made of a reverse arc (possibly
// none) and a straight of at least a minimum length, and the forward part a
// shortest Dubins path to the cusp.
#include <cmath>
#include <optional>

#include "haulpath/approach/reverse_objective.h"
#include "haulpath/curves/one_cusp.h"

namespace haulpath {

// The reverse part of an approach, driven in reverse into the dump: an arc of
// hand `side` (relative to the way the truck faces) turning `arc_rad`, then a
// straight of `straight_m`.
struct ReverseShape {
    Steer side = Steer::Left;
    double arc_rad = 0.0;
    double straight_m = 0.0;

    double length_m(double turning_radius_m) const { return arc_rad * turning_radius_m + straight_m; }
};

// Where the truck stops to reverse along `shape` into `dump`: the reverse run
// backwards, i.e. driven forward out of the dump, straight then arc.
Pose reverse_shape_cusp(const Pose& dump, double turning_radius_m, const ReverseShape& shape);

// The shortest forward path to the shape's cusp, then the shape in reverse.
ReverseApproach reverse_approach_shaped(const Pose& from, const Pose& dump, double turning_radius_m,
                                        WordSet words, const ReverseShape& shape);

struct ReverseLimits {
    double min_straight_m = 0.0;
    double max_length_m = INFINITY;  // arc and straight together
};

// The shape that minimises objective(forward length, reverse length) within
// `limits`, or empty when none fits (max_length_m below min_straight_m). `seed`,
// when given and within the limits, is evaluated and refined too, so the result
// is never worse than it. Deterministic.
std::optional<ReverseShape> search_reverse_shape(const Pose& from, const Pose& dump, double turning_radius_m,
                                                 WordSet words, const ReverseObjective& objective,
                                                 const ReverseLimits& limits,
                                                 const std::optional<ReverseShape>& seed);

}  // namespace haulpath
