// The reverse point's objective in closed form against the route's own
// phases: drive_phases' profiles, costed by the Table 1 rates, over lengths in
// every regime (nothing, a lone braking piece, a triangle, a trapezoid).
#include <vector>

#include "haulpath/approach/reverse_objective.h"
#include "haulpath/trip/cost_model.h"
#include "haulpath/trip/speed_profile.h"
#include "haulpath/scene/scene.h"
#include "test_support.h"

using namespace haulpath;

namespace {

double phases_value(const std::vector<Phase>& built, const Scene& scene, ReverseMeasure measure) {
    std::vector<Phase> phases = built;
    apply_rates(phases, scene.truck);
    const TripCost trip = total(phases, scene.costs);
    return measure == ReverseMeasure::Time ? trip.time_s : trip.cost;
}

}  // namespace

TEST_CASE("the approach objective is the time and money of the route's inbound and reverse phases") {
    Scene scene;
    const TruckParams& t = scene.truck;
    const LinearLimits forward{mps_from_kmh(t.max_forward_speed_kmh), t.acceleration_mps2, t.deceleration_mps2};
    const LinearLimits reverse{mps_from_kmh(t.max_reverse_speed_kmh), t.acceleration_mps2, t.deceleration_mps2};
    for (ReverseMeasure measure : {ReverseMeasure::Time, ReverseMeasure::Money}) {
        for (double fixed_m : {0.0, 2.0, 120.0}) {
            const ReverseObjective objective(scene.truck, scene.costs, measure, fixed_m);
            for (double length_m : {0.0, 1e-12, 0.01, 0.5, 1.0, 2.0, 3.0, 3.9, 4.0, 5.0, 7.5, 10.0, 15.0, 40.0, 250.0}) {
                CAPTURE(length_m);
                CAPTURE(fixed_m);
                const double inbound = phases_value(
                    drive_phases(fixed_m + length_m, Boundary::FullSpeed, Boundary::Rest, forward, Gear::Forward, true),
                    scene, measure);
                const double back = phases_value(
                    drive_phases(length_m, Boundary::Rest, Boundary::Rest, reverse, Gear::Reverse, true), scene, measure);
                CHECK(objective.inbound(length_m) == doctest::Approx(inbound).epsilon(1e-12));
                CHECK(objective.reverse(length_m) == doctest::Approx(back).epsilon(1e-12));
                CHECK(objective(length_m, length_m) == doctest::Approx(inbound + back).epsilon(1e-12));
            }
        }
    }
}

TEST_CASE("the approach objective by hand: 15 m reversed takes 22.49 s") {
    // Reverse at 2.5 km/h (0.694 m/s), accelerating at 0.5 m/s^2 and braking
    // at 1.8: the ramps cover 0.482 + 0.134 m in 1.389 + 0.386 s, and the
    // other 14.384 m at full speed take 20.713 s.
    Scene scene;
    const TruckParams& t = scene.truck;
    const double v = 2.5 / 3.6;
    const double ramps_m = v * v / (2.0 * t.acceleration_mps2) + v * v / (2.0 * t.deceleration_mps2);
    const double expected_s = v / t.acceleration_mps2 + v / t.deceleration_mps2 + (15.0 - ramps_m) / v;
    const ReverseObjective objective(scene.truck, scene.costs, ReverseMeasure::Time, 0.0);
    CHECK(objective.reverse(15.0) == doctest::Approx(expected_s).epsilon(1e-12));
    CHECK(objective.reverse(15.0) == doctest::Approx(22.487).epsilon(1e-4));
}
