#include "haulpath/curves/dubins.h"

#include <cmath>
#include <cstdint>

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

// ---- dubins_word: one word at a time, in scalar code ----
// (dubins_shortest below solves all words at once from the same formulas; the
// tests check it against these.)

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
Vec2 lsr_direction(Vec2 v, double p) { return {p * v.x_m - 2.0 * v.y_m, 2.0 * v.x_m + p * v.y_m}; }
Vec2 rsl_direction(Vec2 v, double p) { return {p * v.x_m + 2.0 * v.y_m, -2.0 * v.x_m + p * v.y_m}; }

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

// ---- dubins_shortest: all six words, two at a time ----
//
// Mirroring the plane (y -> -y) turns left arcs into right ones: RSR from A to
// B is LSL from A' to B' (the mirror images) with the same segment lengths, RSL
// is LSR mirrored and RLR is LRL mirrored. So one SSE2 register's lane 0 solves
// LSL, LSR and LRL for the query while lane 1 solves the same words for its
// mirror image: three words' arithmetic gives all six. Every word is solved
// exactly (one atan2 each, plus an acos for CCC) and without branches: which
// word wins and which way an angle wraps are coin flips on random queries, and
// a mispredicted branch costs about as much as a division. (The previous design
// bounded each word cheaply and solved words in bound order, 1.14 atan2s a
// query; the bounds and their branches cost more than the atan2s they saved:
// 131 ns a query against 83.)

// A vector in both lanes.
struct LaneVec {
    Lanes x, y;
};
inline LaneVec operator+(LaneVec a, LaneVec b) { return {a.x + b.x, a.y + b.y}; }
inline LaneVec operator-(LaneVec a, LaneVec b) { return {a.x - b.x, a.y - b.y}; }
inline Lanes dot(LaneVec a, LaneVec b) { return a.x * b.x + a.y * b.y; }
inline Lanes cross(LaneVec a, LaneVec b) { return a.x * b.y - a.y * b.x; }
inline LaneVec perp(LaneVec a) { return {-a.y, a.x}; }

// wrap_turn_rad per lane: into [0, 2*pi) for angles within (-2*pi, 4*pi),
// near-full turns snapped to zero.
inline Lanes wrap_turn(Lanes a) {
    a += lane_only_if(a < 0.0, splat(kTwoPi));
    a -= lane_only_if(a >= kTwoPi, splat(kTwoPi));
    return lane_only_if(a < kTwoPi - kFullTurnSnapRad, a);
}

// The same for angles within (-2*pi, 2*pi), one step shorter: only a negative
// angle needs a turn added, and if that rounds up to a full turn the snap
// takes it to zero, as wrap_turn would.
inline Lanes wrap_turn_within_turn(Lanes a) {
    a += lane_only_if(a < 0.0, splat(kTwoPi));
    return lane_only_if(a < kTwoPi - kFullTurnSnapRad, a);
}

// ccw_angle_rad per lane (atan2 lies within a half turn).
inline Lanes ccw_turn(LaneVec from, LaneVec to) {
    return wrap_turn_within_turn(fast_atan2(cross(from, to), dot(from, to)));
}

// One word's segments (in turning radii) in both lanes.
struct LaneTriple {
    Lanes t, p, q;
};

// Which word each lane of each group solves, in the order of the candidates.
constexpr DubinsWord kCandidateWords[6] = {DubinsWord::LSL, DubinsWord::RSR, DubinsWord::LSR,
                                           DubinsWord::RSL, DubinsWord::LRL, DubinsWord::RLR};

// Stands in for the length of a word that does not exist (finite, see below).
constexpr double kAbsent = 1e300;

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
    // The frame of the L-first words (see Frame) in lane 0, and of the same
    // words for the mirror image (y, and so headings, negated) in lane 1.
    const Lanes mirror{1.0, -1.0};
    const double inv_r = 1.0 / turning_radius_m;
    const SinCosLanes sc = fast_sincos(Lanes{from.heading_rad, to.heading_rad});
    const LaneVec h0{splat(sc.cos[0]), splat(sc.sin[0]) * mirror};
    const LaneVec h1{splat(sc.cos[1]), splat(sc.sin[1]) * mirror};
    const double turn = to.heading_rad - from.heading_rad;
    // Headings are normally in [0, 2*pi): skip the general wrap then.
    const double dth0 = turn > -kTwoPi && turn < 2.0 * kTwoPi ? wrap_turn(splat(turn))[0] : wrap_two_pi(turn);
    const Lanes dth = wrap_turn_within_turn(splat(dth0) * mirror);  // heading change, in [0, 2*pi)
    const LaneVec d{splat((to.x_m - from.x_m) * inv_r), splat((to.y_m - from.y_m) * inv_r) * mirror};
    // Circle centres, relative to the start: start left perp(h0), goal left
    // d + perp(h1), goal right d - perp(h1).
    const LaneVec v_ll = (d + perp(h1)) - perp(h0);
    const LaneVec v_lr = (d - perp(h1)) - perp(h0);
    const Lanes absent = splat(kAbsent);

    LaneTriple path[3];
    Lanes total[3];

    // LSL (RSR): outer tangent along v, p = |v|; the end arcs turn t + q = dth.
    // Coincident circles: one arc.
    const Lanes d2_ll = dot(v_ll, v_ll), p_ll = lane_sqrt(d2_ll);
    {
        const Lanes t = ccw_turn(h0, v_ll);
        const LaneMask one_arc = p_ll < kSameCircleEps;
        path[0] = {lane_select(one_arc, dth, t), lane_select(one_arc, splat(0.0), p_ll),
                   lane_select(one_arc, splat(0.0), wrap_turn_within_turn(dth - t))};
        total[0] = path[0].t + path[0].p + path[0].q;
    }
    // LSR (RSL): inner tangent of length p; with u the straight's direction and
    // n its left normal the centres satisfy v = p*u - 2*n, which solves for u
    // (times |v|^2, which the angle does not need) without an atan2; t - q = dth.
    // It exists unless the circles overlap by more than rounding.
    {
        const Lanes p2 = dot(v_lr, v_lr) - 4.0;
        const Lanes p = lane_sqrt(lane_max(p2, splat(0.0)));
        const LaneVec u{p * v_lr.x - 2.0 * v_lr.y, 2.0 * v_lr.x + p * v_lr.y};
        const Lanes t = ccw_turn(h0, u);
        path[1] = {t, p, wrap_turn_within_turn(t - dth)};
        total[1] = lane_select(p2 > -1e-12, path[1].t + path[1].p + path[1].q, absent);
    }
    // LRL (RLR), for centres at most 4 radii apart: the middle arc is the branch
    // turning more than half a turn, the only one that can be shortest (Dubins
    // 1957): p = 2*pi - acos(1 - d^2/8). The middle circle's centre sits at
    // start_left + v/2 + h*perp(v/|v|), h = sqrt(4 - d^2/4), and the first arc
    // ends heading along perp(centre - start_left), or after scaling by |v|
    // along |v|/2 perp(v) - h v; t - p + q = dth.
    // Skipped when both lanes' circles are too far apart: common, and the branch
    // costs less than the arithmetic it saves even when mispredicted.
    const LaneMask ccc_exists = d2_ll <= 16.0;
    if (words == WordSet::All && (ccc_exists[0] | ccc_exists[1])) {
        const Lanes c = lane_min(lane_max(1.0 - d2_ll / 8.0, splat(-1.0)), splat(1.0));
        const Lanes p = kTwoPi - fast_atan2(lane_sqrt((1.0 - c) * (1.0 + c)), c);
        const Lanes h = lane_sqrt(lane_max(4.0 - d2_ll / 4.0, splat(0.0)));
        const LaneVec first_end{0.5 * p_ll * -v_ll.y - h * v_ll.x, 0.5 * p_ll * v_ll.x - h * v_ll.y};
        const Lanes t = ccw_turn(h0, first_end);
        path[2] = {t, p, wrap_turn(dth - t + p)};
        total[2] = lane_select(ccc_exists, path[2].t + path[2].p + path[2].q, absent);
    } else {
        path[2] = {absent, absent, absent};
        total[2] = absent;
    }

    // The shortest of the six, chosen without branches: non-negative doubles
    // order like their bit patterns, so each length gets its candidate's index
    // in its lowest three bits (changing it by at most 7 ulps, for the choice
    // only; a nonexistent word's length is finite, so this never makes a NaN)
    // and one min over all finds the shortest and which it is.
    Lanes keyed[3];
    for (int g = 0; g < 3; ++g)
        keyed[g] = from_bits((bits(total[g]) & ~std::uint64_t{7}) |
                             LaneBits{std::uint64_t(2 * g), std::uint64_t(2 * g + 1)});
    const Lanes m = lane_min(lane_min(keyed[0], keyed[1]), keyed[2]);
    const int i = static_cast<int>(bits(lane_min(m, Lanes{m[1], m[0]}))[0] & 7);
    const LaneTriple& best = path[i / 2];
    return scaled(kCandidateWords[i], Triple{best.t[i % 2], best.p[i % 2], best.q[i % 2]}, turning_radius_m);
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
