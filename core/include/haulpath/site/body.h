#pragma once
// The truck's body as the clearance sees it: a rectangle in the frame of the
// rear axle's centre (x ahead, y to the left), whose path is the path.
#include <array>

#include "haulpath/geom/geometry.h"
#include "haulpath/trip/truck.h"

namespace haulpath {

struct BodyShape {
    double front_m = 0.0;       // ahead of the rear axle to the front of the body
    double rear_m = 0.0;        // behind it to the rear
    double half_width_m = 0.0;
};

BodyShape body_shape(const TruckParams& truck);

// The corners at `pose` (the rear axle's), counter-clockwise from the rear left:
// rear left, rear right, front right, front left.
std::array<Vec2, 4> body_corners(const BodyShape& body, const Pose& pose);

// How far the corners of the body, centred on a turntable, reach from its centre.
double body_reach_m(const BodyShape& body);

// Whether the body, centred on a turntable of this diameter, fits within it.
bool body_fits_turntable(const BodyShape& body, double diameter_m);

}  // namespace haulpath
