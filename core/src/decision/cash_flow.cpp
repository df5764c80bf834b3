#include "haulpath/decision/cash_flow.h"

#include <cmath>

namespace haulpath {

double net_present_value(const std::vector<double>& flows, double rate) {
    double value = 0.0, factor = 1.0;
    for (double flow : flows) {
        value += flow * factor;
        factor /= 1.0 + rate;
    }
    return value;
}

std::vector<double> cumulative_flows(const std::vector<double>& flows, double rate) {
    std::vector<double> cumulative;
    cumulative.reserve(flows.size());
    double sum = 0.0, factor = 1.0;
    for (double flow : flows) {
        sum += flow * factor;
        cumulative.push_back(sum);
        factor /= 1.0 + rate;
    }
    return cumulative;
}

std::optional<double> payback_years(const std::vector<double>& flows, double rate) {
    const std::vector<double> cumulative = cumulative_flows(flows, rate);
    for (std::size_t t = 0; t < cumulative.size(); ++t) {
        if (cumulative[t] < 0.0) continue;
        if (t == 0) return 0.0;
        // Within year t, the year's flow taken as evenly spread.
        const double before = cumulative[t - 1], gained = cumulative[t] - before;
        return static_cast<double>(t - 1) + (gained > 0.0 ? -before / gained : 1.0);
    }
    return std::nullopt;
}

RateOfReturn internal_rate_of_return(const std::vector<double>& flows) {
    int changes = 0;
    double last_sign = 0.0;
    for (double flow : flows) {
        if (flow == 0.0) continue;
        const double sign = flow > 0.0 ? 1.0 : -1.0;
        if (last_sign != 0.0 && sign != last_sign) ++changes;
        last_sign = sign;
    }
    if (changes == 0)
        return {std::nullopt, last_sign > 0.0 ? "no investment to earn a return on: every year gains"
                                               : "no year gains: the cash flow never turns positive"};
    if (changes > 1)
        return {std::nullopt, "the cash flow changes sign " + std::to_string(changes) +
                                  " times, so its rate of return is not one number"};
    // One change of sign: one root in (-1, inf). The value at the ends tells
    // which way the flow runs (an investment first, or a gain first).
    double lo = -0.9999, hi = 100.0;
    const double at_lo = net_present_value(flows, lo), at_hi = net_present_value(flows, hi);
    if ((at_lo > 0.0) == (at_hi > 0.0))
        return {std::nullopt, at_hi > 0.0 ? "above 10000% a year" : "below -99.99% a year"};
    for (int step = 0; step < 200 && hi - lo > 1e-10; ++step) {
        const double mid = 0.5 * (lo + hi);
        if ((net_present_value(flows, mid) > 0.0) == (at_lo > 0.0)) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    return {0.5 * (lo + hi), ""};
}

}  // namespace haulpath
