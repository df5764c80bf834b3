// Traces the demo site's obstacles from the geometry make_demo_site draws: the
// crusher building, the product stockpile, the two stretches of the pad's edge
// berm between the haul roads, and the drivable boundary (the pad and the roads
// that break through its berm). Prints them as the `barriers` and
// `site.boundary` of a project file, for assets/demo/demo.json.
//
//   cmake --build build --target demo-barriers
//
// Curves become chords with their vertices on the curve: a barrier's chords are
// pushed out to enclose its arcs, the boundary's lie inside the pad's, so both
// err on the side of the truck keeping clear.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "demo_site_layout.h"

#include <clipper.hpp>

namespace {

using namespace haulpath::demo_site;
using ClipperLib::IntPoint;
using ClipperLib::Path;
using ClipperLib::Paths;

constexpr double kUnitsPerMetre = 1000.0;
constexpr double kChordToleranceM = 0.1;  // how far a chord may stray from its curve
constexpr double kPadCornerM = 40.0;      // make_demo_site's rounding of the pad
constexpr double kBermWidthM = 4.0;       // ... and its berm's width

IntPoint to_int(double x_m, double y_m) {
    return {static_cast<ClipperLib::cInt>(std::lround(x_m * kUnitsPerMetre)),
            static_cast<ClipperLib::cInt>(std::lround(y_m * kUnitsPerMetre))};
}

Paths offset(const Paths& paths, double by_m, ClipperLib::EndType end) {
    ClipperLib::ClipperOffset o;
    o.ArcTolerance = kChordToleranceM * kUnitsPerMetre;
    o.AddPaths(paths, ClipperLib::jtRound, end);
    Paths out;
    o.Execute(out, by_m * kUnitsPerMetre);
    return out;
}

Paths boolean(const Paths& a, const Paths& b, ClipperLib::ClipType type) {
    ClipperLib::Clipper c;
    c.AddPaths(a, ClipperLib::ptSubject, true);
    c.AddPaths(b, ClipperLib::ptClip, true);
    Paths out;
    c.Execute(type, out, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    ClipperLib::CleanPolygons(out, 0.02 * kUnitsPerMetre);
    return out;
}

// The pad grown by `grow_m`: its inner rectangle offset with round joins.
Paths pad(double grow_m) {
    const double hw = kPad.half_w_m - kPadCornerM, hh = kPad.half_h_m - kPadCornerM;
    const Path inner{to_int(kPad.cx_m - hw, kPad.cy_m - hh), to_int(kPad.cx_m + hw, kPad.cy_m - hh),
                     to_int(kPad.cx_m + hw, kPad.cy_m + hh), to_int(kPad.cx_m - hw, kPad.cy_m + hh)};
    return offset({inner}, kPadCornerM + grow_m, ClipperLib::etClosedPolygon);
}

Paths roads() {
    Paths all;
    for (const Road& road : kRoads) {
        Path centre;
        for (const Point& p : road.centre) centre.push_back(to_int(p.x_m, p.y_m));
        for (const Path& p : offset({centre}, road.half_width_m, ClipperLib::etOpenButt)) all.push_back(p);
    }
    return all;
}

// A circle's polygon whose chords touch it, so the polygon encloses it.
Path circle_outside(Point c, double r_m) {
    const int n = static_cast<int>(std::ceil(M_PI / std::acos(1.0 - kChordToleranceM / r_m)));
    const double r_out = r_m / std::cos(M_PI / n);
    Path p;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * M_PI * i / n;
        p.push_back(to_int(c.x_m + r_out * std::cos(a), c.y_m + r_out * std::sin(a)));
    }
    return p;
}

void print_vertices(const Path& p) {
    std::printf("[");
    for (std::size_t i = 0; i < p.size(); ++i) {
        std::printf("%s{\"x_m\": %.2f, \"y_m\": %.2f}", i ? ", " : "", p[i].X / kUnitsPerMetre, p[i].Y / kUnitsPerMetre);
    }
    std::printf("]");
}

void print_barrier(const char* name, const char* kind, const Path& p, bool last) {
    std::printf("    {\"name\": \"%s\", \"kind\": \"%s\", \"vertices\": ", name, kind);
    print_vertices(p);
    std::printf("}%s\n", last ? "" : ",");
}

}  // namespace

int main() {
    const Path crusher{to_int(kCrusher.cx_m - kCrusher.half_w_m, kCrusher.cy_m - kCrusher.half_h_m),
                       to_int(kCrusher.cx_m + kCrusher.half_w_m, kCrusher.cy_m - kCrusher.half_h_m),
                       to_int(kCrusher.cx_m + kCrusher.half_w_m, kCrusher.cy_m + kCrusher.half_h_m),
                       to_int(kCrusher.cx_m - kCrusher.half_w_m, kCrusher.cy_m + kCrusher.half_h_m)};
    const Path stockpile = circle_outside(kStockpile, kStockpileRadiusM);
    const Paths road_area = roads();
    const Paths ring = boolean(pad(kBermWidthM), pad(0.0), ClipperLib::ctDifference);
    const Paths berm = boolean(ring, road_area, ClipperLib::ctDifference);
    const Paths boundary = boolean(pad(0.0), road_area, ClipperLib::ctUnion);
    if (boundary.size() != 1 || berm.size() != 2) {
        std::fprintf(stderr, "unexpected shapes: %zu boundary outlines, %zu berm pieces\n", boundary.size(), berm.size());
        return 1;
    }
    std::printf("{\n  \"barriers\": [\n");
    print_barrier("Crusher", "building", crusher, false);
    print_barrier("Stockpile", "stockpile", stockpile, false);
    // The roads cut the berm into the stretch along the north and west edges and
    // the one along the south edge; the northern one reaches further north.
    const auto north_m = [](const Path& p) {
        ClipperLib::cInt y = p[0].Y;
        for (const IntPoint& v : p) y = std::max(y, v.Y);
        return y;
    };
    const bool first_north = north_m(berm[0]) > north_m(berm[1]);
    print_barrier("North-west berm", "berm", berm[first_north ? 0 : 1], false);
    print_barrier("South berm", "berm", berm[first_north ? 1 : 0], true);
    std::printf("  ],\n  \"boundary\": ");
    print_vertices(boundary[0]);
    std::printf("\n}\n");
    return 0;
}
