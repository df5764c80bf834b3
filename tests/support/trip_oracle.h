#pragma once
// An independent costing of a trip from its section lengths: speed profiles
// worked from the equations of constant acceleration, Table 1's rates applied
// phase by phase, and the turntable's rotation from its angular limits. It
// shares nothing with the library's kinematics or cost model, so the tests
// that compare the two catch a slip in either.
#include <algorithm>
#include <cmath>

#include "haulpath/trip/truck.h"
#include "haulpath/trip/turntable.h"

namespace haulpath::test {

struct OracleCost {
    double time_s = 0.0;
    double fuel_l = 0.0;
    double tyre_mm = 0.0;

    OracleCost& operator+=(const OracleCost& o) {
        time_s += o.time_s;
        fuel_l += o.fuel_l;
        tyre_mm += o.tyre_mm;
        return *this;
    }
};

// Rates for one stretch of driving, in L/h and mm/h.
struct DriveRates {
    double accelerate_lph, cruise_lph, brake_lph, tyre_mmph;
};

// Drives `length_m` entering at full speed or from rest (`enter_full`) and
// leaving at full speed or stopped (`leave_full`), as fast as the limits let.
// A stretch too short for both ends: from rest to rest the peak speed is where
// the accelerating and braking distances meet; with one end at full speed that
// end's speed drops to what the length allows.
inline OracleCost drive_cost(double length_m, bool enter_full, bool leave_full, double v_mps, double a_mps2,
                        double d_mps2, const DriveRates& rates) {
    double accel_s = 0.0, cruise_s = 0.0, brake_s = 0.0;
    if (enter_full && leave_full) {
        cruise_s = length_m / v_mps;
    } else if (enter_full) {  // braking to rest at the end
        const double brake_m = v_mps * v_mps / (2.0 * d_mps2);
        if (length_m >= brake_m) {
            cruise_s = (length_m - brake_m) / v_mps;
            brake_s = v_mps / d_mps2;
        } else {
            brake_s = std::sqrt(2.0 * d_mps2 * length_m) / d_mps2;  // entering at the speed that still stops
        }
    } else if (leave_full) {  // from rest up to speed
        const double accel_m = v_mps * v_mps / (2.0 * a_mps2);
        if (length_m >= accel_m) {
            accel_s = v_mps / a_mps2;
            cruise_s = (length_m - accel_m) / v_mps;
        } else {
            accel_s = std::sqrt(2.0 * a_mps2 * length_m) / a_mps2;  // leaving still accelerating
        }
    } else {  // rest to rest
        const double ramps_m = v_mps * v_mps / (2.0 * a_mps2) + v_mps * v_mps / (2.0 * d_mps2);
        if (length_m >= ramps_m) {
            accel_s = v_mps / a_mps2;
            brake_s = v_mps / d_mps2;
            cruise_s = (length_m - ramps_m) / v_mps;
        } else {
            const double v_peak = std::sqrt(2.0 * length_m * a_mps2 * d_mps2 / (a_mps2 + d_mps2));
            accel_s = v_peak / a_mps2;
            brake_s = v_peak / d_mps2;
        }
    }
    OracleCost c;
    c.time_s = accel_s + cruise_s + brake_s;
    c.fuel_l = (accel_s * rates.accelerate_lph + cruise_s * rates.cruise_lph + brake_s * rates.brake_lph) / 3600.0;
    c.tyre_mm = c.time_s * rates.tyre_mmph / 3600.0;
    return c;
}

// Standing still for `time_s` at `lph`: no tyre wear.
inline OracleCost stand(double time_s, double lph) { return {time_s, time_s * lph / 3600.0, 0.0}; }

// Rest to rest through `angle_deg` with a top speed and an acceleration
// (equal deceleration): a trapezoid, or a triangle for small angles.
inline double turn_time_s(double angle_deg, double w_degps, double alpha_degps2) {
    const double ramps_deg = w_degps * w_degps / alpha_degps2;
    if (angle_deg >= ramps_deg) return 2.0 * w_degps / alpha_degps2 + (angle_deg - ramps_deg) / w_degps;
    return 2.0 * std::sqrt(angle_deg / alpha_degps2);
}

inline DriveRates forward_loaded(const TruckParams& t) {
    // Table 1 has no rate for accelerating forward loaded; the truck never does
    // here (it enters at speed), so the rate is never charged.
    return {t.fuel_accelerating_forward_empty_lph, t.fuel_forward_lph, t.fuel_decelerating_idling_lph,
            t.tyre_wear_loaded_mmph};
}
inline DriveRates forward_empty(const TruckParams& t) {
    return {t.fuel_accelerating_forward_empty_lph, t.fuel_forward_lph, t.fuel_decelerating_idling_lph,
            t.tyre_wear_empty_mmph};
}
inline DriveRates reverse_loaded(const TruckParams& t) {
    return {t.fuel_accelerating_reverse_loaded_lph, t.fuel_reverse_lph, t.fuel_decelerating_idling_lph,
            t.tyre_wear_loaded_mmph};
}

// A trip with a turntable: in at speed to rest, the rotation, tipping, out from rest.
inline OracleCost turntable_trip(const TruckParams& t, const TurntableParams& tt, double inbound_m,
                                 double rotation_deg, double outbound_m) {
    const double v = t.max_forward_speed_kmh / 3.6;
    OracleCost c = drive_cost(inbound_m, true, false, v, t.acceleration_mps2, t.deceleration_mps2, forward_loaded(t));
    c += stand(turn_time_s(rotation_deg, tt.max_angular_speed_degps, tt.angular_acceleration_degps2),
               t.fuel_decelerating_idling_lph);
    c += stand(t.tipping_duration_s, t.fuel_tipping_lph);
    c += drive_cost(outbound_m, false, true, v, t.acceleration_mps2, t.deceleration_mps2, forward_empty(t));
    return c;
}

// A trip reversing in: in at speed to rest at the reverse point, any gear
// change, the reverse from rest to rest, tipping, out from rest.
inline OracleCost reverse_trip(const TruckParams& t, double inbound_m, double reverse_m, double outbound_m) {
    const double v = t.max_forward_speed_kmh / 3.6, vr = t.max_reverse_speed_kmh / 3.6;
    OracleCost c = drive_cost(inbound_m, true, false, v, t.acceleration_mps2, t.deceleration_mps2, forward_loaded(t));
    c += stand(t.gear_change_s, t.fuel_decelerating_idling_lph);
    c += drive_cost(reverse_m, false, false, vr, t.acceleration_mps2, t.deceleration_mps2, reverse_loaded(t));
    c += stand(t.tipping_duration_s, t.fuel_tipping_lph);
    c += drive_cost(outbound_m, false, true, v, t.acceleration_mps2, t.deceleration_mps2, forward_empty(t));
    return c;
}

}  // namespace haulpath::test
