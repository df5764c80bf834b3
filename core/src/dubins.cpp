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
// centres satisfy v = p*u -/+ 2*n, which solves for u (times |v|^2, which the
// angle does not need) without an atan2.
Vec2 lsr_direction(Vec2 v, double p);
Vec2 rsl_direction(Vec2 v, double p);

Triple lsr(const Frame& f, Vec2 v, double p) {
    const Vec2 u = lsr_direction(v, p);
    const double t = ccw_angle_rad(f.h0, u);
    return {t, p, wrap_turn_rad(t - f.dth)};
}

Triple rsl(const Frame& f, Vec2 v, double p) {
    const Vec2 u = rsl_direction(v, p);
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
            return lsr(f, v, p);
        }
        case DubinsWord::RSL: {
            const Vec2 v = f.goal_left - f.start_right;
            const double d2 = dot(v, v), p = inner_tangent(d2);
            if (p < 0.0) return std::nullopt;
            return rsl(f, v, p);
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

struct Candidate {
    DubinsWord word;
    double bound;  // a lower bound on the word's length, in turning radii
};

constexpr double kRoughEps = kRoughAtanErrRad;

// Into [0, 2*pi) for angles within (-2*pi, 4*pi).
inline double wrap_once(double a) { return a < 0.0 ? a + kTwoPi : (a >= kTwoPi ? a - kTwoPi : a); }

inline double rough_ccw(Vec2 a, Vec2 b) { return wrap_once(rough_atan2(cross(a, b), dot(a, b))); }

// True when `angle` (within (-2*pi, 4*pi)) is within the rough error of a whole
// number of turns.
inline bool near_wrap(double angle_rad) {
    const double w = wrap_once(angle_rad);
    return w < kRoughEps || w > kTwoPi - kRoughEps;
}

// True when the counter-clockwise angle from `from` to `a` exceeds that to `b`,
// decided from signs alone; `tie` when the two are within rounding of each other
// or of `from`.
bool ccw_beyond(Vec2 from, Vec2 a, Vec2 b, bool& tie) {
    const double ca = cross(from, a), cb = cross(from, b), ab = cross(a, b);
    const double scale = dot(a, a) * dot(b, b) * 1e-18;
    tie = ab * ab <= scale && dot(a, b) > 0.0;
    const bool a_back = ca < 0.0, b_back = cb < 0.0;
    if ((ca * ca <= dot(a, a) * 1e-18 && dot(from, a) > 0.0) || (cb * cb <= dot(b, b) * 1e-18 && dot(from, b) > 0.0))
        tie = true;
    if (a_back != b_back) return a_back;
    return ab < 0.0;
}

// LSL (and RSR mirrored): the end arcs turn `turn` in all, or a full turn more
// when the first arc `passes` the goal heading; at a tie, the smaller.
double same_hand_bound(double p, double turn, bool passes, bool tie) {
    if (p < kSameCircleEps) return turn;
    if (tie || turn < 1e-9 || turn > kTwoPi - 1e-9) return p + turn;
    return p + turn + (passes ? kTwoPi : 0.0);
}

// LSR and RSL: t + q with q = wrap(t + offset); otherwise at least the
// smaller way round to the goal heading.
double mixed_bound(double p, double least_turn, double t_rough, double offset) {
    const double basic = p + least_turn;
    if (near_wrap(t_rough) || near_wrap(t_rough + offset)) return basic;
    const double t_low = t_rough - kRoughEps;
    const double q_low = wrap_once(t_rough + offset) - kRoughEps;
    const double bound = p + t_low + q_low;
    return bound > basic ? bound : basic;
}

// LRL (RLR with the turn mirrored): the middle arc, plus the least the end arcs
// can turn, t + q = wrap(turn + p) (mod a full turn).
double ccc_bound(double d2, double turn) {
    const double p_low = kTwoPi - rough_acos(1.0 - d2 / 8.0) - kRoughAcosErrRad;
    if (near_wrap(turn + p_low)) return p_low;
    return p_low + wrap_once(turn + p_low) - kRoughAcosErrRad;
}

Vec2 lsr_direction(Vec2 v, double p) { return {p * v.x_m - 2.0 * v.y_m, 2.0 * v.x_m + p * v.y_m}; }
Vec2 rsl_direction(Vec2 v, double p) { return {p * v.x_m + 2.0 * v.y_m, -2.0 * v.x_m + p * v.y_m}; }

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

    // Each word first gets a cheap lower bound on its length; words are then
    // solved exactly (one atan2 each) in order of their bounds until no bound
    // beats the best length found, which is usually after the first. The
    // lengths of LSL and RSR depend on the first turn only through whether it
    // passes the goal heading, which sign tests decide, so their bounds are
    // exact away from ties. LSR and RSL are bounded through a rough atan2, the
    // CCC words through a rough acos of their middle arc.
    const Vec2 v_ll = f.goal_left - f.start_left;
    const Vec2 v_rr = f.goal_right - f.start_right;
    const Vec2 v_lr = f.goal_right - f.start_left;
    const Vec2 v_rl = f.goal_left - f.start_right;
    const double d2_ll = dot(v_ll, v_ll), d2_rr = dot(v_rr, v_rr);
    const double d2_lr = dot(v_lr, v_lr), d2_rl = dot(v_rl, v_rl);
    const double p_ll = std::sqrt(d2_ll), p_rr = std::sqrt(d2_rr);
    const double p_lr = inner_tangent(d2_lr), p_rl = inner_tangent(d2_rl);
    const double dth = f.dth, dth_back = wrap_turn_rad(-f.dth);
    const double mixed_turn = dth < kPi ? dth : kTwoPi - dth;

    Candidate cand[6];
    int n = 0;
    {
        bool tie = false;
        const bool passes = ccw_beyond(f.h0, v_ll, f.h1, tie);
        cand[n++] = {DubinsWord::LSL, same_hand_bound(p_ll, dth, passes, tie)};
    }
    {
        // Clockwise angles are counter-clockwise ones in the mirror (y -> -y).
        const Vec2 m0{f.h0.x_m, -f.h0.y_m}, mv{v_rr.x_m, -v_rr.y_m}, m1{f.h1.x_m, -f.h1.y_m};
        bool tie = false;
        const bool passes = ccw_beyond(m0, mv, m1, tie);
        cand[n++] = {DubinsWord::RSR, same_hand_bound(p_rr, dth_back, passes, tie)};
    }
    if (p_lr >= 0.0) {
        const Vec2 u = lsr_direction(v_lr, p_lr);
        cand[n++] = {DubinsWord::LSR, mixed_bound(p_lr, mixed_turn, rough_ccw(f.h0, u), -dth)};
    }
    if (p_rl >= 0.0) {
        const Vec2 u = rsl_direction(v_rl, p_rl);
        cand[n++] = {DubinsWord::RSL, mixed_bound(p_rl, mixed_turn, rough_ccw(u, f.h0), dth)};
    }
    if (words == WordSet::All) {
        if (d2_ll <= 16.0) cand[n++] = {DubinsWord::LRL, ccc_bound(d2_ll, dth)};
        if (d2_rr <= 16.0) cand[n++] = {DubinsWord::RLR, ccc_bound(d2_rr, dth_back)};
    }

    Triple best{0.0, 0.0, 0.0};
    DubinsWord best_word = DubinsWord::LSL;
    double best_total = INFINITY;
    for (;;) {
        int next = -1;
        for (int i = 0; i < n; ++i)
            if (cand[i].bound < best_total && (next < 0 || cand[i].bound < cand[next].bound)) next = i;
        if (next < 0) break;
        Triple t{};
        switch (cand[next].word) {
            case DubinsWord::LSL: t = lsl(f, v_ll, p_ll); break;
            case DubinsWord::RSR: t = rsr(f, v_rr, p_rr); break;
            case DubinsWord::LSR: t = lsr(f, v_lr, p_lr); break;
            case DubinsWord::RSL: t = rsl(f, v_rl, p_rl); break;
            case DubinsWord::LRL: t = lrl(f, v_ll, d2_ll, ccc_middle(d2_ll)); break;
            case DubinsWord::RLR: t = rlr(f, v_rr, d2_rr, ccc_middle(d2_rr)); break;
        }
        cand[next].bound = INFINITY;  // solved
        if (t.total() < best_total) {
            best_total = t.total();
            best = t;
            best_word = cand[next].word;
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
