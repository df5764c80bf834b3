#include "haulpath/io/project_file.h"
#include "haulpath/scene/solve.h"

#include <algorithm>
#include <cmath>

#include "test_support.h"

using namespace haulpath;
using namespace haulpath::test;

namespace {

Pose pose(double x, double y, double bearing_deg) { return {x, y, heading_from_bearing_rad(bearing_deg)}; }

Scene two_by_two() {
    Scene s;
    s.pairs = {{"West", pose(-220, -150, 60), pose(-232, -140, 240)}, {"East", pose(240, 20, 270), pose(240, -5, 90)}};
    s.dumps = {{"Front", pose(0, -30, 180)}, {"Rear", pose(0, 40, 0)}};
    return s;
}

bool passes_through(const Path& path, const Pose& p) {
    for (const Pose& q : path.sample(1.0))
        if (position_error_m(q, p) < 1e-6 && heading_error_rad(q, p) < 1e-9) return true;
    return false;
}

void check_route_geometry(const Scene& scene, const RouteResult& r) {
    const EntryExitPair& pair = *std::find_if(scene.pairs.begin(), scene.pairs.end(), [&](auto& p) { return p.name == r.pair; });
    const DumpPoint& dump = *std::find_if(scene.dumps.begin(), scene.dumps.end(), [&](auto& d) { return d.name == r.dump; });
    CAPTURE(r.pair);
    CAPTURE(r.dump);
    REQUIRE(r.error.empty());
    // Turntable: entry -> dump (any allowed heading) ... dump -> exit.
    REQUIRE(r.turntable.sections.size() == 2);
    const Section& in = r.turntable.sections[0];
    CHECK_POSE_REACHED(in.path.start, pair.entry);
    CHECK(position_error_m(in.path.end_pose(), dump.pose) < kPoseTolM);
    const Section& out = r.turntable.sections[1];
    CHECK(out.kind == SectionKind::Outbound);
    CHECK_POSE_REACHED(out.path.start, dump.pose);
    CHECK_POSE_REACHED(out.path.end_pose(), pair.exit);
    // Reversing: entry -> reverse point, reverse into the dump facing the exit.
    REQUIRE(r.reverse.sections.size() == 3);
    CHECK_POSE_REACHED(r.reverse.sections[0].path.start, pair.entry);
    CHECK_POSE_REACHED(r.reverse.sections[0].path.end_pose(), r.reverse.reverse_point);
    CHECK(r.reverse.sections[1].kind == SectionKind::Reverse);
    CHECK(r.reverse.sections[1].gear == Gear::Reverse);
    CHECK_POSE_REACHED(r.reverse.sections[1].path.start, r.reverse.reverse_point);
    CHECK_POSE_REACHED(r.reverse.sections[1].path.end_pose(), dump.pose);
    CHECK_POSE_REACHED(r.reverse.sections[2].path.end_pose(), pair.exit);
    // The totals add up.
    for (const VariantResult* v : {&r.turntable, &r.reverse}) {
        double length = 0.0, time = 0.0, fuel = 0.0, tyre = 0.0;
        for (const Section& s : v->sections) length += s.path.length_m();
        for (const Phase& p : v->phases) {
            time += p.duration_s;
            fuel += p.fuel_l;
            tyre += p.tyre_mm;
        }
        CHECK(v->length_m == doctest::Approx(length));
        CHECK(v->time_s == doctest::Approx(time));
        CHECK(v->fuel_l == doctest::Approx(fuel));
        CHECK(v->tyre_mm == doctest::Approx(tyre));
        CHECK(v->cost == doctest::Approx(money(time, fuel, tyre, scene.costs)));
    }
    CHECK(r.saving.time_s == doctest::Approx(r.reverse.time_s - r.turntable.time_s));
    CHECK(r.saving.fuel_l == doctest::Approx(r.reverse.fuel_l - r.turntable.fuel_l));
    CHECK(r.saving.tyre_mm == doctest::Approx(r.reverse.tyre_mm - r.turntable.tyre_mm));
    CHECK(r.saving.cost == doctest::Approx(r.reverse.cost - r.turntable.cost));
}

}  // namespace

TEST_CASE("every pair x dump gets both variants, chained from entry to exit") {
    const Scene scene = two_by_two();
    const Solution sol = solve(scene);
    REQUIRE(sol.routes.size() == 4);
    CHECK(sol.routes[0].pair == "West");
    CHECK(sol.routes[0].dump == "Front");
    CHECK(sol.routes[3].pair == "East");
    CHECK(sol.routes[3].dump == "Rear");
    for (const RouteResult& r : sol.routes) check_route_geometry(scene, r);
    CHECK(sol.annual.trips == doctest::Approx(119355.0));
    CHECK(sol.currency == "AUD");
}

TEST_CASE("a straight run onto a front turntable, worked by hand") {
    Scene scene;
    scene.pairs = {{"South", pose(0, -200, 0), pose(0, -200, 180)}};
    scene.dumps = {{"Front", pose(0, 0, 180)}};
    const Solution sol = solve(scene);
    REQUIRE(sol.routes.size() == 1);
    const VariantResult& t = sol.routes[0].turntable;
    CHECK(t.form == "S / S");
    CHECK(t.rule == "exact: direct");
    CHECK(t.length_m == doctest::Approx(400.0));
    CHECK(t.rotation_s == doctest::Approx(35.0));  // a half turn at 6 deg/s, 1.2 deg/s^2
    // In: 197.857 m at 10 km/h then 1.543 s braking. Out: 5.556 s to full speed
    // over 7.716 m, then 192.284 m at 10 km/h. Plus 35 s turning and 40 s tipping.
    const double v = 10.0 / 3.6;
    const double in_s = (200.0 - v * v / 3.6) / v + v / 1.8;
    const double out_s = v / 0.5 + (200.0 - v * v / 1.0) / v;
    CHECK(t.time_s == doctest::Approx(in_s + 35.0 + 40.0 + out_s));
    const double fuel = ((200.0 - v * v / 3.6) / v * 150.0 + (v / 1.8 + 35.0) * 53.7 + 40.0 * 211.7 +
                         v / 0.5 * 361.0 + (200.0 - v * v) / v * 150.0) / 3600.0;
    CHECK(t.fuel_l == doctest::Approx(fuel));
    const double tyre = (in_s * 0.0231 + out_s * 0.0119) / 3600.0;
    CHECK(t.tyre_mm == doctest::Approx(tyre));
    // Without a turntable the truck turns round and backs in, which costs more.
    const RouteResult& r = sol.routes[0];
    CHECK(r.saving.time_s > 0.0);
    CHECK(r.saving.fuel_l > 0.0);
    CHECK(r.reverse.form.find('|') != std::string::npos);
}

TEST_CASE("waypoints are passed through in order, in their own section") {
    Scene scene = two_by_two();
    RouteSettings& rs = scene.route_settings_for_edit("West", "Rear");
    rs.waypoints.inbound_turntable = {pose(-120, -60, 45), pose(-60, 0, 30)};
    rs.waypoints.inbound_reverse = {pose(-100, -20, 60)};
    rs.waypoints.outbound = {pose(-80, -120, 230)};
    const Solution sol = solve(scene);
    const RouteResult& r = sol.routes[1];
    REQUIRE(r.dump == "Rear");
    check_route_geometry(scene, r);
    for (const Pose& w : rs.waypoints.inbound_turntable) CHECK(passes_through(r.turntable.sections[0].path, w));
    CHECK(passes_through(r.reverse.sections[0].path, rs.waypoints.inbound_reverse[0]));
    CHECK(passes_through(r.turntable.sections[1].path, rs.waypoints.outbound[0]));
    CHECK(passes_through(r.reverse.sections[2].path, rs.waypoints.outbound[0]));
    // Three legs inbound with a turntable: three forms joined by '+'.
    CHECK(std::count(r.turntable.sections[0].form.begin(), r.turntable.sections[0].form.end(), '+') == 2);
    // Other routes are untouched.
    CHECK_FALSE(passes_through(sol.routes[0].turntable.sections[0].path, rs.waypoints.inbound_turntable[0]));
}

TEST_CASE("a pinned reverse point is used as given") {
    Scene scene = two_by_two();
    const Pose pinned = pose(30, -80, 300);
    scene.route_settings_for_edit("East", "Front").reverse_point = pinned;
    const Solution sol = solve(scene);
    const RouteResult& r = sol.routes[2];
    REQUIRE(r.pair == "East");
    REQUIRE(r.dump == "Front");
    CHECK(r.reverse.rule == "pinned");
    CHECK(r.reverse.reverse_point_pinned);
    CHECK_POSE_REACHED(r.reverse.reverse_point, pinned);
    check_route_geometry(scene, r);
    CHECK(sol.routes[0].reverse.rule.rfind("fastest: ", 0) == 0);
}

TEST_CASE("the paper's word set keeps CCC words out of every section") {
    Scene scene = two_by_two();
    scene.solver.dubins_words = WordSet::Paper;
    Rng rng(71);
    for (int i = 0; i < 50; ++i) {
        scene.dumps[0].pose = rng.pose(60.0);
        for (const RouteResult& r : solve(scene).routes)
            for (const VariantResult* v : {&r.turntable, &r.reverse})
                for (const Section& s : v->sections) {
                    CHECK(s.form.find("LRL") == std::string::npos);
                    CHECK(s.form.find("RLR") == std::string::npos);
                }
    }
}

TEST_CASE("degenerate geometry gives a defined result, never NaN") {
    Scene scene;
    scene.pairs = {{"OnTop", pose(0, 0, 180), pose(0, 0, 0)}, {"Here", pose(10, 10, 90), pose(10, 10, 90)}};
    scene.dumps = {{"D", pose(0, 0, 180)}};
    RouteSettings& rs = scene.route_settings_for_edit("Here", "D");
    rs.waypoints.inbound_turntable = {pose(10, 10, 90), pose(10, 10, 90)};  // at its neighbour's position
    rs.waypoints.outbound = {pose(0, 0, 180)};
    rs.reverse_point = pose(0, 0, 180);  // pinned on the dump itself
    const Solution sol = solve(scene);
    for (const RouteResult& r : sol.routes) {
        CHECK(r.error.empty());
        for (const VariantResult* v : {&r.turntable, &r.reverse}) {
            CHECK(std::isfinite(v->time_s));
            CHECK(std::isfinite(v->fuel_l));
            CHECK(std::isfinite(v->tyre_mm));
            CHECK(std::isfinite(v->length_m));
            CHECK(v->time_s >= scene.truck.tipping_duration_s);
        }
    }
    CHECK(std::isfinite(sol.annual.cost));
}

TEST_CASE("a large scene solves completely") {
    Scene scene;
    Rng rng(72);
    for (int i = 0; i < 20; ++i)
        scene.pairs.push_back({"P" + std::to_string(i), rng.pose(400.0), rng.pose(400.0)});
    for (int j = 0; j < 10; ++j) scene.dumps.push_back({"D" + std::to_string(j), rng.pose(60.0)});
    for (const EntryExitPair& p : scene.pairs)
        for (const DumpPoint& d : scene.dumps) {
            RouteSettings& rs = scene.route_settings_for_edit(p.name, d.name);
            rs.waypoints.inbound_turntable = {rng.pose(200.0)};
            rs.waypoints.inbound_reverse = {rng.pose(200.0)};
            rs.waypoints.outbound = {rng.pose(200.0)};
        }
    const Solution sol = solve(scene);
    REQUIRE(sol.routes.size() == 200);
    for (const RouteResult& r : sol.routes) check_route_geometry(scene, r);
}

TEST_CASE("a gear change at the reverse point: so many seconds standing, at idle fuel, no tyre, the same path") {
    Scene scene = two_by_two();
    const Solution without = solve(scene);
    scene.truck.gear_change_s = 5.0;
    const Solution with = solve(scene);
    for (std::size_t i = 0; i < with.routes.size(); ++i) {
        const RouteResult& a = without.routes[i];
        const RouteResult& b = with.routes[i];
        CAPTURE(b.pair + " -> " + b.dump);
        // 5 s at Table 1's 53.7 L/h decelerating/idling rate is 0.0745833 L.
        CHECK(b.reverse.time_s == doctest::Approx(a.reverse.time_s + 5.0));
        CHECK(b.reverse.fuel_l == doctest::Approx(a.reverse.fuel_l + 5.0 * 53.7 / 3600.0));
        CHECK(b.reverse.tyre_mm == doctest::Approx(a.reverse.tyre_mm));
        CHECK(b.reverse.length_m == doctest::Approx(a.reverse.length_m));
        CHECK(b.reverse.reverse_point == a.reverse.reverse_point);
        CHECK(b.turntable.time_s == a.turntable.time_s);
        CHECK(b.saving.time_s == doctest::Approx(a.saving.time_s + 5.0));
        // The stop sits between braking at the reverse point and reversing.
        const auto stop = std::find_if(b.reverse.phases.begin(), b.reverse.phases.end(),
                                       [](const Phase& p) { return p.kind == PhaseKind::GearChange; });
        REQUIRE(stop != b.reverse.phases.end());
        CHECK(stop->duration_s == 5.0);
        CHECK(std::prev(stop)->kind == PhaseKind::Decelerate);
        CHECK(std::next(stop)->gear == Gear::Reverse);
    }
    // None by default: the paper's case has no stop.
    for (const Phase& p : without.routes[0].reverse.phases) CHECK(p.kind != PhaseKind::GearChange);
}

TEST_CASE("routes failing one by one never raise the year's saving: their trips are not counted, not handed on") {
    const Scene demo = load_project(std::string(HAULPATH_ASSETS_DIR) + "/demo/demo.json").scene;
    const Solution solved = solve(demo);
    REQUIRE(solved.routes.size() >= 3);
    std::vector<RouteResult> routes = solved.routes;
    // Shares as a site might give them, uneven.
    double share_total = 0.0;
    for (std::size_t i = 0; i < routes.size(); ++i) {
        REQUIRE(routes[i].error.empty());
        REQUIRE(routes[i].saving.time_s > 0.0);
        routes[i].trip_share = 1.0 + 0.5 * static_cast<double>(i);
        share_total += routes[i].trip_share;
    }
    const double trips = trips_per_year(demo.operations);
    AnnualSaving before = annual_saving(routes, demo.operations, demo.costs);
    CHECK(before.trips_not_counted == 0.0);
    double share_failed = 0.0;
    for (std::size_t i = 0; i < routes.size(); ++i) {
        CAPTURE(i);
        routes[i].error = "broken for the test";
        share_failed += routes[i].trip_share;
        const AnnualSaving after = annual_saving(routes, demo.operations, demo.costs);
        CHECK(after.time_h < before.time_h);
        CHECK(after.fuel_l < before.fuel_l);
        CHECK(after.cost < before.cost);
        CHECK(after.trips == trips);
        CHECK(after.trips_not_counted == doctest::Approx(trips * share_failed / share_total).epsilon(1e-12));
        // By hand: what is left is the sum over the routes still solved of
        // their trips times their saving.
        double time_h = 0.0;
        for (const RouteResult& r : routes)
            if (r.error.empty()) time_h += trips * r.trip_share / share_total * r.saving.time_s / 3600.0;
        CHECK(after.time_h == doctest::Approx(time_h).epsilon(1e-12));
        before = after;
    }
    CHECK(before.time_h == 0.0);
    CHECK(before.routes_counted == 0);
}
