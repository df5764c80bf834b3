#pragma once
// Table 1's rates applied to timed phases: fuel per phase kind and gear, tyre
// wear while the truck moves (loaded until tipping ends, empty after), money.
#include <vector>

#include "haulpath/trip/speed_profile.h"
#include "haulpath/trip/cost_rates.h"
#include "haulpath/trip/truck.h"

namespace haulpath {

// Fuel rate in litres per hour for a phase (Table 1).
double fuel_rate_lph(const Phase& phase, const TruckParams& truck);

// Fills fuel_l and tyre_mm of every phase.
void apply_rates(std::vector<Phase>& phases, const TruckParams& truck);

struct TripCost {
    double time_s = 0.0;
    double fuel_l = 0.0;
    double tyre_mm = 0.0;
    double cost = 0.0;  // in the project's currency
};

TripCost total(const std::vector<Phase>& phases, const CostRates& rates);

}  // namespace haulpath
