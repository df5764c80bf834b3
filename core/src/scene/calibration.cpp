#include "haulpath/scene/calibration.h"

#include <cmath>

namespace haulpath {

double Calibration::metres_per_pixel() const {
    // Not finite when the two points coincide; the project file rejects that.
    return distance_m / std::hypot(bx_px - ax_px, by_px - ay_px);
}

Calibration north_up_calibration(double metres_per_pixel, double origin_x_px, double origin_y_px) {
    // Two points 100 px apart along the top row: the scale to the last bit.
    Calibration calibration;
    calibration.ax_px = 0.0;
    calibration.ay_px = 0.0;
    calibration.bx_px = 100.0;
    calibration.by_px = 0.0;
    calibration.distance_m = 100.0 * metres_per_pixel;
    calibration.origin_x_px = origin_x_px;
    calibration.origin_y_px = origin_y_px;
    return calibration;
}

bool operator==(const Calibration& a, const Calibration& b) {
    return a.ax_px == b.ax_px && a.ay_px == b.ay_px && a.bx_px == b.bx_px && a.by_px == b.by_px &&
           a.distance_m == b.distance_m && a.origin_x_px == b.origin_x_px && a.origin_y_px == b.origin_y_px;
}

Vec2 world_from_image_pixel(const Calibration& calibration, double x_px, double y_px) {
    const double m_per_px = calibration.metres_per_pixel();
    return {(x_px - calibration.origin_x_px) * m_per_px, (calibration.origin_y_px - y_px) * m_per_px};
}

Vec2 image_pixel_from_world(const Calibration& calibration, Vec2 world_m) {
    const double m_per_px = calibration.metres_per_pixel();
    return {calibration.origin_x_px + world_m.x_m / m_per_px, calibration.origin_y_px - world_m.y_m / m_per_px};
}

}  // namespace haulpath
