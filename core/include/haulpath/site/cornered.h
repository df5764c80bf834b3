#pragma once
// A pose no path can reach (or leave) clear: every bounded-curvature path into
// it runs, in its last stretch, within the margin of one obstacle. Traced back
// from the pose, a path of curvature at most 1/R stays between the two full
// turns until it has turned a quarter turn; if the straight and both full
// turns traced back meet the same obstacle within that, and the obstacle
// covers the line between the places they meet it, every path into the pose
// crosses that line within the margin of it. The test follows the rear axle's
// centre, a point of the body: where it cannot pass, the body cannot. The
// planner passes as `margin_m` its margin plus the disc the body holds about
// the axle (the least of its half width, overhang and reach ahead).
#include "haulpath/site/clearance.h"

namespace haulpath {

struct Cornered {
    bool cornered = false;
    int obstacle = kNoObstacle;
    double within_m = 0.0;  // the longest of the three traces before they meet it
};

// `arriving`: the paths into `pose` (else out of it).
Cornered cornered_at(const Pose& pose, bool arriving, const Obstacles& obstacles, double turning_radius_m,
                     double margin_m);

}  // namespace haulpath
