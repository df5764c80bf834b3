#include "haulpath/approach/reverse_objective.h"

#include <cmath>

#include "haulpath/trip/cost_model.h"
#include "haulpath/trip/speed_profile.h"

namespace haulpath {
namespace {

constexpr double kSecondsPerHour = 3600.0;

// What one second of a loaded, moving phase of `kind` in `gear` costs: one
// second of time, or money() of that second's truck time, fuel and tyre wear.
double per_second(PhaseKind kind, Gear gear, const TruckParams& truck, const CostRates& rates,
                  ReverseMeasure measure) {
    if (measure == ReverseMeasure::Time) return 1.0;
    Phase phase;
    phase.kind = kind;
    phase.gear = gear;
    phase.loaded = true;
    const double fuel_l = fuel_rate_lph(phase, truck) / kSecondsPerHour;
    const double tyre_mm = truck.tyre_wear_loaded_mmph / kSecondsPerHour;
    return money(1.0, fuel_l, tyre_mm, rates);
}

}  // namespace

ReverseObjective::ReverseObjective(const TruckParams& truck, const CostRates& rates, ReverseMeasure measure,
                                     double fixed_inbound_m)
    : fixed_inbound_m_(fixed_inbound_m) {
    const auto rates_in = [&](Gear gear) {
        return Rates{per_second(PhaseKind::Accelerate, gear, truck, rates, measure),
                     per_second(PhaseKind::Cruise, gear, truck, rates, measure),
                     per_second(PhaseKind::Decelerate, gear, truck, rates, measure)};
    };
    const double acc = truck.acceleration_mps2;
    const double dec = truck.deceleration_mps2;

    // Inbound: from full speed to rest (drive_phases' FullSpeed -> Rest).
    // Long enough, it cruises then brakes over v^2 / 2d in v / d seconds;
    // shorter, it arrives slower and brakes all the way: sqrt(2 L / d) seconds.
    {
        const Rates per_s = rates_in(Gear::Forward);
        const double v = mps_from_kmh(truck.max_forward_speed_kmh);
        inbound_.ramps_m = v * v / (2.0 * dec);
        inbound_.ramps_cost = v / dec * per_s[2];
        inbound_.cruise_per_m = per_s[1] / v;
        inbound_.short_per_sqrt_m = per_s[2] * std::sqrt(2.0 / dec);
    }
    // Reverse: rest to rest. Long enough, it accelerates over v^2 / 2a in v / a
    // seconds, cruises, and brakes as above; shorter, it peaks at
    // sqrt(2 L a d / (a + d)) and spends peak / a and peak / d seconds.
    {
        const Rates per_s = rates_in(Gear::Reverse);
        const double v = mps_from_kmh(truck.max_reverse_speed_kmh);
        reverse_.ramps_m = v * v / (2.0 * acc) + v * v / (2.0 * dec);
        reverse_.ramps_cost = v / acc * per_s[0] + v / dec * per_s[2];
        reverse_.cruise_per_m = per_s[1] / v;
        reverse_.short_per_sqrt_m = std::sqrt(2.0 * acc * dec / (acc + dec)) * (per_s[0] / acc + per_s[2] / dec);
    }
}

double ReverseObjective::cost_of(const Profile& profile, double length_m) {
    if (length_m <= kLengthEpsM) return 0.0;
    if (length_m >= profile.ramps_m) return profile.ramps_cost + (length_m - profile.ramps_m) * profile.cruise_per_m;
    return profile.short_per_sqrt_m * std::sqrt(length_m);
}

double ReverseObjective::inbound(double forward_m) const { return cost_of(inbound_, fixed_inbound_m_ + forward_m); }

double ReverseObjective::reverse(double reverse_m) const { return cost_of(reverse_, reverse_m); }

}  // namespace haulpath
