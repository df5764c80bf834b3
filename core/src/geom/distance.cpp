#include "haulpath/geom/distance.h"

#include <algorithm>
#include <cmath>

namespace haulpath {

namespace {

// The nearer, and of two as near the earlier along the first piece: where a
// moving point first comes that near.
void keep(Closest& best, const Closest& candidate) {
    if (candidate.distance_m < best.distance_m || (candidate.distance_m == best.distance_m && candidate.t < best.t))
        best = candidate;
}

// Orientation of c about the directed line a-b: positive to the left.
double orient(Vec2 a, Vec2 b, Vec2 c) { return cross(b - a, c - a); }

bool on_segment(Vec2 a, Vec2 b, Vec2 p) {
    return std::min(a.x_m, b.x_m) <= p.x_m && p.x_m <= std::max(a.x_m, b.x_m) && std::min(a.y_m, b.y_m) <= p.y_m &&
           p.y_m <= std::max(a.y_m, b.y_m);
}

// The parameter in [0, 1] of the angle `angle_rad` on the arc, or -1 when the
// arc does not reach it.
double arc_parameter(const Arc& arc, double angle_rad) {
    const double sweep = std::fabs(arc.sweep_rad);
    if (sweep == 0.0) return wrap_pi(angle_rad - arc.start_rad) == 0.0 ? 0.0 : -1.0;
    const double delta = arc.sweep_rad > 0.0 ? wrap_two_pi(angle_rad - arc.start_rad)
                                             : wrap_two_pi(arc.start_rad - angle_rad);
    if (sweep >= kTwoPi) return delta / sweep;
    return delta <= sweep ? delta / sweep : -1.0;
}

}  // namespace

Vec2 Arc::at(double t) const {
    const double angle = start_rad + t * sweep_rad;
    return {centre.x_m + radius_m * std::cos(angle), centre.y_m + radius_m * std::sin(angle)};
}

Arc arc_of_point(Vec2 point, Vec2 centre, double sweep_rad) {
    const Vec2 r = point - centre;
    return {centre, norm(r), std::atan2(r.y_m, r.x_m), sweep_rad};
}

Closest point_segment(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 d = b - a;
    const double length2 = dot(d, d);
    const double u = length2 > 0.0 ? std::clamp(dot(p - a, d) / length2, 0.0, 1.0) : 0.0;
    const Vec2 q = a + u * d;
    return {norm(p - q), 0.0, p, q};
}

bool segments_meet(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
    const double d1 = orient(b0, b1, a0), d2 = orient(b0, b1, a1);
    const double d3 = orient(a0, a1, b0), d4 = orient(a0, a1, b1);
    if (((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0)))
        return true;
    return (d1 == 0.0 && on_segment(b0, b1, a0)) || (d2 == 0.0 && on_segment(b0, b1, a1)) ||
           (d3 == 0.0 && on_segment(a0, a1, b0)) || (d4 == 0.0 && on_segment(a0, a1, b1));
}

Closest segment_segment(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
    const Vec2 da = a1 - a0, db = b1 - b0;
    const double denominator = cross(da, db);
    if (segments_meet(a0, a1, b0, b1) && denominator != 0.0) {
        const double t = std::clamp(cross(b0 - a0, db) / denominator, 0.0, 1.0);
        const Vec2 p = a0 + t * da;
        return {0.0, t, p, p};
    }
    // Apart (or on one line): the closest pair has an end of one of them.
    const double length2 = dot(da, da);
    const auto t_of = [&](Vec2 p) { return length2 > 0.0 ? std::clamp(dot(p - a0, da) / length2, 0.0, 1.0) : 0.0; };
    Closest best = point_segment(a0, b0, b1);
    best.t = 0.0;
    Closest end = point_segment(a1, b0, b1);
    end.t = 1.0;
    keep(best, end);
    for (Vec2 b : {b0, b1}) {
        const Closest c = point_segment(b, a0, a1);
        keep(best, {c.distance_m, t_of(c.on_second), c.on_second, b});
    }
    return best;
}

Closest arc_segment(const Arc& arc, Vec2 b0, Vec2 b1) {
    // The arc's ends against the segment.
    Closest best = point_segment(arc.at(0.0), b0, b1);
    best.t = 0.0;
    Closest last = point_segment(arc.at(1.0), b0, b1);
    last.t = 1.0;
    keep(best, last);
    if (arc.radius_m <= 0.0) return best;

    const auto candidate_at = [&](double angle_rad) {
        const double t = arc_parameter(arc, angle_rad);
        if (t < 0.0) return;
        const Vec2 p = arc.at(t);
        Closest c = point_segment(p, b0, b1);
        c.t = t;
        keep(best, c);
    };
    // The segment's ends, where the arc passes them radially.
    for (Vec2 b : {b0, b1}) {
        const Vec2 r = b - arc.centre;
        if (norm(r) == 0.0) continue;
        const double t = arc_parameter(arc, std::atan2(r.y_m, r.x_m));
        if (t < 0.0) continue;
        const Vec2 p = arc.at(t);
        keep(best, {norm(b - p), t, p, b});
    }
    // Inside both: the arc's point whose radius is square to the segment.
    const Vec2 d = b1 - b0;
    const double length = norm(d);
    if (length > 0.0) {
        const Vec2 n = (1.0 / length) * perp(d);
        candidate_at(std::atan2(n.y_m, n.x_m));
        candidate_at(std::atan2(-n.y_m, -n.x_m));
        // Where the circle crosses the segment, the arc may too.
        const Vec2 f = b0 - arc.centre;
        const double a = dot(d, d), half_b = dot(f, d), c = dot(f, f) - arc.radius_m * arc.radius_m;
        const double disc = half_b * half_b - a * c;
        if (disc >= 0.0) {
            const double root = std::sqrt(disc);
            for (double u : {(-half_b - root) / a, (-half_b + root) / a}) {
                if (u < 0.0 || u > 1.0) continue;
                const Vec2 q = b0 + u * d;
                const Vec2 r = q - arc.centre;
                const double t = arc_parameter(arc, std::atan2(r.y_m, r.x_m));
                if (t >= 0.0) keep(best, {0.0, t, q, q});
            }
        }
    }
    return best;
}

}  // namespace haulpath
