#include "haulpath/site/body.h"

#include <cmath>

namespace haulpath {

BodyShape body_shape(const TruckParams& truck) {
    return {truck.body_length_m - truck.rear_overhang_m, truck.rear_overhang_m, 0.5 * truck.body_width_m};
}

std::array<Vec2, 4> body_corners(const BodyShape& body, const Pose& pose) {
    const Vec2 ahead = direction(pose.heading_rad), left = perp(ahead), at = pose.position();
    return {at - body.rear_m * ahead + body.half_width_m * left, at - body.rear_m * ahead - body.half_width_m * left,
            at + body.front_m * ahead - body.half_width_m * left, at + body.front_m * ahead + body.half_width_m * left};
}

double body_reach_m(const BodyShape& body) {
    // Centred, the body's corners are half its diagonal from the centre.
    return 0.5 * std::hypot(body.front_m + body.rear_m, 2.0 * body.half_width_m);
}

bool body_fits_turntable(const BodyShape& body, double diameter_m) { return body_reach_m(body) <= 0.5 * diameter_m; }

}  // namespace haulpath
