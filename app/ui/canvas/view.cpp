#include "canvas/view.h"

#include <algorithm>
#include <cmath>

namespace haulpath::ui {

void View::setViewport(ImVec2 origin_px, ImVec2 size_px) {
    origin_px_ = origin_px;
    size_px_ = ImVec2(std::max(size_px.x, 1.0f), std::max(size_px.y, 1.0f));
}

ImVec2 View::worldToScreen(Vec2 world) const {
    const ScreenPoint p = worldToScreenExact(world);
    return ImVec2(static_cast<float>(p.x_px), static_cast<float>(p.y_px));
}

ScreenPoint View::worldToScreenExact(Vec2 world) const {
    const double cx_px = origin_px_.x + 0.5 * size_px_.x;
    const double cy_px = origin_px_.y + 0.5 * size_px_.y;
    return {cx_px + (world.x_m - centre_m_.x_m) * pixels_per_m_, cy_px - (world.y_m - centre_m_.y_m) * pixels_per_m_};
}

Vec2 View::screenToWorld(ImVec2 screen) const {
    const double cx_px = origin_px_.x + 0.5 * size_px_.x;
    const double cy_px = origin_px_.y + 0.5 * size_px_.y;
    return {centre_m_.x_m + (screen.x - cx_px) / pixels_per_m_,
            centre_m_.y_m - (screen.y - cy_px) / pixels_per_m_};
}

ImVec2 View::screenDirection(double heading_rad) const {
    return ImVec2(static_cast<float>(std::cos(heading_rad)), static_cast<float>(-std::sin(heading_rad)));
}

void View::setPixelsPerMetre(double pixels_per_m) {
    pixels_per_m_ = std::clamp(pixels_per_m, kMinPixelsPerMetre, kMaxPixelsPerMetre);
}

void View::panByPixels(ImVec2 delta_px) {
    centre_m_.x_m -= delta_px.x / pixels_per_m_;
    centre_m_.y_m += delta_px.y / pixels_per_m_;
}

void View::zoomAt(ImVec2 screen, double factor) {
    const Vec2 anchor_m = screenToWorld(screen);
    setPixelsPerMetre(pixels_per_m_ * factor);
    const Vec2 moved_m = screenToWorld(screen);
    centre_m_ = centre_m_ + (anchor_m - moved_m);
}

void View::fit(Vec2 min_m, Vec2 max_m, double margin_px) {
    const double width_m = std::max(max_m.x_m - min_m.x_m, 1.0);
    const double height_m = std::max(max_m.y_m - min_m.y_m, 1.0);
    const double usable_x_px = std::max(size_px_.x - 2.0 * margin_px, 10.0);
    const double usable_y_px = std::max(size_px_.y - 2.0 * margin_px, 10.0);
    setPixelsPerMetre(std::min(usable_x_px / width_m, usable_y_px / height_m));
    centre_m_ = {0.5 * (min_m.x_m + max_m.x_m), 0.5 * (min_m.y_m + max_m.y_m)};
}

}  // namespace haulpath::ui
