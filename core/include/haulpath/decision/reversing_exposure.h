#pragma once
// The reversing a turntable removes: each variant's reversing a year (the
// distance and time driven in reverse gear, the reversing movements) and the
// trips that pass a crossing flagged below the angle the site allows, over
// the routes the annual saving counts. The paper: "safety is also enhanced".
#include <optional>
#include <string>

#include "haulpath/scene/solution.h"

namespace haulpath {

struct VariantExposure {
    double trips_per_year = 0.0;
    double reversing_km_per_year = 0.0;
    double reversing_h_per_year = 0.0;
    // A movement is a run of driving in reverse gear, from a stop to a stop.
    double reversing_movements_per_year = 0.0;
    // None when the crossings were not looked for.
    std::optional<double> trips_past_flagged_crossing_per_year;
};

struct ReversingExposure {
    VariantExposure turntable, reverse;
};

ReversingExposure reversing_exposure(const Solution& solution);

// "A turntable removes 119,355 reversing movements and 1,650 km of reversing
// a year."
std::string reversing_line(const ReversingExposure& exposure);

}  // namespace haulpath
