// Net present value, rate of return and payback against cash flows worked by
// hand: closed forms of the annuity, payback inside the first year, exactly
// at the end of the life, and never; a rate of return where the flow changes
// sign once, and where it cannot be one number.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "haulpath/decision/cash_flow.h"

using namespace haulpath;

namespace {

// The present value of 1 a year for n years at r: (1 - (1 + r)^-n) / r.
double annuity(double r, int n) { return (1.0 - std::pow(1.0 + r, -n)) / r; }

std::vector<double> level(double capital, double each_year, int years) {
    std::vector<double> flows(static_cast<std::size_t>(years) + 1, each_year);
    flows[0] = -capital;
    return flows;
}

}  // namespace

TEST_CASE("1,000 spent for 300 a year over 5 years at 10%: the textbook case") {
    const std::vector<double> flows = level(1000.0, 300.0, 5);
    // -1000 + 300 x 3.790787 = 137.236.
    CHECK(net_present_value(flows, 0.10) == doctest::Approx(-1000.0 + 300.0 * annuity(0.10, 5)).epsilon(1e-12));
    CHECK(net_present_value(flows, 0.10) == doctest::Approx(137.2360308).epsilon(1e-9));
    CHECK(net_present_value(flows, 0.0) == doctest::Approx(500.0));
    // 1000 / 300 = 3.333 years; discounted: 950.96 after 4 years, 186.28
    // more in the fifth, so 4 + 49.04 / 186.28 = 4.263.
    REQUIRE(payback_years(flows, 0.0));
    CHECK(*payback_years(flows, 0.0) == doctest::Approx(10.0 / 3.0));
    REQUIRE(payback_years(flows, 0.10));
    CHECK(*payback_years(flows, 0.10) == doctest::Approx(4.2632667).epsilon(1e-6));
    // 300 x annuity(r, 5) = 1000 at r = 15.238%.
    const RateOfReturn irr = internal_rate_of_return(flows);
    REQUIRE(irr.rate);
    CHECK(*irr.rate == doctest::Approx(0.1523823712).epsilon(1e-8));
    CHECK(std::fabs(net_present_value(flows, *irr.rate)) < 1e-6);
}

TEST_CASE("payback inside the first year, exactly at the end of the life, and never") {
    // 100 spent, 400 a year: paid back a quarter into the first year.
    REQUIRE(payback_years(level(100.0, 400.0, 10), 0.0));
    CHECK(*payback_years(level(100.0, 400.0, 10), 0.0) == doctest::Approx(0.25));
    // 1000 spent, 200 a year for 5 years: back to zero at the end of year 5,
    // an NPV of 0 undiscounted, and a rate of return of 0.
    const std::vector<double> exact = level(1000.0, 200.0, 5);
    REQUIRE(payback_years(exact, 0.0));
    CHECK(*payback_years(exact, 0.0) == doctest::Approx(5.0));
    CHECK(net_present_value(exact, 0.0) == doctest::Approx(0.0));
    CHECK_FALSE(payback_years(exact, 0.05));  // discounted, it falls short
    REQUIRE(internal_rate_of_return(exact).rate);
    CHECK(std::fabs(*internal_rate_of_return(exact).rate) < 1e-8);
    // Spent and never gained: no payback, no rate of return, and why.
    const std::vector<double> losing = level(1000.0, -50.0, 10);
    CHECK_FALSE(payback_years(losing, 0.0));
    CHECK(internal_rate_of_return(losing).why_none == "no year gains: the cash flow never turns positive");
    // Nothing spent: paid back at once, and no rate of return to give.
    CHECK(*payback_years(level(0.0, 10.0, 3), 0.0) == 0.0);
    CHECK(internal_rate_of_return(level(0.0, 10.0, 3)).why_none == "no investment to earn a return on: every year gains");
}

TEST_CASE("a life with a part year counts that part; a flow that changes sign twice has no one rate of return") {
    // 2.5 years at 200 a year: -500, 200, 200, 100.
    const std::vector<double> part = {-500.0, 200.0, 200.0, 100.0};
    CHECK(net_present_value(part, 0.05) ==
          doctest::Approx(-500.0 + 200.0 / 1.05 + 200.0 / (1.05 * 1.05) + 100.0 / std::pow(1.05, 3)));
    CHECK(net_present_value(part, 0.05) == doctest::Approx(-41.734154).epsilon(1e-7));
    CHECK(*payback_years(part, 0.0) == doctest::Approx(2.0 + 100.0 / 100.0));
    // -100, +230, -132: NPV zero at both 10% and 20%.
    const std::vector<double> twice = {-100.0, 230.0, -132.0};
    CHECK(std::fabs(net_present_value(twice, 0.10)) < 1e-9);
    CHECK(std::fabs(net_present_value(twice, 0.20)) < 1e-9);
    const RateOfReturn none = internal_rate_of_return(twice);
    CHECK_FALSE(none.rate);
    CHECK(none.why_none == "the cash flow changes sign 2 times, so its rate of return is not one number");
    // Cumulative flows: the running sum, discounted.
    const std::vector<double> cumulative = cumulative_flows({-100.0, 110.0, 121.0}, 0.10);
    REQUIRE(cumulative.size() == 3);
    CHECK(cumulative[1] == doctest::Approx(0.0));
    CHECK(cumulative[2] == doctest::Approx(100.0));
}
