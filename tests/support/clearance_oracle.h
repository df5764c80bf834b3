#pragma once
// A brute force for the clearance of a moving body, for tests: the body placed
// at samples of the path, each placement's distance to an obstacle worked from
// scratch, the least refined between its neighbours. Nothing of the library but
// `advance`, so the exact clearance can be held to it.
#include <algorithm>
#include <cmath>
#include <vector>

#include "haulpath/geom/path.h"
#include "haulpath/site/body.h"

namespace haulpath::test {

inline double seg_point(Vec2 p, Vec2 a, Vec2 b) {
    const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m, len2 = dx * dx + dy * dy;
    double u = len2 > 0 ? ((p.x_m - a.x_m) * dx + (p.y_m - a.y_m) * dy) / len2 : 0.0;
    u = std::max(0.0, std::min(1.0, u));
    return std::hypot(p.x_m - (a.x_m + u * dx), p.y_m - (a.y_m + u * dy));
}

inline double side(Vec2 a, Vec2 b, Vec2 c) { return (b.x_m - a.x_m) * (c.y_m - a.y_m) - (b.y_m - a.y_m) * (c.x_m - a.x_m); }

inline bool crossing(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
    const double d1 = side(c, d, a), d2 = side(c, d, b), d3 = side(a, b, c), d4 = side(a, b, d);
    return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

inline bool inside(Vec2 p, const std::vector<Vec2>& poly) {
    bool in = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const Vec2 a = poly[i], b = poly[j];
        if ((a.y_m > p.y_m) != (b.y_m > p.y_m) && p.x_m < a.x_m + (p.y_m - a.y_m) * (b.x_m - a.x_m) / (b.y_m - a.y_m))
            in = !in;
    }
    return in;
}

inline std::vector<Vec2> body_at(const Pose& p, double front, double rear, double half) {
    const double c = std::cos(p.heading_rad), s = std::sin(p.heading_rad);
    const auto at = [&](double x, double y) { return Vec2{p.x_m + x * c - y * s, p.y_m + x * s + y * c}; };
    return {at(-rear, half), at(-rear, -half), at(front, -half), at(front, half)};
}

// The distance between the body and the boundary it must stay within (0 once
// any of it is outside).
inline double static_inside_distance(const std::vector<Vec2>& body, const std::vector<Vec2>& poly) {
    for (Vec2 corner : body)
        if (!inside(corner, poly)) return 0.0;
    double best = INFINITY;
    for (std::size_t i = 0; i < body.size(); ++i)
        for (std::size_t j = 0; j < poly.size(); ++j) {
            if (crossing(body[i], body[(i + 1) % body.size()], poly[j], poly[(j + 1) % poly.size()])) return 0.0;
            best = std::min(best, seg_point(body[i], poly[j], poly[(j + 1) % poly.size()]));
            best = std::min(best, seg_point(poly[j], body[i], body[(i + 1) % body.size()]));
        }
    return best;
}

// The distance between the body and a polygon it must stay outside (0 when they overlap).
inline double static_distance(const std::vector<Vec2>& body, const std::vector<Vec2>& poly) {
    for (std::size_t i = 0; i < body.size(); ++i)
        for (std::size_t j = 0; j < poly.size(); ++j)
            if (crossing(body[i], body[(i + 1) % body.size()], poly[j], poly[(j + 1) % poly.size()])) return 0.0;
    if (inside(body[0], poly) || inside(poly[0], body)) return 0.0;
    double best = INFINITY;
    for (std::size_t i = 0; i < body.size(); ++i)
        for (std::size_t j = 0; j < poly.size(); ++j) {
            best = std::min(best, seg_point(body[i], poly[j], poly[(j + 1) % poly.size()]));
            best = std::min(best, seg_point(poly[j], body[i], body[(i + 1) % body.size()]));
        }
    return best;
}

inline Pose pose_along(const Path& path, double s_m) {
    Pose p = path.start;
    for (const Segment& seg : path.segments) {
        if (s_m <= seg.length_m) return advance(p, {seg.steer, seg.gear, s_m}, path.turning_radius_m);
        p = advance(p, seg, path.turning_radius_m);
        s_m -= seg.length_m;
    }
    return p;
}

struct Brute {
    double clearance_m = INFINITY;
    double along_m = 0.0;
};

inline Brute brute_clearance(const Path& path, const BodyShape& b, const std::vector<Vec2>& poly, double step_m,
                      bool keep_inside = false) {
    const double length = path.length_m();
    const auto at = [&](double s) {
        const std::vector<Vec2> placed = body_at(pose_along(path, s), b.front_m, b.rear_m, b.half_width_m);
        return keep_inside ? static_inside_distance(placed, poly) : static_distance(placed, poly);
    };
    Brute best;
    const int n = std::max(1, static_cast<int>(std::ceil(length / step_m)));
    for (int i = 0; i <= n; ++i) {
        const double s = length * i / n;
        const double d = at(s);
        if (d < best.clearance_m) best = {d, s};
    }
    // Refine between the neighbours of the best sample: ternary steps.
    double lo = std::max(0.0, best.along_m - length / n), hi = std::min(length, best.along_m + length / n);
    for (int k = 0; k < 100 && best.clearance_m > 0.0; ++k) {
        const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
        const double d1 = at(m1), d2 = at(m2);
        if (d1 < best.clearance_m) best = {d1, m1};
        if (d2 < best.clearance_m) best = {d2, m2};
        (d1 < d2 ? hi : lo) = d1 < d2 ? m2 : m1;
    }
    return best;
}

}  // namespace haulpath::test
