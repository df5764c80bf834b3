#pragma once
// Crash recovery: while there are unsaved changes a copy of the project is
// written to the config folder every 30 s; a clean save or quit removes it, so
// a copy found at start-up means the last session ended without either.
#include "state/app_state.h"

namespace haulpath::ui {

constexpr double kRecoveryIntervalS = 30.0;

// Writes the copy when due; `now_s` is ImGui's clock.
void updateRecovery(AppState& state, double now_s);
// How long until the copy is next due (infinite while nothing is unsaved):
// an idle window sleeps until then, not on a timer.
double secondsUntilRecovery(const AppState& state, double now_s);
void clearRecovery(const AppState& state);

// True when a copy from an earlier session exists; call once at start-up.
bool recoveryAvailable(const AppState& state);
// Replaces the scene with the copy (as unsaved changes to its original file).
bool recoverProject(AppState& state);

// The start-up offer, shown while UiState::recovery_offered is pending.
void drawRecoveryOffer(AppState& state);

}  // namespace haulpath::ui
