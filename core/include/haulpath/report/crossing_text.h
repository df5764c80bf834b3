#pragma once
// Crossings between routes in words, as the reports and the app write them:
// the summary of one variant and a line for each crossing and each shared
// stretch.
#include <string>

#include "haulpath/scene/solution.h"

namespace haulpath {

// "2 crossings, 1 below 70 degrees; 1 shared stretch (1 side by side)".
std::string crossings_summary(const RouteCrossings& crossings);

// "West -> Front outbound x West -> Rear inbound, reversing: 35.8 degrees
// (below 70) at (-12.3, 45.6)".
std::string crossing_line(const Solution& solution, CrossingVariant variant, const RouteCrossing& crossing);

// "West -> Front inbound and East -> Rear outbound: side by side for 12.3 m,
// 4.10 m apart, driven opposite ways, from (1.0, 2.0) to (3.0, 4.0)".
std::string shared_line(const Solution& solution, CrossingVariant variant, const SharedStretch& stretch);

}  // namespace haulpath
