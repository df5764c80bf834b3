// haulpath-cli export: the results as CSV and JSON files, the layout as DXF.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "haulpath/report/dxf_export.h"
#include "haulpath/io/project_file.h"
#include "haulpath/report/results_csv.h"
#include "haulpath/report/results_json.h"
#include "haulpath/report/results_table.h"
#include "haulpath/scene/solve.h"
#include "test_files.h"

using haulpath::test::kDemo;

using namespace haulpath::test;

namespace {

fs::path scratch_dir() {
    const fs::path dir = fs::temp_directory_path() / ("haulpath_test_export_" + std::to_string(getpid()));
    fs::create_directories(dir);
    return dir;
}

}  // namespace

TEST_CASE("export writes each requested file, the same as the reports") {
    const fs::path dir = scratch_dir();
    const std::string csv = (dir / "results.csv").string(), dxf = (dir / "layout.dxf").string(),
                      json = (dir / "results.json").string();
    const CliResult r = run_cli({"export", kDemo, "--csv", csv, "--dxf", dxf, "--json=" + json});
    CHECK(r.exit_code == 0);
    CHECK(r.out.empty());
    CHECK(r.err.find("wrote " + csv) != std::string::npos);

    // The files hold what `solve` prints in each format.
    CHECK(read_file(csv) == run_cli({"solve", kDemo, "--format", "csv"}).out);
    CHECK(read_file(json) == run_cli({"solve", kDemo, "--format", "json"}).out);
    // The DXF: a layer per route and variant, the points layer, arcs and lines.
    const std::string drawing = read_file(dxf);
    CHECK(drawing.rfind("0\nSECTION\n", 0) == 0);
    CHECK(drawing.find("WEST-FRONT-TURNTABLE") != std::string::npos);
    CHECK(drawing.find("EAST-REAR-REVERSE") != std::string::npos);
    CHECK(drawing.find("\nARC\n") != std::string::npos);
    CHECK(drawing.find("\nLINE\n") != std::string::npos);
    CHECK(nlohmann::json::parse(read_file(json))["routes"].size() == 4);
    // Nothing but the three outputs: no temporary files left behind.
    CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 3);
    fs::remove_all(dir);
}

TEST_CASE("export --geojson: the layout for GIS, its grid named by the site image's coordinate system") {
    const fs::path dir = scratch_dir();
    const std::string mga = std::string(HAULPATH_ASSETS_DIR) + "/mga/mga.json";
    const std::string with_grid = (dir / "mga.geojson").string(), without = (dir / "demo.geojson").string();
    CHECK(run_cli({"export", mga, "--geojson", with_grid}).exit_code == 0);
    CHECK(run_cli({"export", kDemo, "--geojson", without}).exit_code == 0);
    const nlohmann::json a = nlohmann::json::parse(read_file(with_grid));
    CHECK(a["type"] == "FeatureCollection");
    CHECK(a["crs"]["properties"]["name"] == "urn:ogc:def:crs:EPSG::7850");  // from site.tif
    const nlohmann::json b = nlohmann::json::parse(read_file(without));
    CHECK_FALSE(b.contains("crs"));  // the demo's PNG names no grid
    // The same layout, moved into the grid.
    CHECK(a["features"].size() == b["features"].size());
    CHECK(a["features"][0]["geometry"]["coordinates"][0].get<double>() ==
          doctest::Approx(b["features"][0]["geometry"]["coordinates"][0].get<double>() + 652341.5));
    fs::remove_all(dir);
}

TEST_CASE("export: an unwritable output says so, exits 2 and leaves nothing behind") {
    const fs::path dir = scratch_dir();
    const std::string good = (dir / "ok.csv").string();
    const std::string bad = (dir / "missing" / "layout.dxf").string();
    const CliResult r = run_cli({"export", kDemo, "--dxf", bad});
    CHECK(r.exit_code == 2);
    CHECK(r.err == "haulpath-cli: " + bad + ": cannot write: No such file or directory\n");
    CHECK_FALSE(fs::exists(bad));
    CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 0);
    fs::remove_all(dir);
}

TEST_CASE("export: usage mistakes and bad projects exit 2") {
    CHECK(run_cli({"export", kDemo}).exit_code == 2);
    CHECK(run_cli({"export", kDemo}).err.find("give at least one of --csv, --dxf, --geojson, --json") != std::string::npos);
    CHECK(run_cli({"export", kDemo, "--pdf", "x.pdf"}).exit_code == 2);
    CHECK(run_cli({"export", fixture("bad_bearing.json"), "--csv", "/tmp/never-written.csv"}).exit_code == 2);
    CHECK_FALSE(fs::exists("/tmp/never-written.csv"));
    const CliResult help = run_cli({"export", "--help"});
    CHECK(help.exit_code == 0);
    CHECK(help.out.find("--dxf OUT.dxf") != std::string::npos);
}

namespace {

// The project in a scratch folder, with every other way to name it: the
// ./ and .. spellings, a symbolic link and a hard link.
struct NamedProject {
    fs::path dir = scratch_dir();
    std::string path = (dir / "a.json").string();
    std::string bytes;
    NamedProject() {
        fs::copy_file(kDemo, path, fs::copy_options::overwrite_existing);
        bytes = read_file(path);
        fs::create_directories(dir / "sub");
        fs::create_symlink("a.json", dir / "soft.json");
        fs::create_hard_link(path, dir / "hard.json");
    }
    ~NamedProject() { fs::remove_all(dir); }
    std::vector<std::string> spellings() const {
        return {path, (dir / "." / "a.json").string(), (dir / "sub" / ".." / "a.json").string(),
                (dir / "soft.json").string(), (dir / "hard.json").string()};
    }
    std::size_t entries() const { return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {})); }
};

}  // namespace

TEST_CASE("an output that is the project file is refused, however it is named") {
    NamedProject project;
    const std::size_t entries = project.entries();
    for (const std::string& out : project.spellings()) {
        for (const std::vector<std::string>& command :
             std::vector<std::vector<std::string>>{{"export", project.path, "--csv", out},
                                                   {"export", project.path, "--dxf", out},
                                                   {"export", project.path, "--json", out},
                                                   {"report", project.path, "-o", out},
                                                   {"render", project.path, "-o", out}}) {
            CAPTURE(command[0]);
            CAPTURE(command[2]);
            CAPTURE(out);
            const CliResult r = run_cli(command);
            CHECK(r.exit_code == 2);
            CHECK(r.err == "haulpath-cli: " + out + ": cannot write: it is the project file\n");
            CHECK(read_file(project.path) == project.bytes);
            CHECK(project.entries() == entries);
        }
    }
}

TEST_CASE("the project is refused in the ./ spelling relative to the working folder") {
    NamedProject project;
    const fs::path previous = fs::current_path();
    fs::current_path(project.dir);
    const CliResult r = run_cli({"export", "a.json", "--csv", "results.csv", "--json", "./a.json"});
    const CliResult render = run_cli({"render", "./sub/../a.json", "-o", "a.json"});
    fs::current_path(previous);
    CHECK(r.exit_code == 2);
    CHECK(r.err == "haulpath-cli: ./a.json: cannot write: it is the project file\n");
    CHECK(render.exit_code == 2);
    CHECK(render.err == "haulpath-cli: a.json: cannot write: it is the project file\n");
    CHECK(read_file(project.path) == project.bytes);
    CHECK_FALSE(fs::exists(project.dir / "results.csv"));
}

TEST_CASE("export: two outputs naming one file are a usage error") {
    const fs::path dir = scratch_dir();
    const std::string csv = (dir / "x.txt").string(), json = (dir / "." / "x.txt").string();
    const CliResult r = run_cli({"export", kDemo, "--csv", csv, "--json", json});
    CHECK(r.exit_code == 2);
    CHECK(r.err == "haulpath-cli: export: --csv " + csv + " and --json " + json +
                       " are the same file\nTry 'haulpath-cli --help'.\n");
    CHECK(fs::is_empty(dir));
    fs::remove_all(dir);
}

TEST_CASE("export writes all its outputs or none") {
    const fs::path dir = scratch_dir();
    const std::string good = (dir / "good.csv").string(), bad = (dir / "nodir" / "x.json").string();
    const CliResult fresh = run_cli({"export", kDemo, "--csv", good, "--json", bad});
    CHECK(fresh.exit_code == 2);
    CHECK(fresh.err == "haulpath-cli: " + bad + ": cannot write: No such file or directory\n");
    CHECK_FALSE(fs::exists(good));
    CHECK(fs::is_empty(dir));

    // An existing output stays byte for byte what it was.
    std::ofstream(good, std::ios::binary) << "old,results\n";
    const CliResult again = run_cli({"export", kDemo, "--csv", good, "--dxf", (dir / "d.dxf").string(), "--json", bad});
    CHECK(again.exit_code == 2);
    CHECK(read_file(good) == "old,results\n");
    CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
    fs::remove_all(dir);
}
