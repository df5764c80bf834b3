#include "haulpath/curves/point_approach.h"

#include <cmath>

namespace haulpath {
namespace {

// A target this close (squared, in turning radii) inside the circle counts as on it.
constexpr double kOnCircleEps = 1e-12;

double sign_of(Steer side) { return side == Steer::Left ? 1.0 : -1.0; }

// Turn of an arc of hand `side` from radial `from` to radial `to`: left arcs run
// counter-clockwise about their centre, right arcs clockwise.
double arc_turn_rad(Steer side, Vec2 from, Vec2 to) {
    return side == Steer::Left ? ccw_angle_rad(from, to) : ccw_angle_rad(to, from);
}

}  // namespace

std::optional<PointApproach> arc_line_solution(const Pose& from, Vec2 target, double turning_radius_m,
                                               Steer side) {
    const double r = turning_radius_m;
    const double k = sign_of(side);
    const Vec2 h = direction(from.heading_rad);
    // Work in turning radii, centred on the turning circle.
    const Vec2 w = (1.0 / r) * (target - (from.position() + (k * r) * perp(h)));
    const double d2 = dot(w, w);
    double p2 = d2 - 1.0;
    if (p2 < 0.0) {
        if (p2 < -kOnCircleEps) return std::nullopt;
        p2 = 0.0;
    }
    const double p = std::sqrt(p2);
    // The straight leaves the circle along u, tangent at the point where the
    // centre lies on u's side k: w = p*u - k*perp(u), solved for u (unit length).
    const Vec2 u{(p * w.x_m - k * w.y_m) / d2, (k * w.x_m + p * w.y_m) / d2};
    return PointApproach{(side == Steer::Left ? ccw_angle_rad(h, u) : ccw_angle_rad(u, h)) * r, p * r, u};
}

int arc_arc_solutions(const Pose& from, Vec2 target, double turning_radius_m, Steer first,
                      PointApproach out[2]) {
    const double r = turning_radius_m;
    const Steer second = first == Steer::Left ? Steer::Right : Steer::Left;
    const Vec2 c1 = from.position() + (sign_of(first) * r) * perp(direction(from.heading_rad));
    // The second circle's centre is 2r from c1 and r from the target.
    const Vec2 w = target - c1;
    const double d = norm(w);
    if (d < r * (1.0 - 1e-12) || d > 3.0 * r) return 0;
    const Vec2 along = (1.0 / d) * w;
    // Distance along c1->target to the chord through both candidate centres.
    const double a = (3.0 * r * r + d * d) / (2.0 * d);
    const double h_off = std::sqrt(std::fmax(0.0, 4.0 * r * r - a * a));
    int n = 0;
    for (double side : {1.0, -1.0}) {
        const Vec2 c2 = c1 + a * along + (side * h_off) * perp(along);
        const Vec2 touch = 0.5 * (c1 + c2);
        const Vec2 arrival_radial = (1.0 / r) * (target - c2);
        // The second arc's tangent at the target: counter-clockwise for a left arc.
        const Vec2 arrival = second == Steer::Left ? perp(arrival_radial) : -1.0 * perp(arrival_radial);
        out[n++] = {arc_turn_rad(first, from.position() - c1, touch - c1) * r,
                    arc_turn_rad(second, touch - c2, target - c2) * r, arrival};
    }
    return n;
}

Path point_approach_path(const Pose& from, double turning_radius_m, Steer first, Steer second,
                         const PointApproach& a) {
    Path path;
    path.start = from;
    path.turning_radius_m = turning_radius_m;
    path.push(first, Gear::Forward, a.first_m);
    path.push(second, Gear::Forward, a.second_m);
    return path;
}

std::optional<Path> arc_line_to_point(const Pose& from, Vec2 target, double turning_radius_m,
                                      Steer side) {
    const std::optional<PointApproach> a = arc_line_solution(from, target, turning_radius_m, side);
    if (!a) return std::nullopt;
    return point_approach_path(from, turning_radius_m, side, Steer::Straight, *a);
}

std::optional<Path> arc_arc_to_point(const Pose& from, Vec2 target, double turning_radius_m,
                                     Steer first) {
    PointApproach found[2];
    const int n = arc_arc_solutions(from, target, turning_radius_m, first, found);
    if (n == 0) return std::nullopt;
    const PointApproach& best =
        found[0].first_m + found[0].second_m <= found[1].first_m + found[1].second_m ? found[0] : found[1];
    return point_approach_path(from, turning_radius_m, first, first == Steer::Left ? Steer::Right : Steer::Left,
                               best);
}

}  // namespace haulpath
