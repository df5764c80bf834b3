// The reverse point rules `fastest` and `cheapest` against a dense search over
// the reverse point's free parameters (the reverse arc's hand and turn, the
// straight's length), timed and costed by the route's own speed profiles and
// Table 1 rates; and the paper's rule, the limits and their messages.
#include <algorithm>
#include <vector>

#include "haulpath/approach/reverse_heading.h"
#include "haulpath/approach/reverse_objective.h"
#include "haulpath/approach/reverse_search.h"
#include "haulpath/approach/reverse_rule.h"
#include "haulpath/scene/route.h"
#include "haulpath/scene/scene.h"
#include "haulpath/scene/solve.h"
#include "test_support.h"
#include "trip_oracle.h"

using namespace haulpath;
using namespace haulpath::test;

namespace {

ReverseChoice choose(const Pose& from, const Pose& dump, const Scene& scene, double fixed_m) {
    return choose_reverse_point(from, dump, scene.truck, scene.costs, scene.solver, fixed_m);
}

// The part of a reversing trip that depends on the reverse point, costed by
// the test's own oracle (trip_oracle.h, not the library's speed profiles or
// cost model): the inbound drive (after `fixed_m` of waypoint legs) and the
// reverse, in seconds or money.
double approach_value(const Scene& scene, double fixed_m, double forward_m, double reverse_m, bool money_wanted) {
    const TruckParams& t = scene.truck;
    OracleCost c = drive_cost(fixed_m + forward_m, true, false, t.max_forward_speed_kmh / 3.6, t.acceleration_mps2,
                                t.deceleration_mps2, forward_loaded(t));
    c += drive_cost(reverse_m, false, false, t.max_reverse_speed_kmh / 3.6, t.acceleration_mps2, t.deceleration_mps2,
                      reverse_loaded(t));
    if (!money_wanted) return c.time_s;
    const CostRates& rates = scene.costs;
    return c.time_s / 3600.0 * rates.per_truck_hour + c.fuel_l * rates.per_litre_fuel + c.tyre_mm * rates.per_mm_tyre;
}

struct DenseResult {
    double value = INFINITY;
    double reverse_m = 0.0;
};

// Every reverse arc of either hand in 0.5 degree steps over the full turn, and
// every straight from the minimum in 0.5 m steps up to 40 m longer, within the
// maximum length. The cusp is found by driving out of the dump (`drive`),
// and each cell is valued by the approach objective (which
// test_approach_objective holds to the route's phases). A cell is skipped only
// when its reverse alone costs more than the best found, which cannot change
// the minimum.
DenseResult dense_search(const Scene& scene, const Pose& from, const Pose& dump, double fixed_m, bool money_wanted) {
    const double min_m = scene.solver.effective_min_reverse_straight_m();
    const double max_m = scene.solver.max_reverse_length_m.value_or(INFINITY);
    const ReverseObjective objective(scene.truck, scene.costs, money_wanted ? ReverseMeasure::Money : ReverseMeasure::Time,
                                      fixed_m);
    const double r = scene.truck.turning_radius_m;
    DenseResult best;
    for (int j = 0; j <= 80; ++j) {
        const double s = min_m + 0.5 * j;
        if (s > max_m) break;
        const Pose lined_up = drive(dump, Steer::Straight, s, r);
        for (int i = 0; i < 720; ++i) {
            const double arc_m = r * rad_from_deg(0.5 * i);
            if (arc_m + s > max_m) break;
            if (objective(0.0, arc_m + s) >= best.value) break;
            for (Steer side : {Steer::Left, Steer::Right}) {
                const Pose cusp = drive(lined_up, side, arc_m, r);
                const double forward_m = dubins_shortest_length_m(from, cusp, r, scene.solver.dubins_words);
                const double value = objective(forward_m, arc_m + s);
                if (value < best.value) best = {value, arc_m + s};
            }
        }
    }
    return best;
}

// The rule's approach, timed and costed the same way.
double rule_value(const Scene& scene, const ReverseChoice& choice, double fixed_m, bool money_wanted) {
    return approach_value(scene, fixed_m, choice.approach.forward.length_m(), choice.approach.reverse.length_m(),
                          money_wanted);
}

Scene scene_with(ReversePointRule rule) {
    Scene scene;
    scene.solver.reverse_point = rule;
    return scene;
}

// A start anywhere, or (every other case) within 60 m of the dump each way.
Pose start_near(Rng& rng, const Pose& dump, int i) {
    if (i % 2) return rng.pose(150.0);
    return {dump.x_m + rng.uniform(-60, 60), dump.y_m + rng.uniform(-60, 60), rng.uniform(0, kTwoPi)};
}

// The rule against the dense search and against the paper's rule with the same
// straight, on seeded cases that vary the straight, the word set and the
// waypoint legs before the approach.
void check_against_dense(ReversePointRule rule, bool money_wanted, unsigned seed, int cases, double max_span_m) {
    Rng rng(seed);
    for (int i = 0; i < cases; ++i) {
        Scene scene = scene_with(rule);
        if (i % 3 == 1) scene.solver.min_reverse_straight_m = 0.0;
        if (i % 4 == 2) scene.solver.dubins_words = WordSet::Paper;
        if (max_span_m > 0.0) {
            scene.solver.max_reverse_length_m = scene.solver.effective_min_reverse_straight_m() + rng.uniform(0.0, max_span_m);
        }
        const Pose dump = rng.pose(100.0);
        const Pose from = start_near(rng, dump, i);
        const double fixed_m = i % 5 == 0 ? 120.0 : 0.0;
        CAPTURE(i);
        const ReverseChoice choice = choose(from, dump, scene, fixed_m);
        REQUIRE(choice.error.empty());
        CHECK_POSE_REACHED(choice.approach.forward.end_pose(), choice.approach.reverse_point);
        CHECK_POSE_REACHED(choice.approach.reverse.end_pose(), dump);
        CHECK(choice.approach.reverse.length_m() <= scene.solver.max_reverse_length_m.value_or(INFINITY) + 1e-9);
        const double value = rule_value(scene, choice, fixed_m, money_wanted);
        const DenseResult dense = dense_search(scene, from, dump, fixed_m, money_wanted);
        // The search refines continuously, the dense one samples: it may land a
        // hair closer to a corner of the objective, never more.
        CHECK(value <= dense.value + 1e-3);
        if (!scene.solver.max_reverse_length_m) {
            Scene paper = scene;
            paper.solver.reverse_point = ReversePointRule::Paper;
            paper.solver.min_reverse_straight_m = scene.solver.effective_min_reverse_straight_m();
            const ReverseChoice by_paper = choose(from, dump, paper, fixed_m);
            CHECK(value <= rule_value(paper, by_paper, fixed_m, money_wanted) + 1e-9);
        }
    }
}

}  // namespace

TEST_CASE("fastest: never slower than a dense search over the reverse point, nor than the paper's rule") {
    check_against_dense(ReversePointRule::Fastest, false, 81, 600, 0.0);
}

TEST_CASE("cheapest: never dearer than a dense search over the reverse point, nor than the paper's rule") {
    check_against_dense(ReversePointRule::Cheapest, true, 82, 300, 0.0);
}

TEST_CASE("fastest within a maximum reverse length: never slower than the dense search within it") {
    check_against_dense(ReversePointRule::Fastest, false, 83, 300, 40.0);
}

// Layouts where the best reverse point sits in a basin too thin for a grid:
// where the forward path's straight shrinks to nothing (L S R or R S L becoming
// L R or R L), a usable stretch of it between two samples of the arc, a jump
// and the stretch's end between the same two samples, or the far corner of the
// maximum length. Each was once missed, by up to 29 s.
TEST_CASE("fastest and cheapest find the thin basins a grid of reverse points misses") {
    struct Case {
        Pose from, dump;
        ReversePointRule rule;
        double min_straight_m;
        double max_length_m;  // INFINITY: none
        WordSet words;
        double fixed_m;
    };
    const Case cases[] = {
        {{-51.691033418892317, -100.67164182412881, 4.9987053850544543},
         {-63.858855016946578, -73.307985858903592, 4.9060742048920929}, ReversePointRule::Fastest, 15.0, INFINITY,
         WordSet::Paper, 0.0},
        {{-11.809903320815629, 28.301384310824339, 0.0038034460969287032},
         {9.8753322157163268, 61.76528225316406, 4.9918853720352621}, ReversePointRule::Cheapest, 0.0, INFINITY,
         WordSet::Paper, 0.0},
        {{11.192726847733724, 58.390770153365658, 3.5242403481113884},
         {-39.260858895559394, 84.585618956051064, 3.7345998798686217}, ReversePointRule::Fastest, 15.0,
         19.927098242912464, WordSet::Paper, 0.0},
        {{-27.37542038436986, 37.957466624591504, 5.7053627518340901},
         {-47.637530620217191, 75.199242089649033, 3.2154294085619242}, ReversePointRule::Cheapest, 0.0,
         0.66982720274218743, WordSet::Paper, 120.0},
        {{-27.090056665633362, -33.739589138928132, 5.6236585702958894},
         {-60.33108201269085, -27.685361750603491, 6.1963758331771235}, ReversePointRule::Fastest, 15.0, INFINITY,
         WordSet::All, 0.0},
        {{79.366812649131475, 68.492267224462509, 1.2900645232812757},
         {37.163965465054474, 56.726719647413745, 0.18236991579562439}, ReversePointRule::Fastest, 15.0, INFINITY,
         WordSet::All, 0.0},
        {{50.099371718166211, -61.216741663026397, 3.9176112480361054},
         {19.568780906480015, -61.085777213683428, 5.6771509326641576}, ReversePointRule::Fastest, 0.0,
         31.27017774804202, WordSet::Paper, 0.0},
        {{-92.637694091101594, 37.662975058009657, 5.9331538014661085},
         {-37.707713438007616, 38.116266380026673, 2.2010517033372259}, ReversePointRule::Fastest, 15.0,
         31.304538378565635, WordSet::All, 0.0},
        {{93.879239445710184, 54.113950718192015, 3.1163443785863323},
         {97.612725644798559, -2.5903720770398451, 3.7534198425497314}, ReversePointRule::Fastest, 15.0,
         30.786825080857483, WordSet::Paper, 0.0},
        {{9.0479592983629544, 47.28499501422862, 0.083651554278737369},
         {-2.8327260350709054, 81.1480085154449, 4.9631706539181586}, ReversePointRule::Fastest, 15.0, INFINITY,
         WordSet::All, 0.0},
        {{-38.981657315487396, 24.931276548432919, 2.3588025073448393},
         {6.7396434649156021, 40.447773367322412, 6.1398275286233694}, ReversePointRule::Cheapest, 15.0,
         16.064873336255154, WordSet::All, 0.0},
    };
    for (const Case& c : cases) {
        Scene scene = scene_with(c.rule);
        scene.solver.min_reverse_straight_m = c.min_straight_m;
        if (std::isfinite(c.max_length_m)) scene.solver.max_reverse_length_m = c.max_length_m;
        scene.solver.dubins_words = c.words;
        const bool money_wanted = c.rule == ReversePointRule::Cheapest;
        CAPTURE(c.from.x_m);
        const ReverseChoice choice = choose(c.from, c.dump, scene, c.fixed_m);
        REQUIRE(choice.error.empty());
        CHECK_POSE_REACHED(choice.approach.forward.end_pose(), choice.approach.reverse_point);
        CHECK_POSE_REACHED(choice.approach.reverse.end_pose(), c.dump);
        const double value = rule_value(scene, choice, c.fixed_m, money_wanted);
        CHECK(value <= dense_search(scene, c.from, c.dump, c.fixed_m, money_wanted).value + 1e-3);
    }
}

// Other trucks: where reversing is nearly as quick as driving forward, a short
// reverse arc before the straight can pay where Table 1's truck would back
// straight in; tight and wide turning circles change every edge.
TEST_CASE("fastest and cheapest hold against the dense search for other trucks") {
    Rng rng(87);
    for (int i = 0; i < 300; ++i) {
        Scene scene = scene_with(i % 2 ? ReversePointRule::Cheapest : ReversePointRule::Fastest);
        TruckParams& t = scene.truck;
        t.turning_radius_m = rng.uniform(8.0, 40.0);
        t.max_forward_speed_kmh = rng.uniform(5.0, 40.0);
        t.max_reverse_speed_kmh = rng.uniform(1.0, t.max_forward_speed_kmh);
        t.acceleration_mps2 = rng.uniform(0.1, 2.0);
        t.deceleration_mps2 = rng.uniform(0.2, 3.0);
        if (i % 3 == 1) scene.solver.min_reverse_straight_m = 0.0;
        const Pose dump = rng.pose(100.0);
        const Pose from = start_near(rng, dump, i);
        CAPTURE(i);
        const bool money_wanted = i % 2 == 1;
        const ReverseChoice choice = choose(from, dump, scene, 0.0);
        REQUIRE(choice.error.empty());
        CHECK_POSE_REACHED(choice.approach.reverse.end_pose(), dump);
        CHECK(rule_value(scene, choice, 0.0, money_wanted) <=
              dense_search(scene, from, dump, 0.0, money_wanted).value + 1e-3);
    }
    // Two that were once missed by a short arc: the best is 2.7 and 3.9
    // degrees of reverse arc before the straight, not the straight alone.
    struct Case {
        Pose from, dump;
        ReversePointRule rule;
        double r_m, forward_kmh, reverse_kmh, acceleration_mps2, deceleration_mps2;
    };
    const Case cases[] = {
        {{29.283947004758538, -39.329914894717739, 4.9656176880505241},
         {69.406535211024902, 10.968960847095332, 3.2671741971108084}, ReversePointRule::Fastest, 19.060131194876405,
         19.461128247882222, 11.863665803449431, 0.34935416334939473, 2.6375457092169543},
        {{118.66045743819649, -128.73839904648031, 1.2499986646661445},
         {41.942030017150131, -17.310765389423622, 4.2534568563824164}, ReversePointRule::Cheapest, 37.068428059986609,
         10.693674653567935, 5.0584980464999276, 0.21704920283644136, 1.4485299928474962},
    };
    for (const Case& c : cases) {
        Scene scene = scene_with(c.rule);
        scene.truck.turning_radius_m = c.r_m;
        scene.truck.max_forward_speed_kmh = c.forward_kmh;
        scene.truck.max_reverse_speed_kmh = c.reverse_kmh;
        scene.truck.acceleration_mps2 = c.acceleration_mps2;
        scene.truck.deceleration_mps2 = c.deceleration_mps2;
        const bool money_wanted = c.rule == ReversePointRule::Cheapest;
        const ReverseChoice choice = choose(c.from, c.dump, scene, 0.0);
        REQUIRE(choice.error.empty());
        REQUIRE(choice.approach.reverse.segments.size() == 2);
        CHECK(choice.approach.reverse.segments.front().length_m > c.r_m * rad_from_deg(1.0));
        CHECK(rule_value(scene, choice, 0.0, money_wanted) <=
              dense_search(scene, c.from, c.dump, 0.0, money_wanted).value + 1e-3);
    }
}

TEST_CASE("every rule reverses the minimum straight into the dump, after at most one arc") {
    Rng rng(84);
    for (int i = 0; i < 300; ++i) {
        const ReversePointRule rule = static_cast<ReversePointRule>(i % 3);
        Scene scene = scene_with(rule);
        if (i % 2) scene.solver.min_reverse_straight_m = rng.uniform(0.0, 40.0);
        const double straight_m = scene.solver.effective_min_reverse_straight_m();
        const Pose dump = rng.pose(100.0);
        const Pose from = start_near(rng, dump, i);
        CAPTURE(i);
        const ReverseChoice choice = choose(from, dump, scene, 0.0);
        REQUIRE(choice.error.empty());
        const Path& reverse = choice.approach.reverse;
        CHECK_POSE_REACHED(reverse.end_pose(), dump);
        REQUIRE(reverse.segments.size() <= 2);
        for (const Segment& seg : reverse.segments) CHECK(seg.gear == Gear::Reverse);
        if (straight_m > kLengthEpsM) {
            REQUIRE_FALSE(reverse.segments.empty());
            CHECK(reverse.segments.back().steer == Steer::Straight);
            CHECK(reverse.segments.back().length_m >= straight_m - 1e-9);
        }
        if (reverse.segments.size() == 2) CHECK(reverse.segments.front().steer != Steer::Straight);
    }
    CHECK(scene_with(ReversePointRule::Paper).solver.effective_min_reverse_straight_m() == 0.0);
    CHECK(scene_with(ReversePointRule::Fastest).solver.effective_min_reverse_straight_m() == 15.0);
}

TEST_CASE("the rule is named with the reverse it chose") {
    // Straight at a dump 150 m north whose exit faces north: the truck turns
    // round ahead of it and backs straight in, the 15 m it must.
    const Pose dump{0.0, 150.0, heading_from_bearing_rad(0.0)};
    const Pose from{0.0, 0.0, heading_from_bearing_rad(0.0)};
    Scene scene = scene_with(ReversePointRule::Fastest);
    CHECK(choose(from, dump, scene, 0.0).rule == "fastest: S 15.0 m");
    scene.solver.reverse_point = ReversePointRule::Cheapest;
    CHECK(choose(from, dump, scene, 0.0).rule == "cheapest: S 15.0 m");
    scene.solver.reverse_point = ReversePointRule::Paper;
    const ReverseChoice paper = choose(from, dump, scene, 0.0);
    CHECK(paper.rule == "paper: " + paper.approach.forward.form() + "|" + paper.approach.reverse.form());
    // Elsewhere a reverse arc before the straight can save a turn round.
    scene.solver.reverse_point = ReversePointRule::Fastest;
    Rng rng(85);
    int with_arc = 0;
    for (int i = 0; i < 200; ++i) {
        const Pose d = rng.pose(100.0);
        const std::string rule = choose(start_near(rng, d, i), d, scene, 0.0).rule;
        const bool arc = rule.rfind("fastest: L ", 0) == 0 || rule.rfind("fastest: R ", 0) == 0;
        if (arc) {
            ++with_arc;
            CHECK(rule.find(" deg + S ") != std::string::npos);
        } else {
            CHECK(rule == "fastest: S 15.0 m");
        }
    }
    CHECK(with_arc > 5);
}

TEST_CASE("no reverse point within the maximum length: a clear message, and the route shows it") {
    Scene scene = scene_with(ReversePointRule::Fastest);
    scene.solver.max_reverse_length_m = 10.0;
    const Pose dump{0.0, 0.0, heading_from_bearing_rad(180.0)};
    const Pose from{-150.0, -200.0, heading_from_bearing_rad(30.0)};
    CHECK(choose(from, dump, scene, 0.0).error ==
          "no reverse point satisfies max_reverse_length_m = 10 m: the straight into the dump alone is "
          "min_reverse_straight_m = 15 m");
    // Without the straight, a reverse of up to 10 m is always possible.
    scene.solver.min_reverse_straight_m = 0.0;
    const ReverseChoice short_reverse = choose(from, dump, scene, 0.0);
    CHECK(short_reverse.error.empty());
    CHECK(short_reverse.approach.reverse.length_m() <= 10.0 + 1e-9);

    // The paper's forms are fixed: here each reverses far more than 10 m.
    scene.solver.reverse_point = ReversePointRule::Paper;
    const std::string paper_error = choose(from, dump, scene, 0.0).error;
    CHECK(paper_error.rfind("no reverse point satisfies max_reverse_length_m = 10 m: the paper's rule reverses at least ", 0) == 0);
    scene.solver.max_reverse_length_m.reset();
    const double paper_m = choose(from, dump, scene, 0.0).approach.reverse.length_m();
    scene.solver.max_reverse_length_m = paper_m + 1.0;
    CHECK(choose(from, dump, scene, 0.0).error.empty());

    // The route keeps its name and carries the message, its reverse variant
    // too; the turntable keeps its figures; the annual figures skip the route.
    scene.solver.reverse_point = ReversePointRule::Fastest;
    scene.solver.min_reverse_straight_m.reset();
    scene.solver.max_reverse_length_m = 10.0;
    const EntryExitPair pair{"South", from, {-150.0, -210.0, heading_from_bearing_rad(210.0)}};
    const DumpPoint front{"Front", dump};
    const RouteResult route = solve_route(scene, pair, front, nullptr);
    CHECK(route.pair == "South");
    CHECK(route.error.rfind("no reverse point satisfies max_reverse_length_m = 10 m", 0) == 0);
    CHECK(route.turntable.solved());
    CHECK(route.turntable.time_s > 0.0);
    CHECK(route.reverse.sections.empty());
    CHECK(route.reverse.error == route.error);
    CHECK(annual_saving({route}, scene.operations, scene.costs).left_out ==
          std::vector<std::string>{"South -> Front: " + route.error});

    // A pinned reverse point overrides every rule and limit.
    RouteSettings pinned;
    pinned.reverse_point = Pose{0.0, -40.0, heading_from_bearing_rad(180.0)};
    const RouteResult kept = solve_route(scene, pair, front, &pinned);
    CHECK(kept.error.empty());
    CHECK(kept.reverse.rule == "pinned");
}

TEST_CASE("fastest over a whole route: never slower than the paper's reverse point") {
    Rng rng(86);
    for (int i = 0; i < 100; ++i) {
        const EntryExitPair pair{"P", rng.pose(200.0), rng.pose(200.0)};
        const DumpPoint dump{"D", rng.pose(60.0)};
        RouteSettings settings;
        if (i % 2) settings.waypoints.inbound_reverse = {rng.pose(150.0)};
        Scene fastest = scene_with(ReversePointRule::Fastest);
        fastest.solver.min_reverse_straight_m = 0.0;
        Scene paper = scene_with(ReversePointRule::Paper);
        CAPTURE(i);
        const RouteResult a = solve_route(fastest, pair, dump, &settings);
        const RouteResult b = solve_route(paper, pair, dump, &settings);
        REQUIRE(a.error.empty());
        CHECK(a.reverse.time_s <= b.reverse.time_s + 1e-9);
        CHECK(a.reverse.rule.rfind("fastest: ", 0) == 0);
        CHECK(b.reverse.rule.rfind("paper: ", 0) == 0);
        // Both variants share everything but the approach.
        CHECK(a.turntable.time_s == b.turntable.time_s);
    }
}

namespace {

// A reverse that the rule would drive: at most one arc, of at most half a
// turn, then a straight of at least `min_straight_m` into the dump. A scan's heading is a little off
// the exact one, which the shortest path makes up with a last short arc into
// the dump: one shorter than `slack_m` is let pass.
bool rule_shaped(const Path& reverse, double turning_radius_m, double min_straight_m, double slack_m = 0.0) {
    std::vector<Segment> segments = reverse.segments;
    if (!segments.empty() && segments.back().steer != Steer::Straight && segments.back().length_m < slack_m)
        segments.pop_back();
    if (segments.empty() || segments.size() > 2) return false;
    if (segments.back().steer != Steer::Straight) return false;
    if (segments.size() == 2 && segments.front().steer == Steer::Straight) return false;
    if (segments.size() == 2 && segments.front().length_m > kPi * turning_radius_m) return false;
    return segments.back().length_m >= min_straight_m - 1e-9;
}

}  // namespace

TEST_CASE("a reverse point placed by hand faces as the rule would: lined up on the dump's line, turned beside it") {
    Scene scene;
    const Pose dump{30.0, -10.0, heading_from_bearing_rad(200.0)};
    const Pose from{-200.0, -120.0, heading_from_bearing_rad(60.0)};
    const double r = scene.truck.turning_radius_m;
    const double min_straight_m = scene.solver.effective_min_reverse_straight_m();
    const auto value_of = [&](const Pose& cusp) {
        const ReverseApproach a = reverse_approach_pinned(from, cusp, dump, r, scene.solver.dubins_words);
        return approach_value(scene, 0.0, a.forward.length_m(), a.reverse.length_m(), false);
    };
    const auto at = [&](double ahead_m, double left_m) {
        return pose_from_frame(dump, Pose{ahead_m, left_m, 0.0}).position();
    };
    const auto heading_at = [&](Vec2 p) {
        return reverse_heading_at(p, from, dump, scene.truck, scene.costs, scene.solver, 0.0);
    };

    for (double ahead_m : {min_straight_m, 40.0, 90.0}) {
        CAPTURE(ahead_m);
        CHECK(std::fabs(wrap_pi(heading_at(at(ahead_m, 0.0)) - dump.heading_rad)) < 1e-12);
    }

    // Off the line: the best of a dense scan of headings among those whose
    // reverse the rule would drive, each timed by the oracle.
    for (const auto& [ahead_m, left_m] : {std::pair{40.0, 10.0}, {45.0, -8.0}, {70.0, 30.0}, {60.0, 50.0}}) {
        CAPTURE(ahead_m);
        CAPTURE(left_m);
        const Vec2 p = at(ahead_m, left_m);
        const Pose ours{p.x_m, p.y_m, heading_at(p)};
        const ReverseApproach a = reverse_approach_pinned(from, ours, dump, r, scene.solver.dubins_words);
        CHECK(rule_shaped(a.reverse, r, min_straight_m));
        const Pose in = a.reverse.end_pose();
        CHECK(std::hypot(in.x_m - dump.x_m, in.y_m - dump.y_m) < 1e-6);
        CHECK(std::fabs(wrap_pi(in.heading_rad - dump.heading_rad)) < 1e-9);
        double best = INFINITY;
        for (int i = 0; i < 36000; ++i) {
            const Pose cusp{p.x_m, p.y_m, i * kTwoPi / 36000};
            const ReverseApproach b = reverse_approach_pinned(from, cusp, dump, r, scene.solver.dubins_words);
            if (rule_shaped(b.reverse, r, min_straight_m - 0.005, 0.005)) best = std::min(best, value_of(cusp));
        }
        REQUIRE(best < INFINITY);
        CHECK(value_of(ours) <= best + 0.02);  // the scan's slack lets it shave a little
    }

    // Beside the dump, where no such reverse exists: the heading that makes
    // the shortest paths through the point quickest, against a dense scan.
    const Vec2 beside = at(0.0, 12.0);
    const Pose ours{beside.x_m, beside.y_m, heading_at(beside)};
    double best = INFINITY;
    for (int i = 0; i < 36000; ++i) best = std::min(best, value_of({beside.x_m, beside.y_m, i * kTwoPi / 36000}));
    CHECK(value_of(ours) <= best + 1e-6);
}
