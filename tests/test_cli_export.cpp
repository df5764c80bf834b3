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

using namespace haulpath::test;

namespace {

const std::string kDemo = std::string(HAULPATH_ASSETS_DIR) + "/demo/demo.json";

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
    CHECK(run_cli({"export", kDemo}).err.find("give at least one of --csv, --dxf, --json") != std::string::npos);
    CHECK(run_cli({"export", kDemo, "--pdf", "x.pdf"}).exit_code == 2);
    CHECK(run_cli({"export", fixture("bad_bearing.json"), "--csv", "/tmp/never-written.csv"}).exit_code == 2);
    CHECK_FALSE(fs::exists("/tmp/never-written.csv"));
    const CliResult help = run_cli({"export", "--help"});
    CHECK(help.exit_code == 0);
    CHECK(help.out.find("--dxf OUT.dxf") != std::string::npos);
}
