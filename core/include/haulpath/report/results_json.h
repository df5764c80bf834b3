#pragma once
// The results as JSON: every figure at full precision, each variant with its
// sections and timed phases, keys in the documented order.
#include <string>

#include "haulpath/decision/decision.h"
#include "haulpath/scene/solution.h"

namespace haulpath {

// With a capital decision, its "decision" object too.
std::string report_json(const Solution& solution, const Decision* decision = nullptr);

}  // namespace haulpath
