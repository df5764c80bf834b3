#pragma once
// A brute force for swept envelopes, sharing nothing with the library's
// envelope: each segment's poses worked from its centre and turn in closed
// form, the body placed every centimetre of path, points of its outline and
// inside checked against outlines with an even-odd test of its own, and each
// outline vertex's distance to the nearest placed body (refined between
// placements by a golden-section search of the test's own).
#include <algorithm>
#include <cmath>
#include <vector>

#include "haulpath/geom/path.h"

namespace haulpath::test {

struct OracleBody {
    double front_m = 0.0, rear_m = 0.0, half_width_m = 0.0;
};

// The pose `s_m` along a segment started at `from`: a straight moves along the
// heading (backwards in reverse); an arc turns about the centre on the side
// the truck faces, by s / r, counter-clockwise for a left arc forward.
inline Pose oracle_pose(const Pose& from, Steer steer, Gear gear, double s_m, double r) {
    const double signed_m = gear == Gear::Forward ? s_m : -s_m;
    const double ch = std::cos(from.heading_rad), sh = std::sin(from.heading_rad);
    if (steer == Steer::Straight) return {from.x_m + signed_m * ch, from.y_m + signed_m * sh, from.heading_rad};
    const double side = steer == Steer::Left ? 1.0 : -1.0;
    const double cx = from.x_m - side * r * sh, cy = from.y_m + side * r * ch;
    const double turn = side * signed_m / r;
    const double ct = std::cos(turn), st = std::sin(turn);
    const double dx = from.x_m - cx, dy = from.y_m - cy;
    return {cx + dx * ct - dy * st, cy + dx * st + dy * ct, from.heading_rad + turn};
}

// One placement of the body along a path: the segment, its start, how far along.
struct Placement {
    Pose segment_start;
    Steer steer = Steer::Straight;
    Gear gear = Gear::Forward;
    double segment_length_m = 0.0;
    double s_m = 0.0;
    double r_m = 0.0;
    Pose pose() const { return oracle_pose(segment_start, steer, gear, s_m, r_m); }
};

// Every `step_m` along each segment and at both its ends.
inline std::vector<Placement> placements(const Path& path, double step_m = 0.01) {
    std::vector<Placement> out;
    Pose at = path.start;
    if (path.segments.empty()) out.push_back({at, Steer::Straight, Gear::Forward, 0.0, 0.0, path.turning_radius_m});
    for (const Segment& seg : path.segments) {
        const int n = std::max(1, static_cast<int>(std::ceil(seg.length_m / step_m)));
        for (int i = 0; i <= n; ++i)
            out.push_back({at, seg.steer, seg.gear, seg.length_m, seg.length_m * i / n, path.turning_radius_m});
        at = oracle_pose(at, seg.steer, seg.gear, seg.length_m, path.turning_radius_m);
    }
    return out;
}

// A point of the body at `pose`, given in the body's frame (x ahead, y left).
inline Vec2 body_point(const Pose& pose, double x_m, double y_m) {
    const double c = std::cos(pose.heading_rad), s = std::sin(pose.heading_rad);
    return {pose.x_m + x_m * c - y_m * s, pose.y_m + x_m * s + y_m * c};
}

// Points of the body's outline every `edge_step_m` and a grid inside it.
inline std::vector<Vec2> body_samples(const Pose& pose, const OracleBody& b, double edge_step_m = 0.25,
                                      double inside_step_m = 1.0) {
    std::vector<Vec2> pts;
    const double length_m = b.front_m + b.rear_m, width_m = 2.0 * b.half_width_m;
    const int nl = std::max(1, static_cast<int>(std::ceil(length_m / edge_step_m)));
    const int nw = std::max(1, static_cast<int>(std::ceil(width_m / edge_step_m)));
    for (int i = 0; i <= nl; ++i) {
        const double x = -b.rear_m + length_m * i / nl;
        pts.push_back(body_point(pose, x, b.half_width_m));
        pts.push_back(body_point(pose, x, -b.half_width_m));
    }
    for (int j = 1; j < nw; ++j) {
        const double y = -b.half_width_m + width_m * j / nw;
        pts.push_back(body_point(pose, -b.rear_m, y));
        pts.push_back(body_point(pose, b.front_m, y));
    }
    const int il = std::max(1, static_cast<int>(length_m / inside_step_m));
    const int iw = std::max(1, static_cast<int>(width_m / inside_step_m));
    for (int i = 1; i < il; ++i)
        for (int j = 1; j < iw; ++j)
            pts.push_back(body_point(pose, -b.rear_m + length_m * i / il, -b.half_width_m + width_m * j / iw));
    return pts;
}

// Distance from a point to the body at `pose` (0 inside).
inline double distance_to_body(Vec2 p, const Pose& pose, const OracleBody& b) {
    const double c = std::cos(pose.heading_rad), s = std::sin(pose.heading_rad);
    const double dx = p.x_m - pose.x_m, dy = p.y_m - pose.y_m;
    const double x = dx * c + dy * s, y = -dx * s + dy * c;
    const double ex = std::max({-b.rear_m - x, 0.0, x - b.front_m});
    const double ey = std::max({-b.half_width_m - y, 0.0, y - b.half_width_m});
    return std::hypot(ex, ey);
}

// Even-odd inside-test over many outlines, the edges binned by height so that
// millions of points stay cheap.
class EvenOddRegion {
public:
    explicit EvenOddRegion(const std::vector<std::vector<Vec2>>& outlines, double band_m = 0.5) : band_m_(band_m) {
        for (const auto& o : outlines)
            for (const Vec2 p : o) {
                lo_ = std::min(lo_, p.y_m);
                hi_ = std::max(hi_, p.y_m);
            }
        if (!(lo_ <= hi_)) return;
        bands_.resize(static_cast<std::size_t>((hi_ - lo_) / band_m_) + 1);
        for (const auto& o : outlines)
            for (std::size_t i = 0; i < o.size(); ++i) {
                const Vec2 a = o[i], b = o[(i + 1) % o.size()];
                const std::size_t first = band(std::min(a.y_m, b.y_m)), last = band(std::max(a.y_m, b.y_m));
                for (std::size_t k = first; k <= last; ++k) bands_[k].push_back({a, b});
            }
    }
    bool inside(Vec2 p) const {
        if (bands_.empty() || p.y_m < lo_ || p.y_m > hi_) return false;
        bool in = false;
        for (const auto& [a, b] : bands_[band(p.y_m)]) {
            if ((a.y_m > p.y_m) != (b.y_m > p.y_m) &&
                p.x_m < a.x_m + (p.y_m - a.y_m) * (b.x_m - a.x_m) / (b.y_m - a.y_m))
                in = !in;
        }
        return in;
    }

private:
    std::size_t band(double y_m) const {
        return std::min(bands_.size() - 1, static_cast<std::size_t>(std::max(0.0, (y_m - lo_) / band_m_)));
    }
    double band_m_;
    double lo_ = INFINITY, hi_ = -INFINITY;
    std::vector<std::vector<std::pair<Vec2, Vec2>>> bands_;
};

// How far `p` lies from the body placed anywhere along the paths: the nearest
// centimetre placement, then a golden-section search over its neighbourhood.
// `poses` are the placements' poses, worked once.
inline double distance_to_sweep(Vec2 p, const std::vector<Placement>& places, const std::vector<Pose>& poses,
                                const OracleBody& b) {
    std::size_t best = 0;
    double best_m = INFINITY;
    for (std::size_t i = 0; i < places.size(); ++i) {
        const double d = distance_to_body(p, poses[i], b);
        if (d < best_m) {
            best_m = d;
            best = i;
        }
    }
    const Placement& at = places[best];
    double lo = std::max(0.0, at.s_m - 0.011), hi = std::min(at.segment_length_m, at.s_m + 0.011);
    const auto f = [&](double s) {
        Placement x = at;
        x.s_m = s;
        return distance_to_body(p, x.pose(), b);
    };
    const double g = 0.6180339887498949;
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = f(x1), f2 = f(x2);
    for (int i = 0; i < 60; ++i) {
        if (f1 < f2) {
            hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = f(x1);
        } else {
            lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = f(x2);
        }
    }
    return std::min({best_m, f1, f2});
}

}  // namespace haulpath::test
