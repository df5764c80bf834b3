#pragma once
// The haul truck: its speeds, accelerations, turning circle, tipping time, and
// fuel and tyre rates by phase. Table 1 of the paper supplies every default.

namespace haulpath {

struct TruckParams {
    double max_forward_speed_kmh = 10.0;
    double max_reverse_speed_kmh = 2.5;
    double acceleration_mps2 = 0.5;
    double deceleration_mps2 = 1.8;
    double tipping_duration_s = 40.0;
    double turning_radius_m = 28.4;
    double fuel_forward_lph = 150.0;              // forward at maximum speed
    double fuel_reverse_lph = 205.0;              // reverse at maximum speed
    double fuel_accelerating_forward_empty_lph = 361.0;
    double fuel_accelerating_reverse_loaded_lph = 395.0;
    double fuel_decelerating_idling_lph = 53.7;
    double fuel_tipping_lph = 211.7;
    double tyre_wear_loaded_mmph = 0.0231;
    double tyre_wear_empty_mmph = 0.0119;
    // Ours, not Table 1's: the time the truck stands at the reverse point while
    // the driver changes gear. 0 keeps the paper's case, which has no such stop.
    double gear_change_s = 0.0;
    // The body, for clearance: a rectangle about the rear axle's centre, the
    // point whose path the paths are (a bicycle model's usual reference). A
    // 220 t class rigid haul truck, and the margin kept from every barrier.
    double body_width_m = 7.6;
    double body_length_m = 12.9;
    double rear_overhang_m = 3.0;  // from the rear axle back to the rear of the body
    double clearance_m = 1.0;
};

bool operator==(const TruckParams& a, const TruckParams& b);
inline bool operator!=(const TruckParams& a, const TruckParams& b) { return !(a == b); }

}  // namespace haulpath
