// Crossings in the app with no display: the results count each route's
// crossings and the line above names them; "Reduce crossings" changes the
// layout as the core's reduction does, in one undo step, and tells what it did.
#include <doctest/doctest.h>

#include <string>

#include "haulpath/scene/reduce_crossings.h"
#include "haulpath/scene/solve.h"
#include "ui_harness.h"
#include "test_files.h"

using haulpath::test::kDemo;

namespace {

using haulpath::test::UiHarness;
namespace ui = haulpath::ui;

}  // namespace

TEST_CASE("the demo's flagged crossings are reduced by the button, one undo step, and undone by Ctrl+Z") {
    UiHarness h(kDemo);
    const haulpath::Scene given = h.state.doc.scene();
    const int before = haulpath::crossing_problems(h.state.doc.solution());
    REQUIRE(before > 0);
    // The button stands by the crossings line only while some are flagged.
    REQUIRE(h.state.ui.widget_rects.count("button.reduce_crossings") == 1);
    const std::size_t steps = h.state.doc.undoCount();
    h.click(h.widgetCentre("button.reduce_crossings"));
    h.frame();
    // The layout the core's reduction gives, and nothing else changed.
    const haulpath::CrossingReduction expected = haulpath::reduce_crossings(given);
    CHECK(h.state.doc.scene() == expected.scene);
    CHECK(haulpath::crossing_problems(h.state.doc.solution()) == haulpath::crossing_problems(expected.after));
    CHECK(haulpath::crossing_problems(h.state.doc.solution()) < before);
    CHECK(h.state.doc.undoCount() == steps + 1);
    CHECK(h.state.ui.show_reduction);
    CHECK(h.state.ui.reduction_report.find("What it costs") != std::string::npos);
    CHECK(h.state.ui.status.rfind("Reduce crossings: ", 0) == 0);
    // Closing its window and undoing: the layout given, whole.
    h.state.ui.show_reduction = false;
    h.moveTo(ImVec2(5.0f, 500.0f));
    h.setCtrl(true);
    h.tapKey(ui::keys::kZ);
    h.setCtrl(false);
    h.frame();
    CHECK(h.state.doc.scene() == given);
    CHECK(haulpath::crossing_problems(h.state.doc.solution()) == before);
}
