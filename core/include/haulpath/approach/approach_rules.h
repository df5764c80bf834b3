#pragma once
// The rules that shape a route's approach to its dump: the Dubins word set,
// how a path enters a turntable, and where a truck without one reverses.
#include <optional>

#include "haulpath/curves/dubins.h"

namespace haulpath {

// How the path enters a turntable: `Exact`, the shortest over every allowed
// arrival heading; `Paper`, the paper's two cases (direct LS/RS, else right-angle).
enum class TurntableEntryRule { Exact, Paper };

// Where a truck without a turntable stops and starts reversing: `Paper`, the
// shortest one-cusp path; `Fastest` and `Cheapest`, the reverse point that
// minimises the trip's time or its money cost.
enum class ReversePointRule { Paper, Fastest, Cheapest };

// The default straight reverse into the dump for `Fastest` and `Cheapest`: about
// a haul truck's length (Table 1's turntable, 15 m across, carries one), so the
// whole truck is lined up with the dump before it tips.
constexpr double kDefaultMinReverseStraightM = 15.0;

struct ApproachRules {
    WordSet dubins_words = WordSet::All;
    TurntableEntryRule turntable_entry = TurntableEntryRule::Exact;
    ReversePointRule reverse_point = ReversePointRule::Fastest;
    // Straight reversed into the dump; empty: the rule's default (0 for `Paper`,
    // kDefaultMinReverseStraightM otherwise).
    std::optional<double> min_reverse_straight_m;
    // Longest reverse (arc and straight); empty: no limit.
    std::optional<double> max_reverse_length_m;

    double effective_min_reverse_straight_m() const {
        if (min_reverse_straight_m) return *min_reverse_straight_m;
        return reverse_point == ReversePointRule::Paper ? 0.0 : kDefaultMinReverseStraightM;
    }
};

bool operator==(const ApproachRules& a, const ApproachRules& b);
inline bool operator!=(const ApproachRules& a, const ApproachRules& b) { return !(a == b); }

}  // namespace haulpath
