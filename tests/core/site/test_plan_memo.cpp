// Plans kept from one solve for the next on the same site (the report's
// sensitivity cases): a solve through the memo gives exactly what a fresh
// solve gives, and a memo filled on one site never answers for another.
#include <string>
#include <vector>

#include "haulpath/io/project_file.h"
#include "haulpath/report/results_json.h"
#include "haulpath/scene/solve.h"
#include "haulpath/site/plan_memo.h"
#include "test_support.h"
#include "test_files.h"

using haulpath::test::kDemo;

using namespace haulpath;

namespace {

// Every figure and every path of a solution, bit for bit: the JSON results
// (rounded for people) and the exact ends and lengths of every section, via
// pose and checks spent.
void check_same(const Solution& a, const Solution& b) {
    CHECK(report_json(a) == report_json(b));
    REQUIRE(a.routes.size() == b.routes.size());
    for (std::size_t i = 0; i < a.routes.size(); ++i) {
        const RouteResult &ra = a.routes[i], &rb = b.routes[i];
        CAPTURE(ra.pair + " -> " + ra.dump);
        CHECK(ra.error == rb.error);
        CHECK(ra.saving.time_s == rb.saving.time_s);
        for (const auto& [va, vb] : {std::pair{&ra.turntable, &rb.turntable}, std::pair{&ra.reverse, &rb.reverse}}) {
            CHECK(va->time_s == vb->time_s);
            CHECK(va->cost == vb->cost);
            CHECK(va->planning.checks == vb->planning.checks);
            CHECK(va->planning.no_path == vb->planning.no_path);
            REQUIRE(va->planning.via.size() == vb->planning.via.size());
            REQUIRE(va->sections.size() == vb->sections.size());
            for (std::size_t s = 0; s < va->sections.size(); ++s) {
                const Path &pa = va->sections[s].path, &pb = vb->sections[s].path;
                CHECK(pa.length_m() == pb.length_m());
                CHECK(pa.end_pose().x_m == pb.end_pose().x_m);
                CHECK(pa.end_pose().y_m == pb.end_pose().y_m);
                CHECK(pa.end_pose().heading_rad == pb.end_pose().heading_rad);
            }
        }
    }
}

// The demo's site under the rule sets and speeds the sensitivity tries.
std::vector<Scene> cases_of(const Scene& base) {
    std::vector<Scene> cases;
    for (ReversePointRule rule : {ReversePointRule::Fastest, ReversePointRule::Cheapest, ReversePointRule::Paper}) {
        for (double straight_m : {0.0, 15.0}) {
            Scene s = base;
            for (RouteSettings& route : s.routes) route.reverse_point.reset();
            s.solver.reverse_point = rule;
            s.solver.min_reverse_straight_m = straight_m;
            cases.push_back(s);
        }
    }
    Scene slow = cases.front();
    slow.truck.max_reverse_speed_kmh *= 0.5;
    cases.push_back(slow);
    cases.push_back(base);
    return cases;
}

}  // namespace

TEST_CASE("solving through a memo gives what a fresh solve gives, case after case") {
    const Scene demo = load_project(kDemo).scene;
    REQUIRE_FALSE(demo.barriers.empty());
    PlanMemo memo;
    for (const Scene& scene : cases_of(demo)) check_same(solve(scene, &memo), solve(scene));
    // The cases share legs: the memo answered some of them.
    CHECK(memo.hits() > 0);
    CHECK(memo.size() > 0);
    // Again, every answer from the memo now.
    const long long hits = memo.hits();
    const std::size_t size = memo.size();
    const Scene last = cases_of(demo).front();
    check_same(solve(last, &memo), solve(last));
    CHECK(memo.size() == size);
    CHECK(memo.hits() > hits);
}

TEST_CASE("a memo filled on one site does not answer for another") {
    Scene demo = load_project(kDemo).scene;
    for (RouteSettings& route : demo.routes) route.reverse_point.reset();
    PlanMemo memo;
    const Solution before = solve(demo, &memo);
    REQUIRE(memo.size() > 0);
    SUBCASE("a barrier moved by a metre") {
        Scene moved = demo;
        for (Vec2& v : moved.barriers.front().vertices) v.x_m += 1.0;
        check_same(solve(moved, &memo), solve(moved));
    }
    SUBCASE("a wider truck") {
        Scene wider = demo;
        wider.truck.body_width_m += 0.5;
        check_same(solve(wider, &memo), solve(wider));
    }
    SUBCASE("a larger margin") {
        Scene wary = demo;
        wary.truck.clearance_m += 0.5;
        check_same(solve(wary, &memo), solve(wary));
    }
    SUBCASE("the paper's words") {
        Scene paper = demo;
        paper.solver.dubins_words = WordSet::Paper;
        check_same(solve(paper, &memo), solve(paper));
    }
    SUBCASE("the paper's turntable entry") {
        Scene paper = demo;
        paper.solver.turntable_entry = TurntableEntryRule::Paper;
        check_same(solve(paper, &memo), solve(paper));
    }
    // And back on the first site, as before.
    check_same(solve(demo, &memo), before);
}
