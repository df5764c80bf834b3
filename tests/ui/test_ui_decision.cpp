// The Decision tab and the capital case's parameters: typed like every other
// field (unit, range, one undo step), they move the figures the tab shows,
// which are core's decision of the scene on screen; a drag moves them too.
#include <doctest/doctest.h>

#include <string>

#include "haulpath/decision/capital_sensitivity.h"
#include "haulpath/decision/decision.h"
#include "haulpath/scene/scene_edits.h"
#include "ui_harness.h"

using haulpath::test::kDemo;
using haulpath::test::UiHarness;
using namespace haulpath;

namespace {

// Tall enough that the whole Parameters tab is on the screen.
void tallScreen(UiHarness& h) {
    ImGui::GetIO().DisplaySize = ImVec2(1600.0f, 2400.0f);
    h.frame();
    h.frame();
}

void openTab(UiHarness& h, const char* tab) {
    h.click(h.widgetCentre(tab));
    h.frame();
    h.frame();
}

// What the tab says of the site, as core decides it of the scene on screen.
std::string siteSaid(UiHarness& h) {
    const Decision d = decide(h.state.doc.scene(), h.state.doc.solution());
    return "site: " + payback_text(d.site);
}

}  // namespace

TEST_CASE("the Decision tab says what core decides of the scene on screen, and a price typed moves it") {
    UiHarness h(kDemo);
    tallScreen(h);
    openTab(h, "tab.decision");
    REQUIRE(h.state.ui.widget_rects.count("decision.chart") == 1);
    CHECK(h.state.ui.decision_said == siteSaid(h));
    CHECK(h.state.ui.decision_said.rfind("site: pays back in 5.4 years (7.1 discounted at 7%)", 0) == 0);

    // A price typed under Parameters: one undo step, the routes not solved again.
    openTab(h, "tab.parameters");
    const std::size_t steps = h.state.doc.undoCount();
    const std::size_t solved = h.state.doc.routesSolved();
    h.typeInto("turntable price", "30000000");
    CHECK(h.state.doc.scene().capital.turntable_price == 30'000'000.0);
    CHECK(h.state.doc.undoCount() == steps + 1);
    h.frame();
    CHECK(h.state.doc.routesSolved() == solved);
    openTab(h, "tab.decision");
    CHECK(h.state.ui.decision_said == siteSaid(h));
    CHECK(h.state.ui.decision_said.rfind("site: does not pay back within its 20-year life", 0) == 0);

    // What the figures rest on, typed, is what every output says.
    openTab(h, "tab.parameters");
    h.typeWithoutApplying("capital.price_basis", "Quote 1");
    h.click(ImVec2(400.0f, 400.0f));
    CHECK(h.state.doc.scene().capital.price_basis == "Quote 1");
    h.typeInto("capital.price_basis", "Quote Q-1183");
    CHECK(h.state.doc.scene().capital.price_basis == "Quote Q-1183");
    h.state.doc.undo();
    CHECK(h.state.doc.scene().capital.price_basis == "Quote 1");
    h.state.doc.undo();
    CHECK(h.state.doc.scene().capital.price_basis == std::string(kExamplePriceBasis));
    // A life out of range is refused with the range; the last good value kept.
    h.typeInto("design life", "80");
    CHECK(h.state.ui.field_error.message == "must be from 1 to 50 years, got 80");
    CHECK(h.state.doc.scene().capital.life_years == 20.0);
    h.typeWithoutApplying("capital.price_basis", "Quote 2");
    h.click(ImVec2(400.0f, 400.0f));
    CHECK(h.state.doc.scene().capital.price_basis == "Quote 2");
}

TEST_CASE("a dump moved: the decision follows the paths as they are") {
    UiHarness h(kDemo);
    openTab(h, "tab.decision");
    const double saving_before = decide(h.state.doc.scene(), h.state.doc.solution()).site.operating_saving_per_year;
    // Every route enveloped once for the ground.
    CHECK(h.state.derived.routesEnveloped() == 4);
    // Pull the front dump 30 m back: every route to it is longer and the saving moves.
    h.state.doc.edit(ui::kDumpsPart, [](Scene& s) { s.dumps[0].pose.y_m -= 30.0; });
    h.frame();
    h.frame();
    CHECK(h.state.ui.decision_said == siteSaid(h));
    const Decision d = decide(h.state.doc.scene(), h.state.doc.solution());
    CHECK(d.site.operating_saving_per_year == doctest::Approx(h.state.doc.solution().annual.cost));
    CHECK(d.site.operating_saving_per_year != doctest::Approx(saving_before));
    // The site's row chosen shows its chart; a dump's row shows the dump's.
    CHECK(h.state.ui.decision_case == 2);
    // Only the two routes to the dump moved were enveloped again, and the
    // envelopes are those of the paths as they are.
    CHECK(h.state.derived.routesEnveloped() == 6);
    const std::vector<RouteEnvelopes> fresh = route_envelopes(h.state.doc.scene(), h.state.doc.solution());
    const ui::EnvelopeSet& kept = h.state.derived.envelopes(h.state.doc);
    REQUIRE(kept.routes.size() == fresh.size());
    for (std::size_t i = 0; i < fresh.size(); ++i) {
        CHECK(kept.routes[i].turntable.area_m2() == doctest::Approx(fresh[i].turntable.area_m2()).epsilon(1e-12));
        CHECK(kept.routes[i].reverse.area_m2() == doctest::Approx(fresh[i].reverse.area_m2()).epsilon(1e-12));
    }
    CHECK(d.ground.site_freed_m2 == doctest::Approx(h.state.derived.decision(h.state.doc).ground.site_freed_m2));
}

TEST_CASE("the ground: its radius and clearing rate typed move the Decision tab's table and the capital; Show: Ground draws it") {
    UiHarness h(kDemo);
    tallScreen(h);
    openTab(h, "tab.decision");
    REQUIRE(h.state.ui.widget_rects.count("decision.ground") == 1);
    const GroundFreed before = ground_freed(h.state.doc.scene(), h.state.doc.solution());
    const GroundFreed& shown = h.state.derived.decision(h.state.doc).ground;
    REQUIRE(shown.dumps.size() == 2);
    CHECK(shown.site_freed_m2 == doctest::Approx(before.site_freed_m2));
    CHECK(shown.dumps[0].turntable.area_m2 == doctest::Approx(before.dumps[0].turntable.area_m2));

    // A smaller radius: less ground in both variants, one undo step, no route solved again.
    openTab(h, "tab.parameters");
    const std::size_t steps = h.state.doc.undoCount();
    const std::size_t solved = h.state.doc.routesSolved();
    h.typeInto("ground measured within", "25");
    CHECK(h.state.doc.scene().capital.ground_radius_m == 25.0);
    CHECK(h.state.doc.undoCount() == steps + 1);
    h.frame();
    CHECK(h.state.doc.routesSolved() == solved);
    const GroundFreed& smaller = h.state.derived.decision(h.state.doc).ground;
    CHECK(smaller.radius_m == 25.0);
    CHECK(smaller.site_reverse.area_m2 < before.site_reverse.area_m2);
    CHECK(smaller.site_reverse.area_m2 == doctest::Approx(ground_freed(h.state.doc.scene(), h.state.doc.solution()).site_reverse.area_m2));
    h.typeInto("ground measured within", "2");
    CHECK(h.state.ui.field_error.message == "must be from 5 to 1000 m, got 2");
    CHECK(h.state.doc.scene().capital.ground_radius_m == 25.0);

    // A clearing rate: the ground freed comes off each turntable's capital.
    h.typeInto("clearing, levelling", "200");
    CHECK(h.state.doc.scene().capital.clearing_per_m2 == 200.0);
    const Decision& d = h.state.derived.decision(h.state.doc);
    CHECK(d.site.capital == doctest::Approx(2.0 * turntable_capital(h.state.doc.scene().capital) - 200.0 * d.ground.site_freed_m2));

    // Show: Ground, from the toolbar.
    CHECK_FALSE(h.state.ui.show_ground);
    h.click(h.widgetCentre("toolbar.ground"));
    h.frame();
    CHECK(h.state.ui.show_ground);
    const ui::GroundSet& set = h.state.derived.ground(h.state.doc);
    REQUIRE(set.turntable_fill.size() == 2);
    CHECK_FALSE(set.turntable_fill[0].empty());
    CHECK_FALSE(set.reverse_fill[0].empty());
}

TEST_CASE("the Sensitivity tab gives what the decision hangs on, core's cases of the scene on screen") {
    UiHarness h(kDemo);
    tallScreen(h);
    openTab(h, "tab.sensitivity");
    // Without a frame budget (the tests), the cases are worked out at once.
    const ui::SensitivityCases& cases = h.state.derived.sensitivity(h.state.doc, true);
    REQUIRE(cases.worked_out);
    const std::vector<CapitalSensitivityGroup> expected = capital_sensitivity(h.state.doc.scene(), h.state.doc.solution());
    REQUIRE(cases.capital.size() == expected.size());
    for (std::size_t g = 0; g < expected.size(); ++g) {
        REQUIRE(cases.capital[g].cases.size() == expected[g].cases.size());
        for (std::size_t c = 0; c < expected[g].cases.size(); ++c)
            CHECK(cases.capital[g].cases[c].npv == doctest::Approx(expected[g].cases[c].npv));
    }
    h.frame();
    CHECK(h.state.ui.widget_rects.count("sensitivity.capital") == 1);
}

TEST_CASE("a dump's own turntable, typed in the Inspector: its capital in the Decision tab, one undo step each, kept by a rename") {
    UiHarness h(kDemo);
    tallScreen(h);
    openTab(h, "tab.inspector");
    h.state.ui.selection = ui::pointSelection(ui::ItemKind::Dump, 0);
    h.frame();
    h.frame();
    REQUIRE(h.state.ui.widget_rects.count("dump.own_turntable") == 1);
    const std::size_t steps = h.state.doc.undoCount();
    h.click(h.widgetCentre("dump.own_turntable"));
    h.frame();
    const OwnTurntable* own = own_turntable(h.state.doc.scene().capital, "Front");
    REQUIRE(own != nullptr);
    CHECK(*own->turntable_price == 1'800'000.0);
    CHECK(h.state.doc.undoCount() == steps + 1);
    h.typeInto("price here", "2400000");
    CHECK(*own_turntable(h.state.doc.scene().capital, "Front")->turntable_price == 2'400'000.0);
    CHECK(h.state.doc.undoCount() == steps + 2);
    h.typeInto("life here", "70");
    CHECK(h.state.ui.field_error.message == "must be from 1 to 50 years, got 70");
    const Decision& d = h.state.derived.decision(h.state.doc);
    CHECK(d.dumps[0].capital == doctest::Approx(3'100'000.0));
    CHECK(d.dumps[1].capital == doctest::Approx(2'500'000.0));
    CHECK(d.site.capital == doctest::Approx(5'600'000.0));
    // A rename keeps the dump's own figures.
    h.state.doc.edit(ui::kDumpsPart | ui::kRoutesPart | ui::kCapitalPart,
                     [](Scene& s) { REQUIRE(rename_dump(s, 0, "Front pad")); });
    REQUIRE(own_turntable(h.state.doc.scene().capital, "Front pad") != nullptr);
    h.state.doc.undo();
    // Unticked: the project's again.
    h.frame();
    h.click(h.widgetCentre("dump.own_turntable"));
    h.frame();
    CHECK(own_turntable(h.state.doc.scene().capital, "Front") == nullptr);
    CHECK(h.state.derived.decision(h.state.doc).dumps[0].capital == doctest::Approx(2'500'000.0));
}

TEST_CASE("mid-drag the decision follows the paths and keeps the last ground; let go, the ground is measured again") {
    UiHarness h(kDemo);
    const double before_m2 = h.state.derived.decision(h.state.doc).ground.site_freed_m2;
    CHECK_FALSE(h.state.derived.groundStale());
    h.state.doc.edit(ui::kDumpsPart, [](Scene& s) { s.dumps[0].pose.y_m -= 30.0; });
    h.frame();
    const Decision& held = h.state.derived.decision(h.state.doc, false);
    CHECK(h.state.derived.groundStale());
    CHECK(held.ground.site_freed_m2 == before_m2);
    // The money follows the paths as they are.
    CHECK(held.site.operating_saving_per_year == doctest::Approx(h.state.doc.solution().annual.cost));
    const Decision& let_go = h.state.derived.decision(h.state.doc, true);
    CHECK_FALSE(h.state.derived.groundStale());
    const GroundFreed fresh = ground_freed(h.state.doc.scene(), h.state.doc.solution());
    CHECK(let_go.ground.site_freed_m2 == doctest::Approx(fresh.site_freed_m2));
    CHECK(let_go.ground.site_freed_m2 != doctest::Approx(before_m2));
}
