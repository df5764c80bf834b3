#include "haulpath/approach_objective.h"

#include "haulpath/cost_model.h"

namespace haulpath {
namespace {

constexpr double kSecondsPerHour = 3600.0;

std::size_t slot(PhaseKind kind) {
    switch (kind) {
        case PhaseKind::Accelerate: return 0;
        case PhaseKind::Cruise: return 1;
        default: return 2;  // drive profiles hold only the three driving kinds
    }
}

// What one second of a loaded, moving phase of `kind` in `gear` costs: one
// second of time, or money() of that second's truck time, fuel and tyre wear.
double per_second(PhaseKind kind, Gear gear, const TruckParams& truck, const CostRates& rates,
                  ApproachMeasure measure) {
    if (measure == ApproachMeasure::Time) return 1.0;
    Phase phase;
    phase.kind = kind;
    phase.gear = gear;
    phase.loaded = true;
    const double fuel_l = fuel_rate_lph(phase, truck) / kSecondsPerHour;
    const double tyre_mm = truck.tyre_wear_loaded_mmph / kSecondsPerHour;
    return money(1.0, fuel_l, tyre_mm, rates);
}

}  // namespace

ApproachObjective::ApproachObjective(const TruckParams& truck, const CostRates& rates, ApproachMeasure measure,
                                     double fixed_inbound_m)
    : forward_limits_{mps_from_kmh(truck.max_forward_speed_kmh), truck.acceleration_mps2, truck.deceleration_mps2},
      reverse_limits_{mps_from_kmh(truck.max_reverse_speed_kmh), truck.acceleration_mps2, truck.deceleration_mps2},
      fixed_inbound_m_(fixed_inbound_m) {
    for (PhaseKind kind : {PhaseKind::Accelerate, PhaseKind::Cruise, PhaseKind::Decelerate}) {
        forward_per_s_[slot(kind)] = per_second(kind, Gear::Forward, truck, rates, measure);
        reverse_per_s_[slot(kind)] = per_second(kind, Gear::Reverse, truck, rates, measure);
    }
}

double ApproachObjective::cost_of(const DriveProfile& profile, const Rates& per_s) {
    double cost = 0.0;
    for (int i = 0; i < profile.count; ++i) {
        const ProfilePiece& piece = profile.pieces[static_cast<std::size_t>(i)];
        cost += piece.duration_s() * per_s[slot(piece.kind)];
    }
    return cost;
}

double ApproachObjective::inbound(double forward_m) const {
    return cost_of(drive_profile(fixed_inbound_m_ + forward_m, Boundary::FullSpeed, Boundary::Rest, forward_limits_),
                   forward_per_s_);
}

double ApproachObjective::reverse(double reverse_m) const {
    return cost_of(drive_profile(reverse_m, Boundary::Rest, Boundary::Rest, reverse_limits_), reverse_per_s_);
}

}  // namespace haulpath
