#include "canvas/screen_cells.h"

#include <algorithm>
#include <cmath>

namespace haulpath::ui {

ScreenCells::ScreenCells(const ScreenBox& box, float cell_px)
    : box_(box), cell_px_(cell_px), columns_(cells(box.x1_px - box.x0_px)), rows_(cells(box.y1_px - box.y0_px)),
      taken_(columns_ * rows_, 0) {}

bool ScreenCells::take(ImVec2 at) {
    if (!box_.contains(at)) return false;
    const std::size_t cx = std::min(columns_ - 1, static_cast<std::size_t>((at.x - box_.x0_px) / cell_px_));
    const std::size_t cy = std::min(rows_ - 1, static_cast<std::size_t>((at.y - box_.y0_px) / cell_px_));
    char& cell = taken_[cy * columns_ + cx];
    if (cell) return false;
    cell = 1;
    return true;
}

std::size_t ScreenCells::cells(double extent_px) const {
    return static_cast<std::size_t>(std::clamp(std::ceil(extent_px / cell_px_), 1.0, 100000.0));
}

}  // namespace haulpath::ui
