#pragma once
// Bearings written so that they read back to exactly the heading a project
// holds (internal to core).

namespace haulpath {

// The plainest bearing in degrees (45, not 45.00000000000001) whose heading,
// through heading_from_bearing_rad, is exactly `heading_rad` wrapped into [0, 2*pi).
double bearing_for_file(double heading_rad);

}  // namespace haulpath
