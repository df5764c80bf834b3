#pragma once
// A busy crusher pad: the demo's berms, crusher, stockpile and boundary, with
// many pairs queued along its two haul roads (alternately west and east) and
// many dumps on an ellipse round the crusher, each facing away from it. Every
// route of it has a clear path; with 50 pairs and 20 dumps it is the
// thousand-route site the app and the solver are measured on.
#include <cmath>
#include <cstdio>
#include <string>

#include "haulpath/io/project_file.h"

namespace haulpath::test {

inline std::string busy_name(const char* prefix, int n) {
    char text[16];
    std::snprintf(text, sizeof text, "%s%02d", prefix, n);
    return text;
}

inline Scene busy_site(const std::string& demo_path, int pairs, int dumps) {
    Scene scene = load_project(demo_path).scene;
    scene.pairs.clear();
    scene.dumps.clear();
    scene.routes.clear();
    for (int i = 0; i < dumps; ++i) {
        const double angle_rad = 2.0 * kPi * (i + 0.5) / dumps;
        scene.dumps.push_back({busy_name("D", i + 1), {80.0 * std::cos(angle_rad), 60.0 * std::sin(angle_rad), angle_rad}});
    }
    // The roads' lines into the pad's west and east gaps, and how far apart
    // their pairs queue along them and stand across them.
    struct Road {
        Vec2 gap;
        double bearing_deg, spacing_m, half_apart_m;
    };
    const Road west{{-120.0, -92.3}, 49.1, 4.0, 4.5}, east{{145.0, -8.7}, 272.1, 3.0, 5.0};
    for (int k = 0; k < pairs; ++k) {
        const Road& road = k % 2 == 0 ? west : east;
        const double heading_rad = heading_from_bearing_rad(road.bearing_deg);
        const Vec2 along = direction(heading_rad), across = perp(along);
        const Vec2 base = road.gap - (road.spacing_m * (k / 2)) * along;
        const Vec2 entry = base + road.half_apart_m * across, exit = base - road.half_apart_m * across;
        scene.pairs.push_back({busy_name("P", k + 1), {entry.x_m, entry.y_m, heading_rad},
                               {exit.x_m, exit.y_m, wrap_two_pi(heading_rad + kPi)}});
    }
    return scene;
}

}  // namespace haulpath::test
