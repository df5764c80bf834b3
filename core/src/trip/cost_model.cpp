#include "haulpath/trip/cost_model.h"

namespace haulpath {

double fuel_rate_lph(const Phase& phase, const TruckParams& truck) {
    // Table 1 lists one accelerating rate per gear: forward ones happen leaving
    // the dump empty, reverse ones backing in loaded.
    switch (phase.kind) {
        case PhaseKind::Accelerate:
            return phase.gear == Gear::Forward ? truck.fuel_accelerating_forward_empty_lph
                                               : truck.fuel_accelerating_reverse_loaded_lph;
        case PhaseKind::Cruise:
            return phase.gear == Gear::Forward ? truck.fuel_forward_lph : truck.fuel_reverse_lph;
        case PhaseKind::Decelerate:
        case PhaseKind::Rotate:
        case PhaseKind::GearChange: return truck.fuel_decelerating_idling_lph;
        case PhaseKind::Tip: return truck.fuel_tipping_lph;
    }
    return 0.0;
}

namespace {

bool moving(const Phase& phase) {
    return phase.kind != PhaseKind::Rotate && phase.kind != PhaseKind::GearChange && phase.kind != PhaseKind::Tip;
}

}  // namespace

void apply_rates(std::vector<Phase>& phases, const TruckParams& truck) {
    for (Phase& phase : phases) {
        const double hours = phase.duration_s / 3600.0;
        phase.fuel_l = fuel_rate_lph(phase, truck) * hours;
        // Tyres wear only while the truck moves, at the loaded rate until tipping ends.
        const double wear_mmph = phase.loaded ? truck.tyre_wear_loaded_mmph : truck.tyre_wear_empty_mmph;
        phase.tyre_mm = moving(phase) ? wear_mmph * hours : 0.0;
    }
}

TripCost total(const std::vector<Phase>& phases, const CostRates& rates) {
    TripCost trip;
    for (const Phase& phase : phases) {
        trip.time_s += phase.duration_s;
        trip.fuel_l += phase.fuel_l;
        trip.tyre_mm += phase.tyre_mm;
    }
    trip.cost = money(trip.time_s, trip.fuel_l, trip.tyre_mm, rates);
    return trip;
}

}  // namespace haulpath
