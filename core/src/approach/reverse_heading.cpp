#include "haulpath/approach/reverse_heading.h"

#include <cmath>
#include <vector>

#include "haulpath/approach/reverse_objective.h"
#include "haulpath/approach/reverse_search.h"
#include "haulpath/curves/one_cusp.h"
#include "haulpath/geom/golden_section.h"

namespace haulpath {
namespace {

// A shape's cusp this near the position reaches it (rounding of the inverse).
constexpr double kReachesM = 1e-6;
// Nearer the dump's line than this is on it: the arc such a rounding error
// asks for (of order its square root) would turn a lined-up point.
constexpr double kOnLineM = 1e-9;
// The scan where no shape of the rule reaches the point: every 5 degrees,
// then a golden-section refinement between the best sample's neighbours.
constexpr int kScanSteps = 72;
constexpr double kRefineToleranceRad = 1e-6;

// Arc-then-straight shapes (driven forward out of the dump: straight, then
// arc; reverse_shape_cusp) whose cusp lies at `local`, in the dump's frame. A
// shape of hand k ends k*r*(1 - cos(arc)) to the side and straight + r*sin(arc)
// ahead, so the side fixes the arc up to its mirror 2*pi - arc. The mirror, a
// reverse loop of more than half a turn, is no driver's way in and is left out.
std::vector<ReverseShape> shapes_reaching(Vec2 local, double r) {
    std::vector<ReverseShape> shapes;
    const double side_m = std::fabs(local.y_m) < kOnLineM ? 0.0 : std::fabs(local.y_m);
    if (side_m > 2.0 * r) return shapes;
    // 1 - cos(arc) = 2 sin^2(arc / 2): well conditioned for small arcs.
    const double arc_rad = 2.0 * std::asin(std::sqrt(side_m / (2.0 * r)));
    const double reach_m = r * std::sin(arc_rad);
    for (Steer side : {Steer::Left, Steer::Right}) {
        if ((side == Steer::Left && local.y_m < 0.0) || (side == Steer::Right && local.y_m > 0.0)) continue;
        shapes.push_back({side, arc_rad, local.x_m - reach_m});
        if (side_m == 0.0) break;  // on the line the two hands are one straight
    }
    return shapes;
}

}  // namespace

double reverse_heading_at(Vec2 position, const Pose& from, const Pose& dump, const TruckParams& truck,
                          const CostRates& costs, const ApproachRules& rules, double fixed_inbound_m) {
    const double r = truck.turning_radius_m;
    const WordSet words = rules.dubins_words;
    const ReverseObjective objective(truck, costs,
                                     rules.reverse_point == ReversePointRule::Cheapest ? ReverseMeasure::Money
                                                                                       : ReverseMeasure::Time,
                                     fixed_inbound_m);
    const double min_straight_m = rules.effective_min_reverse_straight_m();
    const double max_length_m = rules.max_reverse_length_m ? *rules.max_reverse_length_m : INFINITY;

    const Pose local_pose = pose_in_frame(dump, {position.x_m, position.y_m, dump.heading_rad});
    double best_heading_rad = dump.heading_rad, best_cost = INFINITY;
    for (const ReverseShape& shape : shapes_reaching(local_pose.position(), r)) {
        if (shape.straight_m < min_straight_m - kReachesM || shape.length_m(r) > max_length_m + kReachesM) continue;
        const Pose cusp = reverse_shape_cusp(dump, r, shape);
        if (norm(cusp.position() - position) > kReachesM) continue;
        const double cost = objective(dubins_shortest_length_m(from, cusp, r, words), shape.length_m(r));
        if (cost < best_cost) {
            best_cost = cost;
            best_heading_rad = cusp.heading_rad;
        }
    }
    if (best_cost < INFINITY) return best_heading_rad;

    // No shape of the rule reaches it: the shortest paths through it, as a
    // pinned reverse point is driven (reverse_approach_pinned).
    const auto cost_at = [&](double heading_rad) {
        const Pose cusp{position.x_m, position.y_m, heading_rad};
        return objective(dubins_shortest_length_m(from, cusp, r, words),
                         dubins_shortest_length_m(dump, cusp, r, words));
    };
    const double step_rad = kTwoPi / kScanSteps;
    int best_step = 0;
    for (int i = 0; i < kScanSteps; ++i) {
        const double cost = cost_at(dump.heading_rad + i * step_rad);
        if (cost < best_cost) {
            best_cost = cost;
            best_step = i;
        }
    }
    struct Probe {
        double heading_rad;
        double value;
    };
    const double centre_rad = dump.heading_rad + best_step * step_rad;
    const Probe best = golden_section(
        [&](double heading_rad) { return Probe{heading_rad, cost_at(heading_rad)}; }, centre_rad - step_rad,
        centre_rad + step_rad, kRefineToleranceRad, Probe{centre_rad, best_cost});
    return wrap_two_pi(best.heading_rad);
}

}  // namespace haulpath
