#include "haulpath/dubins.h"

#include <cmath>

namespace haulpath {
namespace {

// Centre distances within this (in turning radii) count as the same circle: the
// goal then lies on the start's turning circle and the path is a single arc.
constexpr double kSameCircleEps = 1e-10;

// Segment lengths in turning radii.
struct Triple {
    double t, p, q;
    double total() const { return t + p + q; }
};

// Everything the words share, computed once per query in units of the turning
// radius, with the start at the origin. Working with circle centres in the world
// frame needs one atan2 per word and no change of frame.
struct Frame {
    Vec2 h0;            // start direction
    Vec2 h1;            // goal direction
    double dth;         // goal heading minus start heading, in [0, 2*pi)
    Vec2 start_left, start_right, goal_left, goal_right;  // circle centres

    Frame(const Pose& from, const Pose& to, double r) {
        const double inv_r = 1.0 / r;
        h0 = direction(from.heading_rad);
        h1 = direction(to.heading_rad);
        const double turn = to.heading_rad - from.heading_rad;
        // Headings are normally in [0, 2*pi): skip the general wrap then.
        dth = turn > -kTwoPi && turn < 2.0 * kTwoPi ? wrap_turn_rad(turn) : wrap_two_pi(turn);
        const Vec2 d{(to.x_m - from.x_m) * inv_r, (to.y_m - from.y_m) * inv_r};
        start_left = perp(h0);
        start_right = -1.0 * perp(h0);
        goal_left = d + perp(h1);
        goal_right = d - perp(h1);
    }
};

// Outer tangent between circles of the same hand: the straight runs along v.
Triple lsl(const Frame& f, Vec2 v, double p) {
    if (p < kSameCircleEps) return {f.dth, 0.0, 0.0};
    const double t = ccw_angle_rad(f.h0, v);
    return {t, p, wrap_turn_rad(f.dth - t)};
}

Triple rsr(const Frame& f, Vec2 v, double p) {
    const double turn = wrap_turn_rad(-f.dth);
    if (p < kSameCircleEps) return {turn, 0.0, 0.0};
    const double t = ccw_angle_rad(v, f.h0);
    return {t, p, wrap_turn_rad(turn - t)};
}

// Inner tangent: with u the straight's direction and n its left normal, the
// centres satisfy v = p*u -/+ 2*n, which solves for u without an atan2.
Triple lsr(const Frame& f, Vec2 v, double d2, double p) {
    const Vec2 u{(p * v.x_m - 2.0 * v.y_m) / d2, (2.0 * v.x_m + p * v.y_m) / d2};
    const double t = ccw_angle_rad(f.h0, u);
    return {t, p, wrap_turn_rad(t - f.dth)};
}

Triple rsl(const Frame& f, Vec2 v, double d2, double p) {
    const Vec2 u{(p * v.x_m + 2.0 * v.y_m) / d2, (-2.0 * v.x_m + p * v.y_m) / d2};
    const double t = ccw_angle_rad(u, f.h0);
    return {t, p, wrap_turn_rad(f.dth + t)};
}

// Length of an inner tangent for centres d2 (squared) apart, or negative when the
// circles overlap. Centres exactly two radii apart (up to rounding) give zero.
double inner_tangent(double d2) {
    const double p2 = d2 - 4.0;
    if (p2 >= 0.0) return std::sqrt(p2);
    return p2 > -1e-12 ? 0.0 : -1.0;
}

// Middle arc of a CCC word: the branch turning more than half a turn, the only
// one that can be shortest (Dubins 1957). Centres must be at most 4 radii apart.
double ccc_middle(double d2) {
    return kTwoPi - fast_acos(1.0 - d2 / 8.0);
}

// The middle circle sits two radii from both end circles; for LRL on the left of
// the line joining their centres, for RLR on the right.
Vec2 ccc_centre(const Frame& f, Vec2 c0, Vec2 v, double d2, double side) {
    const double d = std::sqrt(d2);
    const Vec2 along = d > kSameCircleEps ? (1.0 / d) * v : f.h0;
    const double h2 = 4.0 - d2 / 4.0;
    const double h = h2 > 0.0 ? std::sqrt(h2) : 0.0;
    return c0 + 0.5 * v + (side * h) * perp(along);
}

Triple lrl(const Frame& f, Vec2 v, double d2, double p) {
    const Vec2 cm = ccc_centre(f, f.start_left, v, d2, 1.0);
    const double t = ccw_angle_rad(f.h0, perp(cm - f.start_left));
    return {t, p, wrap_turn_rad(f.dth - t + p)};
}

Triple rlr(const Frame& f, Vec2 v, double d2, double p) {
    const Vec2 cm = ccc_centre(f, f.start_right, v, d2, -1.0);
    const double t = ccw_angle_rad(-1.0 * perp(cm - f.start_right), f.h0);
    return {t, p, wrap_turn_rad(p - f.dth - t + kTwoPi)};
}

std::optional<Triple> solve_word(const Frame& f, DubinsWord word) {
    switch (word) {
        case DubinsWord::LSL: {
            const Vec2 v = f.goal_left - f.start_left;
            return lsl(f, v, norm(v));
        }
        case DubinsWord::RSR: {
            const Vec2 v = f.goal_right - f.start_right;
            return rsr(f, v, norm(v));
        }
        case DubinsWord::LSR: {
            const Vec2 v = f.goal_right - f.start_left;
            const double d2 = dot(v, v), p = inner_tangent(d2);
            if (p < 0.0) return std::nullopt;
            return lsr(f, v, d2, p);
        }
        case DubinsWord::RSL: {
            const Vec2 v = f.goal_left - f.start_right;
            const double d2 = dot(v, v), p = inner_tangent(d2);
            if (p < 0.0) return std::nullopt;
            return rsl(f, v, d2, p);
        }
        case DubinsWord::LRL: {
            const Vec2 v = f.goal_left - f.start_left;
            const double d2 = dot(v, v);
            if (d2 > 16.0) return std::nullopt;
            return lrl(f, v, d2, ccc_middle(d2));
        }
        case DubinsWord::RLR: {
            const Vec2 v = f.goal_right - f.start_right;
            const double d2 = dot(v, v);
            if (d2 > 16.0) return std::nullopt;
            return rlr(f, v, d2, ccc_middle(d2));
        }
    }
    return std::nullopt;
}

DubinsSolution scaled(DubinsWord word, const Triple& t, double r) {
    return {word, t.t * r, t.p * r, t.q * r};
}

}  // namespace

const char* word_name(DubinsWord word) {
    switch (word) {
        case DubinsWord::LSL: return "LSL";
        case DubinsWord::LSR: return "LSR";
        case DubinsWord::RSL: return "RSL";
        case DubinsWord::RSR: return "RSR";
        case DubinsWord::LRL: return "LRL";
        case DubinsWord::RLR: return "RLR";
    }
    return "?";
}

std::optional<DubinsSolution> dubins_word(const Pose& from, const Pose& to, double turning_radius_m,
                                          DubinsWord word) {
    const Frame f(from, to, turning_radius_m);
    const std::optional<Triple> t = solve_word(f, word);
    if (!t) return std::nullopt;
    return scaled(word, *t, turning_radius_m);
}

DubinsSolution dubins_shortest(const Pose& from, const Pose& to, double turning_radius_m,
                               WordSet words) {
    const Frame f(from, to, turning_radius_m);

    // The four CSC words cost one atan2 each and are independent, so all are
    // evaluated (the processor overlaps them). A CCC word is bounded below by its
    // middle arc plus the least turn its end arcs need, and is evaluated only when
    // that bound beats the best CSC word.
    const Vec2 v_ll = f.goal_left - f.start_left;
    const Vec2 v_rr = f.goal_right - f.start_right;
    const Vec2 v_lr = f.goal_right - f.start_left;
    const Vec2 v_rl = f.goal_left - f.start_right;
    const double d2_ll = dot(v_ll, v_ll), d2_rr = dot(v_rr, v_rr);
    const double d2_lr = dot(v_lr, v_lr), d2_rl = dot(v_rl, v_rl);

    Triple best = lsl(f, v_ll, std::sqrt(d2_ll));
    DubinsWord best_word = DubinsWord::LSL;
    auto keep = [&](const Triple& t, DubinsWord word) {
        if (t.total() < best.total()) {
            best = t;
            best_word = word;
        }
    };
    keep(rsr(f, v_rr, std::sqrt(d2_rr)), DubinsWord::RSR);
    const double p_lr = inner_tangent(d2_lr), p_rl = inner_tangent(d2_rl);
    if (p_lr >= 0.0) keep(lsr(f, v_lr, d2_lr, p_lr), DubinsWord::LSR);
    if (p_rl >= 0.0) keep(rsl(f, v_rl, d2_rl, p_rl), DubinsWord::RSL);
    if (words == WordSet::All) {
        if (d2_ll <= 16.0) {
            const double p = ccc_middle(d2_ll);
            if (p + wrap_turn_rad(f.dth + p) < best.total()) keep(lrl(f, v_ll, d2_ll, p), DubinsWord::LRL);
        }
        if (d2_rr <= 16.0) {
            const double p = ccc_middle(d2_rr);
            if (p + wrap_turn_rad(p - f.dth) < best.total()) keep(rlr(f, v_rr, d2_rr, p), DubinsWord::RLR);
        }
    }
    return scaled(best_word, best, turning_radius_m);
}

double dubins_shortest_length_m(const Pose& from, const Pose& to, double turning_radius_m,
                                WordSet words) {
    return dubins_shortest(from, to, turning_radius_m, words).length_m();
}

Path dubins_path(const Pose& from, const DubinsSolution& solution, double turning_radius_m) {
    static constexpr Steer kSteers[6][3] = {
        {Steer::Left, Steer::Straight, Steer::Left},   {Steer::Left, Steer::Straight, Steer::Right},
        {Steer::Right, Steer::Straight, Steer::Left},  {Steer::Right, Steer::Straight, Steer::Right},
        {Steer::Left, Steer::Right, Steer::Left},      {Steer::Right, Steer::Left, Steer::Right},
    };
    const Steer* steers = kSteers[static_cast<int>(solution.word)];
    Path path;
    path.start = from;
    path.turning_radius_m = turning_radius_m;
    path.push(steers[0], Gear::Forward, solution.first_m);
    path.push(steers[1], Gear::Forward, solution.middle_m);
    path.push(steers[2], Gear::Forward, solution.last_m);
    return path;
}

}  // namespace haulpath
