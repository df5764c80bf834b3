#pragma once
// The selected dump's turntable in the Inspector: the project's figures
// (Parameters > Capital case), or its own where it differs (a larger disc, a
// quote of its own), each figure typed with its unit and range.
#include "state/app_state.h"

namespace haulpath::ui {

void drawDumpTurntable(AppState& state, int dump);

}  // namespace haulpath::ui
