#include "haulpath/geom/geometry.h"

namespace haulpath {

double wrap_two_pi(double angle_rad) {
    // Most inputs are within a turn or two of the interval, so subtract turns
    // directly instead of calling fmod.
    if (angle_rad >= 0.0 && angle_rad < kTwoPi) return angle_rad;
    double wrapped = angle_rad - kTwoPi * std::floor(angle_rad / kTwoPi);
    if (wrapped >= kTwoPi) wrapped -= kTwoPi;
    if (wrapped < 0.0) wrapped = 0.0;
    return wrapped;
}

double wrap_pi(double angle_rad) {
    double wrapped = wrap_two_pi(angle_rad);
    if (wrapped > kPi) wrapped -= kTwoPi;
    return wrapped;
}

double heading_from_bearing_rad(double bearing_deg) {
    // Bearing: clockwise from north; heading: counter-clockwise from east.
    return wrap_two_pi(rad_from_deg(90.0 - bearing_deg));
}

double bearing_deg_from_heading(double heading_rad) {
    double bearing_deg = 90.0 - deg_from_rad(heading_rad);
    bearing_deg -= 360.0 * std::floor(bearing_deg / 360.0);
    if (bearing_deg >= 360.0) bearing_deg -= 360.0;
    return bearing_deg;
}

Pose pose_in_frame(const Pose& frame, const Pose& pose) {
    const double c = std::cos(frame.heading_rad), s = std::sin(frame.heading_rad);
    const double dx_m = pose.x_m - frame.x_m, dy_m = pose.y_m - frame.y_m;
    return {c * dx_m + s * dy_m, -s * dx_m + c * dy_m, wrap_pi(pose.heading_rad - frame.heading_rad)};
}

Pose pose_from_frame(const Pose& frame, const Pose& local) {
    const double c = std::cos(frame.heading_rad), s = std::sin(frame.heading_rad);
    return {frame.x_m + c * local.x_m - s * local.y_m, frame.y_m + s * local.x_m + c * local.y_m,
            wrap_two_pi(frame.heading_rad + local.heading_rad)};
}

}  // namespace haulpath
