#pragma once
// Table 1's rates applied to timed phases: fuel per phase kind and gear, tyre
// wear while the truck moves (loaded until tipping ends, empty after), money.
#include <vector>

#include "haulpath/kinematics.h"
#include "haulpath/scene.h"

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

// Money for an amount of truck time, fuel and tyre wear.
double money(double time_s, double fuel_l, double tyre_mm, const CostRates& rates);

double trips_per_year(const OperationsParams& operations);

}  // namespace haulpath
