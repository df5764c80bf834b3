#pragma once
// Speed profiles: a section's length becomes timed phases (accelerate, cruise,
// decelerate), and a turntable rotation becomes an angular profile.
#include <vector>

#include "haulpath/geom/path.h"

namespace haulpath {

// GearChange: stopped at the reverse point while the driver changes gear.
enum class PhaseKind { Accelerate, Cruise, Decelerate, Rotate, GearChange, Tip };

const char* phase_name(PhaseKind kind);

struct Phase {
    PhaseKind kind = PhaseKind::Cruise;
    Gear gear = Gear::Forward;
    bool loaded = true;
    double duration_s = 0.0;
    double distance_m = 0.0;  // 0 while rotating or tipping
    double start_speed_mps = 0.0;
    double end_speed_mps = 0.0;
    double fuel_l = 0.0;    // filled in by the cost model
    double tyre_mm = 0.0;   // filled in by the cost model
};

// How a section begins and ends: at the section's full speed, or at rest.
enum class Boundary { FullSpeed, Rest };

struct LinearLimits {
    double max_speed_mps = 0.0;
    double acceleration_mps2 = 0.0;
    double deceleration_mps2 = 0.0;
};

// Trapezoidal profile over `length_m`. When the section is too short for the
// requested boundary speeds the profile becomes triangular (rest to rest) or
// one-sided (the boundary at full speed is lowered to what the length allows).
std::vector<Phase> drive_phases(double length_m, Boundary start, Boundary end,
                                const LinearLimits& limits, Gear gear, bool loaded);

// Rest-to-rest rotation through `angle_rad` (trapezoidal, or triangular when
// the turntable cannot reach its top angular speed).
double rotation_time_s(double angle_rad, double max_angular_speed_radps,
                       double angular_acceleration_radps2);

inline double mps_from_kmh(double speed_kmh) { return speed_kmh / 3.6; }

}  // namespace haulpath
