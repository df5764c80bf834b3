// The measure tool through the UI with no display: two clicks or a drag, the
// distance and bearing it shows, Ctrl snapping its ends, Esc.
#include <doctest/doctest.h>

#include <cmath>

#include "canvas/tools/measure_tool.h"
#include "ui_harness.h"

namespace {

using namespace haulpath;
using haulpath::test::screenOf;
using haulpath::test::SmallSite;
using haulpath::test::UiHarness;
namespace keys = haulpath::ui::keys;

ImVec2 screenAt(const UiHarness& h, double x_m, double y_m) { return h.state.ui.view.worldToScreen({x_m, y_m}); }

}  // namespace

TEST_CASE("the measure text: metres, the bearing clockwise from north, and the east and north parts") {
    // A 3-4-5 triangle: 50 m at atan(30/40) = 36.87 degrees east of north.
    CHECK(ui::measureText({0.0, 0.0}, {30.0, 40.0}) == "50.00 m, bearing 36.9\xc2\xb0  (east 30.00 m, north 40.00 m)");
    CHECK(ui::measureText({10.0, 10.0}, {10.0, -5.0}) == "15.00 m, bearing 180.0\xc2\xb0  (east 0.00 m, north -15.00 m)");
    CHECK(ui::measureText({1.0, 2.0}, {1.0, 2.0}) == "0.00 m");
}

TEST_CASE("M, then two clicks, measures between them; a drag does too; Esc ends it, and nothing is edited") {
    SmallSite site;
    UiHarness h(site.path);
    const Scene before = h.state.doc.scene();
    const std::size_t steps = h.state.doc.undoCount();
    h.tapKey(keys::kM);
    REQUIRE(h.state.ui.measure.active);

    h.click(screenAt(h, -100.0, -60.0));
    h.moveTo(screenAt(h, -40.0, -90.0));
    CHECK(h.state.ui.measure.has_a);
    CHECK_FALSE(h.state.ui.measure.has_b);
    h.click(screenAt(h, -40.0, -90.0));
    REQUIRE(h.state.ui.measure.has_b);
    const ui::MeasureTool& tool = h.state.ui.measure;
    const double px_m = 1.0 / h.state.ui.view.pixelsPerMetre();
    CHECK(std::fabs(tool.a_m.x_m + 100.0) <= px_m);
    CHECK(std::fabs(tool.b_m.y_m + 90.0) <= px_m);
    CHECK(norm(tool.b_m - tool.a_m) == doctest::Approx(std::hypot(60.0, 30.0)).epsilon(2.0 * px_m / 67.0));

    // A drag: press at one end, let go at the other.
    h.drag(screenAt(h, -150.0, -30.0), screenAt(h, -150.0, -100.0));
    CHECK(h.state.ui.measure.has_b);
    CHECK(std::fabs(h.state.ui.measure.a_m.y_m + 30.0) <= px_m);
    CHECK(std::fabs(h.state.ui.measure.b_m.y_m + 100.0) <= px_m);

    // Ctrl puts an end on a point nearby: the entry, exactly.
    const Pose entry = h.state.doc.scene().pairs.at(0).entry;
    const ImVec2 near_entry = screenOf(h, entry);
    h.setCtrl(true);
    h.click(ImVec2(near_entry.x + 4.0f, near_entry.y + 3.0f));
    h.setCtrl(false);
    CHECK(h.state.ui.measure.a_m == entry.position());

    h.tapKey(keys::kEscape);
    CHECK_FALSE(h.state.ui.measure.active);
    CHECK(h.state.doc.undoCount() == steps);
    CHECK(h.state.doc.scene().dumps.at(0).pose == before.dumps.at(0).pose);
    CHECK(h.state.doc.scene().pairs.at(0).entry == before.pairs.at(0).entry);
}
