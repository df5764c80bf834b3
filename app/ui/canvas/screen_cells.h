#pragma once
// Screen cells already drawn in, so that marks which would land on one
// another are drawn once: on a site of a thousand routes, hundreds of
// thousands of crossings, and a thousand route numbers, would otherwise bury
// the paths (and the frame).
#include <imgui.h>

#include <cstddef>
#include <vector>

#include "canvas/view.h"

namespace haulpath::ui {

// A grid of `cell_px` cells over `box`; a point outside it counts as taken
// (it is not drawn).
class ScreenCells {
public:
    ScreenCells(const ScreenBox& box, float cell_px);
    // True, and the cell taken, when the cell of `at` was free.
    bool take(ImVec2 at);

private:
    std::size_t cells(double extent_px) const;
    ScreenBox box_;
    float cell_px_;
    std::size_t columns_, rows_;
    std::vector<char> taken_;
};

}  // namespace haulpath::ui
