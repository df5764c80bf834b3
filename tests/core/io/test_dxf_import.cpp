// Barriers from CAD: closed outlines read from DXF drawings the tests write,
// held to geometry worked out here (circles, chords, areas), the problems of
// bad outlines with their layer and handle, the entities that are not
// outlines told of in bounded lines, and the import into a scene.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "dxf_writer.h"
#include "temp_dir.h"
#include "haulpath/io/dxf_outlines.h"
#include "haulpath/io/project_file.h"
#include "haulpath/report/dxf_export.h"
#include "haulpath/scene/barrier_import.h"
#include "haulpath/scene/layout_layers.h"
#include "haulpath/scene/solve.h"
#include "haulpath/scene/ignored_entities.h"
#include "haulpath/scene/limits.h"

using namespace haulpath;
using haulpath::test::DxfDrawing;
using haulpath::test::DxfVertex;
using haulpath::test::TempDir;

namespace {

CadOutlines parse(const DxfDrawing& drawing, const DxfReadOptions& options = {}) {
    return parse_dxf_outlines(drawing.text(), "site.dxf", options);
}

// Twice the area by the shoelace formula, written out again here.
double area_m2(const Polygon& polygon) {
    double twice = 0.0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Vec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
        twice += a.x_m * b.y_m - b.x_m * a.y_m;
    }
    return 0.5 * twice;
}

// How far the middle of the chord a-b lies inside a circle of radius r about c.
double sagitta_m(Vec2 a, Vec2 b, Vec2 c, double r) {
    const double mx = 0.5 * (a.x_m + b.x_m) - c.x_m, my = 0.5 * (a.y_m + b.y_m) - c.y_m;
    return r - std::hypot(mx, my);
}

std::string problem_text(const CadOutlines& read, std::size_t i = 0) {
    REQUIRE(read.problems.size() > i);
    return read.problems[i].text();
}

}  // namespace

TEST_CASE("a rectangle imports exactly, with its layer and handle") {
    DxfDrawing drawing;
    drawing.lwpolyline("BUILDINGS", "2F", {{10.25, 20.5}, {60.25, 20.5}, {60.25, 45.75}, {10.25, 45.75}}, true);
    const CadOutlines read = parse(drawing);
    CHECK(read.problems.empty());
    REQUIRE(read.outlines.size() == 1);
    const CadOutline& outline = read.outlines[0];
    CHECK(outline.source.layer == "BUILDINGS");
    CHECK(outline.source.handle == "2F");
    CHECK(outline.source.entity_type == "LWPOLYLINE");
    const Polygon expected = {{10.25, 20.5}, {60.25, 20.5}, {60.25, 45.75}, {10.25, 45.75}};
    CHECK(outline.vertices == expected);
}

TEST_CASE("a bulge of 1 is a half circle: vertices on it, chords within 0.05 m, area within the bound") {
    const Vec2 centre{1000.0, 2000.0};
    for (const double radius_m : {0.3, 5.0, 30.0, 400.0}) {
        for (const double bulge : {1.0, -1.0}) {
            CAPTURE(radius_m);
            CAPTURE(bulge);
            // From east of the centre to west of it along the arc, then back
            // along the diameter: a half disc.
            DxfDrawing drawing;
            drawing.lwpolyline("STOCKPILE", "A1",
                               {{centre.x_m + radius_m, centre.y_m, bulge}, {centre.x_m - radius_m, centre.y_m}}, true);
            const CadOutlines read = parse(drawing);
            REQUIRE(read.problems.empty());
            REQUIRE(read.outlines.size() == 1);
            const Polygon& polygon = read.outlines[0].vertices;
            REQUIRE(polygon.size() >= 3);
            CHECK(polygon.size() <= limits::kMaxOutlineVertices);
            for (const Vec2 p : polygon) {
                CHECK(std::fabs(std::hypot(p.x_m - centre.x_m, p.y_m - centre.y_m) - radius_m) <= 1e-9);
                // Counter-clockwise (positive) from east to west passes north.
                CHECK((p.y_m - centre.y_m) * bulge >= -1e-9);
            }
            // Every chord but the diameter (the last edge, back to the start).
            double arc_sagitta_m = 0.0;
            for (std::size_t i = 0; i + 1 < polygon.size(); ++i) {
                const double s = sagitta_m(polygon[i], polygon[i + 1], centre, radius_m);
                CHECK(s >= -1e-9);
                CHECK(s <= kArcSagittaM + 1e-12);
                arc_sagitta_m = std::max(arc_sagitta_m, s);
            }
            // Chords within 0.05 m lose at most the arc's length times 0.05 m.
            const double true_area_m2 = 0.5 * M_PI * radius_m * radius_m;
            const double lost_m2 = true_area_m2 - std::fabs(area_m2(polygon));
            CHECK(lost_m2 >= 0.0);
            CHECK(lost_m2 <= M_PI * radius_m * kArcSagittaM);
            // And no more chords than the bound needs: one fewer would pass it.
            const std::size_t chords = polygon.size() - 1;
            if (chords > 1) {
                const double wider = radius_m * (1.0 - std::cos(M_PI / (2.0 * static_cast<double>(chords - 1))));
                CHECK(wider > kArcSagittaM);
            }
        }
    }
}

TEST_CASE("an R12 POLYLINE with bulges gives the same outline as the LWPOLYLINE") {
    const std::vector<DxfVertex> shape = {{0, 0}, {40, 0, 0.5}, {40, 30}, {0, 30, -0.25}};
    DxfDrawing lw, r12("9\n$ACADVER\n1\nAC1009\n");
    lw.lwpolyline("BERM", "10", shape, true);
    r12.polyline("BERM", "11", shape, true);
    const CadOutlines a = parse(lw), b = parse(r12);
    REQUIRE(a.outlines.size() == 1);
    REQUIRE(b.outlines.size() == 1);
    CHECK(b.problems.empty());
    CHECK(b.outlines[0].source.handle == "11");
    CHECK(b.outlines[0].source.entity_type == "POLYLINE");
    CHECK(a.outlines[0].vertices == b.outlines[0].vertices);
    // A bulge of 0.5 turns 4 atan(0.5) = 106.3 degrees: more than the straight 4 corners.
    CHECK(a.outlines[0].vertices.size() > 4);
}

TEST_CASE("a circle becomes a polygon on it within 0.05 m; the last vertex on the first closes a polyline") {
    DxfDrawing drawing;
    drawing.circle("STOCKPILES", "C1", -50.0, 80.0, 12.0);
    drawing.lwpolyline("PAD", "C2", {{0, 0}, {10, 0}, {10, 10}, {0, 0}}, false);  // drawn closed by hand
    const CadOutlines read = parse(drawing);
    CHECK(read.problems.empty());
    REQUIRE(read.outlines.size() == 2);
    const Polygon& circle = read.outlines[0].vertices;
    for (std::size_t i = 0; i < circle.size(); ++i) {
        CHECK(std::fabs(std::hypot(circle[i].x_m + 50.0, circle[i].y_m - 80.0) - 12.0) <= 1e-9);
        CHECK(sagitta_m(circle[i], circle[(i + 1) % circle.size()], {-50.0, 80.0}, 12.0) <= kArcSagittaM + 1e-12);
    }
    CHECK(read.outlines[1].vertices == Polygon{{0, 0}, {10, 0}, {10, 10}});
}

TEST_CASE("bad outlines are reported with their layer and handle; the good ones still come in") {
    DxfDrawing drawing;
    drawing.lwpolyline("BERMS", "2A", {{0, 0}, {10, 0}, {10, 10}}, false);
    drawing.lwpolyline("BERMS", "2B", {{0, 0}, {10, 10}, {10, 0}, {0, 10}}, true);  // a bow tie
    drawing.lwpolyline("STOCKPILE", "2C", {{0, 0}, {10, 0}}, true);
    drawing.raw("0\nLWPOLYLINE\n5\n2D\n8\nSTOCKPILE\n90\n3\n70\n1\n10\n0\n20\nabc\n10\n5\n20\n0\n10\n5\n20\n5\n");
    drawing.polyline("OLD", "", {{0, 0}, {5, 0}, {5, 5}}, false);
    drawing.lwpolyline("BUILDING", "2E", {{100, 100}, {120, 100}, {120, 130}}, true);
    const CadOutlines read = parse(drawing);
    REQUIRE(read.outlines.size() == 1);
    CHECK(read.outlines[0].source.handle == "2E");
    REQUIRE(read.problems.size() == 5);
    CHECK(problem_text(read, 0) == "layer BERMS, LWPOLYLINE 2A: not closed: its ends are 14.142 m apart");
    CHECK(problem_text(read, 1) == "layer BERMS, LWPOLYLINE 2B: crosses itself: edges 0-1 and 2-3 cross");
    CHECK(problem_text(read, 2) == "layer STOCKPILE, LWPOLYLINE 2C: fewer than 3 vertices (2)");
    CHECK(problem_text(read, 3) ==
          "layer STOCKPILE, LWPOLYLINE 2D: a coordinate that is not a finite number (group 20: \"abc\")");
    // Without a handle, the entity's place in the drawing.
    CHECK(problem_text(read, 4) == "layer OLD, POLYLINE entity 5: not closed: its ends are 7.071 m apart");
}

TEST_CASE("outlines dxflib would be misled by are refused one by one, with bounded work") {
    DxfDrawing drawing;
    // A vertex count that would size dxflib's buffer at 32 GB.
    drawing.raw("0\nLWPOLYLINE\n5\n3A\n8\nA\n90\n1000000000\n70\n1\n10\n0\n20\n0\n10\n1\n20\n0\n10\n1\n20\n1\n");
    // A bulge before the first vertex, which dxflib writes before its buffer.
    drawing.raw("0\nLWPOLYLINE\n5\n3B\n8\nA\n90\n3\n70\n1\n42\n1\n10\n0\n20\n0\n10\n1\n20\n0\n10\n1\n20\n1\n");
    // A count of 2 with 3 vertices: dxflib would keep overwriting the last.
    drawing.raw("0\nLWPOLYLINE\n5\n3C\n8\nA\n90\n2\n70\n1\n10\n0\n20\n0\n10\n1\n20\n0\n10\n1\n20\n1\n");
    std::vector<DxfVertex> many;
    for (int i = 0; i < 1200; ++i) many.push_back({std::cos(i * 0.005), std::sin(i * 0.005)});
    drawing.lwpolyline("A", "3D", many, true);
    // A circle so large its chords would pass the vertex limit.
    drawing.circle("A", "3E", 0, 0, 1e6);
    drawing.lwpolyline("A", "3F", {{0, 0}, {1, 0}, {1, 1}}, true);
    const CadOutlines read = parse(drawing);
    REQUIRE(read.outlines.size() == 1);
    CHECK(read.outlines[0].source.handle == "3F");
    REQUIRE(read.problems.size() == 5);
    CHECK(problem_text(read, 0) == "layer A, LWPOLYLINE 3A: says it has 1000000000 vertices (group 90) but has 3");
    CHECK(problem_text(read, 1) == "layer A, LWPOLYLINE 3B: a bulge or coordinate before its first vertex");
    CHECK(problem_text(read, 2) == "layer A, LWPOLYLINE 3C: says it has 2 vertices (group 90) but has 3");
    CHECK(problem_text(read, 3) == "layer A, LWPOLYLINE 3D: more than 1000 vertices, the most an outline may have");
    CHECK(problem_text(read, 4) ==
          "layer A, CIRCLE 3E: more than 1000 vertices once its arcs are drawn as chords within 0.050 m, the most an "
          "outline may have");
}

TEST_CASE("at most 1000 outlines are read from a drawing; the rest are said to be left") {
    DxfDrawing drawing;
    for (std::size_t i = 0; i < kMaxDxfOutlines + 3; ++i)
        drawing.lwpolyline("ROCKS", std::to_string(100 + i), {{0, 0}, {1, 0}, {1, 1}}, true);
    const CadOutlines read = parse(drawing);
    CHECK(read.outlines.size() == kMaxDxfOutlines);
    REQUIRE(read.problems.size() == 1);
    CHECK(problem_text(read) ==
          "layer ROCKS, LWPOLYLINE 1100: not read, nor the 2 after it: at most 1000 outlines are read from a drawing");
}

TEST_CASE("a POLYLINE cut off before its SEQEND is reported") {
    DxfDrawing drawing;
    drawing.raw("0\nPOLYLINE\n5\n7A\n8\nPAD\n66\n1\n70\n1\n0\nVERTEX\n10\n0\n20\n0\n0\nVERTEX\n10\n5\n20\n0\n");
    drawing.circle("PAD", "7B", 0, 0, 3);
    const CadOutlines read = parse(drawing);
    CHECK(read.outlines.size() == 1);
    CHECK(problem_text(read) == "layer PAD, POLYLINE 7A: ends without its SEQEND");
}

TEST_CASE("the chord count is bounded for huge radii and degenerate arcs") {
    CHECK(arc_chord_count(1e300, 1e-160, 1001) == 1);  // a sagitta far below 0.05 m: one chord
    CHECK(arc_chord_count(1e300, 1.0, 1001) == 1001);
    CHECK(arc_chord_count(1e12, 6.0, 1001) == 1001);
    CHECK(arc_chord_count(0.0, 3.0, 1001) == 1);
    CHECK(arc_chord_count(NAN, 3.0, 1001) == 1);
    CHECK(arc_chord_count(10.0, INFINITY, 1001) == 1);
    CHECK(arc_chord_count(10.0, 3.0, 0) == 1);
    for (const double radius_m : {0.01, 0.1, 1.0, 28.4, 1000.0, 9000.0}) {
        for (const double sweep_rad : {0.01, 1.0, M_PI, 6.28}) {
            const std::size_t n = arc_chord_count(radius_m, sweep_rad, 100000);
            CAPTURE(radius_m);
            CAPTURE(sweep_rad);
            CHECK(radius_m * (1.0 - std::cos(sweep_rad / (2.0 * static_cast<double>(n)))) <= kArcSagittaM + 1e-12);
            if (n > 1) CHECK(radius_m * (1.0 - std::cos(sweep_rad / (2.0 * static_cast<double>(n - 1)))) > kArcSagittaM);
        }
    }
}

TEST_CASE("a bulge huge or tiny stays bounded; a mirrored entity reads in plan") {
    DxfDrawing drawing;
    drawing.lwpolyline("A", "1", {{0, 0, 1e200}, {1, 0}, {1, 1}}, true);
    drawing.lwpolyline("A", "2", {{0, 0, 1e-300}, {10, 0}, {10, 10}}, true);
    drawing.lwpolyline("A", "3", {{0, 0}, {10, 0}, {10, 10}}, true, "210\n0\n220\n0\n230\n-1\n");
    const CadOutlines read = parse(drawing);
    REQUIRE(read.problems.size() == 1);
    CHECK(read.problems[0].source.handle == "1");
    REQUIRE(read.outlines.size() == 2);
    CHECK(read.outlines[0].vertices == Polygon{{0, 0}, {10, 0}, {10, 10}});
    CHECK(read.outlines[1].vertices == Polygon{{-0.0, 0}, {-10, 0}, {-10, 10}});
}

TEST_CASE("only the layers asked for are read, in any case; paper space and blocks are not the site") {
    DxfDrawing drawing;
    drawing.lwpolyline("Stockpile", "1", {{0, 0}, {1, 0}, {1, 1}}, true);
    drawing.lwpolyline("CONTOURS", "2", {{0, 0}, {1, 0}, {1, 1}}, false);
    drawing.lwpolyline("STOCKPILE", "3", {{0, 0}, {1, 0}, {1, 1}}, true, "67\n1\n");
    const CadOutlines read = parse(drawing, {{"STOCKPILE"}});
    CHECK(read.problems.empty());
    REQUIRE(read.outlines.size() == 1);
    CHECK(read.outlines[0].source.handle == "1");
    CHECK(parse(drawing).problems.size() == 1);  // the contour, when every layer is read

    const std::string blocks = "0\nSECTION\n2\nBLOCKS\n0\nBLOCK\n8\n0\n2\nTREE\n0\nLWPOLYLINE\n8\nA\n90\n3\n70\n1\n"
                               "10\n0\n20\n0\n10\n1\n20\n0\n10\n1\n20\n1\n0\nENDBLK\n0\nENDSEC\n";
    const CadOutlines none = parse_dxf_outlines(blocks + DxfDrawing().text(), "site.dxf");
    CHECK(none.outlines.empty());
}

namespace {

std::vector<std::string> notes_of(const CadOutlines& read, const BarrierImportOptions& options = {}) {
    return ignored_entity_notes(read, options).lines;
}

}  // namespace

TEST_CASE("entities that are not outlines are told of with their layer and handle, not dropped unsaid") {
    DxfDrawing drawing;
    drawing.raw("0\nXLINE\n5\n2A\n8\nBarriers\n10\n0\n20\n0\n30\n0\n11\n1\n21\n0\n31\n0\n");
    drawing.raw("0\nMLINE\n5\n2B\n8\nBarriers\n");
    drawing.raw("0\nDIMENSION\n5\n2C\n8\nBarriers\n2\n*D1\n");
    drawing.raw("0\nRAY\n5\n2D\n8\nBarriers\n10\n0\n20\n0\n11\n1\n21\n0\n");
    // A block reference with an attribute: the ATTRIB and its SEQEND belong
    // to it. Its block is not in the drawing: that is a problem, not a tally.
    drawing.raw("0\nINSERT\n5\n2E\n8\nBarriers\n66\n1\n2\nCRUSHER\n10\n50\n20\n50\n30\n0\n"
                "0\nATTRIB\n5\n2F\n8\nBarriers\n1\nC1\n2\nTAG\n0\nSEQEND\n5\n30\n8\nBarriers\n");
    drawing.raw("0\nHATCH\n5\n31\n8\nStockpile\n2\nSOLID\n70\n1\n");
    drawing.raw("0\n3DFACE\n5\n32\n8\nStockpile\n10\n0\n20\n0\n30\n0\n11\n1\n21\n0\n31\n0\n12\n1\n22\n1\n32\n0\n");
    drawing.raw("0\nSOLID\n5\n33\n8\nStockpile\n10\n0\n20\n0\n11\n1\n21\n0\n12\n1\n22\n1\n");
    drawing.raw("0\nTEXT\n8\nStockpile\n10\n0\n20\n0\n40\n2.5\n1\nROM PAD\n");  // no handle: its place
    drawing.raw("0\nMTEXT\n5\n36\n8\nStockpile\n10\n0\n20\n0\n1\nNOTE\n");
    drawing.lwpolyline("Stockpile", "34", {{0, 0}, {10, 0}, {10, 10}}, true);
    drawing.raw("0\nHATCH\n5\n35\n8\nBarriers\n67\n1\n");  // paper space: not the site
    const CadOutlines read = parse(drawing);
    REQUIRE(read.outlines.size() == 1);
    REQUIRE(read.problems.size() == 1);
    CHECK(problem_text(read) == "layer Barriers, INSERT 2E: places block \"CRUSHER\", which the drawing does not define");
    REQUIRE(read.ignored.size() == 9);
    CHECK(read.ignored[0].layer == "Barriers");
    CHECK(read.ignored[0].entity_type == "XLINE");
    CHECK(read.ignored[0].count == 1);
    CHECK(read.ignored_unsorted == 0);

    const IgnoredEntityNotes notes = ignored_entity_notes(read, {});
    CHECK(notes.entities == 9);
    const std::string instead = "draw barriers as closed polylines, or as lines and arcs that meet end to end";
    CHECK(notes.lines == std::vector<std::string>{
                             "layer Barriers, XLINE 2A: an endless construction line, not an outline",
                             "layer Barriers, MLINE 2B: a multiline, not read; explode it in CAD, or " + instead,
                             "layer Barriers, DIMENSION 2C: not an outline, not read",
                             "layer Barriers, RAY 2D: an endless construction line, not an outline",
                             "layer Stockpile, HATCH 31: a fill, not read; " + instead,
                             "layer Stockpile, 3DFACE 32: a fill, not read; " + instead,
                             "layer Stockpile, SOLID 33: a fill, not read; " + instead,
                             "layer Stockpile, TEXT entity 11: not an outline, not read",
                             "and 1 more entity of 1 other type, not outlines, not read",
                         });
    // Only the layers the import reads.
    BarrierImportOptions stockpile;
    stockpile.barrier_layer = "STOCKPILE";
    CHECK(notes_of(read, stockpile) ==
          std::vector<std::string>{"layer Stockpile, HATCH 31: a fill, not read; " + instead,
                                   "layer Stockpile, 3DFACE 32: a fill, not read; " + instead,
                                   "layer Stockpile, SOLID 33: a fill, not read; " + instead,
                                   "layer Stockpile, TEXT entity 11: not an outline, not read",
                                   "layer Stockpile, MTEXT 36: not an outline, not read"});
    // A reader told of one layer tallies nothing else.
    CHECK(parse(drawing, {{"Stockpile"}}).ignored.size() == 5);
}

TEST_CASE("many entities not read are told in a few lines: the first of each type, then how many more and where") {
    DxfDrawing drawing;
    drawing.label("Trees", "1");
    for (int i = 0; i < 300; ++i) drawing.label("Barriers", std::to_string(100 + i));
    for (int i = 0; i < 14; ++i) drawing.label("Contours", "");
    drawing.raw("0\nHATCH\n5\nB1\n8\nBarriers\n");
    drawing.raw("0\nHATCH\n5\nB2\n8\nBarriers\n");
    const CadOutlines read = parse(drawing);
    // The tally keeps the first few of each layer and type, not every entity.
    REQUIRE(read.ignored.size() == 4);
    CHECK(read.ignored[1].count == 300);
    CHECK(read.ignored[1].first.size() == kCadIgnoredListed);
    const IgnoredEntityNotes notes = ignored_entity_notes(read, {});
    CHECK(notes.entities == 317);
    const std::string fill = "a fill, not read; draw barriers as closed polylines, or as lines and arcs that meet end to end";
    CHECK(notes.lines == std::vector<std::string>{
                             "layer Trees, TEXT 1: not an outline, not read",
                             "layer Barriers, TEXT 100: not an outline, not read",
                             "layer Barriers, TEXT 101: not an outline, not read",
                             "and 312 more TEXTs on layers Barriers and Contours, not read",
                             "layer Barriers, HATCH B1: " + fill,
                             "layer Barriers, HATCH B2: " + fill,
                         });
    BarrierImportOptions contours;
    contours.barrier_layer = "Contours";
    CHECK(notes_of(read, contours) ==
          std::vector<std::string>{"layer Contours, TEXT entity 302: not an outline, not read",
                                   "layer Contours, TEXT entity 303: not an outline, not read",
                                   "layer Contours, TEXT entity 304: not an outline, not read",
                                   "and 11 more TEXTs on layer Contours, not read"});
}

TEST_CASE("the tally of entities not read is bounded however many layers a drawing has") {
    DxfDrawing drawing;
    const std::size_t layers = 1003;
    for (std::size_t i = 0; i < layers; ++i) drawing.label("L" + std::to_string(i), "");
    const CadOutlines read = parse(drawing);
    CHECK(read.ignored.size() == 1000);
    CHECK(read.ignored_unsorted == 3);
    const IgnoredEntityNotes notes = ignored_entity_notes(read, {});
    CHECK(notes.entities == layers);
    CHECK(notes.lines == std::vector<std::string>{
                             "layer L0, TEXT entity 1: not an outline, not read",
                             "layer L1, TEXT entity 2: not an outline, not read",
                             "layer L2, TEXT entity 3: not an outline, not read",
                             "and 997 more TEXTs on layers L3, L4, L5 and 994 more, not read",
                             "and 3 more entities, not outlines, not read: the drawing has too many layers to tell "
                             "them by",
                         });
}

TEST_CASE("a file that is not a DXF drawing, or cannot be read, says so with its name") {
    TempDir dir;
    const auto error_of = [](const std::string& path) {
        try {
            read_dxf_outlines(path);
        } catch (const DxfError& error) {
            return std::string(error.what());
        }
        return std::string("no error");
    };
    const std::string missing = dir.file("missing.dxf");
    CHECK(error_of(missing) == missing + ": cannot open file: No such file or directory");
    CHECK(error_of(dir.path().string()) == dir.path().string() + ": cannot read file: Is a directory");
    const std::string empty = dir.write("empty.dxf", "");
    CHECK(error_of(empty) == empty + ": the file is empty, not a DXF drawing");
    const std::string json = dir.write("site.dxf", "{\"haulpath_project\": 1}\n");
    CHECK(error_of(json) == json + ": not a DXF drawing: it does not begin with a group code");
    const std::string png = dir.write("image.dxf", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
    CHECK(error_of(png) == png + ": not a DXF drawing: it does not begin with a group code");
    const std::string binary = dir.write("binary.dxf", std::string("AutoCAD Binary DXF\r\n\x1a\0", 22));
    CHECK(error_of(binary) == binary + ": a binary DXF; save the drawing as an ASCII DXF");
    const std::string text = DxfDrawing().lwpolyline("A", "1", {{0, 0}, {1, 0}, {1, 1}}, true).text();
    const std::string cut = dir.write("cut.dxf", text.substr(0, text.size() / 2));
    CHECK(error_of(cut).rfind(cut + ": ", 0) == 0);
    CHECK(error_of(cut).find("cut short") != std::string::npos);
    const std::string garbled = dir.write("garbled.dxf", "0\nSECTION\n2\nENTITIES\nten\nx\n0\nEOF\n");
    CHECK(error_of(garbled) == garbled + ": line 5: expected a group code, got \"ten\"");
    const std::string atoms = dir.write("atoms.dxf", DxfDrawing("9\n$INSUNITS\n70\n11\n").text());
    CHECK(error_of(atoms) == atoms + ": the drawing's units are unit code 11 ($INSUNITS 11), not a length a site plan "
                                     "is drawn in; save it in metres, millimetres or feet");
    const std::string late =
        dir.write("late.dxf", [] {
            const std::string entities = DxfDrawing().circle("A", "1", 0, 0, 5).text();
            return entities.substr(0, entities.size() - 6) + "0\nSECTION\n2\nHEADER\n9\n$INSUNITS\n70\n4\n0\nENDSEC\n0\nEOF\n";
        }());
    CHECK(error_of(late) == late + ": the drawing states its units ($INSUNITS) after its entities, not in its header "
                                   "before them");
    const std::string metres = dir.write("m.dxf", DxfDrawing("9\n$INSUNITS\n70\n6\n").circle("A", "1", 0, 0, 5).text());
    CHECK(read_dxf_outlines(metres).outlines.size() == 1);
    // CR LF line ends, as Windows CAD writes them.
    std::string crlf;
    for (const char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    CHECK(read_dxf_outlines(dir.write("crlf.dxf", crlf)).outlines.size() == 1);
    CHECK_THROWS_WITH_AS(parse_dxf_outlines(std::string(kMaxDxfFileBytes + 1, ' '), "big.dxf"),
                         "big.dxf: larger than 64 MiB, the most a drawing may be", DxfError);
}

TEST_CASE("a drawing in millimetres, feet or US survey feet comes in as metres, and the import says so") {
    const TempDir dir;
    // A shed 10 m square drawn in millimetres, with a round tank of 2 m
    // radius beside it; the same in feet; a circle in US survey feet.
    const std::string mm = dir.write(
        "mm.dxf", DxfDrawing("9\n$INSUNITS\n70\n4\n")
                      .lwpolyline("SHED", "1", {{0, 0}, {10000, 0}, {10000, 10000}, {0, 10000}}, true)
                      .circle("TANK", "2", 20000, 5000, 2000)
                      .text());
    const CadOutlines in_mm = read_dxf_outlines(mm);
    REQUIRE(in_mm.outlines.size() == 2);
    CHECK(in_mm.outlines[0].vertices[2] == Vec2{10.0, 10.0});
    CHECK(in_mm.units == "drawn in millimetres ($INSUNITS 4), read as metres: each length times 0.001");
    // The tank's chords are within the sagitta of a 2 m circle, not a 2000 m one.
    const Polygon& tank = in_mm.outlines[1].vertices;
    for (const Vec2& v : tank) CHECK(std::fabs(norm(v - Vec2{20.0, 5.0}) - 2.0) < 1e-9);
    CHECK(tank.size() == arc_chord_count(2.0, 2.0 * kPi, 10000));

    const std::string ft = dir.write(
        "ft.dxf", DxfDrawing("9\n$INSUNITS\n70\n2\n").lwpolyline("SHED", "1", {{0, 0}, {100, 0}, {100, 50}}, true).text());
    const CadOutlines in_ft = read_dxf_outlines(ft);
    REQUIRE(in_ft.outlines.size() == 1);
    CHECK(in_ft.outlines[0].vertices[1].x_m == doctest::Approx(30.48).epsilon(1e-15));
    CHECK(in_ft.outlines[0].vertices[2].y_m == doctest::Approx(15.24).epsilon(1e-15));

    const std::string survey =
        dir.write("survey.dxf", DxfDrawing("9\n$INSUNITS\n70\n21\n").circle("TANK", "1", 3937, 0, 3937).text());
    const CadOutlines in_survey = read_dxf_outlines(survey);
    REQUIRE(in_survey.outlines.size() == 1);
    CHECK(in_survey.outlines[0].vertices[0].x_m == doctest::Approx(2400.0).epsilon(1e-15));
    CHECK(in_survey.units.find("US survey feet") != std::string::npos);

    // Metres, or no unit said: nothing to tell.
    CHECK(read_dxf_outlines(dir.write("none.dxf", DxfDrawing().circle("A", "1", 0, 0, 5).text())).units.empty());
}

// ---------------------------------------------------------------- into a scene

namespace {

CadSource polyline_source(const std::string& layer, const std::string& handle) {
    CadSource source;
    source.layer = layer;
    source.handle = handle;
    source.entity_type = "LWPOLYLINE";
    return source;
}

CadOutline square(const std::string& layer, const std::string& handle, double x_m) {
    CadOutline outline;
    outline.source = polyline_source(layer, handle);
    outline.vertices = {{x_m, 0}, {x_m + 5, 0}, {x_m + 5, 5}, {x_m, 5}};
    return outline;
}

std::vector<std::string> names(const Scene& scene) {
    std::vector<std::string> found;
    for (const Barrier& barrier : scene.barriers) found.push_back(barrier.name);
    return found;
}

}  // namespace

TEST_CASE("barriers are named after their layer, numbered when several, kinds from the layer's name") {
    Scene scene;
    scene.barriers.push_back({"Crusher", BarrierKind::Building, {{0, 0}, {1, 0}, {1, 1}}});
    CadOutlines drawing;
    drawing.outlines = {square("STOCKPILE", "1", 0), square("Main building", "2", 10), square("STOCKPILE", "3", 20),
                        square("ROM berm", "4", 30), square("Trees", "5", 40)};
    const BarrierImportSummary summary = import_barriers(scene, drawing, {});
    CHECK(summary.barriers_added == 5);
    CHECK(summary.barriers_replaced == 0);
    CHECK_FALSE(summary.boundary_set);
    CHECK(names(scene) ==
          std::vector<std::string>{"Crusher", "STOCKPILE 1", "STOCKPILE 2", "Main building", "ROM berm", "Trees"});
    CHECK(scene.barriers[1].kind == BarrierKind::Stockpile);
    CHECK(scene.barriers[3].kind == BarrierKind::Building);
    CHECK(scene.barriers[4].kind == BarrierKind::Berm);
    CHECK(scene.barriers[5].kind == BarrierKind::Other);
    CHECK(scene.barriers[2].vertices == drawing.outlines[2].vertices);

    // The same drawing again replaces what it gave, and keeps what it did not.
    const BarrierImportSummary again = import_barriers(scene, drawing, {});
    CHECK(again.barriers_replaced == 5);
    CHECK(names(scene) ==
          std::vector<std::string>{"Crusher", "STOCKPILE 1", "STOCKPILE 2", "Main building", "ROM berm", "Trees"});
    // One layer alone replaces that layer's barriers only.
    CadOutlines one;
    one.outlines = {square("stockpile", "9", 50)};
    BarrierImportOptions options;
    options.barrier_layer = "STOCKPILE";
    CHECK(import_barriers(scene, one, options).barriers_replaced == 2);
    CHECK(names(scene) == std::vector<std::string>{"Crusher", "Main building", "ROM berm", "Trees", "stockpile"});
}

TEST_CASE("a name in use takes the next number; a long layer name is cut to the name limit") {
    Scene scene;
    scene.barriers.push_back({"PAD 2x", BarrierKind::Other, {{0, 0}, {1, 0}, {1, 1}}});
    CadOutlines drawing;
    const std::string long_layer(300, 'L');
    drawing.outlines = {square(long_layer, "1", 0), square(long_layer, "2", 10)};
    import_barriers(scene, drawing, {});
    REQUIRE(scene.barriers.size() == 3);
    CHECK(scene.barriers[1].name.size() <= limits::kMaxNameBytes);
    CHECK(scene.barriers[1].name.substr(scene.barriers[1].name.size() - 2) == " 1");
    CHECK(scene.barriers[0].name == "PAD 2x");  // not a name an import gives
}

TEST_CASE("the boundary layer must hold exactly one closed outline") {
    CadOutlines drawing;
    drawing.outlines = {square("PAD", "1", 0), square("ROCKS", "2", 10), square("ROCKS", "3", 20)};
    drawing.problems = {{polyline_source("EDGE", "4"), "not closed"}};
    Scene scene;
    BarrierImportOptions options;
    options.boundary_layer = "pad";
    const BarrierImportSummary summary = import_barriers(scene, drawing, options);
    CHECK(summary.boundary_set);
    REQUIRE(scene.site.boundary);
    CHECK(*scene.site.boundary == drawing.outlines[0].vertices);
    CHECK(names(scene) == std::vector<std::string>{"ROCKS 1", "ROCKS 2"});
    REQUIRE(summary.problems.size() == 1);

    const Scene before = scene;
    options.boundary_layer = "ROCKS";
    CHECK_THROWS_WITH_AS(import_barriers(scene, drawing, options),
                         "layer ROCKS: 2 closed outlines; the boundary must be exactly one", BarrierImportError);
    options.boundary_layer = "LEASE";
    CHECK_THROWS_WITH_AS(import_barriers(scene, drawing, options), "layer LEASE: no closed outline for the boundary",
                         BarrierImportError);
    options.boundary_layer = "EDGE";
    CHECK_THROWS_WITH_AS(import_barriers(scene, drawing, options),
                         "layer EDGE: 1 outline has a problem; the boundary must be exactly one closed outline",
                         BarrierImportError);
    options.boundary_layer = "PAD";
    options.barrier_layer = "Pad";
    CHECK_THROWS_AS(import_barriers(scene, drawing, options), BarrierImportError);
    options.boundary_layer.reset();
    options.barrier_layer = "EDGE";
    CHECK_THROWS_WITH_AS(import_barriers(scene, drawing, options),
                         "layer EDGE: no closed outline to import (see the problems above)", BarrierImportError);
    CHECK(scene == before);  // every refusal left it as it was
    CHECK_THROWS_WITH_AS(import_barriers(scene, CadOutlines{}, {}), "no closed outline to import", BarrierImportError);
}

TEST_CASE("an import tells of the entities not read on its layers, which do not stop a boundary") {
    DxfDrawing drawing;
    drawing.lwpolyline("PAD", "1", {{-100, -100}, {100, -100}, {100, 100}, {-100, 100}}, true);
    drawing.label("PAD", "2");  // the pad's name, written on the boundary's layer
    drawing.lwpolyline("ROCKS", "3", {{0, 0}, {5, 0}, {5, 5}}, true);
    drawing.line("Barriers", "4", 0, 0, 10, 0);
    drawing.line("Barriers", "5", 10, 0, 10, 10);
    const CadOutlines read = parse(drawing);
    Scene scene;
    BarrierImportOptions options;
    options.boundary_layer = "PAD";
    const BarrierImportSummary summary = import_barriers(scene, read, options);
    CHECK(summary.boundary_set);
    CHECK(summary.barriers_added == 1);
    CHECK(summary.entities_not_read == 1);
    CHECK(summary.notes == std::vector<std::string>{"layer PAD, TEXT 2: not an outline, not read"});
    // Two lines meeting at a corner do not close: told with their gap.
    REQUIRE(summary.problems.size() == 1);
    CHECK(summary.problems[0].text() ==
          "layer Barriers, LINE 4 joined to LINE 5: not closed: its ends are 14.142 m apart");
    // A layer of lines that do not close gives nothing, and says where to look.
    BarrierImportOptions lines;
    lines.barrier_layer = "BARRIERS";
    CHECK_THROWS_WITH_AS(import_barriers(scene, read, lines),
                         "layer BARRIERS: no closed outline to import (see the problems above)", BarrierImportError);
    // A line left open on the boundary's layer may be the boundary drawn
    // with a gap: the boundary is not guessed.
    drawing.line("PAD", "6", -100, 0, 100, 0);
    CHECK_THROWS_WITH_AS(import_barriers(scene, parse(drawing), options),
                         "layer PAD: 1 outline has a problem; the boundary must be exactly one closed outline",
                         BarrierImportError);
}

TEST_CASE("an import that would pass the barrier limit is refused whole") {
    Scene scene;
    CadOutlines drawing;
    for (std::size_t i = 0; i <= limits::kMaxBarriers; ++i) drawing.outlines.push_back(square("ROCK", std::to_string(i), 10.0 * i));
    CHECK_THROWS_WITH_AS(import_barriers(scene, drawing, {}),
                         "the drawing's outlines would make 501 barriers; a project holds at most 500", BarrierImportError);
    CHECK(scene.barriers.empty());
    drawing.outlines.pop_back();
    CHECK(import_barriers(scene, drawing, {}).barriers_added == limits::kMaxBarriers);
}

TEST_CASE("the layout drawing Haulpath exports gives back its barriers and boundary, not its paths") {
    const Scene demo = load_project(std::string(HAULPATH_ASSETS_DIR) + "/demo/demo.json").scene;
    REQUIRE(demo.barriers.size() == 4);
    REQUIRE(demo.site.boundary);
    const CadOutlines drawing = parse_dxf_outlines(export_dxf(demo, solve(demo)), "layout.dxf", {});
    // The drawing holds far more closed outlines than barriers: envelopes, the
    // turntable circles, the crossing markers.
    REQUIRE(drawing.outlines.size() > 10);

    // Into the site with its barriers and boundary taken away: exactly them again.
    Scene bare = demo;
    bare.barriers.clear();
    bare.site.boundary.reset();
    BarrierImportOptions options;
    options.boundary_layer = "BOUNDARY";
    const BarrierImportSummary summary = import_barriers(bare, drawing, options);
    CHECK(summary.barriers_added == 4);
    CHECK(summary.boundary_set);
    REQUIRE(bare.barriers.size() == 4);
    const auto near = [](const Polygon& a, const Polygon& b) {
        if (a.size() != b.size()) return false;
        for (std::size_t i = 0; i < a.size(); ++i)
            if (std::fabs(a[i].x_m - b[i].x_m) > 1e-6 || std::fabs(a[i].y_m - b[i].y_m) > 1e-6) return false;
        return true;
    };
    for (std::size_t i = 0; i < 4; ++i) CHECK(near(bare.barriers[i].vertices, demo.barriers[i].vertices));
    CHECK(near(*bare.site.boundary, *demo.site.boundary));

    // Into the site itself: nothing added twice.
    Scene again = demo;
    const BarrierImportSummary second = import_barriers(again, drawing, options);
    CHECK(second.barriers_added == 0);
    CHECK(second.barriers_already_there == 4);
    CHECK(again.barriers == demo.barriers);
}

TEST_CASE("the layers the layout drawing writes worked-out geometry on are known in any case") {
    CHECK(is_layout_output_layer("POINTS"));
    CHECK(is_layout_output_layer("crossings"));
    CHECK(is_layout_output_layer("GROUND-TURNTABLE"));
    CHECK(is_layout_output_layer("ground-reverse"));
    CHECK(is_layout_output_layer(dxf_layer_name("West pit", "Front", "turntable")));
    CHECK(is_layout_output_layer(dxf_envelope_layer_name("W", "R2", "reverse")));
    CHECK(is_layout_output_layer("west-front-Reverse-envelope"));
    CHECK_FALSE(is_layout_output_layer("BARRIERS"));
    CHECK_FALSE(is_layout_output_layer("BOUNDARY"));
    CHECK_FALSE(is_layout_output_layer("STOCKPILE"));
    CHECK_FALSE(is_layout_output_layer("BERM-REVERSE"));   // one name, not a pair and a dump
    CHECK_FALSE(is_layout_output_layer("-X-TURNTABLE"));
    CHECK_FALSE(is_layout_output_layer("TURNTABLE"));
    CHECK_FALSE(is_layout_output_layer("ENVELOPE"));
    // Named on purpose, such a layer is read like any other.
    DxfDrawing drawing;
    drawing.lwpolyline("A-B-TURNTABLE", "2A", {{0, 0}, {4, 0}, {4, 3}, {0, 3}}, true);
    Scene scene;
    CHECK_THROWS_WITH_AS(import_barriers(scene, parse(drawing), {}), "no closed outline to import", BarrierImportError);
    BarrierImportOptions named;
    named.barrier_layer = "A-B-TURNTABLE";
    CHECK(import_barriers(scene, parse(drawing), named).barriers_added == 1);
}
