#pragma once
// When a trip has driven so far: the time into it at which its phases first
// cover a distance (speed linear in time within each, the accelerations
// constant; the still phases, turning and tipping, take time at no distance).
#include <vector>

#include "haulpath/trip/speed_profile.h"

namespace haulpath {

// The earliest time into the trip at which it has driven `along_m`: at a
// stop, the moment it arrives. Below 0, 0; past its end, its whole time.
double time_at_distance_s(const std::vector<Phase>& phases, double along_m);

}  // namespace haulpath
