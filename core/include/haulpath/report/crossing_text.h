#pragma once
// Crossings between routes in words, as the reports and the app write them:
// the summary of one variant and a line for each crossing and each shared
// stretch.
#include <algorithm>
#include <cstddef>
#include <string>

#include "haulpath/scene/solution.h"

namespace haulpath {

// How many of a variant's crossings, and of its shared stretches, an output
// lists or marks one by one. A thousand routes through one pad cross
// hundreds of thousands of times: listed whole, the report ran to 600 MB and
// the DXF to 1 GB, which nothing opens. Past the cap an output lists the
// first, in the solution's order (by route), and says how many it leaves
// out; the counts, per route and in all, are always whole. The report and the
// DXF mark as many as the canvas does on a crowded site; the JSON, for
// programs, lists more.
constexpr std::size_t kCrossingsListed = 2000;
constexpr std::size_t kCrossingsListedInJson = 20000;

inline std::size_t listed_of(std::size_t count, std::size_t cap) { return std::min(count, cap); }

// "2000 of 687942 crossings and 3 shared stretches are listed, the first by
// route", or "" when every one is.
std::string unlisted_words(const RouteCrossings& crossings, std::size_t cap);

// "2 crossings, 1 below 70 degrees; 1 shared stretch (1 side by side)".
std::string crossings_summary(const RouteCrossings& crossings);

// "West -> Front outbound x West -> Rear inbound, reversing: 35.8 degrees
// (below 70) at (-12.3, 45.6)".
std::string crossing_line(const Solution& solution, CrossingVariant variant, const RouteCrossing& crossing);

// "West -> Front inbound and East -> Rear outbound: side by side for 12.3 m,
// 4.10 m apart, driven opposite ways, from (1.0, 2.0) to (3.0, 4.0)".
std::string shared_line(const Solution& solution, CrossingVariant variant, const SharedStretch& stretch);

}  // namespace haulpath
