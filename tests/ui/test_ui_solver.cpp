// The solver's rules switched in the Parameters panel with no display: each
// click re-solves every route under the new rule, the results say which rule
// produced each path, and each change is one undo step.
#include <doctest/doctest.h>

#include <string>

#include "ui_harness.h"

namespace {

using haulpath::ReversePointRule;
using haulpath::Steer;
using haulpath::TurntableEntryRule;
using haulpath::test::SmallSite;
using haulpath::test::openParameters;
using haulpath::test::UiHarness;
namespace ui = haulpath::ui;

bool startsWith(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

// The straight the truck reverses into the dump, as solved.
double reversedStraightM(UiHarness& h) {
    for (const auto& section : h.state.doc.solution().routes.at(0).reverse.sections) {
        if (section.kind == haulpath::SectionKind::Reverse) return section.path.segments.back().length_m;
    }
    return -1.0;
}

void undo(UiHarness& h) {
    h.moveTo(ImVec2(5.0f, 500.0f));
    h.setCtrl(true);
    h.tapKey(ui::keys::kZ);
    h.setCtrl(false);
}

}  // namespace

TEST_CASE("the rule buttons re-solve every route, and the results name the rule") {
    SmallSite site;
    UiHarness h(site.path);
    REQUIRE(h.state.doc.solution().routes.size() == 1);
    CHECK(startsWith(h.state.doc.solution().routes[0].reverse.rule, "fastest: "));
    CHECK(startsWith(h.state.doc.solution().routes[0].turntable.rule, "exact: "));
    openParameters(h);
    const std::size_t steps = h.state.doc.undoCount();

    h.click(h.widgetCentre("solver.reverse.paper"));
    CHECK(h.state.doc.scene().solver.reverse_point == ReversePointRule::Paper);
    CHECK(startsWith(h.state.doc.solution().routes[0].reverse.rule, "paper: "));
    h.click(h.widgetCentre("solver.reverse.cheapest"));
    CHECK(startsWith(h.state.doc.solution().routes[0].reverse.rule, "cheapest: "));
    h.click(h.widgetCentre("solver.entry.paper"));
    CHECK(h.state.doc.scene().solver.turntable_entry == TurntableEntryRule::Paper);
    CHECK(startsWith(h.state.doc.solution().routes[0].turntable.rule, "paper: "));
    CHECK(h.state.doc.undoCount() == steps + 3);

    undo(h);
    CHECK(h.state.doc.scene().solver.turntable_entry == TurntableEntryRule::Exact);
    CHECK(h.state.doc.scene().solver.reverse_point == ReversePointRule::Cheapest);
    undo(h);
    CHECK(h.state.doc.scene().solver.reverse_point == ReversePointRule::Paper);
}

TEST_CASE("a typed straight is reversed into the dump until reset to the rule's default") {
    SmallSite site;
    UiHarness h(site.path);
    openParameters(h);
    CHECK(reversedStraightM(h) == doctest::Approx(15.0));

    h.typeInto("solver.min_straight", "25");
    REQUIRE(h.state.doc.scene().solver.min_reverse_straight_m);
    CHECK(*h.state.doc.scene().solver.min_reverse_straight_m == doctest::Approx(25.0));
    CHECK(reversedStraightM(h) >= 25.0 - 1e-9);

    h.click(h.widgetCentre("solver.min_straight_default"));
    CHECK_FALSE(h.state.doc.scene().solver.min_reverse_straight_m);
    CHECK(reversedStraightM(h) == doctest::Approx(15.0));
}

TEST_CASE("a reverse length limit below the straight gives each route its message, and lifting it clears it") {
    SmallSite site;
    UiHarness h(site.path);
    openParameters(h);
    h.click(h.widgetCentre("solver.limit_reverse"));
    REQUIRE(h.state.doc.scene().solver.max_reverse_length_m);
    // Switched on, the limit starts where it changes nothing.
    CHECK(*h.state.doc.scene().solver.max_reverse_length_m == doctest::Approx(60.0));
    CHECK(h.state.doc.solution().routes[0].error.empty());

    h.typeInto("solver.max_reverse", "10");
    CHECK(h.state.doc.solution().routes[0].error ==
          "no reverse point satisfies max_reverse_length_m = 10 m: the straight into the dump alone is "
          "min_reverse_straight_m = 15 m");
    h.typeInto("solver.max_reverse", "40");
    CHECK(h.state.doc.solution().routes[0].error.empty());
    CHECK(h.state.doc.solution().routes[0].reverse.length_m > 0.0);

    h.click(h.widgetCentre("solver.limit_reverse"));
    CHECK_FALSE(h.state.doc.scene().solver.max_reverse_length_m);
}
