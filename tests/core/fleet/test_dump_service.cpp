// How long a truck holds the dump. The trip's clock against phases worked by
// hand and against the speed trace integrated independently; the service on
// the demo against a brute-force scan of the body (its corners' outline
// every millimetre of the trip, its distance to the dump by its edges): the
// same places to a millimetre, the times the trip's clock gives there. With
// a turntable the service holds the turning and the tipping; reversing, the
// stop, the reverse and the tipping.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "haulpath/fleet/dump_service.h"
#include "haulpath/geom/distance.h"
#include "haulpath/io/project_file.h"
#include "haulpath/scene/solve.h"
#include "haulpath/trip/speed_trace.h"
#include "haulpath/trip/trip_clock.h"
#include "test_files.h"

using namespace haulpath;

namespace {

Phase phase(PhaseKind kind, double duration_s, double distance_m, double v0, double v1) {
    Phase p;
    p.kind = kind;
    p.duration_s = duration_s;
    p.distance_m = distance_m;
    p.start_speed_mps = v0;
    p.end_speed_mps = v1;
    return p;
}

// The body's outline's distance to a point, by its four edges (0 inside).
double outline_distance_m(const BodyShape& body, const Pose& pose, Vec2 point) {
    const std::array<Vec2, 4> c = body_corners(body, pose);
    const Polygon outline(c.begin(), c.end());
    if (point_in_polygon(point, outline)) return 0.0;
    double d = INFINITY;
    for (std::size_t i = 0; i < 4; ++i) d = std::min(d, point_segment(point, c[i], c[(i + 1) % 4]).distance_m);
    return d;
}

}  // namespace

TEST_CASE("the trip's clock, worked by hand: 0 to 5 m/s in 10 s, 20 s at 5 m/s, a 10 s turn, 5 m/s to 0 in 4 s") {
    const std::vector<Phase> phases = {phase(PhaseKind::Accelerate, 10.0, 25.0, 0.0, 5.0),
                                       phase(PhaseKind::Cruise, 20.0, 100.0, 5.0, 5.0),
                                       phase(PhaseKind::Rotate, 10.0, 0.0, 0.0, 0.0),
                                       phase(PhaseKind::Decelerate, 4.0, 10.0, 5.0, 0.0)};
    CHECK(time_at_distance_s(phases, 0.0) == 0.0);
    CHECK(time_at_distance_s(phases, -3.0) == 0.0);
    // x = a t^2 / 2 with a = 0.5: 12.5 m at sqrt(50) s.
    CHECK(time_at_distance_s(phases, 12.5) == doctest::Approx(std::sqrt(50.0)));
    CHECK(time_at_distance_s(phases, 75.0) == doctest::Approx(20.0));
    // At the turn: the moment it arrives, not after it.
    CHECK(time_at_distance_s(phases, 125.0) == doctest::Approx(30.0));
    // Braking: x = 5 t - 0.625 t^2 = 7.5 at t = 2.
    CHECK(time_at_distance_s(phases, 132.5) == doctest::Approx(42.0));
    CHECK(time_at_distance_s(phases, 135.0) == doctest::Approx(44.0));
    CHECK(time_at_distance_s(phases, 1000.0) == doctest::Approx(44.0));
}

TEST_CASE("the trip's clock on the demo: its speed trace integrated reaches each distance at the time the clock says") {
    const Scene scene = load_project(test::kDemo).scene;
    const Solution solution = solve(scene);
    for (const RouteResult& r : solution.routes) {
        for (const VariantResult* v : {&r.turntable, &r.reverse}) {
            // The trace's speed is linear between its points: distance is the
            // trapezoids' area, summed finely.
            const SpeedTrace trace = speed_trace(v->phases);
            double driven_m = 0.0;
            for (std::size_t i = 0; i + 1 < trace.points.size(); ++i) {
                const SpeedPoint a = trace.points[i], b = trace.points[i + 1];
                const double dt = b.time_s - a.time_s;
                if (dt <= 0.0) continue;
                constexpr int kSteps = 50;
                for (int k = 1; k <= kSteps; ++k) {
                    const double t = a.time_s + dt * k / kSteps;
                    const double v0 = std::fabs(a.speed_kmh) / 3.6, v1 = std::fabs(b.speed_kmh) / 3.6;
                    const double frac0 = static_cast<double>(k - 1) / kSteps, frac1 = static_cast<double>(k) / kSteps;
                    driven_m += 0.5 * (v0 + (v1 - v0) * frac0 + v0 + (v1 - v0) * frac1) * dt / kSteps;
                    // Inside the piece, away from its ends: at a stop the clock jumps.
                    if (k % 10 == 5 && (v0 > 0.0 || v1 > 0.0))
                        CHECK(time_at_distance_s(v->phases, driven_m) == doctest::Approx(t).epsilon(1e-6).scale(1.0));
                }
            }
        }
    }
}

TEST_CASE("the service at each dump on the demo, against a brute-force scan of the body every millimetre") {
    const Scene scene = load_project(test::kDemo).scene;
    const Solution solution = solve(scene);
    const BodyShape body = body_shape(scene.truck);
    for (const RouteResult& r : solution.routes) {
        CAPTURE(r.pair);
        CAPTURE(r.dump);
        const Pose dump = std::find_if(scene.dumps.begin(), scene.dumps.end(),
                                       [&](const DumpPoint& d) { return d.name == r.dump; })->pose;
        const DumpService with = turntable_service(r.turntable, scene, dump);
        const DumpService without = reverse_service(r.reverse, scene, dump);
        REQUIRE(with.ok());
        REQUIRE(without.ok());
        CHECK(with.zone_radius_m == doctest::Approx(7.5));
        // The brute force: the first and last millimetre of the trip with
        // the body in the zone.
        const auto scan = [&](const VariantResult& v, double radius_m, double from_m, double& first_m, double& last_m) {
            double length_m = 0.0;
            for (const Section& s : v.sections) length_m += s.path.length_m();
            first_m = -1.0;
            last_m = -1.0;
            for (double at_m = from_m; at_m <= length_m; at_m += 0.001) {
                if (outline_distance_m(body, v.pose_at(at_m), dump.position()) < radius_m) {
                    if (first_m < 0.0) first_m = at_m;
                    last_m = at_m;
                }
            }
        };
        double first_m = 0.0, last_m = 0.0;
        scan(r.turntable, with.zone_radius_m, 0.0, first_m, last_m);
        CHECK(std::fabs(with.from_along_m - first_m) <= 0.0015);
        CHECK(std::fabs(with.to_along_m - last_m) <= 0.0015);
        CHECK(with.from_s == doctest::Approx(time_at_distance_s(r.turntable.phases, with.from_along_m)));
        // It holds the dump all through the turning and the tipping, and the driving on and off.
        CHECK(with.service_s > r.turntable.rotation_s + scene.truck.tipping_duration_s);
        // Reversing: from the stop at the reverse point; its zone holds the whole reverse.
        double stop_m = 0.0;
        for (const Section& s : r.reverse.sections) {
            if (s.kind == SectionKind::Reverse) break;
            stop_m += s.path.length_m();
        }
        CHECK(without.from_along_m == doctest::Approx(stop_m));
        CHECK(without.zone_radius_m >= norm(r.reverse.reverse_point.position() - dump.position()));
        scan(r.reverse, without.zone_radius_m, stop_m, first_m, last_m);
        CHECK(std::fabs(without.to_along_m - last_m) <= 0.0015);
        double reverse_s = 0.0;
        for (const Phase& p : r.reverse.phases)
            if (p.gear == Gear::Reverse && p.distance_m > 0.0) reverse_s += p.duration_s;
        CHECK(without.service_s > reverse_s + scene.truck.tipping_duration_s);
        MESSAGE(r.pair << " -> " << r.dump << ": holds the dump " << with.service_s << " s with a turntable, "
                       << without.service_s << " s reversing (zone " << without.zone_radius_m << " m)");
        // A site's own zone: a wider one holds the truck longer.
        const DumpService wider = turntable_service(r.turntable, scene, dump, 20.0);
        CHECK(wider.zone_radius_m == 20.0);
        CHECK(wider.service_s > with.service_s);
    }
}
