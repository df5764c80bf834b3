#include "haulpath/trip/speed_profile.h"

#include <array>
#include <cmath>

namespace haulpath {

const char* phase_name(PhaseKind kind) {
    switch (kind) {
        case PhaseKind::Accelerate: return "accelerate";
        case PhaseKind::Cruise: return "cruise";
        case PhaseKind::Decelerate: return "decelerate";
        case PhaseKind::Rotate: return "rotate";
        case PhaseKind::GearChange: return "gear change";
        case PhaseKind::Tip: return "tip";
    }
    return "?";
}

namespace {

// One constant-acceleration piece of a profile, before it becomes a Phase.
struct ProfilePiece {
    PhaseKind kind = PhaseKind::Cruise;
    double distance_m = 0.0;
    double start_speed_mps = 0.0;
    double end_speed_mps = 0.0;

    // Constant acceleration: time is distance over mean speed.
    double duration_s() const { return 2.0 * distance_m / (start_speed_mps + end_speed_mps); }
};

// Pieces of zero length are left out.
struct DriveProfile {
    std::array<ProfilePiece, 3> pieces{};
    int count = 0;
};

void add_piece(DriveProfile& profile, PhaseKind kind, double distance_m, double v0_mps, double v1_mps) {
    if (distance_m <= 0.0) return;
    profile.pieces[static_cast<std::size_t>(profile.count++)] = {kind, distance_m, v0_mps, v1_mps};
}

DriveProfile drive_profile(double length_m, Boundary start, Boundary end, const LinearLimits& limits) {
    DriveProfile profile;
    if (length_m <= kLengthEpsM) return profile;
    const double v = limits.max_speed_mps;
    const double acc = limits.acceleration_mps2;
    const double dec = limits.deceleration_mps2;
    const double acc_m = start == Boundary::Rest ? v * v / (2.0 * acc) : 0.0;
    const double dec_m = end == Boundary::Rest ? v * v / (2.0 * dec) : 0.0;

    if (acc_m + dec_m <= length_m) {
        add_piece(profile, PhaseKind::Accelerate, acc_m, 0.0, v);
        add_piece(profile, PhaseKind::Cruise, length_m - acc_m - dec_m, v, v);
        add_piece(profile, PhaseKind::Decelerate, dec_m, v, 0.0);
    } else if (start == Boundary::Rest && end == Boundary::Rest) {
        // Triangular: the peak speed at which accelerating then braking fills the length.
        const double peak = std::sqrt(2.0 * length_m * acc * dec / (acc + dec));
        const double up_m = peak * peak / (2.0 * acc);
        add_piece(profile, PhaseKind::Accelerate, up_m, 0.0, peak);
        add_piece(profile, PhaseKind::Decelerate, length_m - up_m, peak, 0.0);
    } else if (start == Boundary::Rest) {
        // Leaves the section still accelerating.
        add_piece(profile, PhaseKind::Accelerate, length_m, 0.0, std::sqrt(2.0 * acc * length_m));
    } else {
        // Too short to brake from full speed: the truck arrives at the section
        // slower, at the speed from which it can just stop within it.
        add_piece(profile, PhaseKind::Decelerate, length_m, std::sqrt(2.0 * dec * length_m), 0.0);
    }
    return profile;
}

}  // namespace

std::vector<Phase> drive_phases(double length_m, Boundary start, Boundary end,
                                const LinearLimits& limits, Gear gear, bool loaded) {
    const DriveProfile profile = drive_profile(length_m, start, end, limits);
    std::vector<Phase> phases;
    for (int i = 0; i < profile.count; ++i) {
        const ProfilePiece& piece = profile.pieces[static_cast<std::size_t>(i)];
        Phase phase;
        phase.kind = piece.kind;
        phase.gear = gear;
        phase.loaded = loaded;
        phase.distance_m = piece.distance_m;
        phase.start_speed_mps = piece.start_speed_mps;
        phase.end_speed_mps = piece.end_speed_mps;
        phase.duration_s = piece.duration_s();
        phases.push_back(phase);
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
