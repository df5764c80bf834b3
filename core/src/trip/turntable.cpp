#include "haulpath/trip/turntable.h"

namespace haulpath {

bool operator==(const TurntableParams& a, const TurntableParams& b) {
    return a.max_angular_speed_degps == b.max_angular_speed_degps &&
           a.angular_acceleration_degps2 == b.angular_acceleration_degps2 && a.diameter_m == b.diameter_m;
}

}  // namespace haulpath
