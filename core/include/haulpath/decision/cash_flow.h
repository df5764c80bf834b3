#pragma once
// A cash flow year by year (year 0 the investment, then each year's net
// saving) and the three figures a capital decision reads from it: net present
// value, internal rate of return and payback. End-of-year flows, the usual
// convention of engineering economics.
#include <optional>
#include <string>
#include <vector>

namespace haulpath {

// The sum of each year's flow discounted to year 0: flow_t / (1 + rate)^t.
double net_present_value(const std::vector<double>& flows, double rate);

// Each year's cumulative flow, discounted at `rate` (0: undiscounted).
std::vector<double> cumulative_flows(const std::vector<double>& flows, double rate);

// When the cumulative flow first reaches zero, in years, the year it does so
// in taken as evenly spread; none when it never does within the flows.
std::optional<double> payback_years(const std::vector<double>& flows, double rate);

struct RateOfReturn {
    std::optional<double> rate;  // per year: 0.15 for 15%
    std::string why_none;        // when there is none, why
};

// The rate at which the net present value is zero, when there is exactly one
// (a flow that changes sign once: Descartes' rule of signs), found by
// bisection to 1e-10 between -99.99% and 10,000%.
RateOfReturn internal_rate_of_return(const std::vector<double>& flows);

}  // namespace haulpath
