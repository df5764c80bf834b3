#pragma once
// The canvas transform: pan, zoom and the y flip between the world (y north)
// and the screen (y down). Nothing else converts between pixels and metres.
#include <imgui.h>

#include "haulpath/geom/geometry.h"

namespace haulpath::ui {

// A screen position in double precision. Drawing clips its geometry in these
// and makes float vertices only of what lies near the viewport, so a point
// a million metres off at the closest zoom keeps its precision (and stays
// finite) on the way.
struct ScreenPoint {
    double x_px = 0.0;
    double y_px = 0.0;
};

// A box on the screen, in double precision.
struct ScreenBox {
    double x0_px = 0.0, y0_px = 0.0, x1_px = 0.0, y1_px = 0.0;
    bool contains(ImVec2 p) const { return p.x >= x0_px && p.y >= y0_px && p.x <= x1_px && p.y <= y1_px; }
};

class View {
public:
    // Where the canvas sits on the screen this frame.
    void setViewport(ImVec2 origin_px, ImVec2 size_px);
    ImVec2 origin() const { return origin_px_; }
    ImVec2 size() const { return size_px_; }
    // The viewport grown by `margin_px` on every side: what drawing keeps,
    // so that what crosses the edge is not cut short there.
    ScreenBox visible(double margin_px = 0.0) const {
        return {origin_px_.x - margin_px, origin_px_.y - margin_px, origin_px_.x + size_px_.x + margin_px,
                origin_px_.y + size_px_.y + margin_px};
    }

    ImVec2 worldToScreen(Vec2 world) const;
    ScreenPoint worldToScreenExact(Vec2 world) const;
    Vec2 screenToWorld(ImVec2 screen) const;
    // A length on the ground as screen pixels, and back.
    double pixelsFromMetres(double length_m) const { return length_m * pixels_per_m_; }
    double metresFromPixels(double length_px) const { return length_px / pixels_per_m_; }
    // A world direction (heading) as a unit screen direction.
    ImVec2 screenDirection(double heading_rad) const;

    double pixelsPerMetre() const { return pixels_per_m_; }
    Vec2 centre() const { return centre_m_; }
    void setCentre(Vec2 centre_m) { centre_m_ = centre_m; }
    void setPixelsPerMetre(double pixels_per_m);

    void panByPixels(ImVec2 delta_px);
    // Zooms by `factor`, keeping the world point under `screen` in place.
    void zoomAt(ImVec2 screen, double factor);
    // Frames the world box [min, max] with `margin_px` to spare on every side.
    void fit(Vec2 min_m, Vec2 max_m, double margin_px);

private:
    ImVec2 origin_px_{0.0f, 0.0f};
    ImVec2 size_px_{1.0f, 1.0f};
    Vec2 centre_m_{0.0, 0.0};
    double pixels_per_m_ = 1.0;
};

// Zoom limits: from a whole district down to a wheel on screen.
constexpr double kMinPixelsPerMetre = 0.01;
constexpr double kMaxPixelsPerMetre = 200.0;

}  // namespace haulpath::ui
