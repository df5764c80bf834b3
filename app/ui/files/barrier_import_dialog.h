#pragma once
// File > Import barriers: the drawing read, the layers chosen in a dialog, and
// its outlines taken into the scene as one undo step.
#include <string>

#include "haulpath/io/dxf_outlines.h"
#include "haulpath/scene/barrier_import.h"
#include "state/app_state.h"

namespace haulpath::ui {

// Reads the drawing, its lines and arcs joined within `snap_m`, and asks
// which layers give the barriers and the boundary; on an unreadable drawing
// shows its error.
bool beginBarrierImport(AppState& state, const std::string& path, double snap_m = kDefaultSnapM);
// Reads the drawing at `path` and takes its outlines into the scene as one
// undo step; on an error shows it and changes nothing. Problems with single
// outlines go to the messages.
bool importBarriers(AppState& state, const std::string& path, const BarrierImportOptions& options);
bool applyBarrierImport(AppState& state, const std::string& path, const CadOutlines& outlines,
                        const BarrierImportOptions& options);

// The layer chooser while it is open; call once a frame.
void drawBarrierImportChoice(AppState& state);

}  // namespace haulpath::ui
