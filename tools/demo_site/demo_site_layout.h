#pragma once
// The demo site's geometry, in metres (x east, y north, crusher at the origin)
// and in image pixels. assets/demo/demo.json is calibrated to these numbers.
#include <vector>

namespace haulpath::demo_site {

struct Point {
    double x_m, y_m;
};
struct Pixel {
    double x_px, y_px;
};
struct Box {
    double cx_m, cy_m, half_w_m, half_h_m;
};
struct Road {
    std::vector<Point> centre;
    double half_width_m;
};

constexpr int kWidthPx = 1600;
constexpr int kHeightPx = 1200;
constexpr double kMetresPerPixel = 0.25;  // 400 m x 300 m
constexpr Pixel kOriginPx{800.0, 600.0};  // world origin: the crusher's centre

// The scale bar's ends, 50 m apart: the calibration points.
constexpr Pixel kScaleBarA{60.0, 1140.0};
constexpr Pixel kScaleBarB{260.0, 1140.0};

constexpr Box kCrusher{0.0, 0.0, 11.0, 8.0};
// Hoppers on the south (front) and north (rear) walls, under the dump points.
constexpr Box kHoppers[] = {{0.0, -7.0, 5.0, 1.5}, {0.0, 7.0, 5.0, 1.5}};
constexpr Box kPad{5.0, -5.0, 150.0, 105.0};
// The product conveyor runs in a tunnel under the pad and surfaces beyond the
// berm, so trucks may drive anywhere on the pad.
constexpr Point kConveyor[] = {{150.0, 78.0}, {176.0, 110.0}};
constexpr Point kStockpile{182.0, 118.0};
constexpr double kStockpileRadiusM = 20.0;

// Towards the mining area to the lower left, and the one to the right.
inline const Road kRoads[] = {
    {{{-230.0, -190.0}, {-175.0, -140.0}, {-100.0, -75.0}}, 13.0},
    {{{230.0, -12.0}, {175.0, -10.0}, {120.0, -8.0}}, 13.0},
};

}  // namespace haulpath::demo_site
