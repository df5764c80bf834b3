#include "haulpath/trip/cost_rates.h"

namespace haulpath {

bool operator==(const CostRates& a, const CostRates& b) {
    return a.currency == b.currency && a.per_truck_hour == b.per_truck_hour && a.per_litre_fuel == b.per_litre_fuel &&
           a.per_mm_tyre == b.per_mm_tyre;
}

double money(double time_s, double fuel_l, double tyre_mm, const CostRates& rates) {
    return time_s / 3600.0 * rates.per_truck_hour + fuel_l * rates.per_litre_fuel + tyre_mm * rates.per_mm_tyre;
}

}  // namespace haulpath
