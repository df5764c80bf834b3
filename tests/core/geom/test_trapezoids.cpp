// Regions cut into trapezoids: together they have the region's area (the
// shoelace formula's), no two overlap, each is convex, and a point is in one
// exactly when an even-odd test of the test's own puts it in the region.
#include <algorithm>
#include <cmath>
#include <vector>

#include "haulpath/geom/trapezoids.h"
#include "test_support.h"

using namespace haulpath;
using namespace haulpath::test;

namespace {

double shoelace_m2(const Polygon& p) {
    double twice = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec2 a = p[i], b = p[(i + 1) % p.size()];
        twice += a.x_m * b.y_m - b.x_m * a.y_m;
    }
    return 0.5 * twice;
}

bool even_odd(Vec2 p, const std::vector<Polygon>& outlines) {
    bool in = false;
    for (const Polygon& o : outlines)
        for (std::size_t i = 0, j = o.size() - 1; i < o.size(); j = i++)
            if ((o[i].y_m > p.y_m) != (o[j].y_m > p.y_m) &&
                p.x_m < o[i].x_m + (p.y_m - o[i].y_m) * (o[j].x_m - o[i].x_m) / (o[j].y_m - o[i].y_m))
                in = !in;
    return in;
}

// Strictly inside the trapezoid (its corners counter-clockwise).
bool strictly_inside(Vec2 p, const Trapezoid& t) {
    const auto c = t.corners();
    for (std::size_t i = 0; i < 4; ++i) {
        const Vec2 a = c[i], b = c[(i + 1) % 4];
        if (a == b) continue;
        if (cross(b - a, p - a) <= 1e-12) return false;
    }
    return true;
}

bool convex(const Trapezoid& t) {
    const auto c = t.corners();
    if (t.top_y_m <= t.bottom_y_m) return false;
    if (t.bottom_right_x_m < t.bottom_left_x_m || t.top_right_x_m < t.top_left_x_m) return false;
    for (std::size_t i = 0; i < 4; ++i) {
        const Vec2 a = c[i], b = c[(i + 1) % 4], d = c[(i + 2) % 4];
        if (cross(b - a, d - b) < -1e-9) return false;  // never turns right
    }
    return true;
}

// A polygon star-shaped about `centre`, so simple: random radii at angles a
// jittered step apart, no two more than 168 degrees apart.
Polygon star(Rng& rng, Vec2 centre, int n, double r_min, double r_max) {
    Polygon p;
    for (int i = 0; i < n; ++i) {
        const double a = (i + rng.uniform(0.3, 0.7)) * kTwoPi / n;
        const double r = rng.uniform(r_min, r_max);
        p.push_back({centre.x_m + r * std::cos(a), centre.y_m + r * std::sin(a)});
    }
    return p;
}

void check_region(const std::vector<Polygon>& outlines, Rng& rng) {
    const std::vector<Trapezoid> pieces = trapezoids(outlines);
    // Outer outlines add, holes (inside an outer one here) take away.
    double region_m2 = 0.0;
    for (std::size_t i = 0; i < outlines.size(); ++i) {
        bool is_hole = false;
        for (std::size_t j = 0; j < outlines.size(); ++j)
            if (j != i && even_odd(outlines[i][0], {outlines[j]})) is_hole = !is_hole;
        region_m2 += (is_hole ? -1.0 : 1.0) * std::fabs(shoelace_m2(outlines[i]));
    }
    double sum_m2 = 0.0;
    for (const Trapezoid& t : pieces) {
        CHECK(convex(t));
        sum_m2 += t.area_m2();
    }
    CHECK(sum_m2 == doctest::Approx(region_m2).epsilon(1e-9));
    // Sample points: in at most one piece, and in one exactly when inside.
    Box box;
    for (const Polygon& o : outlines)
        for (Vec2 v : o) box.add(v);
    for (int k = 0; k < 3000; ++k) {
        const Vec2 p{rng.uniform(box.min.x_m, box.max.x_m), rng.uniform(box.min.y_m, box.max.y_m)};
        int in = 0;
        for (const Trapezoid& t : pieces) in += strictly_inside(p, t) ? 1 : 0;
        CHECK(in <= 1);
        if (in == 1) CHECK(even_odd(p, outlines));
        if (in == 0 && even_odd(p, outlines)) {
            // Only on a piece's edge, within rounding.
            bool near_edge = false;
            for (const Trapezoid& t : pieces) {
                const auto c = t.corners();
                for (std::size_t i = 0; i < 4; ++i) {
                    const Vec2 a = c[i], b = c[(i + 1) % 4];
                    const double len = norm(b - a);
                    if (len > 0 && std::fabs(cross(b - a, p - a)) / len < 1e-9) near_edge = true;
                }
            }
            CHECK(near_edge);
        }
    }
}

}  // namespace

TEST_CASE("a square is one trapezoid, and a triangle one with a point for its top") {
    const std::vector<Trapezoid> square = trapezoids({{{0, 0}, {2, 0}, {2, 3}, {0, 3}}});
    REQUIRE(square.size() == 1);
    CHECK(square[0].area_m2() == 6.0);
    const std::vector<Trapezoid> tri = trapezoids({{{0, 0}, {4, 0}, {1, 2}}});
    REQUIRE(tri.size() == 1);
    CHECK(tri[0].top_left_x_m == 1.0);
    CHECK(tri[0].top_right_x_m == 1.0);
    CHECK(tri[0].area_m2() == 4.0);
    CHECK(trapezoids({}).empty());
}

TEST_CASE("random star-shaped polygons, either winding: areas add up, no overlap, all convex") {
    Rng rng(5);
    for (int i = 0; i < 60; ++i) {
        Polygon p = star(rng, {rng.uniform(-50, 50), rng.uniform(-50, 50)}, 3 + i % 40, 1.0, 20.0);
        if (i % 2) std::reverse(p.begin(), p.end());
        CAPTURE(i);
        check_region({p}, rng);
    }
}

TEST_CASE("polygons with holes, and several apart: the holes are left out") {
    Rng rng(6);
    for (int i = 0; i < 40; ++i) {
        CAPTURE(i);
        const Vec2 c{rng.uniform(-50, 50), rng.uniform(-50, 50)};
        // Enough vertices that no edge of the outer cuts within 10 m of the centre.
        Polygon outer = star(rng, c, 10 + i % 30, 12.0, 20.0);
        Polygon hole = star(rng, c, 3 + i % 20, 2.0, 10.0);
        std::reverse(hole.begin(), hole.end());
        const Polygon apart = star(rng, {c.x_m + 60.0, c.y_m + rng.uniform(-30, 30)}, 6 + i % 10, 1.0, 15.0);
        check_region({outer, hole, apart}, rng);
    }
}
