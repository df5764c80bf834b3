#pragma once
// The sensitivity of the saving (scene/sensitivity.h) as text: a table for a
// terminal, JSON at full precision, and one CSV table.
#include <string>
#include <vector>

#include "haulpath/scene/sensitivity.h"

namespace haulpath {

std::string sensitivity_table(const std::vector<SensitivityGroup>& groups, const std::string& currency);
std::string sensitivity_json(const std::vector<SensitivityGroup>& groups, const std::string& currency);
std::string sensitivity_csv(const std::vector<SensitivityGroup>& groups, const std::string& currency);

}  // namespace haulpath
