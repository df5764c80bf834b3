#pragma once
// The client report's opening: the decision (payback, NPV, the annual net
// saving, the reversing removed), each figure with its basis, and the two
// variants' cumulative discounted costs as a chart crossing at payback
// (internal to core).
#include <string>

#include "haulpath/decision/decision.h"

namespace haulpath::html {

std::string decision_section(const Decision& decision);

}  // namespace haulpath::html
