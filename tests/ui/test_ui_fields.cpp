// Typed numbers apply when the user presses Enter or leaves the field, within
// the range the project file allows; the field says why when it refuses one.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "document/selection.h"
#include "ui_harness.h"

using haulpath::test::SmallSite;
using haulpath::test::openParameters;
using haulpath::test::UiHarness;
namespace ui = haulpath::ui;

TEST_CASE("a turning radius applies on Enter, not on each keystroke, and one step of undo takes it back") {
    SmallSite site;
    UiHarness h(site.path);
    openParameters(h);
    const std::size_t solved_before = h.state.doc.routesSolved();
    const std::size_t steps_before = h.state.doc.undoCount();
    // Typing 1000 passes through 1, 10 and 100: none of them reaches the scene.
    h.typeWithoutApplying("turning radius", "1000");
    CHECK(h.state.doc.scene().truck.turning_radius_m == 28.4);
    CHECK(h.state.doc.routesSolved() == solved_before);
    h.tapKey(ui::keys::kEnter);
    CHECK(h.state.doc.scene().truck.turning_radius_m == 1000.0);
    CHECK(h.state.doc.undoCount() == steps_before + 1);
    CHECK(h.state.doc.solution().routes.at(0).error.empty());
    h.setCtrl(true);
    h.moveTo(ImVec2(5.0f, 500.0f));
    h.tapKey(ui::keys::kZ);
    h.setCtrl(false);
    CHECK(h.state.doc.scene().truck.turning_radius_m == 28.4);
}

TEST_CASE("a value outside the plausible range is refused with the range, and the last good value kept") {
    SmallSite site;
    UiHarness h(site.path);
    openParameters(h);
    h.typeInto("turning radius", "100000");
    CHECK(h.state.doc.scene().truck.turning_radius_m == 28.4);
    CHECK(h.state.ui.field_error.message == "must be from 1 to 1000 m, got 100000");
    h.typeInto("turning radius", "0.5");
    CHECK(h.state.ui.field_error.message == "must be from 1 to 1000 m, got 0.5");
    CHECK(h.state.doc.scene().truck.turning_radius_m == 28.4);
    h.typeInto("max reverse speed", "0");
    CHECK(h.state.ui.field_error.message == "must be greater than 0 and at most 200 km/h, got 0");
    CHECK(h.state.doc.scene().truck.max_reverse_speed_kmh == 2.5);
    // A good value clears the message.
    h.typeInto("max reverse speed", "3");
    CHECK(h.state.doc.scene().truck.max_reverse_speed_kmh == 3.0);
    CHECK(h.state.ui.field_error.message.empty());
}

TEST_CASE("leaving a field applies what was typed; Escape leaves the value as it was") {
    SmallSite site;
    UiHarness h(site.path);
    openParameters(h);
    h.typeWithoutApplying("tipping duration", "55");
    CHECK(h.state.doc.scene().truck.tipping_duration_s == 40.0);
    h.click(ImVec2(400.0f, 400.0f));  // on the canvas: the field loses focus
    CHECK(h.state.doc.scene().truck.tipping_duration_s == 55.0);
    h.typeWithoutApplying("tipping duration", "70");
    h.tapKey(ui::keys::kEscape);
    h.frame();
    CHECK(h.state.doc.scene().truck.tipping_duration_s == 55.0);
}

TEST_CASE("typed coordinates in the inspector keep within the site's range") {
    SmallSite site;
    UiHarness h(site.path);
    // Select the dump by clicking its knob.
    h.click(haulpath::test::screenOf(h, h.state.doc.scene().dumps[0].pose));
    h.frame();
    h.typeInto("inspector.x", "2e6");
    CHECK(h.state.doc.scene().dumps[0].pose.x_m == 0.0);
    CHECK(h.state.ui.field_error.message == "must be from -1000000 to 1000000 m, got 2e+06");
    h.typeInto("inspector.x", "-120");
    CHECK(h.state.doc.scene().dumps[0].pose.x_m == -120.0);
}

TEST_CASE("a value refused in one vertex row is said under that row alone") {
    SmallSite site;
    UiHarness h(site.path);
    const haulpath::Polygon square = {{100, 100}, {140, 100}, {140, 140}, {100, 140}};
    h.state.doc.edit(haulpath::ui::kBarriersPart, [&](haulpath::Scene& s) {
        s.barriers.push_back({"Crusher", haulpath::BarrierKind::Building, square});
        s.barriers.push_back({"Stockpile", haulpath::BarrierKind::Stockpile, square});
    });
    h.state.ui.selection = ui::outlineSelection(0);
    h.frame();
    h.frame();
    h.typeInto("outline.vertex.1.x", "2e6");
    CHECK(h.state.doc.scene().barriers[0].vertices == square);
    CHECK(h.state.ui.field_error.message == "must be from -1000000 to 1000000 m, got 2e+06");
    // Which fields show the message on a fresh frame: vertex 1's x, no other.
    const auto shownUnder = [&] {
        h.state.ui.widget_rects.clear();
        h.frame();
        std::vector<std::string> fields;
        for (const auto& [name, rect] : h.state.ui.widget_rects)
            if (name.size() > 6 && name.compare(name.size() - 6, 6, ".error") == 0) fields.push_back(name);
        return fields;
    };
    CHECK(shownUnder() == std::vector<std::string>{"outline.vertex.1.x.error"});
    // Nor under the same row of another barrier.
    h.state.ui.selection = ui::outlineSelection(1);
    h.frame();
    CHECK(shownUnder().empty());
    h.state.ui.selection = ui::outlineSelection(0);
    h.frame();
    CHECK(shownUnder() == std::vector<std::string>{"outline.vertex.1.x.error"});
    // A good value there clears it.
    h.typeInto("outline.vertex.1.x", "150");
    CHECK(h.state.doc.scene().barriers[0].vertices[1].x_m == 150.0);
    CHECK(h.state.ui.field_error.message.empty());
    CHECK(shownUnder().empty());
}

TEST_CASE("a decimal comma reads as the decimal point; a number it cannot read is refused, never filtered") {
    SmallSite site;
    UiHarness h(site.path);
    h.click(haulpath::test::screenOf(h, h.state.doc.scene().dumps[0].pose));
    h.frame();
    h.typeInto("inspector.x", "12,5");
    CHECK(h.state.doc.scene().dumps[0].pose.x_m == 12.5);
    CHECK(h.state.ui.field_error.message.empty());
    h.typeInto("inspector.y", " -7,25 ");
    CHECK(h.state.doc.scene().dumps[0].pose.y_m == -7.25);
    // Thousands separators, letters, two signs: said, and the value kept.
    const std::vector<std::pair<std::string, std::string>> refused = {
        {"1,234.5", "not a number: \"1,234.5\" (the decimals after one point or one comma, no thousands separators)"},
        {"1.234,5", "not a number: \"1.234,5\" (the decimals after one point or one comma, no thousands separators)"},
        {"12a", "not a number: \"12a\""},
        {"--3", "not a number: \"--3\""},
        {"nan", "not a number: \"nan\""},
        {"", "nothing typed"},
    };
    for (const auto& [typed, message] : refused) {
        CAPTURE(typed);
        h.typeInto("inspector.x", typed);
        CHECK(h.state.doc.scene().dumps[0].pose.x_m == 12.5);
        CHECK(h.state.ui.field_error.message == message);
    }
    h.typeInto("inspector.x", "1e400");
    CHECK(h.state.ui.field_error.message == "\"1e400\" is beyond the range of numbers");
    h.typeInto("inspector.x", "+4e1");
    CHECK(h.state.doc.scene().dumps[0].pose.x_m == 40.0);
    CHECK(h.state.ui.field_error.message.empty());
}

TEST_CASE("a field left as it shows the value keeps the value exact, not as rounded for showing") {
    SmallSite site;
    UiHarness h(site.path);
    h.state.doc.edit(ui::kAllParts, [](haulpath::Scene& s) { s.dumps[0].pose.x_m = 12.3456789; });
    h.click(haulpath::test::screenOf(h, h.state.doc.scene().dumps[0].pose));
    h.frame();
    const std::size_t steps = h.state.doc.undoCount();
    h.click(h.widgetCentre("inspector.x"));
    h.tapKey(ui::keys::kEnter);
    h.click(h.widgetCentre("inspector.x"));
    h.type("9");
    h.tapKey(ui::keys::kEscape);
    h.frame();
    CHECK(h.state.doc.scene().dumps[0].pose.x_m == 12.3456789);
    CHECK(h.state.doc.undoCount() == steps);
}

TEST_CASE("a knob clicked while Parameters or Sensitivity shows brings the Inspector forward") {
    SmallSite site;
    UiHarness h(site.path);
    const auto inspectorShown = [&] {
        h.state.ui.widget_rects.erase("inspector.x");
        h.frame();
        return h.state.ui.widget_rects.count("inspector.x") == 1;
    };
    for (const char* tab : {"tab.parameters", "tab.sensitivity"}) {
        CAPTURE(tab);
        h.click(h.widgetCentre(tab));
        h.frame();
        REQUIRE_FALSE(inspectorShown());
        // The same selection kept: the tab chosen stays.
        REQUIRE_FALSE(inspectorShown());
        h.click(haulpath::test::screenOf(h, h.state.doc.scene().pairs[0].entry));
        CHECK(inspectorShown());
        h.click(h.widgetCentre(tab));
        h.frame();
        CHECK_FALSE(inspectorShown());
        h.click(haulpath::test::screenOf(h, h.state.doc.scene().dumps[0].pose));
        CHECK(inspectorShown());
    }
}

TEST_CASE("a project's name typed, then a click elsewhere: applied as typed, one undo step") {
    SmallSite site;
    UiHarness h(site.path);
    openParameters(h);
    h.click(h.widgetCentre("project.header"));
    h.frame();
    const std::size_t steps = h.state.doc.undoCount();
    h.typeWithoutApplying("project.client", "Iron & Co");
    CHECK(h.state.doc.scene().site.client.empty());  // not on each keystroke
    h.click(ImVec2(400.0f, 400.0f));                // on the canvas: the field is left
    CHECK(h.state.doc.scene().site.client == "Iron & Co");
    CHECK(h.state.doc.undoCount() == steps + 1);
}
