#pragma once
// Brute-force Dubins lengths: for each word, scan the first arc's turn for the
// values at which the rest of the word can close onto the goal, using only
// `advance`. Independent of the closed-form solver it checks.
#include <optional>

#include "haulpath/curves/dubins.h"
#include "test_support.h"

namespace haulpath::test {

inline double side_sign(Steer s) { return s == Steer::Left ? 1.0 : -1.0; }

// Turn of an arc of hand `steer` from heading a to heading b.
inline double arc_turn(Steer steer, double a_rad, double b_rad) {
    return wrap_two_pi(steer == Steer::Left ? b_rad - a_rad : a_rad - b_rad);
}

inline std::optional<double> brute_word_m(const Pose& from, const Pose& to, double r, DubinsWord word,
                                          int steps = 3600) {
    const Steer x = (word == DubinsWord::LSL || word == DubinsWord::LSR || word == DubinsWord::LRL)
                        ? Steer::Left : Steer::Right;
    const Steer y = (word == DubinsWord::LSL || word == DubinsWord::RSL || word == DubinsWord::LRL)
                        ? Steer::Left : Steer::Right;
    const bool ccc = word == DubinsWord::LRL || word == DubinsWord::RLR;
    std::optional<double> best;
    auto consider = [&](double length_m, const Path& path) {
        if (position_error_m(path.end_pose(), to) > 1e-5 || heading_error_rad(path.end_pose(), to) > 1e-7) return;
        if (!best || length_m < *best) best = length_m;
    };
    const double lo = -1e-3, hi = kTwoPi + 1e-3;
    if (!ccc) {
        // After the first arc, back up the last arc from the goal: the straight
        // must join the two, along the truck's heading.
        auto gap = [&](double t) {
            const Pose p1 = drive(from, x, std::fmax(t, 0.0) * r, r);
            const double q = arc_turn(y, p1.heading_rad, to.heading_rad);
            const Pose p2 = drive(to, y, q * r, r, Gear::Reverse);
            return cross(direction(p1.heading_rad), p2.position() - p1.position());
        };
        for (double t : scan_roots(gap, lo, hi, steps)) {
            t = std::fmax(t, 0.0);
            const Pose p1 = drive(from, x, t * r, r);
            const double q = arc_turn(y, p1.heading_rad, to.heading_rad);
            const Pose p2 = drive(to, y, q * r, r, Gear::Reverse);
            const double s = dot(direction(p1.heading_rad), p2.position() - p1.position());
            if (s < -1e-9) continue;
            Path path;
            path.start = from;
            path.turning_radius_m = r;
            path.push(x, Gear::Forward, t * r);
            path.push(Steer::Straight, Gear::Forward, std::fmax(s, 0.0));
            path.push(y, Gear::Forward, q * r);
            consider(path.length_m(), path);
        }
    } else {
        const Steer mid = x == Steer::Left ? Steer::Right : Steer::Left;
        const Vec2 goal_centre = to.position() + (side_sign(x) * r) * perp(direction(to.heading_rad));
        auto gap = [&](double t) {
            const Pose p1 = drive(from, x, std::fmax(t, 0.0) * r, r);
            const Vec2 c = p1.position() + (side_sign(mid) * r) * perp(direction(p1.heading_rad));
            return norm(c - goal_centre) - 2.0 * r;
        };
        for (double t : scan_roots(gap, lo, hi, steps)) {
            t = std::fmax(t, 0.0);
            const Pose p1 = drive(from, x, t * r, r);
            const Vec2 c = p1.position() + (side_sign(mid) * r) * perp(direction(p1.heading_rad));
            const Vec2 touch = 0.5 * (c + goal_centre);
            // Heading at the touching point: tangent of the middle circle there.
            const Vec2 radial = touch - c;
            const Vec2 tangent = mid == Steer::Left ? perp(radial) : -1.0 * perp(radial);
            const double h2 = std::atan2(tangent.y_m, tangent.x_m);
            const double p = arc_turn(mid, p1.heading_rad, h2);
            const double q = arc_turn(x, h2, to.heading_rad);
            Path path;
            path.start = from;
            path.turning_radius_m = r;
            path.push(x, Gear::Forward, t * r);
            path.push(mid, Gear::Forward, p * r);
            path.push(x, Gear::Forward, q * r);
            consider(path.length_m(), path);
        }
    }
    return best;
}

inline std::optional<double> brute_shortest_m(const Pose& from, const Pose& to, double r, WordSet words) {
    std::optional<double> best;
    const int n = words == WordSet::All ? 6 : 4;
    for (int w = 0; w < n; ++w) {
        const std::optional<double> len = brute_word_m(from, to, r, static_cast<DubinsWord>(w));
        if (len && (!best || *len < *best)) best = len;
    }
    return best;
}

}  // namespace haulpath::test
