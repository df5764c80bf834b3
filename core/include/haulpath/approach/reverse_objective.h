#pragma once
// What a reverse point costs: the parts of a reversing trip that depend on
// where the truck stops and reverses, in seconds (`fastest`) or money
// (`cheapest`). The inbound section runs from full speed at the entry to rest
// at the reverse point; the reverse runs from rest to rest; both are loaded.
// Evaluated from the same speed profiles (drive_phases) and Table 1 rates the
// route's report uses, in closed form.
#include <array>

#include "haulpath/trip/cost_rates.h"
#include "haulpath/trip/truck.h"

namespace haulpath {

enum class ReverseMeasure { Time, Money };

class ReverseObjective {
public:
    // `fixed_inbound_m`: the inbound length before the approach (waypoint legs).
    ReverseObjective(const TruckParams& truck, const CostRates& rates, ReverseMeasure measure,
                      double fixed_inbound_m);

    // The inbound section with `forward_m` of approach after its fixed part.
    double inbound(double forward_m) const;
    // Reversing `reverse_m` into the dump.
    double reverse(double reverse_m) const;
    double operator()(double forward_m, double reverse_m) const { return inbound(forward_m) + reverse(reverse_m); }

private:
    // Per second of each phase kind (accelerate, cruise, decelerate) in a gear.
    using Rates = std::array<double, 3>;

    // The speed profiles in closed form (the search evaluates thousands of
    // lengths): a trapezoid's cost is linear in its length, a triangle's (or
    // a lone braking piece's) goes as the square root of it.
    struct Profile {
        double ramps_m = 0.0;         // accelerating and braking at full speed
        double ramps_cost = 0.0;      // their cost
        double cruise_per_m = 0.0;    // cost per metre at full speed
        double short_per_sqrt_m = 0.0;  // cost / sqrt(length) below ramps_m
    };
    static double cost_of(const Profile& profile, double length_m);

    Profile inbound_;
    Profile reverse_;
    double fixed_inbound_m_ = 0.0;
};

}  // namespace haulpath
