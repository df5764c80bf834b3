// What the saving hangs on: one assumption changed at a time, each case summed
// up as the project's own figures are.
#include <string>

#include <nlohmann/json.hpp>

#include "haulpath/io/project_file.h"
#include "haulpath/report/sensitivity_report.h"
#include "haulpath/scene/sensitivity.h"
#include "haulpath/scene/solve.h"
#include "test_support.h"
#include "test_files.h"

using haulpath::test::kDemo;

using namespace haulpath;

namespace {

const SensitivityGroup& group_named(const std::vector<SensitivityGroup>& groups, const std::string& name) {
    for (const SensitivityGroup& g : groups)
        if (g.assumption == name) return g;
    FAIL("no group " << name);
    return groups.front();
}

}  // namespace

TEST_CASE("the demo's sensitivity: five assumptions, the project's case matching its own solve") {
    const Scene scene = load_project(kDemo).scene;
    const Solution own = solve(scene);
    const std::vector<SensitivityGroup> groups = sensitivity(scene);
    REQUIRE(groups.size() == 5);
    CHECK(group_named(groups, "Rule set").cases.size() == 4);
    CHECK(group_named(groups, "Minimum reverse straight").cases.size() == 4);
    CHECK(group_named(groups, "Stop to change gear").cases.size() == 3);
    CHECK(group_named(groups, "Reverse speed").cases.size() == 4);
    CHECK(group_named(groups, "Turntable speed").cases.size() == 3);

    // The mean saving per trip of the project, worked from its routes (equal shares).
    double mean_s = 0.0;
    for (const RouteResult& r : own.routes) mean_s += r.saving.time_s / own.routes.size();
    for (const SensitivityGroup& g : groups) {
        for (const SensitivityCase& c : g.cases) {
            if (!c.project) continue;
            CAPTURE(g.assumption);
            CHECK(c.per_trip.time_s == doctest::Approx(mean_s));
            CHECK(c.annual.time_h == doctest::Approx(own.annual.time_h));
            CHECK(c.routes == 4);
            CHECK(c.failed == 0);
        }
    }
    // The demo pins every reverse point: the straight's cases all place them by the rule.
    for (const SensitivityCase& c : group_named(groups, "Minimum reverse straight").cases) CHECK_FALSE(c.project);
    CHECK(group_named(groups, "Rule set").cases.back().label == "the project's, 4 pinned");
}

TEST_CASE("each case moves the saving the way it must") {
    const Scene scene = load_project(kDemo).scene;
    const std::vector<SensitivityGroup> groups = sensitivity(scene);
    // A stop at the reverse point adds its seconds to every reversing trip, and only there.
    const auto& stops = group_named(groups, "Stop to change gear").cases;
    CHECK(stops[1].per_trip.time_s == doctest::Approx(stops[0].per_trip.time_s + 5.0));
    CHECK(stops[2].per_trip.time_s == doctest::Approx(stops[0].per_trip.time_s + 10.0));
    CHECK(stops[2].min_time_s == doctest::Approx(stops[0].min_time_s + 10.0));
    // Through pinned reverse points the reverse is fixed: reversing faster can only save time.
    const auto& speeds = group_named(groups, "Reverse speed").cases;
    for (std::size_t i = 1; i < speeds.size(); ++i) CHECK(speeds[i].per_trip.time_s < speeds[i - 1].per_trip.time_s);
    // A faster turntable shortens only the turntable's trip.
    const auto& tables = group_named(groups, "Turntable speed").cases;
    for (std::size_t i = 1; i < tables.size(); ++i) CHECK(tables[i].per_trip.time_s > tables[i - 1].per_trip.time_s);
}

TEST_CASE("a case's mean weighs routes by their share of trips") {
    Scene scene = load_project(kDemo).scene;
    scene.route_settings_for_edit("West", "Front").trip_share = 3.0;
    scene.route_settings_for_edit("East", "Rear").trip_share = 0.0;
    const Solution s = solve(scene);
    double weighted = 0.0, shares = 0.0;
    for (const RouteResult& r : s.routes) {
        weighted += r.trip_share * r.saving.time_s;
        shares += r.trip_share;
    }
    const SensitivityCase c = sensitivity_case(scene, "as is");
    CHECK(c.per_trip.time_s == doctest::Approx(weighted / shares));
    CHECK(shares == doctest::Approx(5.0));
}

TEST_CASE("the sensitivity as JSON and CSV holds every case") {
    const Scene scene = load_project(kDemo).scene;
    const std::vector<SensitivityGroup> groups = sensitivity(scene);
    const auto json = nlohmann::json::parse(sensitivity_json(groups, "AUD"));
    CHECK(json["currency"] == "AUD");
    REQUIRE(json["sensitivity"].size() == 5);
    CHECK(json["sensitivity"][1]["cases"][2]["label"] == "30 m");
    const std::string csv = sensitivity_csv(groups, "AUD");
    CHECK(std::count(csv.begin(), csv.end(), '\n') == 1 + 4 + 4 + 3 + 4 + 3);
    CHECK(csv.rfind("assumption,case,project,routes,failed,time_s,fuel_l,tyre_mm,cost_AUD,", 0) == 0);
    const std::string table = sensitivity_table(groups, "AUD");
    CHECK(table.find("* the project's, 4 pinned") != std::string::npos);
}

TEST_CASE("the sensitivity counts its cases as it goes, and stops when asked, giving no groups") {
    const Scene scene = load_project(std::string(HAULPATH_ASSETS_DIR) + "/demo/demo.json").scene;
    SensitivityWatch watch;
    const std::vector<SensitivityGroup> groups = sensitivity(scene, &watch);
    std::size_t cases = 0;
    for (const SensitivityGroup& g : groups) cases += g.cases.size();
    CHECK(cases == static_cast<std::size_t>(kSensitivityCases));
    CHECK(watch.cases_done.load() == kSensitivityCases);

    SensitivityWatch stopped;
    stopped.stop = true;
    CHECK(sensitivity(scene, &stopped).empty());
    CHECK(stopped.cases_done.load() == 0);
}
