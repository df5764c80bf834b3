#include "haulpath/kinematics.h"

#include <cmath>

namespace haulpath {

const char* phase_name(PhaseKind kind) {
    switch (kind) {
        case PhaseKind::Accelerate: return "accelerate";
        case PhaseKind::Cruise: return "cruise";
        case PhaseKind::Decelerate: return "decelerate";
        case PhaseKind::Rotate: return "rotate";
        case PhaseKind::Tip: return "tip";
    }
    return "?";
}

namespace {

struct Builder {
    std::vector<Phase>& phases;
    Gear gear;
    bool loaded;

    void add(PhaseKind kind, double distance_m, double v0_mps, double v1_mps) {
        if (distance_m <= 0.0) return;
        Phase phase;
        phase.kind = kind;
        phase.gear = gear;
        phase.loaded = loaded;
        phase.distance_m = distance_m;
        phase.start_speed_mps = v0_mps;
        phase.end_speed_mps = v1_mps;
        // Constant acceleration: time is distance over mean speed.
        phase.duration_s = 2.0 * distance_m / (v0_mps + v1_mps);
        phases.push_back(phase);
    }
};

}  // namespace

std::vector<Phase> drive_phases(double length_m, Boundary start, Boundary end,
                                const LinearLimits& limits, Gear gear, bool loaded) {
    std::vector<Phase> phases;
    if (length_m <= kLengthEpsM) return phases;
    Builder b{phases, gear, loaded};
    const double v = limits.max_speed_mps;
    const double acc = limits.acceleration_mps2;
    const double dec = limits.deceleration_mps2;
    const double acc_m = start == Boundary::Rest ? v * v / (2.0 * acc) : 0.0;
    const double dec_m = end == Boundary::Rest ? v * v / (2.0 * dec) : 0.0;

    if (acc_m + dec_m <= length_m) {
        b.add(PhaseKind::Accelerate, acc_m, 0.0, v);
        b.add(PhaseKind::Cruise, length_m - acc_m - dec_m, v, v);
        b.add(PhaseKind::Decelerate, dec_m, v, 0.0);
    } else if (start == Boundary::Rest && end == Boundary::Rest) {
        // Triangular: the peak speed at which accelerating then braking fills the length.
        const double peak = std::sqrt(2.0 * length_m * acc * dec / (acc + dec));
        const double up_m = peak * peak / (2.0 * acc);
        b.add(PhaseKind::Accelerate, up_m, 0.0, peak);
        b.add(PhaseKind::Decelerate, length_m - up_m, peak, 0.0);
    } else if (start == Boundary::Rest) {
        // Leaves the section still accelerating.
        b.add(PhaseKind::Accelerate, length_m, 0.0, std::sqrt(2.0 * acc * length_m));
    } else {
        // Too short to brake from full speed: the truck arrives at the section
        // slower, at the speed from which it can just stop within it.
        b.add(PhaseKind::Decelerate, length_m, std::sqrt(2.0 * dec * length_m), 0.0);
    }
    return phases;
}

double rotation_time_s(double angle_rad, double max_angular_speed_radps,
                       double angular_acceleration_radps2) {
    const double w = max_angular_speed_radps;
    const double a = angular_acceleration_radps2;
    if (angle_rad <= 0.0) return 0.0;
    // Speeding up and slowing down together cover w^2/a.
    if (angle_rad >= w * w / a) return angle_rad / w + w / a;
    return 2.0 * std::sqrt(angle_rad / a);
}

}  // namespace haulpath
