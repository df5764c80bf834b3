#include "haulpath/trip/operations.h"

namespace haulpath {

bool operator==(const OperationsParams& a, const OperationsParams& b) {
    return a.trips_per_shift == b.trips_per_shift && a.shifts_per_day == b.shifts_per_day &&
           a.days_per_year == b.days_per_year;
}

double trips_per_year(const OperationsParams& operations) {
    return operations.trips_per_shift * operations.shifts_per_day * operations.days_per_year;
}

}  // namespace haulpath
