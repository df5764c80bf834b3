#pragma once
// The client's decision as the reports write it: a block for the terminal's
// table (per dump and for the site: the capital, the annual net saving, NPV,
// IRR and payback, each with its basis; the reversing a year of each variant
// and what the turntable removes), and the same figures, with the cash flow
// year by year, for JSON.
#include <string>

#include "haulpath/decision/decision.h"
#include "haulpath/report/json_writer.h"

namespace haulpath {

std::string decision_table(const Decision& decision);

// The "decision" object of the JSON report: every case's figures and years.
void decision_json(JsonWriter& w, const Decision& decision);

}  // namespace haulpath
