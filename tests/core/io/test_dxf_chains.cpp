// CAD as it is drawn: outlines of LINEs, ARCs, SPLINEs, ELLIPSEs and open
// polylines joined end to end, blocks inserted scaled, turned, nested and
// copied, and drawings in other units, each held to geometry worked out here
// (the corners placed by hand, points on the circle or ellipse they must lie
// on, a Bezier curve by its Bernstein form), with the messages for what
// cannot be read.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "dxf_writer.h"
#include "haulpath/io/dxf_outlines.h"
#include "haulpath/scene/barrier_import.h"
#include "haulpath/scene/limits.h"

using namespace haulpath;
using haulpath::test::DxfDrawing;

namespace {

constexpr double kPiHere = 3.14159265358979323846;

CadOutlines read_drawing(const DxfDrawing& drawing, double snap_m = kDefaultSnapM) {
    DxfReadOptions options;
    options.snap_m = snap_m;
    return parse_dxf_outlines(drawing.text(), "site.dxf", options);
}

std::string problem_at(const CadOutlines& read, std::size_t i = 0) {
    REQUIRE(read.problems.size() > i);
    return read.problems[i].text();
}

bool holds_vertex(const Polygon& polygon, Vec2 p, double within_m = 1e-9) {
    for (const Vec2 v : polygon)
        if (std::hypot(v.x_m - p.x_m, v.y_m - p.y_m) <= within_m) return true;
    return false;
}

// The outline's vertices, each of them one of `corners` and every corner
// among them.
bool same_corners(const Polygon& polygon, const std::vector<Vec2>& corners, double within_m = 1e-9) {
    if (polygon.size() != corners.size()) return false;
    for (const Vec2 c : corners)
        if (!holds_vertex(polygon, c, within_m)) return false;
    return true;
}

double area_of(const Polygon& polygon) {
    double twice = 0.0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Vec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
        twice += a.x_m * b.y_m - b.x_m * a.y_m;
    }
    return 0.5 * std::fabs(twice);
}

// A point of the rectangle [0, 10] x [0, 5], scaled, turned about the origin
// and moved, as a block reference places it.
Vec2 placed(Vec2 p, double sx, double sy, double rotation_deg, Vec2 at) {
    const double a = rotation_deg * kPiHere / 180.0;
    const double x = sx * p.x_m, y = sy * p.y_m;
    return {at.x_m + std::cos(a) * x - std::sin(a) * y, at.y_m + std::sin(a) * x + std::cos(a) * y};
}

// A shed of four LINEs, drawn in no particular order or direction.
std::string shed_lines(const std::string& layer) {
    DxfDrawing shed;
    shed.line(layer, "S1", 0, 0, 10, 0);
    shed.line(layer, "S3", 10, 5, 0, 5);
    shed.line(layer, "S2", 10, 5, 10, 0);
    shed.line(layer, "S4", 0, 0, 0, 5);
    return shed.entities();
}

}  // namespace

TEST_CASE("a square of four LINEs is one outline, its corners exactly where they were drawn") {
    DxfDrawing drawing;
    drawing.line("SHEDS", "1A", 20, 10, 50, 10);
    drawing.line("SHEDS", "1B", 50, 40, 50, 10);  // drawn backwards
    drawing.line("SHEDS", "1C", 20, 40, 50, 40);
    drawing.line("SHEDS", "1D", 20, 10, 20, 40);
    const CadOutlines read = read_drawing(drawing);
    CHECK(read.problems.empty());
    REQUIRE(read.outlines.size() == 1);
    const CadOutline& shed = read.outlines[0];
    CHECK(same_corners(shed.vertices, {{20, 10}, {50, 10}, {50, 40}, {20, 40}}, 0.0));
    CHECK(shed.pieces == 4);
    CHECK(shed.ends_snapped == 0);
    CHECK(shed.source.text() == "layer SHEDS, LINE 1A joined to LINE 1B, LINE 1C and LINE 1D");
    CHECK(area_of(shed.vertices) == doctest::Approx(900.0));
    // Into a scene: one barrier, and the import says what it joined.
    Scene scene;
    const BarrierImportSummary summary = import_barriers(scene, read, {});
    CHECK(summary.barriers_added == 1);
    CHECK(joining_text(summary) ==
          "1 outline joined end to end from 4 entities, every end on the next (ends are joined within 0.050 m)");
}

TEST_CASE("a berm of an ARC and a LINE: its vertices on the arc, chords within 0.05 m of it") {
    DxfDrawing drawing;
    // A half disc of radius 12 about (100, 200): the arc over the top, the
    // line along its foot.
    drawing.arc("BERM", "2A", 100, 200, 12, 0, 180);
    drawing.line("BERM", "2B", 88, 200, 112, 200);
    const CadOutlines read = read_drawing(drawing);
    CHECK(read.problems.empty());
    REQUIRE(read.outlines.size() == 1);
    const Polygon& berm = read.outlines[0].vertices;
    CHECK(read.outlines[0].pieces == 2);
    CHECK(holds_vertex(berm, {112, 200}, 1e-9));
    CHECK(holds_vertex(berm, {88, 200}, 1e-9));
    CHECK(holds_vertex(berm, {100, 212}, 0.05));
    double widest_m = 0.0;
    for (std::size_t i = 0; i < berm.size(); ++i) {
        const Vec2 a = berm[i], b = berm[(i + 1) % berm.size()];
        CHECK(std::hypot(a.x_m - 100, a.y_m - 200) == doctest::Approx(12.0).epsilon(1e-12));
        // The foot's chord is the line itself; every other lies under the arc.
        if (std::fabs(a.y_m - 200) < 1e-9 && std::fabs(b.y_m - 200) < 1e-9) continue;
        const double mx = 0.5 * (a.x_m + b.x_m) - 100, my = 0.5 * (a.y_m + b.y_m) - 200;
        widest_m = std::max(widest_m, 12.0 - std::hypot(mx, my));
    }
    CHECK(widest_m <= kArcSagittaM + 1e-12);
    CHECK(widest_m > 0.5 * kArcSagittaM);  // no more chords than needed
    // Its area is the half disc's, less the slivers under the chords.
    const double half_disc_m2 = 0.5 * kPiHere * 144.0;
    CHECK(area_of(berm) < half_disc_m2);
    CHECK(area_of(berm) > half_disc_m2 - kArcSagittaM * kPiHere * 12.0);
}

TEST_CASE("a chain with a 3 cm gap: joined within 0.05 m, refused within 0.01 m with the gap named") {
    DxfDrawing drawing;
    drawing.line("PAD", "3A", 0, 0, 40, 0);
    drawing.line("PAD", "3B", 40, 0, 40, 30);
    drawing.line("PAD", "3C", 40, 30, 0, 30);
    drawing.line("PAD", "3D", 0, 30, 0, 0.03);  // stops 3 cm short of where 3A starts
    SUBCASE("joined at 0.05 m: the two ends meet half-way") {
        const CadOutlines read = read_drawing(drawing, 0.05);
        CHECK(read.problems.empty());
        REQUIRE(read.outlines.size() == 1);
        const CadOutline& pad = read.outlines[0];
        CHECK(pad.ends_snapped == 1);
        CHECK(pad.largest_snap_m == doctest::Approx(0.03));
        CHECK(same_corners(pad.vertices, {{0, 0.015}, {40, 0}, {40, 30}, {0, 30}}, 1e-12));
        Scene scene;
        CHECK(joining_text(import_barriers(scene, read, {})) ==
              "1 outline joined end to end from 4 entities, 1 end snapped to the next (0.030 m apart at most; ends "
              "are joined within 0.050 m)");
    }
    SUBCASE("refused at 0.01 m: the chain, its handles and its gap") {
        const CadOutlines read = read_drawing(drawing, 0.01);
        CHECK(read.outlines.empty());
        CHECK(problem_at(read) == "layer PAD, LINE 3A joined to LINE 3B, LINE 3C and LINE 3D: not closed: its ends "
                                    "are 0.030 m apart, more than the 0.010 m within which ends are joined");
    }
    SUBCASE("a tolerance outside its range is refused") {
        DxfReadOptions options;
        options.snap_m = 2.0;
        CHECK_THROWS_WITH_AS(parse_dxf_outlines(drawing.text(), "site.dxf", options),
                             "site.dxf: the snapping tolerance must be from 0 to 1 m, got 2", DxfError);
    }
}

TEST_CASE("open polylines with bulges join lines and one another; a polyline nearly closed closes itself") {
    DxfDrawing drawing;
    // A round-ended stockpile: two open polylines, each a straight and a half
    // circle (bulge 1), meeting end to end.
    drawing.lwpolyline("STOCKPILE", "4A", {{0, 0}, {30, 0, 1}, {30, 20}}, false);
    drawing.lwpolyline("STOCKPILE", "4B", {{30, 20}, {0, 20, 1}, {0, 0}}, false);
    // A slab drawn open, its last vertex 2 cm from its first.
    drawing.lwpolyline("SLAB", "4C", {{100, 0}, {110, 0}, {110, 10}, {100, 10}, {100.02, 0}}, false);
    const CadOutlines read = read_drawing(drawing);
    CHECK(read.problems.empty());
    REQUIRE(read.outlines.size() == 2);
    const Polygon& pile = read.outlines[0].vertices;
    for (const Vec2 v : pile) {
        // On one of the two straights, or on one of the end circles of radius 10.
        const bool straight = std::fabs(v.y_m) < 1e-9 || std::fabs(v.y_m - 20) < 1e-9;
        const bool east = std::fabs(std::hypot(v.x_m - 30, v.y_m - 10) - 10) < 1e-9 && v.x_m >= 30 - 1e-9;
        const bool west = std::fabs(std::hypot(v.x_m, v.y_m - 10) - 10) < 1e-9 && v.x_m <= 1e-9;
        CHECK((straight || east || west));
    }
    CHECK(area_of(pile) == doctest::Approx(600.0 + kPiHere * 100.0).epsilon(0.01));
    CHECK(read.outlines[1].pieces == 1);
    CHECK(read.outlines[1].ends_snapped == 1);
    CHECK(same_corners(read.outlines[1].vertices, {{100.01, 0}, {110, 0}, {110, 10}, {100, 10}}, 1e-12));
}

TEST_CASE("lines that do not close are listed with every handle and their gap; a layer's lines stay on it") {
    DxfDrawing drawing;
    drawing.line("FENCE", "5A", 0, 0, 10, 0);
    drawing.line("FENCE", "5B", 10, 0, 10, 10);
    drawing.line("ROAD", "5C", 10, 10, 0, 0);  // would close the fence, but on another layer
    const CadOutlines read = read_drawing(drawing);
    CHECK(read.outlines.empty());
    REQUIRE(read.problems.size() == 2);
    CHECK(problem_at(read, 0) == "layer FENCE, LINE 5A joined to LINE 5B: not closed: its ends are 14.142 m apart");
    CHECK(problem_at(read, 1) == "layer ROAD, LINE 5C: not closed: its ends are 14.142 m apart");
}

TEST_CASE("a block inserted twice, turned and scaled, gives each copy where its placement puts it") {
    const std::string blocks = DxfDrawing::block("SHED", 0, 0, shed_lines("0"));
    DxfDrawing drawing("", blocks);
    drawing.insert("SHEDS", "6A", "SHED", 100, 50, 2, 2, 90);
    drawing.insert("SHEDS", "6B", "shed", -50, 0, 1, 3, 30);  // block names in any case
    const CadOutlines read = read_drawing(drawing);
    CHECK(read.problems.empty());
    REQUIRE(read.outlines.size() == 2);
    CHECK(read.inserts_expanded == 2);
    CHECK(read.entities_placed == 8);
    const std::vector<Vec2> corners = {{0, 0}, {10, 0}, {10, 5}, {0, 5}};
    std::vector<Vec2> first, second;
    for (const Vec2 c : corners) {
        first.push_back(placed(c, 2, 2, 90, {100, 50}));
        second.push_back(placed(c, 1, 3, 30, {-50, 0}));
    }
    CHECK(same_corners(read.outlines[0].vertices, first, 1e-9));
    CHECK(same_corners(read.outlines[1].vertices, second, 1e-9));
    // The block's layer-0 entities land on the reference's layer, and each
    // outline says which reference placed it.
    CHECK(read.outlines[0].source.layer == "SHEDS");
    CHECK(read.outlines[0].source.text() ==
          "layer SHEDS, LINE S1 in block SHED (INSERT 6A) joined to LINE S2, LINE S3 and LINE S4");
    CHECK(area_of(read.outlines[1].vertices) == doctest::Approx(150.0));
}

TEST_CASE("a block's base point, nested blocks, a mirrored reference and a MINSERT's copies") {
    DxfDrawing rock;
    rock.lwpolyline("ROCKS", "R1", {{5, 5}, {7, 5}, {7, 6}}, true);
    // ROCK's base point is (5, 5): a reference at P puts the rock's corner there.
    std::string blocks = DxfDrawing::block("ROCK", 5, 5, rock.entities());
    DxfDrawing pair;
    pair.insert("0", "P1", "ROCK", 0, 0);
    pair.insert("0", "P2", "ROCK", 10, 0, 1, 1, 90);
    blocks += DxfDrawing::block("PAIR", 0, 0, pair.entities());
    DxfDrawing drawing("", blocks);
    drawing.insert("YARD", "7A", "PAIR", 1000, 2000, 2, 2, 0);
    // Seen from below: x the other way.
    drawing.raw("0\nINSERT\n5\n7B\n8\nYARD\n2\nROCK\n10\n-300\n20\n0\n210\n0\n220\n0\n230\n-1\n");
    // Three columns 20 m apart and two rows 50 m apart.
    drawing.raw("0\nINSERT\n5\n7C\n8\nYARD\n2\nROCK\n10\n0\n20\n-500\n70\n3\n71\n2\n44\n20\n45\n50\n");
    const CadOutlines read = read_drawing(drawing);
    CHECK(read.problems.empty());
    REQUIRE(read.outlines.size() == 2 + 1 + 6);
    // Nested: ROCK within PAIR within the 2x reference at (1000, 2000); the
    // entities keep their own layer.
    CHECK(same_corners(read.outlines[0].vertices, {{1000, 2000}, {1004, 2000}, {1004, 2002}}, 1e-9));
    CHECK(same_corners(read.outlines[1].vertices, {{1020, 2000}, {1020, 2004}, {1018, 2004}}, 1e-9));
    CHECK(read.outlines[0].source.layer == "ROCKS");
    CHECK(read.outlines[0].source.text() == "layer ROCKS, LWPOLYLINE R1 in block ROCK (INSERT P1) in block PAIR (INSERT 7A)");
    CHECK(same_corners(read.outlines[2].vertices, {{300, 0}, {298, 0}, {298, 1}}, 1e-9));
    std::vector<std::vector<Vec2>> copies;
    for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 3; ++c) {
            const Vec2 at{20.0 * c, -500.0 + 50.0 * r};
            CHECK(same_corners(read.outlines[3 + 3 * r + c].vertices,
                               {at, {at.x_m + 2, at.y_m}, {at.x_m + 2, at.y_m + 1}}, 1e-9));
        }
}

TEST_CASE("block references that cannot be expanded are named, with bounded work") {
    DxfDrawing loop;
    loop.insert("0", "L1", "LOOP", 1, 0);
    std::string blocks = DxfDrawing::block("LOOP", 0, 0, loop.entities());
    blocks += "0\nBLOCK\n8\n0\n2\nXREF\n70\n4\n10\n0\n20\n0\n1\nother.dxf\n0\nENDBLK\n";
    // A block of ten blocks of ten... : a million copies of one label.
    DxfDrawing label;
    label.label("0", "");
    blocks += DxfDrawing::block("B0", 0, 0, label.entities());
    for (int level = 1; level <= 6; ++level) {
        DxfDrawing ten;
        for (int i = 0; i < 10; ++i) ten.insert("0", "", "B" + std::to_string(level - 1), 2.0 * i, 0);
        blocks += DxfDrawing::block("B" + std::to_string(level), 0, 0, ten.entities());
    }
    DxfDrawing drawing("", blocks);
    drawing.insert("A", "8A", "NOWHERE", 0, 0);
    drawing.insert("A", "8B", "XREF", 0, 0);
    drawing.insert("A", "8C", "LOOP", 0, 0);
    drawing.insert("A", "8D", "B6", 0, 0);
    drawing.insert("A", "8E", "SHED", 0, 0, 0, 1);
    const CadOutlines read = read_drawing(drawing);
    CHECK(read.outlines.empty());
    CHECK(problem_at(read, 0) == "layer A, INSERT 8A: places block \"NOWHERE\", which the drawing does not define");
    CHECK(problem_at(read, 1) == "layer A, INSERT 8B: places block \"XREF\", a reference to another drawing (an "
                                   "xref), which is not read; bind it in CAD");
    CHECK(problem_at(read, 2) == "layer A, INSERT L1 in block LOOP (INSERT 8C): places block \"LOOP\" within itself");
    REQUIRE(read.problems.size() == 5);
    CHECK(read.problems[3].problem.rfind("not expanded", 0) == 0);
    CHECK(read.problems[3].problem.find("nor the block references after it: the drawing's block references would "
                                        "place more than 200000 entities") != std::string::npos);
    CHECK(read.entities_placed <= 200000);
    CHECK(problem_at(read, read.problems.size() - 1) ==
          "layer A, INSERT 8E: a block reference scaled by 0 (group 41), which draws nothing");
}

TEST_CASE("a rational quadratic SPLINE drawn as a circle: every vertex on the circle, every chord within 0.05 m") {
    // The circle of radius 8 about (40, 30) as nine control points round a
    // square, the corners weighted by cos 45 degrees, knots in quarters.
    const double w = std::sqrt(0.5);
    const double cx = 40, cy = 30, r = 8;
    const std::vector<std::array<double, 3>> control = {{cx + r, cy, 1},     {cx + r, cy + r, w}, {cx, cy + r, 1},
                                                        {cx - r, cy + r, w}, {cx - r, cy, 1},     {cx - r, cy - r, w},
                                                        {cx, cy - r, 1},     {cx + r, cy - r, w}, {cx + r, cy, 1}};
    std::string spline = "0\nSPLINE\n5\n9A\n8\nTANKS\n70\n12\n71\n2\n72\n12\n73\n9\n74\n0\n";
    for (const double k : {0.0, 0.0, 0.0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1.0, 1.0, 1.0})
        spline += "40\n" + DxfDrawing::number(k) + "\n";
    for (const auto& c : control)
        spline += "10\n" + DxfDrawing::number(c[0]) + "\n20\n" + DxfDrawing::number(c[1]) + "\n30\n0\n41\n" +
                  DxfDrawing::number(c[2]) + "\n";
    DxfDrawing drawing;
    drawing.raw(spline);
    const CadOutlines read = read_drawing(drawing);
    CHECK(read.problems.empty());
    REQUIRE(read.outlines.size() == 1);
    const Polygon& tank = read.outlines[0].vertices;
    CHECK(tank.size() >= 20);
    for (std::size_t i = 0; i < tank.size(); ++i) {
        const Vec2 a = tank[i], b = tank[(i + 1) % tank.size()];
        CHECK(std::hypot(a.x_m - cx, a.y_m - cy) == doctest::Approx(r).epsilon(1e-12));
        const double mid_m = std::hypot(0.5 * (a.x_m + b.x_m) - cx, 0.5 * (a.y_m + b.y_m) - cy);
        CHECK(r - mid_m <= kArcSagittaM + 1e-9);
    }
    CHECK(area_of(tank) == doctest::Approx(kPiHere * r * r).epsilon(kArcSagittaM * 2.0 / r));
}

TEST_CASE("a cubic SPLINE and a LINE: the curve's vertices on the Bezier curve its control points make") {
    // A clamped cubic of four control points is a Bezier curve:
    // B(t) = (1-t)^3 P0 + 3 (1-t)^2 t P1 + 3 (1-t) t^2 P2 + t^3 P3.
    const double px[4] = {0, 10, 30, 40}, py[4] = {0, 25, 25, 0};
    std::string spline = "0\nSPLINE\n5\nAA\n8\nMOUND\n70\n8\n71\n3\n72\n8\n73\n4\n";
    for (const double k : {0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0}) spline += "40\n" + DxfDrawing::number(k) + "\n";
    for (int i = 0; i < 4; ++i)
        spline += "10\n" + DxfDrawing::number(px[i]) + "\n20\n" + DxfDrawing::number(py[i]) + "\n30\n0\n";
    DxfDrawing drawing;
    drawing.raw(spline);
    drawing.line("MOUND", "AB", 40, 0, 0, 0);
    const CadOutlines read = read_drawing(drawing);
    CHECK(read.problems.empty());
    REQUIRE(read.outlines.size() == 1);
    const Polygon& mound = read.outlines[0].vertices;
    // Each vertex off the foot is B(t) for some t: found by bisection on x,
    // which rises along this curve, then y compared.
    const auto bezier = [&](double t, const double* p) {
        const double s = 1.0 - t;
        return s * s * s * p[0] + 3 * s * s * t * p[1] + 3 * s * t * t * p[2] + t * t * t * p[3];
    };
    for (const Vec2 v : mound) {
        if (std::fabs(v.y_m) < 1e-12) continue;
        double lo = 0.0, hi = 1.0;
        for (int k = 0; k < 80; ++k) {
            const double mid = 0.5 * (lo + hi);
            (bezier(mid, px) < v.x_m ? lo : hi) = mid;
        }
        CHECK(v.y_m == doctest::Approx(bezier(0.5 * (lo + hi), py)).epsilon(1e-9));
    }
    // Every chord within 0.05 m of the curve: the curve at the chord's middle
    // parameter lies within the sagitta of the chord.
    double most_m = 0.0;
    for (int k = 0; k <= 2000; ++k) {
        const double t = k / 2000.0;
        const Vec2 p{bezier(t, px), bezier(t, py)};
        double nearest_m = INFINITY;
        for (std::size_t i = 0; i < mound.size(); ++i) {
            const Vec2 a = mound[i], b = mound[(i + 1) % mound.size()];
            const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
            const double len2 = dx * dx + dy * dy;
            const double u = len2 > 0 ? std::clamp(((p.x_m - a.x_m) * dx + (p.y_m - a.y_m) * dy) / len2, 0.0, 1.0) : 0.0;
            nearest_m = std::min(nearest_m, std::hypot(p.x_m - (a.x_m + u * dx), p.y_m - (a.y_m + u * dy)));
        }
        most_m = std::max(most_m, nearest_m);
    }
    CHECK(most_m <= kArcSagittaM + 1e-9);
}

TEST_CASE("an ELLIPSE whole is an outline on it; a half ellipse and a line close a berm") {
    DxfDrawing drawing;
    // Semi-axes 20 (along 30 degrees) and 5, about (500, 500).
    const double a = 20, b = 5, t = 30 * kPiHere / 180;
    drawing.raw("0\nELLIPSE\n5\nB1\n8\nPOND\n10\n500\n20\n500\n30\n0\n11\n" + DxfDrawing::number(a * std::cos(t)) +
                "\n21\n" + DxfDrawing::number(a * std::sin(t)) + "\n31\n0\n40\n0.25\n41\n0\n42\n" +
                DxfDrawing::number(2 * kPiHere) + "\n");
    // The upper half of an ellipse of semi-axes 10 and 4 about the origin,
    // and the line across its ends.
    drawing.raw("0\nELLIPSE\n5\nB2\n8\nBERM\n10\n0\n20\n0\n30\n0\n11\n10\n21\n0\n31\n0\n40\n0.4\n41\n0\n42\n" +
                DxfDrawing::number(kPiHere) + "\n");
    drawing.line("BERM", "B3", -10, 0, 10, 0);
    const CadOutlines read = read_drawing(drawing);
    CHECK(read.problems.empty());
    REQUIRE(read.outlines.size() == 2);
    for (const Vec2 v : read.outlines[0].vertices) {
        const double dx = v.x_m - 500, dy = v.y_m - 500;
        const double u = std::cos(t) * dx + std::sin(t) * dy, w = -std::sin(t) * dx + std::cos(t) * dy;
        CHECK((u / a) * (u / a) + (w / b) * (w / b) == doctest::Approx(1.0).epsilon(1e-9));
    }
    CHECK(area_of(read.outlines[0].vertices) == doctest::Approx(kPiHere * a * b).epsilon(0.01));
    CHECK(area_of(read.outlines[1].vertices) == doctest::Approx(0.5 * kPiHere * 10 * 4).epsilon(0.01));
}

TEST_CASE("splines, arcs and ellipses that cannot be read say why") {
    DxfDrawing drawing;
    drawing.raw("0\nSPLINE\n5\nC1\n8\nA\n71\n3\n72\n3\n73\n4\n40\n0\n40\n0\n40\n1\n10\n0\n20\n0\n10\n1\n20\n1\n10\n2\n20\n0\n"
                "10\n3\n20\n1\n");
    drawing.raw("0\nSPLINE\n5\nC2\n8\nA\n71\n3\n74\n3\n11\n0\n21\n0\n11\n1\n21\n1\n11\n2\n21\n0\n");
    drawing.raw("0\nSPLINE\n5\nC3\n8\nA\n71\n1\n72\n4\n73\n2\n40\n1\n40\n0\n40\n1\n40\n1\n10\n0\n20\n0\n10\n1\n20\n1\n");
    drawing.raw("0\nSPLINE\n5\nC4\n8\nA\n71\n25\n");
    drawing.raw("0\nARC\n5\nC5\n8\nA\n10\n0\n20\n0\n40\n-2\n50\n0\n51\n90\n");
    drawing.raw("0\nELLIPSE\n5\nC6\n8\nA\n10\n0\n20\n0\n11\n5\n21\n0\n40\n1.5\n");
    drawing.raw("0\nARC\n5\nC7\n8\nA\n10\n0\n20\n0\n40\n2\n50\n0\n51\n90\n210\n1\n220\n0\n230\n0\n");
    drawing.raw("0\nLINE\n5\nC8\n8\nA\n10\n0\n20\nabc\n11\n1\n21\n1\n");
    const CadOutlines read = read_drawing(drawing);
    CHECK(read.outlines.empty());
    REQUIRE(read.problems.size() == 8);
    CHECK(problem_at(read, 0) == "layer A, SPLINE C1: a spline of degree 3 with 4 control points needs 8 knots, and has 3");
    CHECK(problem_at(read, 1) == "layer A, SPLINE C2: a spline drawn through fit points alone, with no control points, "
                                   "is not read; convert it to a polyline in CAD");
    CHECK(problem_at(read, 2) == "layer A, SPLINE C3: its knots (group 40) do not rise from one to the next");
    CHECK(problem_at(read, 3) == "layer A, SPLINE C4: a spline of degree 25 (group 71): it must be from 1 to 11");
    CHECK(problem_at(read, 4) == "layer A, ARC C5: an arc of radius -2.000 m");
    CHECK(problem_at(read, 5) == "layer A, ELLIPSE C6: an ellipse whose minor axis is 1.5 of its major (group 40): it "
                                   "must be greater than 0 and at most 1");
    CHECK(problem_at(read, 6) == "layer A, ARC C7: not drawn in plan (extrusion 1, 0, 0)");
    CHECK(problem_at(read, 7) == "layer A, LINE C8: group 20 is not a finite number: \"abc\"");
}

TEST_CASE("a drawing in millimetres: lines, arcs and a block's placement all come in as metres") {
    const std::string blocks = DxfDrawing::block("SHED", 0, 0, shed_lines("0"));
    DxfDrawing drawing("9\n$INSUNITS\n70\n4\n", blocks);
    // The shed's block is drawn in millimetres too: 10 mm by 5 mm, scaled by
    // 1000 at (652341500, 7483120250) mm.
    drawing.insert("SHEDS", "DA", "SHED", 652341500.0, 7483120250.0, 1000, 1000, 0);
    drawing.arc("BERM", "DB", 10000, 0, 5000, 0, 180);
    drawing.line("BERM", "DC", 5000, 0, 15000, 0);
    const CadOutlines read = read_drawing(drawing);
    CHECK(read.problems.empty());
    REQUIRE(read.outlines.size() == 2);
    CHECK(same_corners(read.outlines[0].vertices,
                       {{652341.5, 7483120.25}, {652351.5, 7483120.25}, {652351.5, 7483125.25}, {652341.5, 7483125.25}},
                       1e-6));
    for (const Vec2 v : read.outlines[1].vertices)
        CHECK((std::fabs(v.y_m) < 1e-12 || std::fabs(std::hypot(v.x_m - 10, v.y_m) - 5) < 1e-9));
    CHECK(read.units == "drawn in millimetres ($INSUNITS 4), read as metres: each length times 0.001");
}

TEST_CASE("only the layers asked for are joined, and a block's entities are asked for by the layer they land on") {
    const std::string blocks = DxfDrawing::block("SHED", 0, 0, shed_lines("0"));
    DxfDrawing drawing("", blocks);
    drawing.insert("SHEDS", "EA", "SHED", 0, 0);
    drawing.insert("OTHER", "EB", "SHED", 50, 0);
    drawing.line("OTHER", "EC", 0, 0, 1, 1);
    DxfReadOptions options;
    options.layers = {"sheds"};
    const CadOutlines read = parse_dxf_outlines(drawing.text(), "site.dxf", options);
    CHECK(read.problems.empty());
    REQUIRE(read.outlines.size() == 1);
    CHECK(read.outlines[0].source.within == "block SHED (INSERT EA)");
}

TEST_CASE("hostile drawings are answered in bounded work: a message, never a crash or a hang") {
    const auto read_text = [](const std::string& text) { return parse_dxf_outlines(text, "x.dxf", {}); };
    // A second vertex count, which dxflib would size again and free twice.
    CHECK(read_text("0\nSECTION\n2\nENTITIES\n0\nLWPOLYLINE\n90\n3\n10\n0\n20\n0\n10\n1\n20\n0\n10\n0\n20\n1\n90\n"
                    "600000000\n0\nEOF\n")
              .problems.at(0)
              .problem == "two vertex counts (group 90)");
    // Numbers far out of their range, read before they are checked.
    CHECK(read_text("0\nSECTION\n2\nBLOCKS\n0\nBLOCK\n70\n1e24\n0\nEOF\n").problems.empty());
    CHECK(read_text("0\nSECTION\n2\nENTITIES\n0\nSPLINE\n71\n1e19\n0\nEOF\n").problems.at(0).problem ==
          "a spline of degree 1e+19 (group 71): it must be from 1 to 11");
    // A block placed at a scale of 1e308: its line is nowhere a project can be.
    const CadOutlines huge = read_text(
        "0\nSECTION\n2\nBLOCKS\n0\nBLOCK\n2\nL\n0\nLINE\n10\n9\n20\n9\n11\n0\n21\n0\n0\nENDBLK\n0\nSECTION\n2\nENTITIES\n0\n"
        "INSERT\n2\nL\n10\n0\n20\n0\n41\n1e308\n42\n1e308\n50\n30\n0\nEOF\n");
    REQUIRE(huge.problems.size() == 1);
    CHECK(huge.problems[0].problem.find("is outside the grid a project allows") != std::string::npos);
    // A trillion copies of an empty block, and a hundred thousand copies of
    // one line drawn over one another.
    CHECK(read_text("0\nSECTION\n2\nBLOCKS\n0\nBLOCK\n2\nE\n0\nENDBLK\n0\nSECTION\n2\nENTITIES\n0\nINSERT\n2\nE\n10\n0\n"
                    "20\n0\n70\n1000000\n71\n1000000\n0\nEOF\n")
              .problems.at(0)
              .problem.find("would place more than 200000 entities") != std::string::npos);
    const CadOutlines over = read_text(
        "0\nSECTION\n2\nBLOCKS\n0\nBLOCK\n2\nL\n0\nLINE\n10\n0\n20\n0\n11\n0.001\n21\n0\n0\nENDBLK\n0\nSECTION\n2\nENTITIES\n"
        "0\nINSERT\n2\nL\n10\n0\n20\n0\n70\n1000\n71\n99\n0\nEOF\n");
    CHECK(over.entities_placed == 99000);
    CHECK(over.problems.size() == kMaxDxfOutlines + 1);  // the rest said to be left
}
