#pragma once
// The section of a path that enters a dump point without a turntable: the truck
// drives forward to a reverse point, stops, and reverses into the dump
// (Reeds and Shepp 1990, one-cusp forms with the cusp before the last arc).
#include <optional>

#include "haulpath/curves/dubins.h"

namespace haulpath {

enum class ReverseForm { LSL_R, LSR_L, RSL_R, RSR_L, LR_L, RL_R };

const char* reverse_form_name(ReverseForm form);

struct ReverseApproach {
    Path forward;   // from the start pose to the reverse point
    Path reverse;   // from the reverse point, in reverse gear, into the dump
    Pose reverse_point;
};

// One form, if it exists. The dump pose's heading is the exit heading, which is
// the way the truck faces while it tips.
std::optional<ReverseApproach> reverse_form(const Pose& from, const Pose& dump,
                                            double turning_radius_m, ReverseForm form);

// The paper's rule: shortest of LSL|R, LSR|L, RSL|R, RSR|L (second arc exactly a
// quarter turn), plus LR|L and RL|R under WordSet::All. When `words` is Paper and
// none of the four exists (start very close to the dump), the CC|C forms are used,
// which always exist then.
ReverseApproach reverse_approach_paper(const Pose& from, const Pose& dump, double turning_radius_m,
                                       WordSet words);

// Through a reverse point set by the user: the shortest forward path to it, then
// the shortest path driven in reverse from it into the dump.
ReverseApproach reverse_approach_pinned(const Pose& from, const Pose& reverse_point,
                                        const Pose& dump, double turning_radius_m, WordSet words);

}  // namespace haulpath
