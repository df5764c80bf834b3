// A site in a survey grid (eastings in the hundreds of thousands of metres,
// northings in the millions): the demo moved there opens, solves and writes
// every output in the grid, with the figures of the demo where it was.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haulpath/io/project_file.h"
#include "haulpath/report/dxf_export.h"
#include "haulpath/report/results_csv.h"
#include "haulpath/report/results_json.h"
#include "haulpath/scene/barrier_import.h"
#include "haulpath/scene/site_grid.h"
#include "haulpath/scene/solve.h"
#include "test_files.h"

using namespace haulpath;
using haulpath::test::kDemo;
using Json = nlohmann::json;

namespace {

// The shift of the issue that asked for grids: an MGA zone's coordinates.
const Vec2 kShift{652341.5, 7483120.25};

std::string demo_dir() { return kDemo.substr(0, kDemo.find_last_of('/')); }

Json demo_json() {
    std::ifstream in(kDemo);
    std::stringstream text;
    text << in.rdbuf();
    return Json::parse(text.str());
}

// Every position of the file (an object with "x_m" and "y_m": points, poses,
// vertices) moved by `by`, as a hand would move it.
void shift_positions(Json& value, Vec2 by) {
    if (value.is_array()) {
        for (Json& item : value) shift_positions(item, by);
        return;
    }
    if (!value.is_object()) return;
    if (value.contains("x_m") && value.contains("y_m") && value["x_m"].is_number() && value["y_m"].is_number()) {
        value["x_m"] = value["x_m"].get<double>() + by.x_m;
        value["y_m"] = value["y_m"].get<double>() + by.y_m;
    }
    for (auto& item : value.items()) shift_positions(item.value(), by);
}

// The demo in the grid, stating its origin at the shift: the image's origin
// pixel is then where the demo has it.
std::string shifted_with_origin() {
    Json demo = demo_json();
    shift_positions(demo, kShift);
    demo["site"]["origin"] = {{"x_m", kShift.x_m}, {"y_m", kShift.y_m}};
    return demo.dump(2);
}

double metres_per_pixel(const Json& calibration) {
    const Json& a = calibration["point_a"];
    const Json& b = calibration["point_b"];
    return calibration["distance_m"].get<double>() /
           std::hypot(b["x_px"].get<double>() - a["x_px"].get<double>(), b["y_px"].get<double>() - a["y_px"].get<double>());
}

// The demo in the grid with no origin stated: the image's origin pixel is
// then the pixel at the grid's zero, moved by the shift in pixels.
std::string shifted_without_origin() {
    Json demo = demo_json();
    shift_positions(demo, kShift);
    Json& calibration = demo["site"]["calibration"];
    const double m_per_px = metres_per_pixel(calibration);
    calibration["origin"]["x_px"] = calibration["origin"]["x_px"].get<double>() - kShift.x_m / m_per_px;
    calibration["origin"]["y_px"] = calibration["origin"]["y_px"].get<double>() + kShift.y_m / m_per_px;
    return demo.dump(2);
}

void check_same_figures(const Solution& got, const Solution& want) {
    constexpr double kWithin = 1e-6;
    REQUIRE(got.routes.size() == want.routes.size());
    for (std::size_t r = 0; r < got.routes.size(); ++r) {
        CAPTURE(want.routes[r].pair + " -> " + want.routes[r].dump);
        CHECK(got.routes[r].error == want.routes[r].error);
        for (const auto member : {&RouteResult::turntable, &RouteResult::reverse}) {
            const VariantResult& g = got.routes[r].*member;
            const VariantResult& w = want.routes[r].*member;
            CHECK(std::fabs(g.length_m - w.length_m) <= kWithin);
            CHECK(std::fabs(g.time_s - w.time_s) <= kWithin);
            CHECK(std::fabs(g.fuel_l - w.fuel_l) <= kWithin);
            CHECK(std::fabs(g.tyre_mm - w.tyre_mm) <= kWithin);
            CHECK(std::fabs(g.cost - w.cost) <= kWithin);
            CHECK(g.form == w.form);
            if (w.clearance.checked) CHECK(std::fabs(g.clearance.min_m - w.clearance.min_m) <= kWithin);
        }
    }
    CHECK(std::fabs(got.annual.cost - want.annual.cost) <= kWithin);
    CHECK(std::fabs(got.annual.time_h - want.annual.time_h) <= kWithin);
    CHECK(got.turntable_crossings.crossings.size() == want.turntable_crossings.crossings.size());
    CHECK(got.reverse_crossings.crossings.size() == want.reverse_crossings.crossings.size());
}

// Every number written at DXF group code `code` (10: x, 20: y), in order,
// but on the swept envelopes' layers: their outlines are unions worked out on
// an integer grid, whose vertices may differ by one where the paths differ
// by rounding (the figures above say the paths are the demo's).
std::vector<double> dxf_values(const std::string& dxf, int code) {
    std::vector<double> values;
    std::istringstream in(dxf);
    std::string group, value;
    std::string layer;
    while (std::getline(in, group) && std::getline(in, value)) {
        const int g = std::stoi(group);
        if (g == 8) layer = value;
        const bool envelope = layer.size() >= 9 && layer.compare(layer.size() - 9, 9, "-ENVELOPE") == 0;
        if (g == code && !envelope) values.push_back(std::stod(value));
    }
    return values;
}

// Every section's start in the results JSON, in order.
std::vector<Vec2> section_starts(const std::string& json) {
    std::vector<Vec2> starts;
    const Json results = Json::parse(json);
    for (const Json& route : results["routes"])
        for (const char* variant : {"turntable", "reverse"})
            for (const Json& section : route[variant]["sections"])
                starts.push_back({section["start"]["x_m"].get<double>(), section["start"]["y_m"].get<double>()});
    return starts;
}

}  // namespace

TEST_CASE("the demo moved into a survey grid, its origin stated: every figure the demo's, every output in the grid") {
    const LoadedProject here = load_project(kDemo);
    const LoadedProject there = parse_project(shifted_with_origin(), "mga.json", demo_dir());
    CHECK(there.scene.site.origin == kShift);
    const Solution want = solve(here.scene);
    const Solution got = solve(there.scene);
    check_same_figures(got, want);

    // The JSON's positions are the grid's: the demo's moved by the shift, to the millimetre.
    const std::vector<Vec2> starts_here = section_starts(report_json(want));
    const std::vector<Vec2> starts_there = section_starts(report_json(got));
    REQUIRE(starts_there.size() == starts_here.size());
    REQUIRE_FALSE(starts_here.empty());
    for (std::size_t i = 0; i < starts_here.size(); ++i) {
        CHECK(std::fabs(starts_there[i].x_m - (starts_here[i].x_m + kShift.x_m)) <= 1e-3);
        CHECK(std::fabs(starts_there[i].y_m - (starts_here[i].y_m + kShift.y_m)) <= 1e-3);
    }
    // So are the DXF's, every one (a polyline's own elevation point, 0 in
    // both, is not a position).
    for (const auto& [code, by] : {std::pair{10, kShift.x_m}, std::pair{20, kShift.y_m}}) {
        const std::vector<double> a = dxf_values(export_dxf(here.scene, want), code);
        const std::vector<double> b = dxf_values(export_dxf(there.scene, got), code);
        REQUIRE(a.size() == b.size());
        int positions = 0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            if (a[i] == 0.0 && b[i] == 0.0) continue;
            ++positions;
            CHECK(std::fabs(b[i] - (a[i] + by)) <= 1e-3);
        }
        CHECK(positions > 100);
    }
    // The CSV holds figures, no positions: the same as the demo's.
    CHECK(report_csv(got) == report_csv(want));
}

TEST_CASE("a survey grid's file that states no origin is worked from one near it, and saves exactly what it read") {
    const LoadedProject here = load_project(kDemo);
    const std::string text = shifted_without_origin();
    const LoadedProject there = parse_project(text, "mga.json", demo_dir());
    // Whole kilometres near the middle of its positions.
    CHECK(there.scene.site.origin == Vec2{652000.0, 7483000.0});
    CHECK(std::fabs(there.scene.dumps[0].pose.x_m - (here.scene.dumps[0].pose.x_m + 341.5)) <= 1e-9);
    // The image lies where the grid puts it, as the demo's lies on the demo.
    const Vec2 corner_here = world_from_image_pixel(here.scene.site.calibration, 0.0, 0.0);
    const Vec2 corner_there =
        grid_from_site(there.scene.site, world_from_image_pixel(there.scene.site.calibration, 0.0, 0.0));
    CHECK(std::fabs(corner_there.x_m - (corner_here.x_m + kShift.x_m)) <= 1e-6);
    CHECK(std::fabs(corner_there.y_m - (corner_here.y_m + kShift.y_m)) <= 1e-6);
    check_same_figures(solve(there.scene), solve(here.scene));

    // Saved: the origin stated, every position the file's own number.
    const Json saved = Json::parse(serialize_project(there.scene));
    const Json read = Json::parse(text);
    CHECK(saved["site"]["origin"]["x_m"].get<double>() == 652000.0);
    CHECK(saved["site"]["origin"]["y_m"].get<double>() == 7483000.0);
    CHECK(saved["dumps"][0]["x_m"].get<double>() == read["dumps"][0]["x_m"].get<double>());
    CHECK(saved["dumps"][0]["y_m"].get<double>() == read["dumps"][0]["y_m"].get<double>());
    CHECK(saved["site"]["boundary"] == read["site"]["boundary"]);
    CHECK(saved["barriers"] == read["barriers"]);
    CHECK(saved["pairs"] == read["pairs"]);
    // And that file reads back as the same scene.
    CHECK(parse_project(saved.dump(2), "again.json", demo_dir()).scene == there.scene);
}

TEST_CASE("an origin given as null is none: the file is read as one that states none") {
    Json file = Json::parse(shifted_without_origin());
    file["site"]["origin"] = nullptr;
    const LoadedProject nulled = parse_project(file.dump(), "mga.json", demo_dir());
    const LoadedProject none = parse_project(shifted_without_origin(), "mga.json", demo_dir());
    CHECK(nulled.scene.site.origin == none.scene.site.origin);
    CHECK(nulled.scene.site.calibration == none.scene.site.calibration);
}

TEST_CASE("a file in a survey grid with no site section is worked from an origin near it all the same") {
    Json file = Json::parse(shifted_without_origin());
    file.erase("site");
    file.erase("barriers");
    const LoadedProject loaded = parse_project(file.dump(), "mga.json", "");
    CHECK(loaded.scene.site.origin == Vec2{652000.0, 7483000.0});
    const Json saved = Json::parse(serialize_project(loaded.scene));
    CHECK(saved["pairs"] == file["pairs"]);
    CHECK(saved["dumps"] == file["dumps"]);
}

TEST_CASE("a site near the grid's zero keeps no origin and saves as before") {
    const LoadedProject demo = load_project(kDemo);
    CHECK(demo.scene.site.origin == Vec2{});
    CHECK(Json::parse(serialize_project(demo.scene))["site"].count("origin") == 0);
}

TEST_CASE("positions beyond the grid, or too far from the site's origin, are refused with the range") {
    Json demo = demo_json();
    demo["dumps"][0]["x_m"] = 2e8;
    CHECK_THROWS_WITH(parse_project(demo.dump(), "far.json", ""),
                      "far.json: /dumps/0/x_m: must be from -100000000 to 100000000 m, got 200000000.0");
    Json grid = Json::parse(shifted_with_origin());
    grid["dumps"][0]["y_m"] = 9483120.0;
    CHECK_THROWS_WITH(parse_project(grid.dump(), "far.json", ""),
                      "far.json: /dumps/0/y_m: must be within 1000000 m of the site's origin (y_m 7483120.25), got "
                      "9483120.0");
    grid = Json::parse(shifted_with_origin());
    grid["site"]["origin"]["x_m"] = "east";
    CHECK_THROWS_WITH(parse_project(grid.dump(), "far.json", ""), "far.json: /site/origin/x_m: expected a number, got \"east\"");
}

TEST_CASE("outlines drawn in the grid, imported into a site worked from the grid's zero, give it an origin near them") {
    Scene scene = load_project(kDemo).scene;
    // The site's own layout is near zero; a drawing of it in the grid is the
    // barriers moved by the shift.
    CadOutlines drawing;
    for (const Barrier& barrier : scene.barriers) {
        CadOutline outline;
        outline.source.layer = "BERMS";
        for (Vec2 v : barrier.vertices) outline.vertices.push_back(v + kShift);
        drawing.outlines.push_back(outline);
    }
    // The layout's own positions move into the grid first, as a planner
    // moves a sketch onto the survey.
    Scene in_grid = scene;
    in_grid.barriers.clear();
    translate_positions(in_grid, kShift);
    BarrierImportOptions options;
    options.barrier_layer = "BERMS";
    const BarrierImportSummary summary = import_barriers(in_grid, drawing, options);
    REQUIRE(summary.origin_set);
    CHECK(*summary.origin_set == in_grid.site.origin);
    CHECK(std::fabs(in_grid.site.origin.x_m - kShift.x_m) < 1000.0);
    CHECK(std::fmod(in_grid.site.origin.x_m, 1000.0) == 0.0);
    REQUIRE(in_grid.barriers.size() == scene.barriers.size());
    for (std::size_t b = 0; b < scene.barriers.size(); ++b) {
        const Vec2 got = grid_from_site(in_grid.site, in_grid.barriers[b].vertices[0]);
        const Vec2 want = scene.barriers[b].vertices[0] + kShift;
        CHECK(std::fabs(got.x_m - want.x_m) <= 1e-9);
        CHECK(std::fabs(got.y_m - want.y_m) <= 1e-9);
    }
    // The pairs and dumps stay where they were in the grid.
    CHECK(std::fabs(grid_from_site(in_grid.site, in_grid.dumps[0].pose.position()).x_m -
                    (scene.dumps[0].pose.x_m + kShift.x_m)) <= 1e-9);
}

TEST_CASE("a drawing in a survey grid beside a site that is not: refused, saying so and what to do") {
    Scene scene = load_project(kDemo).scene;
    CadOutlines drawing;
    CadOutline outline;
    outline.source.layer = "BERMS";
    outline.vertices = {kShift, kShift + Vec2{20.0, 0.0}, kShift + Vec2{20.0, 10.0}};
    drawing.outlines.push_back(outline);
    // The site's pairs and dumps are near zero, the drawing 7,000 km off:
    // no origin serves both.
    try {
        import_barriers(scene, drawing, {});
        FAIL("imported");
    } catch (const BarrierImportError& error) {
        CHECK(std::string(error.what()) ==
              "no closed outline to import: 1 outline lies more than 1000000 m from the site's origin (0.000, 0.000), "
              "as a drawing in a survey grid does beside a site that is not; place the site in the drawing's grid "
              "first (Set origin)");
    }
    // Placed in the grid first, the site takes it.
    REQUIRE_FALSE(place_in_grid(scene, scene.dumps[0].pose.position(), scene.dumps[0].pose.position() + kShift));
    const std::size_t before = scene.barriers.size();
    CHECK(import_barriers(scene, drawing, {}).barriers_added == 1);
    CHECK(scene.barriers.size() == before + 1);
}

TEST_CASE("a sketch placed in the grid by one known point: worked from whole kilometres, nothing moved on the image") {
    const Scene local = load_project(kDemo).scene;
    const Solution local_solved = solve(local);
    Scene scene = local;
    // The surveyor says the first dump is at the shifted position.
    const Vec2 known_m = local.dumps[0].pose.position();
    REQUIRE_FALSE(place_in_grid(scene, known_m, known_m + kShift));
    CHECK(std::fmod(scene.site.origin.x_m, 1000.0) == 0.0);
    CHECK(std::fmod(scene.site.origin.y_m, 1000.0) == 0.0);
    CHECK(std::fabs(scene.site.origin.x_m - kShift.x_m) <= 500.0);
    CHECK(std::fabs(scene.site.origin.y_m - kShift.y_m) <= 500.0);
    // Every position reads as the local one shifted, to well within a micrometre.
    const auto near = [](Vec2 got, Vec2 want) {
        return std::fabs(got.x_m - want.x_m) <= 1e-9 && std::fabs(got.y_m - want.y_m) <= 1e-9;
    };
    for (std::size_t d = 0; d < local.dumps.size(); ++d)
        CHECK(near(grid_from_site(scene.site, scene.dumps[d].pose.position()), local.dumps[d].pose.position() + kShift));
    for (std::size_t b = 0; b < local.barriers.size(); ++b)
        CHECK(near(grid_from_site(scene.site, scene.barriers[b].vertices.back()), local.barriers[b].vertices.back() + kShift));
    // The image's pixel under the dump is the one it was under.
    const Vec2 px_before = image_pixel_from_world(local.site.calibration, known_m);
    const Vec2 px_after = image_pixel_from_world(scene.site.calibration, scene.dumps[0].pose.position());
    CHECK(px_after.x_m == doctest::Approx(px_before.x_m).epsilon(1e-12));
    CHECK(px_after.y_m == doctest::Approx(px_before.y_m).epsilon(1e-12));
    // The same paths: every figure the sketch's.
    const Solution solved = solve(scene);
    REQUIRE(solved.routes.size() == local_solved.routes.size());
    for (std::size_t r = 0; r < solved.routes.size(); ++r) {
        CHECK(solved.routes[r].turntable.time_s == doctest::Approx(local_solved.routes[r].turntable.time_s).epsilon(1e-9));
        CHECK(solved.routes[r].reverse.length_m == doctest::Approx(local_solved.routes[r].reverse.length_m).epsilon(1e-9));
    }
    // Placed back at zero, the scene is the sketch again.
    const Vec2 grid_known = grid_from_site(scene.site, scene.dumps[0].pose.position());
    REQUIRE_FALSE(place_in_grid(scene, scene.dumps[0].pose.position(), grid_known - kShift));
    CHECK(scene.site.origin == Vec2{});
    CHECK(near(scene.pairs[0].entry.position(), local.pairs[0].entry.position()));
    // A point that would put the site past the grid's end changes nothing.
    const Scene kept = scene;
    CHECK(place_in_grid(scene, known_m, {99999990.0, 0.0}) ==
          "a position of the site would lie outside the grid a project may hold (from -100000000 to 100000000 m)");
    CHECK(scene.pairs[0].entry == kept.pairs[0].entry);
}

TEST_CASE("a whole site at the grid's far end loads, worked from an origin there; a position past the end is refused") {
    const auto site = [](double x_m) {
        Json pose_a = {{"x_m", x_m}, {"y_m", 0}, {"bearing_deg", 0}};
        Json pose_b = {{"x_m", x_m + 100.0}, {"y_m", 0}, {"bearing_deg", 180}};
        Json file = {{"haulpath_project", 1}};
        file["pairs"] = Json::array({{{"name", "West"}, {"entry", pose_a}, {"exit", pose_b}}});
        file["dumps"] = Json::array({{{"name", "Front"}, {"x_m", x_m + 50.0}, {"y_m", 60}, {"bearing_deg", 180}}});
        return file.dump();
    };
    const LoadedProject far = parse_project(site(1e8 - 100.0), "far.json", "");
    CHECK(far.scene.site.origin == Vec2{1e8, 0.0});
    CHECK(far.scene.dumps[0].pose.x_m == -50.0);
    CHECK(solve(far.scene).routes.at(0).error.empty());
    CHECK_THROWS_WITH(parse_project(site(1e8 - 99.0), "far.json", ""),
                      "far.json: /pairs/0/exit/x_m: must be from -100000000 to 100000000 m, got 100000001.0");
}
