#include "haulpath/trip/truck.h"

namespace haulpath {

bool operator==(const TruckParams& a, const TruckParams& b) {
    return a.max_forward_speed_kmh == b.max_forward_speed_kmh && a.max_reverse_speed_kmh == b.max_reverse_speed_kmh &&
           a.acceleration_mps2 == b.acceleration_mps2 && a.deceleration_mps2 == b.deceleration_mps2 &&
           a.tipping_duration_s == b.tipping_duration_s && a.turning_radius_m == b.turning_radius_m &&
           a.fuel_forward_lph == b.fuel_forward_lph && a.fuel_reverse_lph == b.fuel_reverse_lph &&
           a.fuel_accelerating_forward_empty_lph == b.fuel_accelerating_forward_empty_lph &&
           a.fuel_accelerating_reverse_loaded_lph == b.fuel_accelerating_reverse_loaded_lph &&
           a.fuel_decelerating_idling_lph == b.fuel_decelerating_idling_lph &&
           a.fuel_tipping_lph == b.fuel_tipping_lph && a.tyre_wear_loaded_mmph == b.tyre_wear_loaded_mmph &&
           a.tyre_wear_empty_mmph == b.tyre_wear_empty_mmph && a.gear_change_s == b.gear_change_s &&
           a.body_width_m == b.body_width_m && a.body_length_m == b.body_length_m &&
           a.rear_overhang_m == b.rear_overhang_m && a.clearance_m == b.clearance_m;
}

}  // namespace haulpath
