// The planner round barriers: on the reference's crusher pad against the best
// lengths any method has found, on random sites against dense sampling of the
// body along every path it returns, and its plain words when no path exists.
#include <doctest/doctest.h>

#include <random>

#include "clearance_oracle.h"
#include "planning_scene.h"
#include "haulpath/site/leg_planner.h"
#include "sweep.h"

using namespace haulpath;

namespace {

const std::string kCrusherPad = std::string(HAULPATH_TEST_DATA_DIR) + "/planning/crusher_pad.json";

// Dense samples of the rear axle's centre (a point truck): inside a barrier
// or outside the boundary is a touch; else the least distance to an outline.
double point_clearance_m(const Path& path, const test::PlanningScene& scene, double step_m) {
    double least_m = INFINITY;
    const double length_m = path.length_m();
    const int n = std::max(1, static_cast<int>(std::ceil(length_m / step_m)));
    for (int i = 0; i <= n; ++i) {
        const Vec2 p = test::pose_along(path, length_m * i / n).position();
        for (const Barrier& b : scene.barriers) {
            if (test::inside(p, b.vertices)) return -1.0;
            for (std::size_t k = 0; k < b.vertices.size(); ++k)
                least_m = std::min(least_m, test::seg_point(p, b.vertices[k], b.vertices[(k + 1) % b.vertices.size()]));
        }
        if (!test::inside(p, scene.boundary)) return -1.0;
    }
    return least_m;
}

void check_reaches(const Path& path, const Pose& to) {
    // The end pose the segments actually reach, driven from the start.
    Pose at = path.start;
    for (const Segment& s : path.segments) at = advance(at, s, path.turning_radius_m);
    CHECK(std::fabs(at.x_m - to.x_m) < 1e-6);
    CHECK(std::fabs(at.y_m - to.y_m) < 1e-6);
    CHECK(std::fabs(wrap_pi(at.heading_rad - to.heading_rad)) < 1e-9);
}

}  // namespace

TEST_CASE("on the crusher pad the planned paths are clear and within 1% of the best known") {
    const test::PlanningScene scene = test::load_planning_scene(kCrusherPad);
    const Obstacles obstacles(scene.barriers, &scene.boundary);
    const PlanningSite site{&obstacles, BodyShape{}, 0.0, scene.turning_radius_m, WordSet::All};
    int reachable = 0;
    for (const test::PlanningQuery& q : scene.queries) {
        if (!q.best_known_m) continue;
        ++reachable;
        CAPTURE(q.name);
        const LegPlan plan = plan_leg(q.from, LegGoal{{q.to}, nullptr, {}}, site);
        REQUIRE(plan.status == PlanStatus::Planned);
        CHECK(plan.path.length_m() <= *q.best_known_m * 1.01);
        // Never shorter than with no barriers at all.
        CHECK(plan.path.length_m() >= *q.free_space_m - 1e-9);
        check_reaches(plan.path, q.to);
        CHECK(point_clearance_m(plan.path, scene, 0.01) > 0.0);
        CHECK(plan.checks <= PlanBudget{}.max_checks);
    }
    CHECK(reachable == 2);
}

TEST_CASE("a dump walled in by the turning radius has no clear path, and the planner says so at once") {
    const test::PlanningScene scene = test::load_planning_scene(kCrusherPad);
    const Obstacles obstacles(scene.barriers, &scene.boundary);
    const PlanningSite site{&obstacles, BodyShape{}, 0.0, scene.turning_radius_m, WordSet::All};
    int walled = 0;
    for (const test::PlanningQuery& q : scene.queries) {
        if (q.best_known_m) continue;
        ++walled;
        CAPTURE(q.name);
        const LegPlan plan = plan_leg(q.from, LegGoal{{q.to}, nullptr, {}}, site);
        CHECK(plan.status == PlanStatus::NoPath);
        CHECK(plan.cause == NoPathCause::GoalCornered);
        CHECK(plan.obstacle == 0);  // the crusher
        // The reference's own bound: the face is 15 m away; the full turns
        // meet it after an arc of R asin(15 / R).
        CHECK(plan.within_m == doctest::Approx(28.4 * std::asin(15.0 / 28.4)).epsilon(1e-3));
        CHECK(plan.path.segments.empty());
        CHECK(plan.searches == 0);
    }
    CHECK(walled == 2);
}

TEST_CASE("a path already clear is the plain path, untouched") {
    const Barrier far{"Far", BarrierKind::Building, {{500, 500}, {520, 500}, {520, 520}, {500, 520}}};
    const std::vector<Barrier> barriers{far};
    const Obstacles obstacles(barriers, nullptr);
    TruckParams truck;
    const PlanningSite site{&obstacles, body_shape(truck), 1.0, 28.4, WordSet::All};
    const Pose from{0, 0, 0}, to{100, 30, 1.0};
    const LegPlan plan = plan_leg(from, LegGoal{{to}, nullptr, {}}, site);
    CHECK(plan.status == PlanStatus::Direct);
    CHECK(plan.path.length_m() == plan.plain.length_m());
    CHECK(plan.path.form() == dubins_shortest_path(from, to, 28.4, WordSet::All).form());
    CHECK(plan.via.empty());
}

TEST_CASE("a start whose body already touches a barrier has no clear path") {
    const std::vector<Barrier> barriers{{"Wall", BarrierKind::Berm, {{-5, 2}, {5, 2}, {5, 4}, {-5, 4}}}};
    const Obstacles obstacles(barriers, nullptr);
    TruckParams truck;
    const PlanningSite site{&obstacles, body_shape(truck), 1.0, 28.4, WordSet::All};
    const LegPlan plan = plan_leg({0, 0, 0}, LegGoal{{{200, 0, 0}}, nullptr, {}}, site);
    CHECK(plan.status == PlanStatus::NoPath);
    CHECK(plan.cause == NoPathCause::StartNotClear);
    CHECK(plan.obstacle == 0);
}

// Random sites: two barriers anywhere and one across the way between the
// query's poses, inside a square boundary; the body of a 220 t truck with a
// 1 m margin.
void check_random_sites(unsigned seed, int queries) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> coord(-120.0, 120.0), size(8.0, 40.0), angle(0.0, kTwoPi),
        spread(80.0, 200.0), offset(-15.0, 15.0);
    TruckParams truck;
    const BodyShape body = body_shape(truck);
    const double margin_m = 1.0;
    const Polygon boundary{{-260, -260}, {260, -260}, {260, 260}, {-260, 260}};
    const auto rectangle = [](Vec2 c, double w, double h, double a) {
        const Vec2 u = direction(a), v = perp(u);
        return Polygon{c - 0.5 * w * u - 0.5 * h * v, c + 0.5 * w * u - 0.5 * h * v, c + 0.5 * w * u + 0.5 * h * v,
                       c - 0.5 * w * u + 0.5 * h * v};
    };
    int planned = 0, direct = 0, none = 0;
    for (int q = 0; q < queries; ++q) {
        const Pose from{coord(rng), coord(rng), angle(rng)};
        const double away_m = spread(rng), bearing = angle(rng);
        const Vec2 to_at = from.position() + away_m * direction(bearing);
        const Pose to{to_at.x_m, to_at.y_m, angle(rng)};
        const Vec2 middle = 0.5 * (from.position() + to.position()) + offset(rng) * perp(direction(bearing));
        std::vector<Barrier> barriers{
            {"Across", BarrierKind::Building, rectangle(middle, size(rng), size(rng), bearing + kHalfPi)},
            {"A", BarrierKind::Other, rectangle({coord(rng), coord(rng)}, size(rng), size(rng), angle(rng))},
            {"B", BarrierKind::Other, rectangle({coord(rng), coord(rng)}, size(rng), size(rng), angle(rng))}};
        const Obstacles obstacles(barriers, &boundary);
        const PlanningSite site{&obstacles, body, margin_m, 28.4, WordSet::All};
        const LegPlan plan = plan_leg(from, LegGoal{{to}, nullptr, {}}, site);
        if (plan.status == PlanStatus::NoPath) {
            ++none;
            CHECK(plan.path.segments.empty());
            continue;
        }
        (plan.status == PlanStatus::Planned ? planned : direct)++;
        CAPTURE(q);
        check_reaches(plan.path, to);
        for (const Barrier& b : barriers) {
            const test::Brute brute = test::brute_clearance(plan.path, body, b.vertices, 0.25);
            CHECK(brute.clearance_m >= margin_m - 1e-6);
        }
        CHECK(test::brute_clearance(plan.path, body, boundary, 0.25, true).clearance_m >= margin_m - 1e-6);
        if (plan.status == PlanStatus::Planned && q % 8 == 0) {
            const LegPlan again = plan_leg(from, LegGoal{{to}, nullptr, {}}, site);
            REQUIRE(again.path.segments.size() == plan.path.segments.size());
            for (std::size_t s = 0; s < plan.path.segments.size(); ++s) {
                CHECK(again.path.segments[s].steer == plan.path.segments[s].steer);
                CHECK(again.path.segments[s].length_m == plan.path.segments[s].length_m);
            }
        }
    }
    MESSAGE("planned " << planned << ", direct " << direct << ", no path " << none);
    CHECK(planned >= queries / 3);
}

// Twenty shards of three hundred queries each (some 3,000 planned paths in
// all), so that ctest runs them side by side.
#define RANDOM_SITES_SHARD(n)                                                                                      \
    TEST_CASE("on random sites every planned path keeps the body clear by dense sampling, and plans alike twice: " \
              #n * kSweep) {                                                                                       \
        check_random_sites(20261221u + 7919u * (n), 300);                                                          \
    }
RANDOM_SITES_SHARD(1)
RANDOM_SITES_SHARD(2)
RANDOM_SITES_SHARD(3)
RANDOM_SITES_SHARD(4)
RANDOM_SITES_SHARD(5)
RANDOM_SITES_SHARD(6)
RANDOM_SITES_SHARD(7)
RANDOM_SITES_SHARD(8)
RANDOM_SITES_SHARD(9)
RANDOM_SITES_SHARD(10)
RANDOM_SITES_SHARD(11)
RANDOM_SITES_SHARD(12)
RANDOM_SITES_SHARD(13)
RANDOM_SITES_SHARD(14)
RANDOM_SITES_SHARD(15)
RANDOM_SITES_SHARD(16)
RANDOM_SITES_SHARD(17)
RANDOM_SITES_SHARD(18)
RANDOM_SITES_SHARD(19)
RANDOM_SITES_SHARD(20)
