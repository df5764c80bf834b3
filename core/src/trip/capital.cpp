#include "haulpath/trip/capital.h"

namespace haulpath {

bool operator==(const CapitalParams& a, const CapitalParams& b) {
    return a.turntable_price == b.turntable_price && a.installation_civil == b.installation_civil &&
           a.life_years == b.life_years && a.maintenance_per_year == b.maintenance_per_year &&
           a.motor_power_kw == b.motor_power_kw && a.electricity_per_kwh == b.electricity_per_kwh &&
           a.discount_rate_pct == b.discount_rate_pct &&
           a.ground_radius_m == b.ground_radius_m && a.clearing_per_m2 == b.clearing_per_m2 && a.price_basis == b.price_basis;
}

}  // namespace haulpath
