#pragma once
// A path is a list of segments, each an arc of the turning radius or a straight,
// driven forward or in reverse. Arc sides are relative to the direction the truck
// faces (the paper's convention for the reverse arc), not its direction of travel.
#include <string>
#include <vector>

#include "haulpath/geom/geometry.h"

namespace haulpath {

enum class Steer { Left, Straight, Right };
enum class Gear { Forward, Reverse };

struct Segment {
    Steer steer = Steer::Straight;
    Gear gear = Gear::Forward;
    double length_m = 0.0;  // distance travelled along the segment, >= 0
};

// Pose reached from `start` after driving `segment` on circles of `turning_radius_m`.
Pose advance(const Pose& start, const Segment& segment, double turning_radius_m);

struct Path {
    Pose start;
    double turning_radius_m = 0.0;
    std::vector<Segment> segments;

    double length_m() const;
    double length_m(Gear gear) const;
    Pose end_pose() const;
    // The pose `along_m` from the start (clamped to the path).
    Pose pose_at(double along_m) const;
    // Form such as "LSR" or "RSL|R": one letter per non-zero segment, '|' at each
    // change of gear.
    std::string form() const;
    // Points along the path at most `step_m` apart, including both ends.
    std::vector<Pose> sample(double step_m) const;

    // Appends `other` (which must start where this path ends) to this path.
    void append(const Path& other);
    // Appends a segment, skipping zero-length ones.
    void push(Steer steer, Gear gear, double length_m);
};

char steer_letter(Steer steer);

}  // namespace haulpath
