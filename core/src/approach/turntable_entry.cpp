#include "haulpath/approach/turntable_entry.h"

#include <cmath>

#include "haulpath/curves/point_approach.h"

namespace haulpath {
namespace {

// Headings on the boundary of the allowed range count as inside it.
constexpr double kHeadingEpsRad = 1e-9;

}  // namespace

bool entry_heading_allowed(double arrival_heading_rad, double exit_heading_rad) {
    // "Towards the crusher" is the reverse of the exit heading; the paper allows
    // any entry within 90 degrees either side of it.
    const double towards_rad = exit_heading_rad + kPi;
    return std::fabs(wrap_pi(arrival_heading_rad - towards_rad)) <= kHalfPi + kHeadingEpsRad;
}

double turntable_rotation_rad(double arrival_heading_rad, double exit_heading_rad) {
    return std::fabs(wrap_pi(exit_heading_rad - arrival_heading_rad));
}

TurntableEntry turntable_entry_paper(const Pose& from, const Pose& dump, double turning_radius_m,
                                     WordSet words) {
    const double r = turning_radius_m;
    TurntableEntry best;
    bool found = false;
    // First the arc-and-line paths (LS, RS), if one enters within the allowed range.
    for (Steer side : {Steer::Left, Steer::Right}) {
        const std::optional<Path> path = arc_line_to_point(from, dump.position(), r, side);
        if (!path) continue;
        const double arrival_rad = path->end_pose().heading_rad;
        if (!entry_heading_allowed(arrival_rad, dump.heading_rad)) continue;
        if (found && path->length_m() >= best.path.length_m()) continue;
        best.path = *path;
        best.arrival_heading_rad = arrival_rad;
        best.rule_case = "direct";
        found = true;
    }
    if (!found) {
        // Otherwise a Dubins path entering at right angles to the exit direction,
        // from whichever side is shorter (the paper's Figure 2, right).
        for (double side : {1.0, -1.0}) {
            const Pose goal{dump.x_m, dump.y_m, wrap_two_pi(dump.heading_rad + side * kHalfPi)};
            const Path path = dubins_shortest_path(from, goal, r, words);
            if (found && path.length_m() >= best.path.length_m()) continue;
            best.path = path;
            best.arrival_heading_rad = goal.heading_rad;
            best.rule_case = "right-angle";
            found = true;
        }
    }
    best.rotation_rad = turntable_rotation_rad(best.arrival_heading_rad, dump.heading_rad);
    return best;
}

TurntableEntry turntable_entry(const Pose& from, const Pose& dump, double turning_radius_m, WordSet words,
                               TurntableEntryRule rule) {
    return rule == TurntableEntryRule::Paper ? turntable_entry_paper(from, dump, turning_radius_m, words)
                                             : turntable_entry_exact(from, dump, turning_radius_m, words);
}

}  // namespace haulpath
