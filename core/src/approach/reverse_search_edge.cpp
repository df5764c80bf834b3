#include "haulpath/approach/reverse_search_edge.h"

namespace haulpath {
namespace {

// How far apart the touching circles are kept, relative to their radius: enough
// that rounding cannot remove the straight of zero length, too little to matter.
constexpr double kTouchGap = 1e-9;

}  // namespace

ArcArcEdge::ArcArcEdge(const Pose& from, const Pose& dump, double turning_radius_m, Steer side)
    : r_(turning_radius_m), k_(side == Steer::Left ? 1.0 : -1.0), dump_(dump.position()),
      exit_(direction(dump.heading_rad)), normal_(perp(exit_)),
      start_dir_(direction(from.heading_rad)),
      first_centre_(from.position() + (k_ * turning_radius_m) * perp(start_dir_)),
      offset_along_m_(dot(dump_ - first_centre_, exit_)), offset_across_m_(dot(dump_ - first_centre_, normal_)),
      touch_m_(2.0 * turning_radius_m * (1.0 + kTouchGap)) {}

// Driving out of the dump: straight s, then the arc of hand k turning a, to the
// cusp, whose heading is the exit's turned by k*a. The forward path's last arc
// has the other hand, so its centre lies 2r from the reverse arc's centre
// (q + k r n), towards the cusp's right for k left: in the exit's frame it is
// (s + 2 r sin a, k r (1 - 2 cos a)).
Vec2 ArcArcEdge::last_centre(double cos_a, double sin_a, double straight_m) const {
    return dump_ + (straight_m + 2.0 * r_ * sin_a) * exit_ + (k_ * r_ * (1.0 - 2.0 * cos_a)) * normal_;
}

double ArcArcEdge::room_m2(double cos_a) const {
    const double across_m = offset_across_m_ + k_ * r_ * (1.0 - 2.0 * cos_a);
    return touch_m_ * touch_m_ - across_m * across_m;
}

double ArcArcEdge::straight_m(double cos_a, double sin_a, int branch) const {
    // |last centre - first centre| = touch: a quadratic in the straight.
    const double room = room_m2(cos_a);
    if (room < 0.0) return NAN;
    return -offset_along_m_ - 2.0 * r_ * sin_a + branch * std::sqrt(room);
}

ArcArcEdge::TwoArcs ArcArcEdge::forward(double cos_a, double sin_a, double straight_m) const {
    const Vec2 apart = last_centre(cos_a, sin_a, straight_m) - first_centre_;
    // Where the circles touch the truck heads along k * perp(apart): the first
    // arc (hand k) turns onto that, the last (hand -k) onto the cusp's heading.
    const Vec2 touch_dir = k_ * perp(apart);
    const Vec2 cusp_dir = cos_a * exit_ + (k_ * sin_a) * normal_;
    if (k_ > 0) return {ccw_angle_rad(start_dir_, touch_dir), ccw_angle_rad(cusp_dir, touch_dir)};
    return {ccw_angle_rad(touch_dir, start_dir_), ccw_angle_rad(touch_dir, cusp_dir)};
}

}  // namespace haulpath
