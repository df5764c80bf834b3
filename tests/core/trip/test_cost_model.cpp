#include "haulpath/trip/cost_model.h"

#include "haulpath/scene/solve.h"
#include "test_support.h"

using namespace haulpath;

namespace {

Phase phase(PhaseKind kind, Gear gear, bool loaded, double duration_s) {
    Phase p;
    p.kind = kind;
    p.gear = gear;
    p.loaded = loaded;
    p.duration_s = duration_s;
    return p;
}

RouteResult route_saving(double time_s, double fuel_l, double tyre_mm, double share = 1.0) {
    RouteResult r;
    r.trip_share = share;
    r.saving = {time_s, fuel_l, tyre_mm, 0.0};
    return r;
}

}  // namespace

TEST_CASE("Table 1's fuel and tyre rates per phase, worked by hand") {
    const TruckParams truck;  // Table 1
    std::vector<Phase> phases = {
        phase(PhaseKind::Cruise, Gear::Forward, true, 36.0),       // 150 L/h for 0.01 h
        phase(PhaseKind::Decelerate, Gear::Forward, true, 3.6),    // 53.7 L/h for 0.001 h
        phase(PhaseKind::Accelerate, Gear::Reverse, true, 3.6),    // 395 L/h
        phase(PhaseKind::Cruise, Gear::Reverse, true, 36.0),       // 205 L/h
        phase(PhaseKind::Rotate, Gear::Forward, true, 20.0),       // idling, tyres still
        phase(PhaseKind::Tip, Gear::Forward, true, 40.0),          // 211.7 L/h, tyres still
        phase(PhaseKind::Accelerate, Gear::Forward, false, 7.2),   // 361 L/h empty
        phase(PhaseKind::Cruise, Gear::Forward, false, 36.0),      // 150 L/h empty
    };
    apply_rates(phases, truck);
    CHECK(phases[0].fuel_l == doctest::Approx(1.5));
    CHECK(phases[1].fuel_l == doctest::Approx(0.0537));
    CHECK(phases[2].fuel_l == doctest::Approx(0.395));
    CHECK(phases[3].fuel_l == doctest::Approx(2.05));
    CHECK(phases[4].fuel_l == doctest::Approx(53.7 * 20.0 / 3600.0));
    CHECK(phases[5].fuel_l == doctest::Approx(211.7 * 40.0 / 3600.0));
    CHECK(phases[6].fuel_l == doctest::Approx(0.722));
    CHECK(phases[7].fuel_l == doctest::Approx(1.5));
    // Loaded wear 0.0231 mm/h until tipping ends, empty 0.0119 mm/h after, none when still.
    CHECK(phases[0].tyre_mm == doctest::Approx(0.000231));
    CHECK(phases[3].tyre_mm == doctest::Approx(0.000231));
    CHECK(phases[4].tyre_mm == 0.0);
    CHECK(phases[5].tyre_mm == 0.0);
    CHECK(phases[6].tyre_mm == doctest::Approx(0.0000238));
    CHECK(phases[7].tyre_mm == doctest::Approx(0.000119));

    CostRates rates;
    rates.per_truck_hour = 300.0;
    rates.per_litre_fuel = 1.6;
    rates.per_mm_tyre = 3600.0;
    const TripCost trip = total(phases, rates);
    CHECK(trip.time_s == doctest::Approx(182.4));
    const double fuel = 1.5 + 0.0537 + 0.395 + 2.05 + 53.7 * 20.0 / 3600.0 + 211.7 * 40.0 / 3600.0 + 0.722 + 1.5;
    CHECK(trip.fuel_l == doctest::Approx(fuel));
    const double tyre = 0.000231 + 0.0000231 + 0.0231 * 0.001 + 0.000231 + 0.0000238 + 0.000119;
    CHECK(trip.tyre_mm == doctest::Approx(tyre));
    CHECK(trip.cost == doctest::Approx(182.4 / 3600.0 * 300.0 + fuel * 1.6 + tyre * 3600.0));
}

TEST_CASE("the paper's annual arithmetic: 109 trips x 3 shifts x 365 days") {
    const OperationsParams ops;  // the paper's defaults
    CHECK(trips_per_year(ops) == 119355.0);
    // The paper reports "around 1666 hours of truck time, 480 000 L of fuel, and
    // 57 mm of tyre wear" a year over 119,355 trips: per trip on average 50.25 s,
    // 4.02 L and 0.00048 mm, as it would print them. Four routes with savings in
    // the paper's ranges (15-85 s, 2.0-5.8 L, 0.0003-0.0007 mm) and those means.
    const std::vector<RouteResult> routes = {route_saving(15.0, 2.0, 0.0003), route_saving(85.0, 5.8, 0.0007),
                                             route_saving(40.0, 3.5, 0.00045), route_saving(61.0, 4.78, 0.00047)};
    const AnnualSaving a = annual_saving(routes, ops, CostRates{});
    // Within the rounding of the figures it prints: 1666 to the hour (+-0.5 h is
    // +-0.015 s a trip), 480 000 to two figures (+-5 000 L), 57 to the mm.
    CHECK(std::fabs(a.time_h - 1666.0) <= 0.5 + 0.005 * 119355.0 / 3600.0);
    CHECK(std::fabs(a.fuel_l - 480000.0) <= 5000.0);
    CHECK(std::fabs(a.tyre_mm - 57.0) <= 0.5 + 0.000005 * 119355.0);
    // And exactly the mean saving per trip times the trips a year.
    CHECK(a.time_h == doctest::Approx(50.25 * 119355.0 / 3600.0));
    CHECK(a.fuel_l == doctest::Approx(4.02 * 119355.0));
    CHECK(a.tyre_mm == doctest::Approx(0.0004800 * 119355.0));
}

TEST_CASE("routes weigh in by their share of trips; failed routes do not count") {
    OperationsParams ops;
    ops.trips_per_shift = 10.0;
    ops.shifts_per_day = 2.0;
    ops.days_per_year = 100.0;  // 2000 trips
    std::vector<RouteResult> routes = {route_saving(60.0, 1.0, 0.001, 3.0), route_saving(20.0, 5.0, 0.002, 1.0)};
    RouteResult failed = route_saving(1e6, 1e6, 1e6);
    failed.error = "no path";
    routes.push_back(failed);
    CostRates rates;
    const AnnualSaving a = annual_saving(routes, ops, rates);
    CHECK(a.trips == doctest::Approx(2000.0));
    CHECK(a.time_h == doctest::Approx((0.75 * 60.0 + 0.25 * 20.0) * 2000.0 / 3600.0));
    CHECK(a.fuel_l == doctest::Approx((0.75 * 1.0 + 0.25 * 5.0) * 2000.0));
    CHECK(a.tyre_mm == doctest::Approx((0.75 * 0.001 + 0.25 * 0.002) * 2000.0));
    CHECK(a.cost == doctest::Approx(a.time_h * rates.per_truck_hour + a.fuel_l * rates.per_litre_fuel +
                                    a.tyre_mm * rates.per_mm_tyre));
    // No trips at all: zero, not NaN.
    const AnnualSaving none = annual_saving({}, ops, rates);
    CHECK(none.time_h == 0.0);
}
