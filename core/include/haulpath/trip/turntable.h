#pragma once
// The truck turntable at a dump: how fast it turns the truck, and its size
// (Table 1 of the paper).

namespace haulpath {

struct TurntableParams {
    double max_angular_speed_degps = 6.0;
    double angular_acceleration_degps2 = 1.2;
    double diameter_m = 15.0;
};

bool operator==(const TurntableParams& a, const TurntableParams& b);
inline bool operator!=(const TurntableParams& a, const TurntableParams& b) { return !(a == b); }

}  // namespace haulpath
