#pragma once
// The solver's rules, for comparing them live: the Dubins word set, the
// turntable entry rule, and the reverse point rule with its straight into the
// dump and an optional limit on the reverse's length.
#include "state/app_state.h"

namespace haulpath::ui {

void drawSolverSettings(AppState& state);

}  // namespace haulpath::ui
