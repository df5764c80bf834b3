// The exact turntable entry: the shortest path over the whole allowed range of
// arrival headings. Every candidate is costed in closed form without building
// a Path (no allocation); only the winner becomes one.
#include <cmath>

#include "haulpath/turntable_entry.h"

namespace haulpath {
namespace {

// A target this close (squared, in turning radii) inside a circle counts as on it.
constexpr double kOnCircleEps = 1e-12;
// Cosine slack for "within 90 degrees of towards the crusher": tighter than
// entry_heading_allowed's 1e-9 rad, so every accepted heading passes it.
constexpr double kInRangeCos = 1e-10;

enum class Kind { Direct, ArcArc, Boundary };

// One candidate entry, in metres. Direct: arc `first`, then a straight of
// `second_m`. ArcArc: arc `first`, then an arc of the other hand. Boundary: the
// Dubins path `dubins` to the dump at `boundary_heading_rad`.
struct Candidate {
    Kind kind = Kind::Direct;
    double length_m = INFINITY;
    Steer first = Steer::Left;
    double first_m = 0.0;
    double second_m = 0.0;
    DubinsSolution dubins;
    double boundary_heading_rad = 0.0;
};

double sign_of(Steer side) { return side == Steer::Left ? 1.0 : -1.0; }
Steer other_hand(Steer side) { return side == Steer::Left ? Steer::Right : Steer::Left; }

// Turn of an arc of hand `side` from radial (or heading) `from` to `to`: left
// arcs run counter-clockwise about their centre, right arcs clockwise.
double arc_turn_rad(Steer side, Vec2 from, Vec2 to) {
    return side == Steer::Left ? ccw_angle_rad(from, to) : ccw_angle_rad(to, from);
}

void keep_if_shorter(Candidate& best, const Candidate& c) {
    if (c.length_m < best.length_m) best = c;
}

// LS or RS to the dump (the tangent from the target to the start's circle), when
// it arrives within the allowed range.
void try_direct(const Pose& from, Vec2 target, Vec2 towards, double r, Steer side, Candidate& best) {
    const double k = sign_of(side);
    const Vec2 h = direction(from.heading_rad);
    const Vec2 w = (1.0 / r) * (target - (from.position() + (k * r) * perp(h)));
    const double d2 = dot(w, w);
    double p2 = d2 - 1.0;
    if (p2 < 0.0) {
        if (p2 < -kOnCircleEps) return;
        p2 = 0.0;
    }
    const double p = std::sqrt(p2);
    // The straight's direction u: w = p*u - k*perp(u), solved for u (unit length).
    const Vec2 u{(p * w.x_m - k * w.y_m) / d2, (k * w.x_m + p * w.y_m) / d2};
    if (dot(u, towards) < -kInRangeCos) return;
    Candidate c;
    c.kind = Kind::Direct;
    c.first = side;
    c.first_m = arc_turn_rad(side, h, u) * r;
    c.second_m = p * r;
    c.length_m = c.first_m + c.second_m;
    keep_if_shorter(best, c);
}

// LR or RL to the dump: the second circle touches the start's `first` circle
// (centres 2r apart) and passes through the target (its centre r from it). Both
// such circles are tried: the shorter may arrive out of range when the longer
// does not.
void try_arc_arc(const Pose& from, Vec2 target, Vec2 towards, double r, Steer first, Candidate& best) {
    const double k = sign_of(first);
    const Steer second = other_hand(first);
    const Vec2 c1 = from.position() + (k * r) * perp(direction(from.heading_rad));
    const Vec2 w = target - c1;
    const double d = norm(w);
    if (d < r * (1.0 - 1e-12) || d > 3.0 * r) return;
    const Vec2 along = (1.0 / d) * w;
    // Distance along c1->target to the chord through both candidate centres.
    const double a = (3.0 * r * r + d * d) / (2.0 * d);
    const double h_off = std::sqrt(std::fmax(0.0, 4.0 * r * r - a * a));
    for (double side : {1.0, -1.0}) {
        const Vec2 c2 = c1 + a * along + (side * h_off) * perp(along);
        const Vec2 touch = 0.5 * (c1 + c2);
        const Vec2 arrival_radial = target - c2;
        // The second arc's tangent at the target: counter-clockwise for a left arc.
        const Vec2 tangent = second == Steer::Left ? perp(arrival_radial) : -1.0 * perp(arrival_radial);
        if (dot(tangent, towards) < -kInRangeCos * norm(tangent)) continue;
        Candidate c;
        c.kind = Kind::ArcArc;
        c.first = first;
        c.first_m = arc_turn_rad(first, from.position() - c1, touch - c1) * r;
        c.second_m = arc_turn_rad(second, touch - c2, arrival_radial) * r;
        c.length_m = c.first_m + c.second_m;
        keep_if_shorter(best, c);
    }
}

// The shortest Dubins path arriving at an edge of the range, at right angles to
// the exit direction.
void try_boundary(const Pose& from, const Pose& dump, double r, WordSet words, double side, Candidate& best) {
    const double heading_rad = wrap_two_pi(dump.heading_rad + side * kHalfPi);
    Candidate c;
    c.kind = Kind::Boundary;
    c.dubins = dubins_shortest(from, {dump.x_m, dump.y_m, heading_rad}, r, words);
    c.boundary_heading_rad = heading_rad;
    c.length_m = c.dubins.length_m();
    keep_if_shorter(best, c);
}

}  // namespace

TurntableEntry turntable_entry_exact(const Pose& from, const Pose& dump, double turning_radius_m,
                                     WordSet words) {
    const double r = turning_radius_m;
    const Vec2 target = dump.position();
    // "Towards the crusher" is the reverse of the exit heading.
    const Vec2 towards = -1.0 * direction(dump.heading_rad);
    Candidate best;
    // The free-heading paths first, so that one arriving exactly on an edge is
    // reported as what it is rather than as a boundary case of equal length.
    for (Steer side : {Steer::Left, Steer::Right}) try_direct(from, target, towards, r, side, best);
    for (Steer side : {Steer::Left, Steer::Right}) try_arc_arc(from, target, towards, r, side, best);
    for (double side : {1.0, -1.0}) try_boundary(from, dump, r, words, side, best);

    TurntableEntry entry;
    if (best.kind == Kind::Boundary) {
        entry.path = dubins_path(from, best.dubins, r);
        entry.arrival_heading_rad = best.boundary_heading_rad;
        entry.rule_case = "boundary";
    } else {
        entry.path.start = from;
        entry.path.turning_radius_m = r;
        entry.path.push(best.first, Gear::Forward, best.first_m);
        const Steer second = best.kind == Kind::Direct ? Steer::Straight : other_hand(best.first);
        entry.path.push(second, Gear::Forward, best.second_m);
        entry.arrival_heading_rad = entry.path.end_pose().heading_rad;
        entry.rule_case = best.kind == Kind::Direct ? "direct" : "arc-arc";
    }
    entry.rotation_rad = turntable_rotation_rad(entry.arrival_heading_rad, dump.heading_rad);
    return entry;
}

}  // namespace haulpath
