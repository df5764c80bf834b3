// The Decision tab and the capital case's parameters: typed like every other
// field (unit, range, one undo step), they move the figures the tab shows,
// which are core's decision of the scene on screen; a drag moves them too.
#include <doctest/doctest.h>

#include <string>

#include "haulpath/decision/decision.h"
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
}
