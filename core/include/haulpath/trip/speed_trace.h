#pragma once
// A trip's speed against time, from its timed phases: the corners of the curve
// (speed is linear in time within a phase, the accelerations being constant)
// and the phases as bands along the time axis. Every chart of a trip draws
// this: the app's plot and the client report's.
#include <vector>

#include "haulpath/trip/speed_profile.h"

namespace haulpath {

struct SpeedPoint {
    double time_s = 0.0;
    double speed_kmh = 0.0;  // negative while reversing
};

struct PhaseBand {
    double start_s = 0.0;
    double end_s = 0.0;
    PhaseKind kind = PhaseKind::Cruise;
    Gear gear = Gear::Forward;
};

struct SpeedTrace {
    std::vector<SpeedPoint> points;  // two a phase: its start and its end
    std::vector<PhaseBand> bands;    // one a phase that lasts
    double total_s = 0.0;
};

SpeedTrace speed_trace(const std::vector<Phase>& phases);

// What a band shows: driving in reverse gear (accelerating or cruising) is
// "reverse" whatever its phase; braking and the still phases keep their kind.
bool band_is_reversing(const PhaseBand& band);

}  // namespace haulpath
