#pragma once
// The Decision tab: what the turntable costs and when it pays back, per dump
// and for the site, the reversing it removes, and the two variants'
// cumulative discounted costs as a chart crossing at payback; of the solution
// as it is, so it moves with a drag.
#include "state/app_state.h"

namespace haulpath::ui {

void drawDecisionPanel(AppState& state);

}  // namespace haulpath::ui
