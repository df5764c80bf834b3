#include "haulpath/trip/trip_clock.h"

#include <algorithm>
#include <cmath>

namespace haulpath {

double time_at_distance_s(const std::vector<Phase>& phases, double along_m) {
    double time_s = 0.0, driven_m = 0.0;
    if (!(along_m > 0.0)) return 0.0;
    for (const Phase& phase : phases) {
        if (phase.distance_m > 0.0 && along_m <= driven_m + phase.distance_m) {
            // x = v0 t + a t^2 / 2 for the part x of the phase, solved in the
            // form that needs no division by a (a may be 0).
            const double x = along_m - driven_m;
            const double v0 = phase.start_speed_mps;
            const double a = phase.duration_s > 0.0 ? (phase.end_speed_mps - v0) / phase.duration_s : 0.0;
            const double root = std::sqrt(std::max(0.0, v0 * v0 + 2.0 * a * x));
            const double t = v0 + root > 0.0 ? 2.0 * x / (v0 + root) : 0.0;
            return time_s + std::min(t, phase.duration_s);
        }
        time_s += phase.duration_s;
        driven_m += phase.distance_m;
    }
    return time_s;
}

}  // namespace haulpath
