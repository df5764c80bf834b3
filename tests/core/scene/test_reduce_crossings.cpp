// Reducing crossings: on the demo it lowers the flagged crossings at a small
// cost; it never raises them, never moves what the user fixed, reports the
// cost the re-solved layout really has, and gives the same layout each time.
// Also the command line: reduce-crossings and solve --reduce-crossings.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "temp_dir.h"
#include "haulpath/io/project_file.h"
#include "haulpath/report/reduction_report.h"
#include "haulpath/scene/reduce_crossings.h"
#include "haulpath/scene/solve.h"
#include "test_support.h"
#include "test_files.h"
#include "sweep.h"

using haulpath::test::kDemo;

using namespace haulpath;

namespace {

int flagged(const Solution& s) { return s.turntable_crossings.flagged + s.reverse_crossings.flagged; }

// `before` appears in `after` in order, perhaps with more between.
bool kept_in_order(const std::vector<Pose>& before, const std::vector<Pose>& after) {
    std::size_t k = 0;
    for (const Pose& p : after)
        if (k < before.size() && p == before[k]) ++k;
    return k == before.size();
}

// Everything the reduction promises of its result, checked against solves
// of its own.
void check_reduction(const Scene& scene, const CrossingReduction& r) {
    // What the user fixed is where it was.
    CHECK(r.scene.pairs == scene.pairs);
    CHECK(r.scene.dumps == scene.dumps);
    CHECK(r.scene.barriers.size() == scene.barriers.size());
    for (const RouteSettings& given : scene.routes) {
        const RouteSettings* now = r.scene.route_settings(given.pair, given.dump);
        REQUIRE(now);
        CHECK(kept_in_order(given.waypoints.inbound_turntable, now->waypoints.inbound_turntable));
        CHECK(kept_in_order(given.waypoints.inbound_reverse, now->waypoints.inbound_reverse));
        CHECK(kept_in_order(given.waypoints.outbound, now->waypoints.outbound));
        if (given.reverse_point) CHECK(now->reverse_point == given.reverse_point);
        CHECK(now->trip_share == given.trip_share);
    }
    // Its figures are the re-solved layout's.
    const Solution before = solve(scene), after = solve(r.scene);
    CHECK(crossing_problems(r.before) == crossing_problems(before));
    CHECK(crossing_problems(r.after) == crossing_problems(after));
    CHECK(crossing_problems(after) <= crossing_problems(before));
    CHECK(flagged(after) <= flagged(before) + static_cast<int>(before.turntable_crossings.shared.size() +
                                                               before.reverse_crossings.shared.size()));
    REQUIRE(after.routes.size() == before.routes.size());
    for (const bool turntable : {true, false}) {
        double share_sum = 0.0, dt = 0.0, dc = 0.0;
        for (std::size_t i = 0; i < before.routes.size(); ++i) {
            const VariantResult& b = turntable ? before.routes[i].turntable : before.routes[i].reverse;
            const VariantResult& a = turntable ? after.routes[i].turntable : after.routes[i].reverse;
            share_sum += before.routes[i].trip_share;
            if (!a.solved() || !b.solved()) continue;
            dt += before.routes[i].trip_share * (a.time_s - b.time_s);
            dc += before.routes[i].trip_share * (a.cost - b.cost);
        }
        const ReductionCost& c = turntable ? r.turntable : r.reverse;
        CHECK(c.time_s_per_trip == doctest::Approx(dt / share_sum));
        CHECK(c.cost_per_trip == doctest::Approx(dc / share_sum));
        const double trips = before.annual.trips;
        CHECK(c.time_h_per_year == doctest::Approx(dt / share_sum * trips / 3600.0));
        CHECK(c.cost_per_year == doctest::Approx(dc / share_sum * trips));
    }
    // No route lost a path it had, and no new conflict with a barrier.
    for (std::size_t i = 0; i < before.routes.size(); ++i) {
        if (before.routes[i].turntable.solved()) CHECK(after.routes[i].turntable.solved());
        if (before.routes[i].reverse.solved()) CHECK(after.routes[i].reverse.solved());
    }
    // Every problem left is named, with a reason.
    CHECK(r.left.size() == static_cast<std::size_t>(crossing_problems(after)));
    for (const CrossingLeft& l : r.left) CHECK_FALSE(l.reason.empty());
}

}  // namespace

TEST_CASE("the demo: fewer flagged crossings, at a cost the re-solved layout confirms") {
    const Scene demo = load_project(kDemo).scene;
    const CrossingReduction r = reduce_crossings(demo);
    check_reduction(demo, r);
    CHECK(crossing_problems(r.after) < crossing_problems(r.before));
    CHECK_FALSE(r.changes.empty());
    // It saves the layout as a project that reads back to the same answer.
    const Scene again = parse_project(serialize_project(r.scene), "reduced.json", ".").scene;
    CHECK(crossing_problems(solve(again)) == crossing_problems(r.after));
    // The same layout every time.
    CHECK(serialize_project(reduce_crossings(demo).scene) == serialize_project(r.scene));
    const std::string text = reduction_text(r);
    CHECK(text.find("What it costs") != std::string::npos);
    MESSAGE(text);
}

TEST_CASE("random sites, reverse points left to the rule: never more flagged crossings, nothing fixed moves" * kSweep) {
    test::Rng rng(2212);
    for (int site = 0; site < 3; ++site) {
        CAPTURE(site);
        Scene scene;
        for (int p = 0; p < 2; ++p) scene.pairs.push_back({"P" + std::to_string(p), rng.pose(150.0), rng.pose(150.0)});
        for (int d = 0; d < 2; ++d) scene.dumps.push_back({"D" + std::to_string(d), rng.pose(60.0)});
        // A waypoint of the user's on one route, which must stay.
        RouteSettings fixed;
        fixed.pair = "P0";
        fixed.dump = "D1";
        fixed.waypoints.outbound.push_back(rng.pose(100.0));
        scene.routes.push_back(fixed);
        check_reduction(scene, reduce_crossings(scene));
    }
}

TEST_CASE("one route, or none flagged: nothing to do, nothing changed") {
    Scene scene;
    scene.pairs = {{"A", {-200.0, 0.0, 0.0}, {-200.0, -40.0, kPi}}};
    scene.dumps = {{"D", {0.0, 0.0, kPi}}};
    const CrossingReduction r = reduce_crossings(scene);
    CHECK(r.changes.empty());
    CHECK(r.left.empty());
    CHECK(serialize_project(r.scene) == serialize_project(scene));
    CHECK(r.turntable.time_s_per_trip == 0.0);
}

TEST_CASE("reduce-crossings -o writes the reduced project beside the given one, never over it") {
    using namespace haulpath::test;
    TempDir dir;
    const std::string project = dir / "demo.json";
    std::ofstream(project, std::ios::binary) << read_file(kDemo);
    const std::string out = dir / "reduced.json";
    const CliResult r = run_cli({"reduce-crossings", project, "-o", out});
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("Changes, in the order made") != std::string::npos);
    CHECK(r.err.find("wrote " + out) != std::string::npos);
    CHECK(read_file(project) == read_file(kDemo));
    const Scene reduced = load_project(out).scene;
    CHECK(serialize_project(reduced) == serialize_project(reduce_crossings(load_project(project).scene).scene));
    const CliResult over = run_cli({"reduce-crossings", project, "-o", project});
    CHECK(over.exit_code == 2);
    CHECK(over.err == "haulpath-cli: " + project + ": cannot write: it is the project file\n");
    CHECK(read_file(project) == read_file(kDemo));
    // solve --reduce-crossings: the reduced layout's results, with the reduction.
    const CliResult solved = run_cli({"solve", project, "--reduce-crossings", "--format", "json"});
    CHECK(solved.exit_code == 0);
    const Solution expected = solve(reduced);
    CHECK(solved.out.find("\"reduction\"") != std::string::npos);
    CHECK(solved.out.find("\"problems_after\": " + std::to_string(crossing_problems(expected))) != std::string::npos);
    const CliResult both = run_cli({"solve", project, "--reduce-crossings", "--sensitivity"});
    CHECK(both.exit_code == 2);
}
