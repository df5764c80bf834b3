#pragma once
// The report's section on what the saving hangs on: the sensitivity cases as a
// table and as a bar chart of the saving per trip with its range over the
// routes (internal to core).
#include <string>
#include <vector>

#include "haulpath/scene/sensitivity.h"

namespace haulpath::html {

std::string sensitivity_section(const std::vector<SensitivityGroup>& groups, const std::string& currency);

}  // namespace haulpath::html
