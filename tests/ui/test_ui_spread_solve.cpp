// A site of hundreds of routes in the window: opened, it draws at once and
// solves over the frames after (the window's frame budget), saying how far it
// has got; a drag's routes are solved from its own frame on; an export in between
// writes the whole answer, never a part of one.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "busy_site.h"
#include "haulpath/decision/decision.h"
#include "haulpath/io/project_file.h"
#include "haulpath/report/results_json.h"
#include "haulpath/scene/envelopes.h"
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
    const haulpath::Scene busy = haulpath::load_project(dir.file("busy.json")).scene;
    const haulpath::Solution solved = haulpath::solve(busy);
    const haulpath::Decision decision = haulpath::decide(busy, solved);
    const std::string whole = haulpath::report_json(solved, &decision);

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

    // A dump dragged: of its 15 routes, those the frame has no time for show
    // their paths from before, and are solved
    // on the frames after; then their crossings, and the whole is again
    // what a fresh solve gives.
    const std::size_t solved_before = h.state.doc.routesSolved();
    h.state.doc.edit(ui::kDumpsPart, [](haulpath::Scene& s) { s.dumps[4].pose.x_m += 1.5; });
    h.frame();
    const std::size_t solved_now = h.state.doc.routesSolved() - solved_before;
    CHECK(solved_now >= 1);
    CHECK(h.state.doc.routesBehind() == scene.pairs.size() - solved_now);
    CHECK(h.state.doc.solution().routes.size() == routes);
    CHECK(h.state.doc.working());
    while (h.state.doc.working()) {
        REQUIRE(++frames < 10000);
        h.frame();
    }
    CHECK(h.state.doc.routesSolved() - solved_before == scene.pairs.size());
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

TEST_CASE("a dump dragged on a large site: each frame solves what it has time for, a held still frame goes on, "
          "and the release ends as a fresh solve") {
    const haulpath::Scene scene = haulpath::test::busy_site(kDemo, 15, 6);
    const TempDir dir;
    haulpath::save_project(scene, dir.file("busy.json"));
    UiHarness h(kDemo);
    REQUIRE(ui::openProject(h.state, dir.file("busy.json")));
    h.frame();
    // Every route solved, crossings too, before the drag.
    CHECK_FALSE(h.state.doc.working());
    const int dragged = 2;
    const std::size_t dumps = scene.dumps.size();
    // No time to spare: each frame of the drag solves a route a thread.
    h.state.doc.setFrameBudget(1e-6);
    const ImVec2 at = screenOf(h, h.state.doc.scene().dumps[dragged].pose);
    h.moveTo(at);
    h.press();
    const std::size_t solved_before = h.state.doc.routesSolved();
    h.moveTo(ImVec2(at.x + 12.0f, at.y + 4.0f));
    const haulpath::Pose moved = h.state.doc.scene().dumps[dragged].pose;
    REQUIRE(moved.x_m != scene.dumps[dragged].pose.x_m);
    const std::size_t first = h.state.doc.routesSolved() - solved_before;
    CHECK(first >= 1);
    CHECK(first < scene.pairs.size());
    CHECK(h.state.doc.routesBehind() == scene.pairs.size() - first);
    // The routes not yet solved again still show their paths to the dump as
    // it was; those solved, to the dump where it is.
    const haulpath::Solution& during = h.state.doc.solution();
    std::size_t at_new = 0;
    for (std::size_t p = 0; p < scene.pairs.size(); ++p) {
        const haulpath::RouteResult& route = during.routes[p * dumps + dragged];
        REQUIRE_FALSE(route.turntable.sections.empty());
        const haulpath::Vec2 end = route.turntable.sections.front().path.end_pose().position();
        const bool now = haulpath::norm(end - moved.position()) < 1e-9;
        const bool was = haulpath::norm(end - scene.dumps[dragged].pose.position()) < 1e-9;
        CHECK((now || was));
        CHECK(now == !h.state.doc.routeBehind(p * dumps + dragged));
        at_new += now ? 1 : 0;
    }
    CHECK(at_new == first);
    // The envelopes as they are now, half caught up.
    const std::size_t route = dragged + dumps * (scene.pairs.size() - 1);
    REQUIRE(h.state.doc.routeBehind(route));
    const haulpath::Polygon envelope_before =
        h.state.derived.envelopes(h.state.doc).routes.at(route).turntable.outlines.at(0);
    // Held still: the frames go on with the routes behind, then the crossings.
    int frames = 0;
    std::size_t behind = h.state.doc.routesBehind();
    while (h.state.doc.routesBehind() > 0) {
        REQUIRE(++frames < 1000);
        h.frame();
        CHECK(h.state.doc.routesBehind() < behind);
        behind = h.state.doc.routesBehind();
    }
    CHECK(h.state.doc.scene().dumps[dragged].pose.x_m == moved.x_m);
    // With no edit since, the envelopes are those of the routes caught up.
    const std::vector<haulpath::RouteEnvelopes> fresh =
        haulpath::route_envelopes(h.state.doc.scene(), haulpath::solve(h.state.doc.scene()));
    const haulpath::Polygon envelope_after = h.state.derived.envelopes(h.state.doc).routes.at(route).turntable.outlines.at(0);
    CHECK(envelope_after == fresh.at(route).turntable.outlines.at(0));
    CHECK_FALSE(envelope_after == envelope_before);
    h.release();
    h.state.doc.setFrameBudget(0.025);
    while (h.state.doc.working()) {
        REQUIRE(++frames < 10000);
        h.frame();
    }
    CHECK(h.state.doc.routesSolved() - solved_before == scene.pairs.size());
    CHECK(haulpath::report_json(h.state.doc.solution()) == haulpath::report_json(haulpath::solve(h.state.doc.scene())));
}
