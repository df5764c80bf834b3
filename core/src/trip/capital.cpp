#include "haulpath/trip/capital.h"

namespace haulpath {

bool operator==(const OwnTurntable& a, const OwnTurntable& b) {
    return a.dump == b.dump && a.turntable_price == b.turntable_price && a.installation_civil == b.installation_civil &&
           a.life_years == b.life_years && a.maintenance_per_year == b.maintenance_per_year &&
           a.motor_power_kw == b.motor_power_kw;
}

bool operator==(const CapitalParams& a, const CapitalParams& b) {
    return a.turntable_price == b.turntable_price && a.installation_civil == b.installation_civil &&
           a.life_years == b.life_years && a.maintenance_per_year == b.maintenance_per_year &&
           a.motor_power_kw == b.motor_power_kw && a.electricity_per_kwh == b.electricity_per_kwh &&
           a.discount_rate_pct == b.discount_rate_pct && a.ground_radius_m == b.ground_radius_m &&
           a.clearing_per_m2 == b.clearing_per_m2 && a.price_basis == b.price_basis && a.own == b.own;
}

const OwnTurntable* own_turntable(const CapitalParams& capital, const std::string& dump) {
    for (const OwnTurntable& own : capital.own)
        if (own.dump == dump) return &own;
    return nullptr;
}

CapitalParams capital_at(const CapitalParams& project, const std::string& dump) {
    CapitalParams at = project;
    at.own.clear();
    if (const OwnTurntable* own = own_turntable(project, dump)) {
        if (own->turntable_price) at.turntable_price = *own->turntable_price;
        if (own->installation_civil) at.installation_civil = *own->installation_civil;
        if (own->life_years) at.life_years = *own->life_years;
        if (own->maintenance_per_year) at.maintenance_per_year = *own->maintenance_per_year;
        if (own->motor_power_kw) at.motor_power_kw = *own->motor_power_kw;
    }
    return at;
}

}  // namespace haulpath
