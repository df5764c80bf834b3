#pragma once
// The Sensitivity tab: how the turntable's saving moves with the assumptions
// that decide it (core's sensitivity), as bars and a table, worked out again
// when the scene has changed and nothing is being dragged.
#include "state/app_state.h"

namespace haulpath::ui {

void drawSensitivityPanel(AppState& state);

}  // namespace haulpath::ui
