#pragma once
// The reverse point search's walk along the arc-arc edges (arc_arc_edge.h) of
// both hands, both branches each, where the best reverse point so often lies.
#include <functional>

#include "haulpath/approach/reverse_objective.h"
#include "haulpath/approach/reverse_search.h"

namespace haulpath {

struct EdgeWalkBounds {
    double min_straight_m = 0.0;
    double max_straight_m = INFINITY;
    double max_length_m = INFINITY;  // arc and straight together
    // Reverses longer than this cannot beat the best found so far.
    double budget_m = INFINITY;
};

// Samples each edge along the reverse arc's turn and hands `try_shape` the
// shapes worth its true evaluation: each sampled minimum followed by
// golden-section steps, each end of a usable stretch (found by bisection,
// including stretches too short for the samples to see), and the low side of
// each jump, where an arc of the forward path passes a full turn.
// `try_shape` returns the shape's value with the true shortest forward path.
void walk_arc_arc_edges(const Pose& from, const Pose& dump, double turning_radius_m,
                        const ReverseObjective& objective, const EdgeWalkBounds& bounds,
                        const std::function<double(const ReverseShape&)>& try_shape);

}  // namespace haulpath
