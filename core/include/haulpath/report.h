#pragma once
// Solutions as text: the results table, JSON and CSV.
#include <string>

#include "haulpath/scene.h"
#include "haulpath/solution.h"

namespace haulpath {

std::string report_table(const Solution& solution);
std::string report_json(const Solution& solution);
std::string report_csv(const Solution& solution);

}  // namespace haulpath
