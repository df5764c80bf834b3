// haulpath-cli import-barriers: a drawing's outlines into a project, printed
// or written beside it, never over it; exit statuses and messages.
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "cli_runner.h"
#include "dxf_writer.h"
#include "temp_dir.h"
#include "haulpath/io/project_file.h"

using namespace haulpath::test;

namespace {

const std::string kProject = R"({
  "haulpath_project": 1,
  "pairs": [{"name": "West", "entry": {"x_m": -200, "y_m": 0, "bearing_deg": 90},
             "exit": {"x_m": -200, "y_m": -40, "bearing_deg": 270}}],
  "dumps": [{"name": "Front", "x_m": 0, "y_m": 0, "bearing_deg": 270}],
  "barriers": [{"name": "Crusher", "kind": "building",
                "vertices": [{"x_m": 10, "y_m": -10}, {"x_m": 30, "y_m": -10}, {"x_m": 30, "y_m": 10}]}]
}
)";

// Two stockpiles, a building, a boundary, an unclosed berm and a bow tie.
DxfDrawing site_drawing() {
    DxfDrawing drawing;
    drawing.lwpolyline("STOCKPILE", "A1", {{-100, 50}, {-80, 50, 1.0}, {-80, 70}, {-100, 70}}, true);
    drawing.circle("STOCKPILE", "A2", -150, 80, 10);
    drawing.polyline("WORKSHOP BUILDING", "A3", {{50, 50}, {80, 50}, {80, 70}, {50, 70}}, true);
    drawing.lwpolyline("PAD", "A4", {{-300, -150}, {150, -150}, {150, 150}, {-300, 150}}, true);
    drawing.lwpolyline("BERM", "A5", {{0, 100}, {40, 100}, {40, 110}}, false);
    drawing.lwpolyline("ROCKS", "A6", {{0, 0}, {10, 10}, {10, 0}, {0, 10}}, true);
    return drawing;
}

struct Site {
    TempDir dir;
    std::string project = dir.write("site.json", kProject);
    std::string drawing = dir.write("site.dxf", site_drawing().text());
};

haulpath::Scene scene_of(const std::string& json) { return haulpath::parse_project(json, "out.json", ".").scene; }

std::vector<std::string> barrier_names(const haulpath::Scene& scene) {
    std::vector<std::string> names;
    for (const haulpath::Barrier& barrier : scene.barriers) names.push_back(barrier.name);
    return names;
}

}  // namespace

TEST_CASE("import-barriers prints the new project, tells what came in and lists each problem") {
    Site site;
    const CliResult r = run_cli({"import-barriers", site.project, site.drawing, "--boundary-layer", "PAD"});
    CHECK(r.exit_code == 0);
    const haulpath::Scene scene = scene_of(r.out);
    CHECK(barrier_names(scene) ==
          std::vector<std::string>{"Crusher", "STOCKPILE 1", "STOCKPILE 2", "WORKSHOP BUILDING"});
    CHECK(scene.barriers[3].kind == haulpath::BarrierKind::Building);
    REQUIRE(scene.site.boundary);
    CHECK(scene.site.boundary->size() == 4);
    CHECK(r.err == "warning: " + site.drawing + ": layer BERM, LWPOLYLINE A5: not closed: its ends are 41.231 m apart\n" +
                       "warning: " + site.drawing + ": layer ROCKS, LWPOLYLINE A6: crosses itself: edges 0-1 and 2-3 cross\n" +
                       "imported 3 barriers and the boundary from " + site.drawing + "; 2 outlines left out\n");
    // The project itself is as it was.
    CHECK(read_file(site.project) == kProject);
}

TEST_CASE("import-barriers -o writes a project that loads, and a second import replaces the first") {
    Site site;
    const std::string out = site.dir.file("with-barriers.json");
    const CliResult r = run_cli({"import-barriers", site.project, site.drawing, "--layer", "stockpile",
                                 "--boundary-layer=PAD", "-o", out});
    CHECK(r.exit_code == 0);
    CHECK(r.out.empty());
    CHECK(r.err == "imported 2 barriers and the boundary from " + site.drawing + "\nwrote " + out + "\n");
    const haulpath::Scene scene = haulpath::load_project(out).scene;
    CHECK(barrier_names(scene) == std::vector<std::string>{"Crusher", "STOCKPILE 1", "STOCKPILE 2"});
    CHECK(scene.barriers[1].kind == haulpath::BarrierKind::Stockpile);
    CHECK(scene.site.boundary);

    // From the written project, into another file: no duplicates.
    const std::string again = site.dir.file("again.json");
    const CliResult second = run_cli({"import-barriers", out, site.drawing, "--layer", "STOCKPILE", "-o", again});
    CHECK(second.exit_code == 0);
    CHECK(second.err.find("imported 2 barriers (replacing 2 from an earlier import) from") == 0);
    CHECK(barrier_names(haulpath::load_project(again).scene) ==
          std::vector<std::string>{"Crusher", "STOCKPILE 1", "STOCKPILE 2"});
}

TEST_CASE("import-barriers never writes over the project, however it is named") {
    Site site;
    const std::string before = read_file(site.project);
    const std::string dotted = (site.dir.path() / "." / "site.json").string();
    const std::string link = site.dir.file("link.json");
    fs::create_symlink(site.project, link);
    for (const std::string& out : {site.project, dotted, link}) {
        CAPTURE(out);
        const CliResult r = run_cli({"import-barriers", site.project, site.drawing, "-o", out});
        CHECK(r.exit_code == 2);
        CHECK(r.err == "haulpath-cli: " + out + ": cannot write: it is the project file\n");
    }
    const CliResult onto_drawing = run_cli({"import-barriers", site.project, site.drawing, "-o", site.drawing});
    CHECK(onto_drawing.exit_code == 2);
    CHECK(onto_drawing.err == "haulpath-cli: " + site.drawing + ": cannot write: it is the drawing\n");
    CHECK(read_file(site.project) == before);
    CHECK(fs::is_symlink(link));
}

TEST_CASE("import-barriers: a boundary layer with no outline or two, or nothing usable, exits 2") {
    Site site;
    const CliResult none = run_cli({"import-barriers", site.project, site.drawing, "--boundary-layer", "LEASE"});
    CHECK(none.exit_code == 2);
    CHECK(none.out.empty());
    CHECK(none.err.find("haulpath-cli: " + site.drawing + ": layer LEASE: no closed outline for the boundary\n") !=
          std::string::npos);
    const CliResult two = run_cli({"import-barriers", site.project, site.drawing, "--boundary-layer", "STOCKPILE"});
    CHECK(two.exit_code == 2);
    CHECK(two.err.find(": layer STOCKPILE: 2 closed outlines; the boundary must be exactly one\n") != std::string::npos);
    // Only problems on the layer asked for: they are listed, and nothing is imported.
    const CliResult bad = run_cli({"import-barriers", site.project, site.drawing, "--layer", "BERM"});
    CHECK(bad.exit_code == 2);
    CHECK(bad.err == "warning: " + site.drawing + ": layer BERM, LWPOLYLINE A5: not closed: its ends are 41.231 m apart\n" +
                         "haulpath-cli: " + site.drawing + ": layer BERM: no closed outline to import (see the problems above)\n");
    const std::string out = site.dir.file("out.json");
    const CliResult missing_layer = run_cli({"import-barriers", site.project, site.drawing, "--layer", "TREES", "-o", out});
    CHECK(missing_layer.exit_code == 2);
    CHECK_FALSE(fs::exists(out));
}

TEST_CASE("import-barriers tells of the entities that are not outlines, a few by name and the rest counted") {
    Site site;
    DxfDrawing drawing;
    drawing.lwpolyline("STOCKPILE", "A1", {{-100, 50}, {-80, 50}, {-80, 70}, {-100, 70}}, true);
    for (int i = 0; i < 315; ++i) {
        char handle[16];
        std::snprintf(handle, sizeof handle, "%X", 0x2A + i);  // handles are hexadecimal
        drawing.label("Barriers", handle);
    }
    drawing.raw("0\nHATCH\n5\nF0\n8\nBarriers\n");
    const std::string path = site.dir.write("lines.dxf", drawing.text());
    const std::string lines = "warning: " + path + ": layer Barriers, TEXT 2A: not an outline, not read\n" +
                              "warning: " + path + ": layer Barriers, TEXT 2B: not an outline, not read\n" +
                              "warning: " + path + ": layer Barriers, TEXT 2C: not an outline, not read\n" +
                              "warning: " + path + ": and 312 more TEXTs on layer Barriers, not read\n" +
                              "warning: " + path + ": layer Barriers, HATCH F0: a fill, not read; draw barriers as " +
                              "closed polylines, or as lines and arcs that meet end to end\n";
    const CliResult r = run_cli({"import-barriers", site.project, path});
    CHECK(r.exit_code == 0);
    CHECK(barrier_names(scene_of(r.out)) == std::vector<std::string>{"Crusher", "STOCKPILE"});
    CHECK(r.err == lines + "imported 1 barrier from " + path + "; 316 other entities not read\n");
    // A layer of text alone gives no barrier; the entities say why.
    const CliResult none = run_cli({"import-barriers", site.project, path, "--layer", "BARRIERS"});
    CHECK(none.exit_code == 2);
    CHECK(none.out.empty());
    CHECK(none.err == lines + "haulpath-cli: " + path + ": layer BARRIERS: no closed outline to import (see the problems above)\n");
    // The other layer's are not told of.
    const CliResult stockpile = run_cli({"import-barriers", site.project, path, "--layer", "STOCKPILE"});
    CHECK(stockpile.exit_code == 0);
    CHECK(stockpile.err == "imported 1 barrier from " + path + "\n");
}

TEST_CASE("import-barriers joins lines and arcs, expands blocks, and says how far it snapped") {
    Site site;
    DxfDrawing shed;
    shed.line("0", "S1", 0, 0, 10, 0);
    shed.line("0", "S2", 10, 0, 10, 5);
    shed.line("0", "S3", 10, 5, 0, 5);
    shed.line("0", "S4", 0, 5, 0, 0.03);  // 3 cm short
    DxfDrawing drawing("", DxfDrawing::block("SHED", 0, 0, shed.entities()));
    drawing.insert("SHEDS", "B1", "SHED", 50, 50);
    drawing.insert("SHEDS", "B2", "SHED", -100, 60, 1, 1, 90);
    drawing.arc("BERM", "B3", 0, 100, 20, 0, 180);
    drawing.line("BERM", "B4", -20, 100, 20, 100);
    const std::string path = site.dir.write("lines.dxf", drawing.text());
    const CliResult r = run_cli({"import-barriers", site.project, path});
    CHECK(r.exit_code == 0);
    CHECK(barrier_names(scene_of(r.out)) == std::vector<std::string>{"Crusher", "SHEDS 1", "SHEDS 2", "BERM"});
    CHECK(r.err == "imported 3 barriers from " + path +
                       "; 2 block references expanded; 3 outlines joined end to end from 10 entities, 2 ends snapped "
                       "to the next (0.030 m apart at most; ends are joined within 0.050 m)\n");
    // Joined within 1 cm, the sheds do not close: each says where, and by how much.
    const CliResult tight = run_cli({"import-barriers", site.project, path, "--snap", "0.01"});
    CHECK(tight.exit_code == 0);
    CHECK(tight.err == "warning: " + path + ": layer SHEDS, LINE S1 in block SHED (INSERT B1) joined to LINE S2, LINE S3 " +
                           "and LINE S4: not closed: its ends are 0.030 m apart, more than the 0.010 m within which " +
                           "ends are joined\n" +
                           "warning: " + path + ": layer SHEDS, LINE S1 in block SHED (INSERT B2) joined to LINE S2, LINE S3 " +
                           "and LINE S4: not closed: its ends are 0.030 m apart, more than the 0.010 m within which " +
                           "ends are joined\n" +
                           "imported 1 barrier from " + path +
                           "; 2 block references expanded; 1 outline joined end to end from 2 entities, every end on "
                           "the next (ends are joined within 0.010 m); 2 outlines left out\n");
    for (const std::string bad : {"-1", "2", "abc", ""}) {
        const CliResult refused = run_cli({"import-barriers", site.project, path, "--snap", bad});
        CHECK(refused.exit_code == 2);
        CHECK(refused.err.find("--snap: expected metres, from 0 to 1 m, got '" + bad + "'") != std::string::npos);
    }
}

TEST_CASE("import-barriers: bad drawings, bad projects and bad command lines") {
    Site site;
    const std::string json = site.dir.write("not.dxf", kProject);
    const CliResult not_dxf = run_cli({"import-barriers", site.project, json});
    CHECK(not_dxf.exit_code == 2);
    CHECK(not_dxf.err == "haulpath-cli: " + json + ": a Haulpath project, not a drawing (DXF or GeoJSON)\n");
    const std::string empty = site.dir.write("empty.dxf", "");
    CHECK(run_cli({"import-barriers", site.project, empty}).err ==
          "haulpath-cli: " + empty + ": the file is empty, not a DXF drawing\n");
    const std::string missing = site.dir.file("missing.dxf");
    const CliResult gone = run_cli({"import-barriers", site.project, missing});
    CHECK(gone.exit_code == 2);
    CHECK(gone.err == "haulpath-cli: " + missing + ": cannot open file: No such file or directory\n");
    const CliResult bad_project = run_cli({"import-barriers", site.dir.file("nope.json"), site.drawing});
    CHECK(bad_project.exit_code == 2);
    CHECK(bad_project.err.find("cannot open file") != std::string::npos);

    const CliResult no_drawing = run_cli({"import-barriers", site.project});
    CHECK(no_drawing.exit_code == 2);
    CHECK(no_drawing.err == "haulpath-cli: import-barriers: missing DRAWING.dxf\nTry 'haulpath-cli --help'.\n");
    const CliResult same = run_cli({"import-barriers", site.project, site.drawing, "--layer", "PAD", "--boundary-layer", "pad"});
    CHECK(same.exit_code == 2);
    CHECK(same.err.find("--layer and --boundary-layer name the same layer") != std::string::npos);
    CHECK(run_cli({"import-barriers", site.project, site.drawing, "--layer="}).exit_code == 2);

    const CliResult help = run_cli({"import-barriers", "--help"});
    CHECK(help.exit_code == 0);
    CHECK(help.out.find("haulpath-cli import-barriers PROJECT DRAWING.dxf|.geojson [--layer NAME] [--boundary-layer NAME] [--snap M] [-o OUT.json]") !=
          std::string::npos);
    CHECK(run_cli({"--help"}).out.find("import-barriers") != std::string::npos);
}
