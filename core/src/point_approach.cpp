#include "haulpath/point_approach.h"

#include <cmath>

namespace haulpath {
namespace {

// A target this close (squared, in turning radii) inside the circle counts as on it.
constexpr double kOnCircleEps = 1e-12;

Path start_path(const Pose& from, double r) {
    Path path;
    path.start = from;
    path.turning_radius_m = r;
    return path;
}

}  // namespace

std::optional<Path> arc_line_to_point(const Pose& from, Vec2 target, double turning_radius_m,
                                      Steer side) {
    const double r = turning_radius_m;
    const double k = side == Steer::Left ? 1.0 : -1.0;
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
    // centre lies on u's side k: w = p*u - k*perp(u), solved for u.
    const Vec2 u{(p * w.x_m - k * w.y_m) / d2, (k * w.x_m + p * w.y_m) / d2};
    const double t = side == Steer::Left ? ccw_angle_rad(h, u) : ccw_angle_rad(u, h);
    Path path = start_path(from, r);
    path.push(side, Gear::Forward, t * r);
    path.push(Steer::Straight, Gear::Forward, p * r);
    return path;
}

std::optional<Path> arc_arc_to_point(const Pose& from, Vec2 target, double turning_radius_m,
                                     Steer first) {
    const double r = turning_radius_m;
    const double k = first == Steer::Left ? 1.0 : -1.0;
    const Vec2 h = direction(from.heading_rad);
    const Vec2 c1 = from.position() + (k * r) * perp(h);
    // The second circle touches the first, so its centre is 2r from c1, and it
    // passes through the target, so its centre is r from the target.
    const Vec2 w = target - c1;
    const double d = norm(w);
    if (d < r * (1.0 - 1e-12) || d > 3.0 * r) return std::nullopt;
    const Vec2 along = (1.0 / d) * w;
    const double a = (3.0 * r * r + d * d) / (2.0 * d);
    const double h_off = std::sqrt(std::fmax(0.0, 4.0 * r * r - a * a));
    const Steer second = first == Steer::Left ? Steer::Right : Steer::Left;

    std::optional<Path> best;
    for (double side : {1.0, -1.0}) {
        const Vec2 c2 = c1 + a * along + (side * h_off) * perp(along);
        const Vec2 touch = 0.5 * (c1 + c2);
        const Vec2 r0 = from.position() - c1, r1 = touch - c1;
        const Vec2 s0 = touch - c2, s1 = target - c2;
        // Left arcs run counter-clockwise about their centre, right arcs clockwise.
        const double t = first == Steer::Left ? ccw_angle_rad(r0, r1) : ccw_angle_rad(r1, r0);
        const double q = second == Steer::Left ? ccw_angle_rad(s0, s1) : ccw_angle_rad(s1, s0);
        Path path = start_path(from, r);
        path.push(first, Gear::Forward, t * r);
        path.push(second, Gear::Forward, q * r);
        if (!best || path.length_m() < best->length_m()) best = path;
    }
    return best;
}

}  // namespace haulpath
