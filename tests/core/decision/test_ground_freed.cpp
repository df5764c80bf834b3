// The ground a turntable frees. Against areas worked by hand (a road through
// the dump and a leg reversing off it, as rectangles, cut to the radius), and
// on the demo against an independent raster count of the same envelopes:
// cells of 5 mm, each counted when its centre lies within the radius and in
// an envelope (or on the disc), to within the raster's own error (every cell
// a boundary can cross) and the polygons' stated tolerances. The cost of the
// ground enters the capital once, at year 0; ground two dumps share counts
// once for the site.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "haulpath/decision/decision.h"
#include "haulpath/decision/ground_freed.h"
#include "haulpath/io/project_file.h"
#include "haulpath/scene/solve.h"
#include "haulpath/site/body.h"
#include "test_files.h"

using namespace haulpath;

namespace {

constexpr double kPiTest = 3.14159265358979323846;

Envelope rectangle(double x0, double y0, double x1, double y1) {
    Envelope e;
    e.outlines = {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
    return e;
}

// The area of the disc of radius r about the origin within |y| <= h.
double disc_in_strip(double r, double h) {
    if (h >= r) return kPiTest * r * r;
    return 2.0 * (h * std::sqrt(r * r - h * h) + r * r * std::asin(h / r));
}

// The area of the disc of radius r about the origin with |x| <= w and y >= y0
// (0 <= y0 < r, w small enough that the band meets the circle above y0).
double disc_cap_band(double r, double w, double y0) {
    const auto F = [r](double x) { return 0.5 * (x * std::sqrt(r * r - x * x) + r * r * std::asin(x / r)); };
    return F(w) - F(-w) - 2.0 * w * y0;
}

struct RasterArea {
    double area_m2 = 0.0;
    double bound_m2 = 0.0;  // every cell a boundary can pass through
};

// Cells of `cell_m` about `centre`, counted where the centre lies within
// `radius_m` and inside some part (even-odd, per part) or on `disc`. Rows are
// filled from the crossings of each part's edges with the row's centre line.
RasterArea raster_area(const std::vector<const Envelope*>& parts, std::optional<Disc> disc, Vec2 centre,
                       double radius_m, double cell_m) {
    const int n = static_cast<int>(std::ceil(2.0 * radius_m / cell_m));
    const double x0 = centre.x_m - radius_m, y0 = centre.y_m - radius_m;
    struct Crossing {
        int part;
        double x;
    };
    std::vector<std::vector<Crossing>> rows(static_cast<std::size_t>(n));
    RasterArea out;
    // A boundary edge passes through at most |dx|/cell + |dy|/cell + 2 cells.
    const auto bound_edge = [&](Vec2 a, Vec2 b) {
        out.bound_m2 += (std::fabs(b.x_m - a.x_m) / cell_m + std::fabs(b.y_m - a.y_m) / cell_m + 2.0) * cell_m * cell_m;
    };
    for (std::size_t p = 0; p < parts.size(); ++p) {
        for (const Polygon& outline : parts[p]->outlines) {
            for (std::size_t i = 0; i < outline.size(); ++i) {
                const Vec2 a = outline[i], b = outline[(i + 1) % outline.size()];
                if (std::max(a.y_m, b.y_m) < y0 || std::min(a.y_m, b.y_m) > y0 + 2.0 * radius_m) continue;
                // Every crossing of a row counts for its parity; only those
                // within the square can bound the region's edge.
                if (std::max(a.x_m, b.x_m) >= x0 && std::min(a.x_m, b.x_m) <= x0 + 2.0 * radius_m) bound_edge(a, b);
                const int j0 = std::max(0, static_cast<int>(std::ceil((std::min(a.y_m, b.y_m) - y0) / cell_m - 0.5)));
                const int j1 = std::min(n - 1, static_cast<int>(std::floor((std::max(a.y_m, b.y_m) - y0) / cell_m - 0.5)));
                for (int j = j0; j <= j1; ++j) {
                    const double y = y0 + (j + 0.5) * cell_m;
                    if ((a.y_m > y) == (b.y_m > y)) continue;
                    rows[static_cast<std::size_t>(j)].push_back(
                        {static_cast<int>(p), a.x_m + (y - a.y_m) * (b.x_m - a.x_m) / (b.y_m - a.y_m)});
                }
            }
        }
    }
    // The circles' own boundaries: 8 r / cell cells at most, with a margin.
    out.bound_m2 += (8.0 * radius_m / cell_m + 4.0) * cell_m * cell_m;
    if (disc) out.bound_m2 += (8.0 * disc->radius_m / cell_m + 4.0) * cell_m * cell_m;

    long long cells = 0;
    std::vector<std::pair<double, double>> spans;
    for (int j = 0; j < n; ++j) {
        const double y = y0 + (j + 0.5) * cell_m, dy = y - centre.y_m;
        if (std::fabs(dy) > radius_m) continue;
        const double half = std::sqrt(radius_m * radius_m - dy * dy);
        const double lo_x = centre.x_m - half, hi_x = centre.x_m + half;
        std::vector<Crossing>& row = rows[static_cast<std::size_t>(j)];
        std::sort(row.begin(), row.end(),
                  [](const Crossing& a, const Crossing& b) { return a.part < b.part || (a.part == b.part && a.x < b.x); });
        spans.clear();
        for (std::size_t k = 0; k + 1 < row.size(); k += 2) {
            REQUIRE(row[k].part == row[k + 1].part);
            spans.push_back({row[k].x, row[k + 1].x});
        }
        if (disc) {
            const double ddy = y - disc->centre.y_m;
            if (std::fabs(ddy) <= disc->radius_m) {
                const double h = std::sqrt(disc->radius_m * disc->radius_m - ddy * ddy);
                spans.push_back({disc->centre.x_m - h, disc->centre.x_m + h});
            }
        }
        std::sort(spans.begin(), spans.end());
        // Merge, cut to the chord and count the cell centres x0 + (i + 1/2) cell.
        double run_lo = 0.0, run_hi = -INFINITY;
        const auto count = [&](double lo, double hi) {
            lo = std::max(lo, lo_x);
            hi = std::min(hi, hi_x);
            if (hi < lo) return;
            const long long first = static_cast<long long>(std::ceil((lo - x0) / cell_m - 0.5));
            const long long last = static_cast<long long>(std::floor((hi - x0) / cell_m - 0.5));
            if (last >= first) cells += last - first + 1;
        };
        for (const auto& [lo, hi] : spans) {
            if (lo > run_hi) {
                if (run_hi > -INFINITY) count(run_lo, run_hi);
                run_lo = lo;
                run_hi = hi;
            } else {
                run_hi = std::max(run_hi, hi);
            }
        }
        if (run_hi > -INFINITY) count(run_lo, run_hi);
    }
    out.area_m2 = static_cast<double>(cells) * cell_m * cell_m;
    return out;
}

// What region_union's polygons may add or leave: the circles kept to
// kDiscToleranceM (the turntable's drawn round it, so a little over), and
// the grid's rounding along every edge.
double polygon_allowance_m2(const std::vector<const Envelope*>& parts, double radius_m, double disc_m) {
    double perimeter_m = 2.0 * kPiTest * (radius_m + disc_m);
    for (const Envelope* part : parts)
        for (const Polygon& outline : part->outlines)
            for (std::size_t i = 0; i < outline.size(); ++i) perimeter_m += norm(outline[(i + 1) % outline.size()] - outline[i]);
    return 2.0 * kPiTest * (radius_m + disc_m) * 1.1 * kDiscToleranceM + perimeter_m * 1e-4;
}

// A road through the dump along x, 8 m wide, and (reversing) a leg 8 m wide
// off it along y: hand-worked areas within 20 m of the dump.
struct Crossroads {
    Scene scene;
    Solution solution;
    std::vector<RouteEnvelopes> envelopes;
    Crossroads() {
        scene.dumps = {{"Front", {0.0, 0.0, 0.0}}};
        scene.capital.ground_radius_m = 20.0;
        RouteResult route;
        route.pair = "West";
        route.dump = "Front";
        solution.routes = {route};
        RouteEnvelopes e;
        e.turntable = rectangle(-60.0, -4.0, 60.0, 4.0);
        e.reverse = rectangle(-60.0, -4.0, 60.0, 4.0);
        // The reversing leg as a second outline over the road.
        e.reverse.outlines.push_back({{-4.0, -2.0}, {4.0, -2.0}, {4.0, 45.0}, {-4.0, 45.0}});
        envelopes = {e};
    }
};

}  // namespace

TEST_CASE("the ground within the radius, worked by hand: a road, the turntable's disc and a reversing leg") {
    Crossroads c;
    // Table 1's body, centred on the disc, reaches 7.49 m: the 15 m disc is wider.
    const double r = 7.5, R = 20.0;
    REQUIRE(body_reach_m(body_shape(c.scene.truck)) < r);
    const GroundFreed g = ground_freed(c.scene, c.solution, c.envelopes);
    REQUIRE(g.dumps.size() == 1);
    const DumpGround& d = g.dumps[0];
    REQUIRE(d.measured());
    CHECK(d.routes == 1);
    const double road = disc_in_strip(R, 4.0);
    const double turntable = road + kPiTest * r * r - disc_in_strip(r, 4.0);
    const double reverse = road + disc_cap_band(R, 4.0, 4.0);
    // The circles are polygons kept within a millimetre.
    const double allowed_m2 = 2.0 * kPiTest * (R + r) * 1.1 * kDiscToleranceM + 0.01;
    CHECK(std::fabs(d.turntable.area_m2 - turntable) < allowed_m2);
    CHECK(std::fabs(d.reverse.area_m2 - reverse) < allowed_m2);
    CHECK(std::fabs(d.freed_m2 - (reverse - turntable)) < 2.0 * allowed_m2);
    // Nothing is counted past the radius.
    for (const Polygon& outline : d.reverse.outlines)
        for (Vec2 p : outline) CHECK(norm(p) <= R + 1e-3);
    // One dump: the site's figures are its.
    CHECK(g.site_turntable.area_m2 == doctest::Approx(d.turntable.area_m2));
    CHECK(g.site_freed_m2 == doctest::Approx(d.freed_m2));
    CHECK(ground_line(g).find("A turntable frees ") == 0);
    CHECK(ground_line(g).find("within 20 m of the dump:") != std::string::npos);

    // A wider radius takes in more of the road and leg; the disc is whole in either.
    c.scene.capital.ground_radius_m = 40.0;
    const DumpGround wide = ground_freed(c.scene, c.solution, c.envelopes).dumps[0];
    CHECK(std::fabs(wide.reverse.area_m2 - (disc_in_strip(40.0, 4.0) + disc_cap_band(40.0, 4.0, 4.0))) < 2.0 * allowed_m2);
}

TEST_CASE("a turntable wider than the ground reversing needs: said as more ground, not freed") {
    Crossroads c;
    c.scene.turntable.diameter_m = 30.0;
    c.envelopes[0].reverse = c.envelopes[0].turntable;  // reversing on the road alone
    const GroundFreed g = ground_freed(c.scene, c.solution, c.envelopes);
    const DumpGround& d = g.dumps[0];
    CHECK(d.freed_m2 < -100.0);
    CHECK(dump_ground_text(d).find("more with it") != std::string::npos);
    CHECK(ground_line(g).find("A turntable needs ") == 0);
}

TEST_CASE("ground two dumps share counts once for the site; a dump with no route is said, not measured") {
    Crossroads c;
    // A second dump at the same place served by the same envelopes.
    c.scene.dumps.push_back({"Rear", {0.0, 0.0, kPiTest}});
    RouteResult second = c.solution.routes[0];
    second.dump = "Rear";
    c.solution.routes.push_back(second);
    c.envelopes.push_back(c.envelopes[0]);
    c.scene.dumps.push_back({"Spare", {200.0, 0.0, 0.0}});
    const GroundFreed g = ground_freed(c.scene, c.solution, c.envelopes);
    REQUIRE(g.dumps.size() == 3);
    CHECK(g.dumps_measured == 2);
    CHECK(g.dumps[0].reverse.area_m2 == doctest::Approx(g.dumps[1].reverse.area_m2));
    CHECK(g.site_reverse.area_m2 == doctest::Approx(g.dumps[0].reverse.area_m2).epsilon(1e-6));
    CHECK(g.site_turntable.area_m2 == doctest::Approx(g.dumps[0].turntable.area_m2).epsilon(1e-6));
    CHECK_FALSE(g.dumps[2].measured());
    CHECK(g.dumps[2].why_not == "no route to Spare has both variants solved");
    CHECK(dump_ground_text(g.dumps[2]) == "Spare: not measured, no route to Spare has both variants solved");

    // A route with a variant unsolved is not counted either.
    c.solution.routes[0].reverse.error = "no clear path";
    const GroundFreed g2 = ground_freed(c.scene, c.solution, c.envelopes);
    CHECK_FALSE(g2.dumps[0].measured());
    CHECK(g2.dumps[1].measured());
}

TEST_CASE("the demo's ground against a raster count of its envelopes, cells of 5 mm") {
    const Scene scene = load_project(test::kDemo).scene;
    const Solution solution = solve(scene);
    const std::vector<RouteEnvelopes> envelopes = route_envelopes(scene, solution);
    const GroundFreed g = ground_freed(scene, solution, envelopes);
    REQUIRE(g.dumps.size() == scene.dumps.size());
    const double R = scene.capital.ground_radius_m;
    const double disc_m = std::max(0.5 * scene.turntable.diameter_m, body_reach_m(body_shape(scene.truck)));
    for (const DumpGround& d : g.dumps) {
        CAPTURE(d.dump);
        REQUIRE(d.measured());
        std::vector<const Envelope*> turntable, reverse;
        for (std::size_t i = 0; i < solution.routes.size(); ++i) {
            if (solution.routes[i].dump != d.dump) continue;
            turntable.push_back(&envelopes[i].turntable);
            reverse.push_back(&envelopes[i].reverse);
        }
        CHECK(static_cast<int>(turntable.size()) == d.routes);
        const RasterArea rt = raster_area(turntable, Disc{d.within.centre, disc_m}, d.within.centre, R, 0.005);
        const RasterArea rr = raster_area(reverse, std::nullopt, d.within.centre, R, 0.005);
        const double allow_t = rt.bound_m2 + polygon_allowance_m2(turntable, R, disc_m);
        const double allow_r = rr.bound_m2 + polygon_allowance_m2(reverse, R, 0.0);
        MESSAGE(d.dump << ": turntable " << d.turntable.area_m2 << " m2, raster " << rt.area_m2 << " (allowed "
                       << allow_t << "); reverse " << d.reverse.area_m2 << ", raster " << rr.area_m2 << " (allowed "
                       << allow_r << ")");
        CHECK(std::fabs(d.turntable.area_m2 - rt.area_m2) <= allow_t);
        CHECK(std::fabs(d.reverse.area_m2 - rr.area_m2) <= allow_r);
        CHECK(std::fabs(d.freed_m2 - (rr.area_m2 - rt.area_m2)) <= allow_t + allow_r);
        // The demo's reversing needs more ground than the turntable.
        CHECK(rr.area_m2 - rt.area_m2 > allow_t + allow_r);
    }
}

TEST_CASE("the ground's cost enters the capital at year 0, once, at the clearing rate") {
    Scene scene = load_project(test::kDemo).scene;
    const Solution solution = solve(scene);
    const Decision before = decide(scene, solution);
    CHECK(before.site.ground_saving == 0.0);
    CHECK(before.site.capital == doctest::Approx(2.0 * turntable_capital(scene.capital)));
    scene.capital.clearing_per_m2 = 150.0;
    const Decision after = decide(scene, solution);
    REQUIRE(after.ground.dumps_measured == 2);
    const DumpGround& front = after.ground.dumps[0];
    CHECK(after.dumps[0].ground_freed_m2 == doctest::Approx(front.freed_m2));
    CHECK(after.dumps[0].ground_saving == doctest::Approx(150.0 * front.freed_m2));
    CHECK(after.dumps[0].capital == doctest::Approx(turntable_capital(scene.capital) - 150.0 * front.freed_m2));
    CHECK(after.site.ground_saving == doctest::Approx(150.0 * after.ground.site_freed_m2));
    // Spent (or saved) at year 0: the NPV moves by exactly the saving.
    CHECK(after.site.npv - before.site.npv == doctest::Approx(after.site.ground_saving));
    CHECK(after.site.flows[0] == doctest::Approx(-after.site.capital));
    CHECK(after.site.net_saving_per_year == doctest::Approx(before.site.net_saving_per_year));
}
