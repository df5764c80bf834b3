// reverse_sweep: the `fastest` and `cheapest` reverse point rules against a
// dense search over the reverse point, on many random layouts. Slower than a
// test can afford; run it after changing the search:
//
//   reverse_sweep [--cases N] [--seed S] [--other-trucks] [--step-deg D] [--step-m M]
//
// Each layout draws a dump within 100 m of the origin and a start anywhere
// within 150 m (or, every other layout, within 60 m of the dump), and varies
// the rule, the straight (15 m or 0), the word set, a maximum reverse length
// and waypoint legs before the approach. With --other-trucks the turning
// radius, speeds and rates vary too. Every layout the rule does worse than the
// dense search (by more than 0.001 s or money unit) is printed in full; the
// last line counts them. Exit status 1 when there is any.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>

#include "haulpath/approach/reverse_objective.h"
#include "haulpath/curves/dubins.h"
#include "haulpath/approach/reverse_search.h"
#include "haulpath/approach/reverse_rule.h"
#include "haulpath/scene/scene.h"

using namespace haulpath;

namespace {

struct Options {
    int cases = 4000;
    unsigned seed = 1;
    bool other_trucks = false;
    double step_deg = 0.5;
    double step_m = 0.5;
};

// Every reverse arc of either hand in `step_deg` steps over the full turn and
// every straight from the minimum in `step_m` steps up to 60 m longer, within
// the maximum length; a cell whose reverse alone costs more than the best is
// skipped, which cannot change the minimum.
double dense_value(const Pose& from, const Pose& dump, const Scene& scene, const ReverseObjective& objective,
                   const Options& options) {
    const double r = scene.truck.turning_radius_m;
    const double min_m = scene.solver.effective_min_reverse_straight_m();
    const double max_m = scene.solver.max_reverse_length_m.value_or(INFINITY);
    const int arc_steps = static_cast<int>(360.0 / options.step_deg);
    double best = INFINITY;
    for (int j = 0;; ++j) {
        const double s = min_m + options.step_m * j;
        if (s > max_m || s > min_m + 60.0 || objective(0.0, s) >= best) break;
        for (int i = 0; i < arc_steps; ++i) {
            const double arc_rad = rad_from_deg(options.step_deg * i);
            if (arc_rad * r + s > max_m || objective(0.0, arc_rad * r + s) >= best) break;
            for (Steer side : {Steer::Left, Steer::Right}) {
                const ReverseShape shape{side, arc_rad, s};
                const Pose cusp = reverse_shape_cusp(dump, r, shape);
                const double forward_m = dubins_shortest_length_m(from, cusp, r, scene.solver.dubins_words);
                best = std::fmin(best, objective(forward_m, shape.length_m(r)));
            }
        }
    }
    return best;
}

bool parse(int argc, char** argv, Options& options) {
    for (int i = 1; i < argc; ++i) {
        const bool more = i + 1 < argc;
        if (!std::strcmp(argv[i], "--cases") && more) options.cases = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--seed") && more) options.seed = static_cast<unsigned>(std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--step-deg") && more) options.step_deg = std::atof(argv[++i]);
        else if (!std::strcmp(argv[i], "--step-m") && more) options.step_m = std::atof(argv[++i]);
        else if (!std::strcmp(argv[i], "--other-trucks")) options.other_trucks = true;
        else return false;
    }
    return options.cases > 0 && options.step_deg > 0.0 && options.step_m > 0.0;
}

}  // namespace

int main(int argc, char** argv) {
    Options options;
    if (!parse(argc, argv, options)) {
        std::fputs("usage: reverse_sweep [--cases N] [--seed S] [--other-trucks] [--step-deg D] [--step-m M]\n", stderr);
        return 2;
    }
    std::mt19937_64 rng(options.seed);
    const auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    const auto pose = [&](double half_m) { return Pose{uniform(-half_m, half_m), uniform(-half_m, half_m), uniform(0.0, kTwoPi)}; };
    int worse = 0;
    double worst = 0.0, search_s = 0.0;
    for (int i = 0; i < options.cases; ++i) {
        Scene scene;
        const bool money = i % 2 == 1;
        scene.solver.reverse_point = money ? ReversePointRule::Cheapest : ReversePointRule::Fastest;
        if (i % 3 == 1) scene.solver.min_reverse_straight_m = 0.0;
        if (i % 4 == 2) scene.solver.dubins_words = WordSet::Paper;
        if (i % 5 == 3) scene.solver.max_reverse_length_m = scene.solver.effective_min_reverse_straight_m() + uniform(0.0, 40.0);
        if (options.other_trucks) {
            TruckParams& t = scene.truck;
            t.turning_radius_m = uniform(8.0, 40.0);
            t.max_forward_speed_kmh = uniform(5.0, 40.0);
            t.max_reverse_speed_kmh = uniform(1.0, t.max_forward_speed_kmh);
            t.acceleration_mps2 = uniform(0.1, 2.0);
            t.deceleration_mps2 = uniform(0.2, 3.0);
        }
        const Pose dump = pose(100.0);
        const Pose from = money ? pose(150.0) : Pose{dump.x_m + uniform(-60, 60), dump.y_m + uniform(-60, 60), uniform(0, kTwoPi)};
        const double fixed_m = i % 7 == 0 ? 120.0 : 0.0;
        const ReverseObjective objective(scene.truck, scene.costs, money ? ReverseMeasure::Money : ReverseMeasure::Time,
                                          fixed_m);

        const auto start = std::chrono::steady_clock::now();
        const ReverseChoice choice = choose_reverse_point(from, dump, scene.truck, scene.costs, scene.solver, fixed_m);
        search_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double dense = dense_value(from, dump, scene, objective, options);
        const double value = choice.error.empty()
                                 ? objective(choice.approach.forward.length_m(), choice.approach.reverse.length_m())
                                 : INFINITY;
        const double gap = value - dense;
        if (!(gap <= 1e-3)) {
            ++worse;
            worst = std::fmax(worst, gap);
            std::printf("layout %d: %s %.6f, dense %.6f | from (%.17g, %.17g, %.17g) dump (%.17g, %.17g, %.17g) "
                        "straight %g max %g words %s legs %g m | truck r %.17g forward %.17g reverse %.17g "
                        "acceleration %.17g deceleration %.17g\n",
                        i, choice.error.empty() ? choice.rule.c_str() : choice.error.c_str(), value, dense, from.x_m,
                        from.y_m, from.heading_rad, dump.x_m, dump.y_m, dump.heading_rad,
                        scene.solver.effective_min_reverse_straight_m(), scene.solver.max_reverse_length_m.value_or(-1.0),
                        scene.solver.dubins_words == WordSet::All ? "all" : "paper", fixed_m,
                        scene.truck.turning_radius_m, scene.truck.max_forward_speed_kmh,
                        scene.truck.max_reverse_speed_kmh, scene.truck.acceleration_mps2, scene.truck.deceleration_mps2);
        }
    }
    std::printf("%d layouts: %d worse than the dense search (worst by %.4f); the rule took %.1f us a layout\n",
                options.cases, worse, worst, 1e6 * search_s / options.cases);
    return worse ? 1 : 0;
}
