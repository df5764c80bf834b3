// The bundled demo site reproduces the paper's case study: four routes (two
// entry/exit pairs, a dump in front of the crusher and one behind it), with
// savings per trip inside the ranges the paper reports.
#include <algorithm>
#include <cmath>
#include <string>

#include "haulpath/io/project_file.h"
#include "haulpath/scene/solve.h"
#include "haulpath/curves/dubins.h"
#include "haulpath/site/body.h"
#include "clearance_oracle.h"
#include "test_support.h"
#include "trip_oracle.h"
#include "test_files.h"

using haulpath::test::kDemo;

using namespace haulpath;

namespace {

}  // namespace

TEST_CASE("the demo loads with its site image, calibrated to the scale bar") {
    const LoadedProject p = load_project(kDemo);
    CHECK(p.warnings.empty());
    CHECK(p.scene.site.image == "site.png");
    // The scale bar's 50 m span 200 pixels.
    CHECK(p.scene.site.calibration.metres_per_pixel() == doctest::Approx(0.25));
    CHECK(p.scene.pairs.size() == 2);
    CHECK(p.scene.dumps.size() == 2);
    CHECK(trips_per_year(p.scene.operations) == doctest::Approx(109.0 * 3.0 * 365.0));
}

TEST_CASE("the demo's savings per trip fall inside the paper's ranges") {
    const Solution s = solve(load_project(kDemo).scene);
    REQUIRE(s.routes.size() == 4);
    for (const RouteResult& r : s.routes) {
        CAPTURE(r.pair);
        CAPTURE(r.dump);
        REQUIRE(r.error.empty());
        // The paper: 15-85 s, 2.0-5.8 L and 0.0003-0.0007 mm of tyre a trip.
        CHECK(r.saving.time_s >= 15.0);
        CHECK(r.saving.time_s <= 85.0);
        CHECK(r.saving.fuel_l >= 2.0);
        CHECK(r.saving.fuel_l <= 5.8);
        CHECK(r.saving.tyre_mm >= 0.0003);
        CHECK(r.saving.tyre_mm <= 0.0007);
    }
}

TEST_CASE("the demo's barriers and boundary trace its image, and every route keeps the margin from them") {
    const Scene scene = load_project(kDemo).scene;
    REQUIRE(scene.barriers.size() == 4);
    CHECK(scene.barriers[0].name == "Crusher");
    CHECK(scene.barriers[0].kind == BarrierKind::Building);
    // The crusher's walls are those make_demo_site draws: 22 m by 16 m about the origin.
    for (const Vec2& v : scene.barriers[0].vertices) {
        CHECK(std::fabs(v.x_m) == doctest::Approx(11.0));
        CHECK(std::fabs(v.y_m) == doctest::Approx(8.0));
    }
    REQUIRE(scene.site.boundary.has_value());
    const BodyShape body = body_shape(scene.truck);
    const Solution s = solve(scene);
    for (const RouteResult& r : s.routes)
        for (const VariantResult* v : {&r.turntable, &r.reverse}) {
            CAPTURE(r.pair);
            CAPTURE(r.dump);
            REQUIRE(v->clearance.checked);
            CHECK(v->clearance.ok());
            CHECK(v->clearance.min_m >= scene.truck.clearance_m);
            // The body placed every 5 cm: never nearer than the exact least clearance.
            double sampled_m = INFINITY;
            for (const Section& section : v->sections) {
                for (const Barrier& barrier : scene.barriers)
                    sampled_m = std::min(
                        sampled_m, test::brute_clearance(section.path, body, barrier.vertices, 0.05).clearance_m);
                sampled_m = std::min(
                    sampled_m,
                    test::brute_clearance(section.path, body, *scene.site.boundary, 0.05, true).clearance_m);
            }
            CHECK(sampled_m >= scene.truck.clearance_m);
            CHECK(sampled_m >= v->clearance.min_m - 1e-6);
            CHECK(sampled_m <= v->clearance.min_m + 1e-3);
        }
}

namespace {

using test::OracleCost;

Scene unpinned_demo(ReversePointRule rule, TurntableEntryRule entry, WordSet words) {
    Scene scene = load_project(kDemo).scene;
    for (RouteSettings& route : scene.routes) route.reverse_point.reset();
    scene.solver.reverse_point = rule;
    scene.solver.turntable_entry = entry;
    scene.solver.dubins_words = words;
    // The rules against dense searches with no barriers; planned round the
    // demo's barriers the reverse points move (test_solve_planning.cpp).
    scene.solver.avoid_barriers = false;
    return scene;
}

const EntryExitPair& pair_named(const Scene& s, const std::string& name) {
    return *std::find_if(s.pairs.begin(), s.pairs.end(), [&](const EntryExitPair& p) { return p.name == name; });
}
const DumpPoint& dump_named(const Scene& s, const std::string& name) {
    return *std::find_if(s.dumps.begin(), s.dumps.end(), [&](const DumpPoint& d) { return d.name == name; });
}

// The inbound waypoint legs of a section, as the oracle drives them.
double legs_m(const Pose& from, const std::vector<Pose>& waypoints, double r, WordSet words, Pose& end) {
    double length_m = 0.0;
    end = from;
    for (const Pose& w : waypoints) {
        length_m += dubins_shortest_length_m(end, w, r, words);
        end = w;
    }
    return length_m;
}

// The shortest path onto the dump with any arrival heading the turntable
// allows (within 90 degrees of facing the crusher), by a scan every 0.01 degrees.
double dense_turntable_entry_m(const Pose& from, const Pose& dump, double r, WordSet words) {
    double best_m = INFINITY;
    for (int i = -9000; i <= 9000; ++i) {
        const double heading = dump.heading_rad + kPi + rad_from_deg(i * 0.01);
        best_m = std::min(best_m, dubins_shortest_length_m(from, {dump.x_m, dump.y_m, heading}, r, words));
    }
    return best_m;
}

// The part of a reversing trip that depends on the reverse point, by the
// oracle, in seconds (or money), over a grid of reverse shapes: an arc of
// either hand every 1 degree, then a straight of at least `min_straight_m`
// every 0.5 m. Driven out of the dump forward, the shape ends at its cusp.
double dense_reverse_value(const Scene& s, const Pose& from, double fixed_m, const Pose& dump, bool money) {
    const TruckParams& t = s.truck;
    const double r = t.turning_radius_m, min_m = s.solver.effective_min_reverse_straight_m();
    const auto value = [&](double forward_m, double reverse_m) {
        OracleCost c = test::drive_cost(fixed_m + forward_m, true, false, t.max_forward_speed_kmh / 3.6, t.acceleration_mps2,
                                   t.deceleration_mps2, test::forward_loaded(t));
        c += test::drive_cost(reverse_m, false, false, t.max_reverse_speed_kmh / 3.6, t.acceleration_mps2,
                         t.deceleration_mps2, test::reverse_loaded(t));
        return money ? c.time_s / 3600.0 * s.costs.per_truck_hour + c.fuel_l * s.costs.per_litre_fuel +
                           c.tyre_mm * s.costs.per_mm_tyre
                     : c.time_s;
    };
    double best = INFINITY;
    for (Steer side : {Steer::Left, Steer::Right}) {
        for (int deg = 0; deg < 360; ++deg) {
            for (double straight_m = min_m;; straight_m += 0.5) {
                const double reverse_m = straight_m + rad_from_deg(deg) * r;
                if (value(0.0, reverse_m) - value(0.0, 0.0) > best) break;  // the reverse alone costs more
                const Pose cusp = test::drive(test::drive(dump, Steer::Straight, straight_m, r), side,
                                              rad_from_deg(deg) * r, r);
                best = std::min(best, value(dubins_shortest_length_m(from, cusp, r, s.solver.dubins_words), reverse_m));
                if (straight_m > min_m + 200.0) break;
            }
        }
    }
    return best;
}

void check_against_oracle(const Scene& scene, bool check_entry_optimal, bool check_reverse_optimal, bool money) {
    const Solution solution = solve(scene);
    const double r = scene.truck.turning_radius_m;
    REQUIRE(solution.routes.size() == 4);
    for (const RouteResult& route : solution.routes) {
        CAPTURE(route.pair + " -> " + route.dump);
        REQUIRE(route.error.empty());
        const EntryExitPair& pair = pair_named(scene, route.pair);
        const DumpPoint& dump = dump_named(scene, route.dump);
        const RouteSettings* settings = scene.route_settings(route.pair, route.dump);
        const RouteWaypoints waypoints = settings ? settings->waypoints : RouteWaypoints{};

        // With a turntable: the path reaches the dump with an allowed heading; the
        // oracle costs its lengths and its rotation.
        const VariantResult& tt = route.turntable;
        REQUIRE(tt.sections.size() == 2);
        const Pose arrival = tt.sections[0].path.end_pose();
        CHECK(test::position_error_m(arrival, dump.pose) < 1e-6);
        const double rotation_deg = deg_from_rad(std::fabs(wrap_pi(arrival.heading_rad - dump.pose.heading_rad)));
        CHECK(rotation_deg >= 90.0 - 1e-6);  // within 90 degrees of facing the crusher
        const OracleCost t_cost = test::turntable_trip(scene.truck, scene.turntable, tt.sections[0].path.length_m(),
                                                       rotation_deg, tt.sections[1].path.length_m());
        CHECK(tt.time_s == doctest::Approx(t_cost.time_s).epsilon(1e-9));
        CHECK(tt.fuel_l == doctest::Approx(t_cost.fuel_l).epsilon(1e-9));
        CHECK(tt.tyre_mm == doctest::Approx(t_cost.tyre_mm).epsilon(1e-9));
        if (check_entry_optimal) {
            Pose from;
            const double fixed_m = legs_m(pair.entry, waypoints.inbound_turntable, r, scene.solver.dubins_words, from);
            const double dense_m = dense_turntable_entry_m(from, dump.pose, r, scene.solver.dubins_words);
            CHECK(tt.sections[0].path.length_m() - fixed_m <= dense_m + 1e-6);
            CHECK(tt.sections[0].path.length_m() - fixed_m >= dense_m - 0.01);
        }

        // Reversing: forward to the cusp, back into the dump facing the exit, out.
        const VariantResult& rv = route.reverse;
        REQUIRE(rv.sections.size() == 3);
        CHECK_POSE_REACHED(rv.sections[0].path.end_pose(), rv.reverse_point);
        CHECK_POSE_REACHED(rv.sections[1].path.end_pose(), dump.pose);
        CHECK_POSE_REACHED(rv.sections[2].path.end_pose(), pair.exit);
        const OracleCost r_cost = test::reverse_trip(scene.truck, rv.sections[0].path.length_m(),
                                                     rv.sections[1].path.length_m(), rv.sections[2].path.length_m());
        CHECK(rv.time_s == doctest::Approx(r_cost.time_s).epsilon(1e-9));
        CHECK(rv.fuel_l == doctest::Approx(r_cost.fuel_l).epsilon(1e-9));
        CHECK(rv.tyre_mm == doctest::Approx(r_cost.tyre_mm).epsilon(1e-9));
        CHECK(route.saving.time_s == doctest::Approx(r_cost.time_s - t_cost.time_s).epsilon(1e-9));
        CHECK(route.saving.fuel_l == doctest::Approx(r_cost.fuel_l - t_cost.fuel_l).epsilon(1e-9));
        if (check_reverse_optimal) {
            Pose from;
            const double fixed_m = legs_m(pair.entry, waypoints.inbound_reverse, r, scene.solver.dubins_words, from);
            const double dense = dense_reverse_value(scene, from, fixed_m, dump.pose, money);
            const double forward_m = rv.sections[0].path.length_m() - fixed_m;
            OracleCost chosen = test::drive_cost(fixed_m + forward_m, true, false, scene.truck.max_forward_speed_kmh / 3.6,
                                            scene.truck.acceleration_mps2, scene.truck.deceleration_mps2,
                                            test::forward_loaded(scene.truck));
            chosen += test::drive_cost(rv.sections[1].path.length_m(), false, false, scene.truck.max_reverse_speed_kmh / 3.6,
                                  scene.truck.acceleration_mps2, scene.truck.deceleration_mps2,
                                  test::reverse_loaded(scene.truck));
            const double value = money ? chosen.time_s / 3600.0 * scene.costs.per_truck_hour +
                                             chosen.fuel_l * scene.costs.per_litre_fuel +
                                             chosen.tyre_mm * scene.costs.per_mm_tyre
                                       : chosen.time_s;
            CHECK(value <= dense + 1e-6);
        }
    }
}

}  // namespace

TEST_CASE("the demo unpinned, under the paper's rules: each trip costed by an independent oracle") {
    check_against_oracle(unpinned_demo(ReversePointRule::Paper, TurntableEntryRule::Paper, WordSet::Paper), false, false,
                         false);
}

TEST_CASE("the demo unpinned, exact entry and fastest reverse point: optimal against dense searches") {
    check_against_oracle(unpinned_demo(ReversePointRule::Fastest, TurntableEntryRule::Exact, WordSet::All), true, true,
                         false);
}

TEST_CASE("the demo unpinned, exact entry and cheapest reverse point: optimal against dense searches") {
    check_against_oracle(unpinned_demo(ReversePointRule::Cheapest, TurntableEntryRule::Exact, WordSet::All), true,
                         true, true);
}

TEST_CASE("the demo as shipped, with its pinned reverse points, costed by the oracle") {
    const Scene scene = load_project(kDemo).scene;
    check_against_oracle(scene, true, false, false);
}
