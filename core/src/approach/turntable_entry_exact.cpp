// The exact turntable entry: the shortest path over the whole allowed range of
// arrival headings. Every candidate is costed in closed form without building
// a Path (no allocation); only the winner becomes one.
#include <cmath>

#include "haulpath/curves/point_approach.h"
#include "haulpath/approach/turntable_entry.h"

namespace haulpath {
namespace {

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

Steer other_hand(Steer side) { return side == Steer::Left ? Steer::Right : Steer::Left; }

// Shorter by more than rounding: a path tried later that is as long as the
// best within it (a direct path arriving on an edge of the range, and the
// boundary case to that edge) leaves the one tried first, whatever the
// rounding of the site's coordinates.
constexpr double kSameLengthM = 1e-9;

void keep_if_shorter(Candidate& best, const Candidate& c) {
    if (c.length_m < best.length_m - kSameLengthM) best = c;
}

// LS or RS to the dump, when it arrives within the allowed range.
void try_direct(const Pose& from, Vec2 target, Vec2 towards, double r, Steer side, Candidate& best) {
    const std::optional<PointApproach> a = arc_line_solution(from, target, r, side);
    if (!a || dot(a->arrival, towards) < -kInRangeCos) return;
    Candidate c;
    c.kind = Kind::Direct;
    c.first = side;
    c.first_m = a->first_m;
    c.second_m = a->second_m;
    c.length_m = c.first_m + c.second_m;
    keep_if_shorter(best, c);
}

// LR or RL to the dump. Both solutions are tried: the shorter may arrive out of
// range when the longer does not.
void try_arc_arc(const Pose& from, Vec2 target, Vec2 towards, double r, Steer first, Candidate& best) {
    PointApproach found[2];
    const int n = arc_arc_solutions(from, target, r, first, found);
    for (int i = 0; i < n; ++i) {
        if (dot(found[i].arrival, towards) < -kInRangeCos) continue;
        Candidate c;
        c.kind = Kind::ArcArc;
        c.first = first;
        c.first_m = found[i].first_m;
        c.second_m = found[i].second_m;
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
        const Steer second = best.kind == Kind::Direct ? Steer::Straight : other_hand(best.first);
        entry.path = point_approach_path(from, r, best.first, second, {best.first_m, best.second_m, {}});
        entry.arrival_heading_rad = entry.path.end_pose().heading_rad;
        entry.rule_case = best.kind == Kind::Direct ? "direct" : "arc-arc";
    }
    entry.rotation_rad = turntable_rotation_rad(entry.arrival_heading_rad, dump.heading_rad);
    return entry;
}

}  // namespace haulpath
