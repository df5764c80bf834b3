#pragma once
// The report's section on what the saving hangs on: the sensitivity cases as a
// table and as a bar chart of the saving per trip with its range over the
// routes; and what the decision hangs on, as a table (internal to core).
#include <string>
#include <vector>

#include "haulpath/decision/capital_sensitivity.h"
#include "haulpath/scene/sensitivity.h"

namespace haulpath::html {

std::string sensitivity_section(const std::vector<SensitivityGroup>& groups, const std::string& currency);

// The decision's: the site's payback and NPV as each capital assumption
// changes, as a table.
std::string capital_sensitivity_section(const std::vector<CapitalSensitivityGroup>& groups, const std::string& currency);

}  // namespace haulpath::html
