#pragma once
// How the site image's pixels map to the world: two pixels a known distance
// apart set the scale, one pixel marks the origin (x right and y down on the
// image; x east and y north in the world).
#include "haulpath/geom/geometry.h"

namespace haulpath {

struct Calibration {
    // Two pixels on the image and the distance between them on the ground.
    double ax_px = 0.0, ay_px = 0.0;
    double bx_px = 100.0, by_px = 0.0;
    double distance_m = 100.0;
    // The pixel that sits at the world origin.
    double origin_x_px = 0.0, origin_y_px = 0.0;

    double metres_per_pixel() const;
};

// North-up square pixels of `metres_per_pixel`, pixel (origin_x_px,
// origin_y_px) at the origin: as a world file or a geotransform places an
// image.
Calibration north_up_calibration(double metres_per_pixel, double origin_x_px, double origin_y_px);

bool operator==(const Calibration& a, const Calibration& b);
inline bool operator!=(const Calibration& a, const Calibration& b) { return !(a == b); }

// Image pixel (x right, y down) to world metres, and back.
Vec2 world_from_image_pixel(const Calibration& calibration, double x_px, double y_px);
Vec2 image_pixel_from_world(const Calibration& calibration, Vec2 world_m);

}  // namespace haulpath
