#pragma once
// The section of a path that enters a turntable (the paper's Figure 2 rule).
// The truck may enter from any heading within 90 degrees of "towards the
// crusher" (the reverse of the exit heading); the turntable then turns it to the
// exit heading before tipping.
#include <string>

#include "haulpath/curves/dubins.h"
#include "haulpath/approach/approach_rules.h"

namespace haulpath {

struct TurntableEntry {
    Path path;
    // Which case produced the path. The paper's rule: "direct" (LS/RS within
    // the allowed range) or "right-angle" (a Dubins path arriving perpendicular
    // to the exit direction). The exact rule: "direct" (LS/RS), "arc-arc"
    // (LR/RL) or "boundary" (a Dubins path arriving at an edge of the range).
    std::string rule_case;
    double arrival_heading_rad = 0.0;
    double rotation_rad = 0.0;  // turntable rotation to the exit heading, in [0, pi]
};

// True when `arrival_heading_rad` lies in the allowed 180 degrees for a dump whose
// exit heading is `exit_heading_rad`.
bool entry_heading_allowed(double arrival_heading_rad, double exit_heading_rad);

// Angle the turntable turns the truck through, in [0, pi].
double turntable_rotation_rad(double arrival_heading_rad, double exit_heading_rad);

TurntableEntry turntable_entry_paper(const Pose& from, const Pose& dump, double turning_radius_m,
                                     WordSet words);

// The shortest path under `words` over every arrival heading in the allowed
// 180 degrees. A shortest path over a closed range of final headings either has
// its heading free, and a free final heading makes the last arc vanish (its
// costate is zero at the end, by the maximum principle), leaving LS, RS, LR or
// RL to the point; or it arrives at one of the two edges of the range.
TurntableEntry turntable_entry_exact(const Pose& from, const Pose& dump, double turning_radius_m,
                                     WordSet words);

// The entry under `rule`.
TurntableEntry turntable_entry(const Pose& from, const Pose& dump, double turning_radius_m, WordSet words,
                               TurntableEntryRule rule);

}  // namespace haulpath
