#include "haulpath/report/chart_axis.h"

#include <algorithm>
#include <cmath>

namespace haulpath {

double nice_step(double limit) {
    if (!std::isfinite(limit) || !(limit > 0.0)) return limit;
    const double decade = std::pow(10.0, std::floor(std::log10(limit)));
    for (double factor : {5.0, 2.0, 1.0}) {
        if (factor * decade <= limit) return factor * decade;
    }
    return decade;
}

std::vector<double> axis_ticks(double span, int max_ticks) {
    std::vector<double> ticks;
    if (!std::isfinite(span) || !(span > 0.0)) return ticks;
    max_ticks = std::max(max_ticks, 4);
    // The smallest nice step that keeps the count within bounds: from the
    // largest nice step at most span / (max_ticks - 1), up through 1-2-5.
    double step = nice_step(span / (max_ticks - 1));
    while (std::floor(span / step) + 1.0 > max_ticks) {
        const double mantissa = step / std::pow(10.0, std::floor(std::log10(step)));
        step *= mantissa < 1.5 ? 2.0 : mantissa < 3.5 ? 2.5 : 2.0;
    }
    const int count = static_cast<int>(std::floor(span / step + 1e-9)) + 1;
    ticks.reserve(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) ticks.push_back(i * step);
    return ticks;
}

}  // namespace haulpath
