// The clearance of a route as solve gives it, against figures worked by hand:
// the straight run onto a front turntable (tests/data/cli/straight_run.json)
// runs along x = 0, so the body's left and right sides lie at x = -3.8 m and
// 3.8 m all the way (Table 1's truck is 7.6 m wide). A barrier whose nearest
// edge is at x = d is d - 3.8 m from the body.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;
using haulpath::test::fixture;
using haulpath::test::run_cli;
using haulpath::test::CliResult;

// The straight run with one rectangular barrier east of the path, in a file of its own.
struct StraightRunWithBarrier {
    haulpath::test::TempDir folder{"haulpath-clearance"};
    fs::path dir = folder.path();
    fs::path path = dir / "run.json";
    explicit StraightRunWithBarrier(double west_edge_m, double diameter_m = 15.0) {
        std::ifstream in(fixture("straight_run.json"));
        nlohmann::json project = nlohmann::json::parse(in);
        project["barriers"] = {{{"name", "Stockpile"},
                                {"kind", "stockpile"},
                                {"vertices",
                                 {{{"x_m", west_edge_m}, {"y_m", -150.0}},
                                  {{"x_m", west_edge_m + 20.0}, {"y_m", -150.0}},
                                  {{"x_m", west_edge_m + 20.0}, {"y_m", -60.0}},
                                  {{"x_m", west_edge_m}, {"y_m", -60.0}}}}}};
        project["turntable"]["diameter_m"] = diameter_m;
        // The rules' own path, so that a barrier near it is a conflict to report
        // (planned, the path would keep clear of it).
        project["solver"]["avoid_barriers"] = false;
        std::ofstream(path) << project.dump(2);
    }
};

const nlohmann::json& turntable_of(const nlohmann::json& doc) { return doc["routes"][0]["turntable"]; }

}  // namespace

TEST_CASE("a barrier 10 m east of the straight run: 6.2 m of clearance, no conflict, in JSON, CSV and table") {
    StraightRunWithBarrier run(10.0);
    const CliResult json = run_cli({"solve", run.path.string(), "--format", "json"});
    REQUIRE(json.exit_code == 0);
    const nlohmann::json doc = nlohmann::json::parse(json.out);
    const nlohmann::json& c = turntable_of(doc)["clearance"];
    CHECK(c["min_m"].get<double>() == doctest::Approx(10.0 - 3.8));
    CHECK(c["barrier"] == "Stockpile");
    CHECK(c["ok"] == true);
    CHECK(c["conflicts"].empty());
    // The sections re-trace: one straight of 200 m in, one out.
    const nlohmann::json& in = turntable_of(doc)["sections"][0];
    CHECK(in["segments"][0]["kind"] == "S");
    CHECK(in["segments"][0]["length_m"].get<double>() == doctest::Approx(200.0));

    const CliResult csv = run_cli({"solve", run.path.string(), "--format", "csv"});
    REQUIRE(csv.exit_code == 0);
    CHECK(csv.out.find("clearance_m,clearance_to,clear") != std::string::npos);
    const std::size_t field = csv.out.find(",Stockpile,yes");
    REQUIRE(field != std::string::npos);
    const std::size_t start = csv.out.rfind(',', field - 1) + 1;
    CHECK(std::stod(csv.out.substr(start, field - start)) == doctest::Approx(6.2));

    const CliResult table = run_cli({"solve", run.path.string()});
    REQUIRE(table.exit_code == 0);
    CHECK(table.out.find("clearance m") != std::string::npos);
    CHECK(table.out.find("6.20") != std::string::npos);
    CHECK(table.out.find("conflicts") == std::string::npos);
}

TEST_CASE("a barrier 4.5 m east: 0.7 m, inside the 1 m margin, is a conflict and the costs still stand") {
    StraightRunWithBarrier clear(10.0);
    StraightRunWithBarrier near(4.5);
    const nlohmann::json a = nlohmann::json::parse(run_cli({"solve", clear.path.string(), "--format", "json"}).out);
    const CliResult result = run_cli({"solve", near.path.string(), "--format", "json"});
    REQUIRE(result.exit_code == 0);
    const nlohmann::json b = nlohmann::json::parse(result.out);
    const nlohmann::json& c = turntable_of(b)["clearance"];
    CHECK(c["min_m"].get<double>() == doctest::Approx(0.7));
    CHECK(c["ok"] == false);
    REQUIRE(c["conflicts"].size() >= 1);
    CHECK(c["conflicts"][0]["barrier"] == "Stockpile");
    CHECK(c["conflicts"][0]["clearance_m"].get<double>() == doctest::Approx(0.7));
    // The body's side runs 0.7 m from the barrier's west edge from where its front
    // corner, 9.9 m ahead of the rear axle, comes level with the south edge
    // (y = -150 m, 200 - 150 - 9.9 m in) to where its rear corner, 3 m behind,
    // leaves the north edge (y = -60 m, 143 m in): the nearest is on that stretch.
    CHECK(c["conflicts"][0]["at_m"].get<double>() >= 40.1 - 1e-6);
    CHECK(c["conflicts"][0]["at_m"].get<double>() <= 143.0 + 1e-6);
    CHECK(c["conflicts"][0]["section"] == "inbound");
    CHECK(turntable_of(b)["time_s"].get<double>() == doctest::Approx(turntable_of(a)["time_s"].get<double>()));

    const CliResult csv = run_cli({"solve", near.path.string(), "--format", "csv"});
    CHECK(csv.out.find(",Stockpile,no") != std::string::npos);
    const CliResult table = run_cli({"solve", near.path.string()});
    CHECK(table.out.find("0.70 !") != std::string::npos);
    CHECK(table.out.find("Stockpile") != std::string::npos);
}

TEST_CASE("a barrier across the run's line: the body drives into it part-way, overlapping from where it enters") {
    // West edge at x = 2 m, inside the body's side at x = 3.8 m: the body
    // meets the barrier where its front corner, 9.9 m ahead of the rear axle,
    // comes level with the barrier's near edge, 200 - 150 - 9.9 = 40.1 m in
    // (as in the case above), and drives on into it.
    StraightRunWithBarrier across(2.0);
    const CliResult result = run_cli({"solve", across.path.string(), "--format", "json"});
    REQUIRE(result.exit_code == 0);
    const nlohmann::json doc = nlohmann::json::parse(result.out);
    const nlohmann::json& c = turntable_of(doc)["clearance"];
    CHECK(c["min_m"].get<double>() == 0.0);
    REQUIRE(c["conflicts"].size() >= 1);
    const nlohmann::json& first = c["conflicts"][0];
    CHECK(first["barrier"] == "Stockpile");
    CHECK(first["overlapping"] == true);
    CHECK(first["section"] == "inbound");
    CHECK(first["at_m"].get<double>() == doctest::Approx(200.0 - 150.0 - 9.9).epsilon(1e-9));
    CHECK(run_cli({"solve", across.path.string()}).out.find("into Stockpile") != std::string::npos);
}

TEST_CASE("a 12 m turntable is too small for the body: the table and JSON flag it, the figures stand") {
    // Half the body's diagonal: 0.5 * hypot(12.9, 7.6) = 7.486 m, beyond the 6 m radius.
    StraightRunWithBarrier run(10.0, 12.0);
    const CliResult json = run_cli({"solve", run.path.string(), "--format", "json"});
    REQUIRE(json.exit_code == 0);
    const nlohmann::json doc = nlohmann::json::parse(json.out);
    CHECK(doc["turntable_fit"]["fits"] == false);
    CHECK(doc["turntable_fit"]["body_reach_m"].get<double>() == doctest::Approx(0.5 * std::hypot(12.9, 7.6)));
    CHECK(doc["turntable_fit"]["radius_m"].get<double>() == doctest::Approx(6.0));
    const CliResult table = run_cli({"solve", run.path.string()});
    CHECK(table.out.find("does not fit the turntable") != std::string::npos);
    CHECK(table.out.find("7.49 m") != std::string::npos);

    StraightRunWithBarrier fits(10.0, 15.0);
    const nlohmann::json ok = nlohmann::json::parse(run_cli({"solve", fits.path.string(), "--format", "json"}).out);
    CHECK(ok["turntable_fit"]["fits"] == true);
    CHECK(run_cli({"solve", fits.path.string()}).out.find("does not fit") == std::string::npos);
}

TEST_CASE("the client report gives the clearance column and the conflicts") {
    StraightRunWithBarrier near(4.5);
    const fs::path out = near.dir / "report.html";
    const CliResult result = run_cli({"report", near.path.string(), "-o", out.string()});
    REQUIRE(result.exit_code == 0);
    std::ifstream in(out);
    const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(html.find("<th>Clearance m</th>") != std::string::npos);
    CHECK(html.find("<h2>Clearance</h2>") != std::string::npos);
    CHECK(html.find("class=\"conflict\" title=\"to Stockpile\">0.70</td>") != std::string::npos);
    CHECK(html.find("fill=\"url(#hatch-turntable)\"") != std::string::npos);
}
