#include "haulpath/trip/speed_trace.h"

namespace haulpath {

namespace {

constexpr double kKmhPerMps = 3.6;

double signed_kmh(const Phase& phase, double speed_mps) {
    return (phase.gear == Gear::Reverse ? -speed_mps : speed_mps) * kKmhPerMps;
}

}  // namespace

SpeedTrace speed_trace(const std::vector<Phase>& phases) {
    SpeedTrace trace;
    trace.points.reserve(2 * phases.size());
    for (const Phase& phase : phases) {
        const double start_s = trace.total_s;
        trace.total_s += phase.duration_s;
        trace.points.push_back({start_s, signed_kmh(phase, phase.start_speed_mps)});
        trace.points.push_back({trace.total_s, signed_kmh(phase, phase.end_speed_mps)});
        if (phase.duration_s > 0.0) trace.bands.push_back({start_s, trace.total_s, phase.kind, phase.gear});
    }
    return trace;
}

bool band_is_reversing(const PhaseBand& band) {
    return band.gear == Gear::Reverse && (band.kind == PhaseKind::Accelerate || band.kind == PhaseKind::Cruise);
}

}  // namespace haulpath
