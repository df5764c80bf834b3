#pragma once
// What a turntable costs to own: the paper's first planned enhancement, the
// "bottom line", carried past operating savings to the investment. Each dump
// gets a turntable of these figures; the money is in the project's currency
// (CostRates::currency), at constant prices, discounted at a real rate.
#include <optional>
#include <string>
#include <vector>

namespace haulpath {

// The price is the vendor's: the demo's figures are an example, and every
// output says what the figures rest on (price_basis).
inline constexpr const char* kExamplePriceBasis = "example figures, not a vendor's quote";

// A dump's own turntable, where it is not the project's (a larger disc, a
// quote of its own): each figure given replaces the project's at that dump.
struct OwnTurntable {
    std::string dump;  // the dump's name
    std::optional<double> turntable_price;
    std::optional<double> installation_civil;
    std::optional<double> life_years;
    std::optional<double> maintenance_per_year;
    std::optional<double> motor_power_kw;
};

bool operator==(const OwnTurntable& a, const OwnTurntable& b);
inline bool operator!=(const OwnTurntable& a, const OwnTurntable& b) { return !(a == b); }

struct CapitalParams {
    double turntable_price = 1'800'000.0;      // each dump's turntable, delivered
    double installation_civil = 700'000.0;     // installing it, its pit and civil works
    double life_years = 20.0;                  // design life: the years of savings counted
    double maintenance_per_year = 45'000.0;
    double motor_power_kw = 110.0;             // drawn while the disc turns a truck
    double electricity_per_kwh = 0.25;
    // Real (above inflation): the Australian Government's cost-benefit
    // guidance uses 7% (OBPR, Cost-benefit analysis guidance note, 2020).
    double discount_rate_pct = 7.0;
    // The ground each variant needs is measured within this of each dump
    // (decision/ground_freed.h): 50 m holds Table 1's truck reversing 34 m
    // from the dump and its body beyond.
    double ground_radius_m = 50.0;
    // Clearing and levelling a square metre of pad: the site's own earthworks
    // rate. 0, the default, leaves the ground out of the capital case.
    double clearing_per_m2 = 0.0;
    std::string price_basis = kExamplePriceBasis;
    // The dumps whose turntable differs, at most one entry a dump; every
    // other dump's is the project's. The discount rate is the project's.
    std::vector<OwnTurntable> own;
};

bool operator==(const CapitalParams& a, const CapitalParams& b);
inline bool operator!=(const CapitalParams& a, const CapitalParams& b) { return !(a == b); }

// The figures of the turntable at `dump`: its own where given, else the project's.
CapitalParams capital_at(const CapitalParams& project, const std::string& dump);
// The dump's own figures, or none.
const OwnTurntable* own_turntable(const CapitalParams& capital, const std::string& dump);

// A turntable's price and installation: what is spent before the first trip.
inline double turntable_capital(const CapitalParams& capital) {
    return capital.turntable_price + capital.installation_civil;
}

}  // namespace haulpath
