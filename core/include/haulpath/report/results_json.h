#pragma once
// The results as JSON: every figure at full precision, each variant with its
// sections and timed phases, keys in the documented order.
#include <string>

#include "haulpath/scene/solution.h"

namespace haulpath {

std::string report_json(const Solution& solution);

}  // namespace haulpath
