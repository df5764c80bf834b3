#pragma once
// The results as a table for a terminal: per route the two variants and the saving,
// then the annual saving; figures rounded as docs/command-line.md states.
#include <string>

#include "haulpath/decision/decision.h"
#include "haulpath/scene/solution.h"

namespace haulpath {

// With a capital decision, its block at the end.
std::string report_table(const Solution& solution, const Decision* decision = nullptr);

}  // namespace haulpath
