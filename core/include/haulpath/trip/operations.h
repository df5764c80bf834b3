#pragma once
// How many trips the site runs in a year: the multiplier from a saving per trip
// to a saving per year.

namespace haulpath {

// The paper's case: 109 trips per eight-hour shift, three shifts, every day.
struct OperationsParams {
    double trips_per_shift = 109.0;
    double shifts_per_day = 3.0;
    double days_per_year = 365.0;
};

bool operator==(const OperationsParams& a, const OperationsParams& b);
inline bool operator!=(const OperationsParams& a, const OperationsParams& b) { return !(a == b); }

double trips_per_year(const OperationsParams& operations);

}  // namespace haulpath
