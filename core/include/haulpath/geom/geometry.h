#pragma once
// Plane geometry shared by every part of the solver.
// World frame: metres, x east, y north. Headings are radians counter-clockwise
// from +x; files and the UI speak bearings in degrees clockwise from north.
#include <cmath>

#include "haulpath/geom/fast_math.h"

namespace haulpath {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kHalfPi = 0.5 * kPi;

// Below this a segment length counts as zero (dropped from forms and polylines).
constexpr double kLengthEpsM = 1e-9;

struct Vec2 {
    double x_m = 0.0;
    double y_m = 0.0;
};

inline bool operator==(Vec2 a, Vec2 b) { return a.x_m == b.x_m && a.y_m == b.y_m; }
inline bool operator!=(Vec2 a, Vec2 b) { return !(a == b); }
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x_m + b.x_m, a.y_m + b.y_m}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x_m - b.x_m, a.y_m - b.y_m}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x_m, s * a.y_m}; }
inline double dot(Vec2 a, Vec2 b) { return a.x_m * b.x_m + a.y_m * b.y_m; }
inline double cross(Vec2 a, Vec2 b) { return a.x_m * b.y_m - a.y_m * b.x_m; }
inline double norm(Vec2 a) { return std::sqrt(dot(a, a)); }
// Rotation by +90 degrees (the left normal of a direction).
inline Vec2 perp(Vec2 a) { return {-a.y_m, a.x_m}; }

struct Pose {
    double x_m = 0.0;
    double y_m = 0.0;
    double heading_rad = 0.0;

    Vec2 position() const { return {x_m, y_m}; }
};

inline bool operator==(const Pose& a, const Pose& b) {
    return a.x_m == b.x_m && a.y_m == b.y_m && a.heading_rad == b.heading_rad;
}
inline bool operator!=(const Pose& a, const Pose& b) { return !(a == b); }

// Angle wrapped into [0, 2*pi).
double wrap_two_pi(double angle_rad);
// Angle wrapped into (-pi, pi].
double wrap_pi(double angle_rad);

// The one place bearings become headings and back (DESIGN.md conventions).
double heading_from_bearing_rad(double bearing_deg);
// Bearing in [0, 360).
double bearing_deg_from_heading(double heading_rad);

inline double deg_from_rad(double a_rad) { return a_rad * (180.0 / kPi); }
inline double rad_from_deg(double a_deg) { return a_deg * (kPi / 180.0); }

// A turn within this of a full turn is a zero turn that rounding pushed below
// zero; without the snap a path straight ahead would gain a full loop.
constexpr double kFullTurnSnapRad = 1e-10;

// An arc's turn: wrapped into [0, 2*pi) for inputs within (-2*pi, 4*pi), with
// near-full turns snapped to zero.
inline double wrap_turn_rad(double angle_rad) {
    if (angle_rad < 0.0) angle_rad += kTwoPi;
    if (angle_rad >= kTwoPi) angle_rad -= kTwoPi;
    if (angle_rad >= kTwoPi - kFullTurnSnapRad) angle_rad = 0.0;
    return angle_rad;
}

// Counter-clockwise turn in [0, 2*pi) that takes direction `from` onto `to`
// (neither needs to be unit length), snapped as wrap_turn_rad.
inline double ccw_angle_rad(Vec2 from, Vec2 to) {
    return wrap_turn_rad(fast_atan2(cross(from, to), dot(from, to)));
}

// A pose as seen from `frame` (its position the origin, its heading +x), and
// back: how a point fixed to something that moves (a reverse point to its
// dump) is kept. Exact sines, not fast_sincos: a file stores the result.
Pose pose_in_frame(const Pose& frame, const Pose& pose);
Pose pose_from_frame(const Pose& frame, const Pose& local);

inline Vec2 direction(double heading_rad) {
    const SinCos sc = fast_sincos(heading_rad);
    return {sc.cos, sc.sin};
}

}  // namespace haulpath
