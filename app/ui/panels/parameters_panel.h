#pragma once
// The solver's rules first (solver_panel.h), then every Table 1 parameter, the
// operations and the money rates, each with its unit, range-checked as typed
// (an out-of-range value is shown, not applied), with "reset to defaults" per
// group.
#include "state/app_state.h"

namespace haulpath::ui {

void drawParametersPanel(AppState& state);

}  // namespace haulpath::ui
