#pragma once
// The sensitivity of the saving (scene/sensitivity.h) and of the decision
// (decision/capital_sensitivity.h) as text: a table for a terminal, JSON at
// full precision, and one CSV table.
#include <string>
#include <vector>

#include "haulpath/decision/capital_sensitivity.h"
#include "haulpath/scene/sensitivity.h"

namespace haulpath {

// With the capital's groups (decision/capital_sensitivity.h), the site's
// payback and NPV against each of them too: a block of the table, a "capital"
// member of the JSON, rows and columns of the CSV.
using CapitalGroups = std::vector<CapitalSensitivityGroup>;
std::string sensitivity_table(const std::vector<SensitivityGroup>& groups, const std::string& currency,
                              const CapitalGroups* capital = nullptr);
std::string sensitivity_json(const std::vector<SensitivityGroup>& groups, const std::string& currency,
                             const CapitalGroups* capital = nullptr);
std::string sensitivity_csv(const std::vector<SensitivityGroup>& groups, const std::string& currency,
                            const CapitalGroups* capital = nullptr);

}  // namespace haulpath
