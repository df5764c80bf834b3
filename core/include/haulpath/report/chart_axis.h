#pragma once
// Axis steps and ticks for charts, maps and scale bars: round numbers (1, 2 or
// 5 times a power of ten), and never more ticks than a page has room for,
// whatever the magnitudes of the figures.
#include <vector>

namespace haulpath {

// The largest 1, 2 or 5 times a power of ten that is at most `limit` (> 0);
// `limit` itself when it is not a finite positive number.
double nice_step(double limit);

// Ticks at multiples of a nice step from 0 up to `span`: at least two, and at
// most `max_ticks` (taken as 4 when smaller: nice steps are up to 2.5 apart, so
// fewer cannot always be met). Empty when `span` is not a finite positive number.
std::vector<double> axis_ticks(double span, int max_ticks);

}  // namespace haulpath
