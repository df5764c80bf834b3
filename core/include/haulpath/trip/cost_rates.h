#pragma once
// Money rates for truck time, fuel and tyre wear: the paper's first planned
// enhancement, the "bottom line" of a saving.
#include <string>

namespace haulpath {

// Illustrative money rates; users set their own.
struct CostRates {
    std::string currency = "AUD";
    double per_truck_hour = 300.0;
    double per_litre_fuel = 1.60;
    double per_mm_tyre = 3600.0;
};

bool operator==(const CostRates& a, const CostRates& b);
inline bool operator!=(const CostRates& a, const CostRates& b) { return !(a == b); }

// Money for an amount of truck time, fuel and tyre wear.
double money(double time_s, double fuel_l, double tyre_mm, const CostRates& rates);

}  // namespace haulpath
