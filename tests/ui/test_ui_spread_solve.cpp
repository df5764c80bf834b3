// A site of hundreds of routes in the window: opened, it draws at once and
// solves over the frames after (the window's frame budget), saying how far it
// has got; a drag's routes are solved on its own frame; an export in between
// writes the whole answer, never a part of one.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "busy_site.h"
#include "haulpath/io/project_file.h"
#include "haulpath/report/results_json.h"
#include "haulpath/scene/sensitivity.h"
#include "haulpath/scene/solve.h"
#include "haulpath/scene/solve_cache.h"
#include "files/exports.h"
#include "files/project_files.h"
#include "temp_dir.h"
#include "test_files.h"
#include "ui_harness.h"

using haulpath::test::kDemo;
using haulpath::test::TempDir;
using haulpath::test::UiHarness;
namespace ui = haulpath::ui;

namespace {

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace

TEST_CASE("a large site draws at once and solves over the frames after, its progress said, its exports whole") {
    // 15 pairs x 15 dumps: more routes than one frame solves.
    const haulpath::Scene scene = haulpath::test::busy_site(kDemo, 15, 15);
    const std::size_t routes = scene.pairs.size() * scene.dumps.size();
    REQUIRE(routes > haulpath::kRoutesSolvedWhole);
    const TempDir dir;
    haulpath::save_project(scene, dir.file("busy.json"));
    const std::string whole = haulpath::report_json(haulpath::solve(haulpath::load_project(dir.file("busy.json")).scene));

    UiHarness h(kDemo);
    // A millisecond a frame: far less than the site needs.
    h.state.doc.setFrameBudget(0.001);
    REQUIRE(ui::openProject(h.state, dir.file("busy.json")));
    h.frame();
    CHECK(h.state.doc.working());
    CHECK(h.state.doc.routesTotal() == routes);
    CHECK(h.state.doc.routesPending() > 0);
    CHECK(h.state.doc.solution().routes.empty());  // no route shown until all are

    // Frames go on with it: every route, then their crossings.
    int frames = 0;
    std::size_t routes_pending = h.state.doc.routesPending();
    while (h.state.doc.routesPending() > 0) {
        REQUIRE(++frames < 5000);
        h.frame();
        CHECK(h.state.doc.routesPending() <= routes_pending);
        routes_pending = h.state.doc.routesPending();
    }
    CHECK(h.state.doc.solution().routes.size() == routes);
    CHECK(h.state.doc.working());
    CHECK(h.state.doc.crossingPairsPending() > 0);

    // An export now writes the whole solution: the same as solving the file.
    REQUIRE(ui::exportTo(h.state, ui::BrowsePurpose::ExportJson, dir.file("results.json")));
    CHECK(read_file(dir.file("results.json")) == whole);
    CHECK_FALSE(h.state.doc.working());

    // A dump dragged: its 15 routes are solved on that frame, their
    // crossings over the frames after, and the whole is again what a fresh
    // solve gives.
    const std::size_t solved_before = h.state.doc.routesSolved();
    h.state.doc.edit(ui::kDumpsPart, [](haulpath::Scene& s) { s.dumps[4].pose.x_m += 1.5; });
    h.frame();
    CHECK(h.state.doc.routesSolved() - solved_before == scene.pairs.size());
    CHECK(h.state.doc.solution().routes.size() == routes);
    while (h.state.doc.working()) {
        REQUIRE(++frames < 10000);
        h.frame();
    }
    CHECK(haulpath::report_json(h.state.doc.solution()) == haulpath::report_json(haulpath::solve(h.state.doc.scene())));
}

namespace {

// Frames, a few milliseconds apart, until the sensitivity run is done (or
// a minute has gone).
void frames_until_sensitivity_done(UiHarness& h) {
    for (int k = 0; k < 60000 && h.state.derived.working(); ++k) {
        h.frame();
        ::usleep(1000);
    }
    h.frame();
}

void check_same_cases(const std::vector<haulpath::SensitivityGroup>& got,
                      const std::vector<haulpath::SensitivityGroup>& want) {
    REQUIRE(got.size() == want.size());
    for (std::size_t g = 0; g < got.size(); ++g) {
        REQUIRE(got[g].cases.size() == want[g].cases.size());
        for (std::size_t c = 0; c < got[g].cases.size(); ++c) {
            CHECK(got[g].cases[c].label == want[g].cases[c].label);
            CHECK(got[g].cases[c].per_trip.time_s == want[g].cases[c].per_trip.time_s);
            CHECK(got[g].cases[c].annual.cost == want[g].cases[c].annual.cost);
        }
    }
}

}  // namespace

TEST_CASE("in the window the sensitivity is worked out on a thread of its own, and an edit starts it again") {
    UiHarness h(kDemo);
    h.state.doc.setFrameBudget(0.025);
    h.click(h.widgetCentre("tab.sensitivity"));
    h.frame();
    // The frame comes back at once, saying the cases are being worked out.
    const haulpath::ui::SensitivityCases& first = h.state.derived.sensitivity(h.state.doc, true);
    CHECK(first.working);
    CHECK_FALSE(first.worked_out);
    frames_until_sensitivity_done(h);
    const haulpath::ui::SensitivityCases& done = h.state.derived.sensitivity(h.state.doc, true);
    REQUIRE(done.worked_out);
    CHECK_FALSE(done.working);
    CHECK_FALSE(done.stale);
    check_same_cases(done.groups, haulpath::sensitivity(h.state.doc.scene()));

    // An edit: the cases are stale until a new run, of the edited scene, is done.
    h.state.doc.edit(haulpath::ui::kTruckPart, [](haulpath::Scene& s) { s.truck.max_reverse_speed_kmh = 3.0; });
    h.frame();
    const haulpath::ui::SensitivityCases& again = h.state.derived.sensitivity(h.state.doc, true);
    CHECK(again.stale);
    CHECK(again.working);
    // A second edit while it runs: that run is stopped, and the cases that
    // come are the second edit's.
    h.state.doc.edit(haulpath::ui::kTruckPart, [](haulpath::Scene& s) { s.truck.max_reverse_speed_kmh = 4.0; });
    frames_until_sensitivity_done(h);
    const haulpath::ui::SensitivityCases& last = h.state.derived.sensitivity(h.state.doc, true);
    CHECK_FALSE(last.stale);
    check_same_cases(last.groups, haulpath::sensitivity(h.state.doc.scene()));
}
