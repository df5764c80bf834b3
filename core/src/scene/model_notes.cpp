#include "haulpath/scene/model_notes.h"

#include <cstdio>

namespace haulpath {

namespace {

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

std::string words_text(WordSet words) {
    return words == WordSet::All ? "all six Dubins words (LSL, LSR, RSL, RSR, LRL, RLR) between directed points"
                                 : "the paper's four Dubins words (LSL, LSR, RSL, RSR) between directed points";
}

std::string entry_text(TurntableEntryRule rule) {
    return rule == TurntableEntryRule::Exact
               ? "Exact: the shortest path arriving with any heading in the turntable's allowed 180 degrees"
               : "The paper's rule: an arc then a line when it arrives within the allowed range, else the shortest "
                 "path arriving at right angles to the exit direction";
}

std::string reverse_text(const SolverSettings& solver) {
    std::string text;
    switch (solver.reverse_point) {
        case ReversePointRule::Fastest: text = "Fastest: the reverse point that makes the trip quickest"; break;
        case ReversePointRule::Cheapest: text = "Cheapest: the reverse point that makes the trip cheapest"; break;
        case ReversePointRule::Paper: text = "The paper's rule: the shortest one-cusp path"; break;
    }
    text += ", with a straight of " + number(solver.effective_min_reverse_straight_m()) + " m reversed into the dump";
    text += solver.min_reverse_straight_m ? " (set in the project)" : " (the rule's default)";
    text += solver.max_reverse_length_m ? ", reversing at most " + number(*solver.max_reverse_length_m) + " m in all"
                                        : ", with no limit on the reverse's length";
    return text;
}

}  // namespace

std::vector<ModelNote> rules_in_force(const Scene& scene) {
    std::vector<ModelNote> notes;
    notes.push_back({"Paths", "Shortest curvature-constrained paths at a turning radius of " +
                                  number(scene.truck.turning_radius_m) + " m, using " +
                                  words_text(scene.solver.dubins_words) + "."});
    notes.push_back({"Turntable entry", entry_text(scene.solver.turntable_entry) + "."});
    notes.push_back({"Reverse point", reverse_text(scene.solver) + "."});
    int pinned = 0, routes = 0;
    for (const EntryExitPair& pair : scene.pairs) {
        for (const DumpPoint& dump : scene.dumps) {
            ++routes;
            const RouteSettings* settings = scene.route_settings(pair.name, dump.name);
            if (settings && settings->reverse_point) ++pinned;
        }
    }
    if (pinned > 0) {
        notes.push_back({"Pinned reverse points",
                         std::to_string(pinned) + " of " + std::to_string(routes) +
                             " routes reverse from a point set in the project, which overrides the rule: "
                             "the shortest path forward to it, then the shortest path in reverse into the dump."});
    }
    return notes;
}

std::vector<ModelNote> our_assumptions(const Scene& scene) {
    std::vector<ModelNote> notes;
    notes.push_back({"Dump points", "Every path ends at the dump point itself, the centre of the turntable where "
                                    "there is one; the truck stops there to tip."});
    notes.push_back({"At the reverse point",
                     scene.truck.gear_change_s > 0.0
                         ? "The truck stands " + number(scene.truck.gear_change_s) +
                               " s at the reverse point to change gear, at the idling fuel rate."
                         : "The truck stops at the reverse point and starts reversing at once: no time is given to "
                           "the gear change (set truck.gear_change_s to add one)."});
    notes.push_back({"Turntable rotation", "While the turntable turns the truck, fuel is charged at the "
                                           "decelerating/idling rate; Table 1 gives no rate for it."});
    notes.push_back({"Load", "A phase's fuel rate depends on the load only where Table 1 distinguishes it "
                             "(accelerating forward empty, accelerating in reverse loaded); tyres wear at the "
                             "loaded rate until tipping ends and at the empty rate after, and not while standing."});
    notes.push_back({"Speeds at the ends", "The truck arrives at the entry at full speed and leaves by the exit "
                                           "at up to full speed; each section's speed profile is trapezoidal, or "
                                           "shorter where the section is too short to reach full speed."});
    return notes;
}

}  // namespace haulpath
