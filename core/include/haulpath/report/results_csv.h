#pragma once
// The results as one CSV table (RFC 4180), full precision, no exponents: three
// rows a route (turntable, reverse, saving), the annual row, and with two
// routes or more a row for each variant's crossings.
#include <string>

#include "haulpath/scene/solution.h"

namespace haulpath {

std::string report_csv(const Solution& solution);

}  // namespace haulpath
