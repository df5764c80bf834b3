#pragma once
// Reducing the crossings between routes (the paper's second planned
// enhancement: "modification of the paths to eliminate path crossings or,
// where that is not feasible, to ensure that paths cross at an acceptable
// angle"). A greedy search over the choices the model already leaves open,
// each written into the project as the planner would write it:
//  - another Dubins word for the piece of a section where a crossing lies,
//    held by a waypoint at the middle of that word's path;
//  - a waypoint at the crossing that turns the route (or both, by half each)
//    to cross at a steeper angle;
//  - a step aside, for a stretch two routes share;
//  - a via-point of the planner's round a barrier moved to either side;
//  - an automatic reverse point moved (mirrored about the dump's line, or
//    nearer or further out) and pinned there.
// What the user fixed never moves: entries, exits, dumps, their waypoints
// (kept in order; new ones go between them) and pinned reverse points.
// Each round tries every choice at every flagged crossing and shared stretch
// and keeps the one that leaves the fewest of them over both variants, at
// the least added cost (weighted by trip share); a choice that leaves a
// variant without a path or adds a conflict with a barrier is not taken. It
// stops when no choice helps. Deterministic: choices are tried in a fixed
// order and ties go to the first.
#include <string>
#include <vector>

#include "haulpath/scene/scene.h"
#include "haulpath/scene/solution.h"

namespace haulpath {

// One choice taken, in the order taken.
struct CrossingChange {
    std::string route;        // "West -> Front"
    std::string description;  // "outbound: waypoint 1 added at (12.3, -4.5), bearing 80.0 degrees, for LSL"
    int problems_before = 0;  // flagged crossings and shared stretches, both variants
    int problems_after = 0;
};

// One variant's figures against the unreduced layout: per trip, weighted by
// the routes' trip shares, and per year.
struct ReductionCost {
    double time_s_per_trip = 0.0;
    double cost_per_trip = 0.0;
    double time_h_per_year = 0.0;
    double cost_per_year = 0.0;
};

// A flagged crossing or shared stretch left, and why.
struct CrossingLeft {
    CrossingVariant variant = CrossingVariant::Turntable;
    std::string what;    // the crossing or stretch in words
    std::string reason;
};

struct CrossingReduction {
    Scene scene;       // the reduced layout
    Solution before;   // the layout given, solved
    Solution after;    // the reduced layout, solved
    std::vector<CrossingChange> changes;
    ReductionCost turntable, reverse;
    std::vector<CrossingLeft> left;
    int candidates_tried = 0;
};

// Flagged crossings and shared stretches over both variants: what the
// reduction lowers.
int crossing_problems(const Solution& solution);

CrossingReduction reduce_crossings(const Scene& scene);

// The per-trip and per-year cost of `after` against `before`, one variant.
ReductionCost reduction_cost(const Scene& scene, const Solution& before, const Solution& after,
                             CrossingVariant variant);

}  // namespace haulpath
