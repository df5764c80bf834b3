// The bundled demo site reproduces the paper's case study: four routes (two
// entry/exit pairs, a dump in front of the crusher and one behind it), with
// savings per trip inside the ranges the paper reports.
#include <algorithm>
#include <cmath>
#include <string>

#include "haulpath/io/project_file.h"
#include "haulpath/scene/solve.h"
#include "test_support.h"

using namespace haulpath;

namespace {

const std::string kDemo = std::string(HAULPATH_ASSETS_DIR) + "/demo/demo.json";

// The crusher building on the demo image (tools/demo_site/demo_site_layout.h).
double crusher_clearance_m(const Pose& p) {
    const double qx = std::fabs(p.x_m) - 11.0, qy = std::fabs(p.y_m) - 8.0;
    return std::hypot(std::max(qx, 0.0), std::max(qy, 0.0)) + std::min(std::max(qx, qy), 0.0);
}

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

TEST_CASE("the demo's paths keep clear of the crusher") {
    const Solution s = solve(load_project(kDemo).scene);
    for (const RouteResult& r : s.routes)
        for (const VariantResult* v : {&r.turntable, &r.reverse})
            for (const Section& section : v->sections) {
                CAPTURE(r.pair);
                CAPTURE(r.dump);
                CAPTURE(section_name(section.kind));
                const Pose start = section.path.start, end = section.path.end_pose();
                for (const Pose& q : section.path.sample(0.5)) {
                    // The last metres into the dump are alongside the hopper by design.
                    const double from_dump_m = std::min(test::position_error_m(q, start), test::position_error_m(q, end));
                    if (from_dump_m < 12.0) continue;
                    CHECK(crusher_clearance_m(q) > 9.0);
                }
            }
}
