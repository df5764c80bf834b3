// The Help menu: its controls are docs/app.md's, row for row, and it opens.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>

#include "panels/help.h"
#include "ui_harness.h"

namespace {

using haulpath::test::SmallSite;
using haulpath::test::UiHarness;

std::string appDoc() {
    std::ifstream in(std::string(HAULPATH_ASSETS_DIR) + "/../docs/app.md");
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace

TEST_CASE("every control in Help > Controls is a row of docs/app.md's controls table, and none is missing") {
    const std::string text = appDoc();
    REQUIRE_FALSE(text.empty());
    const std::string start = "| To | Do |\n|---|---|\n";
    const std::size_t table = text.find(start);
    REQUIRE(table != std::string::npos);
    std::size_t at = table + start.size();
    std::vector<std::string> rows;
    while (at < text.size() && text[at] == '|') {
        const std::size_t end = text.find(" |", at + 2);
        rows.push_back(text.substr(at + 2, end - at - 2));
        at = text.find('\n', at) + 1;
    }
    const auto& controls = haulpath::ui::controls();
    REQUIRE(rows.size() == controls.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        CAPTURE(i);
        CHECK(rows[i] == controls[i].to);
    }
}

TEST_CASE("Help > Controls and Help > About open their windows") {
    SmallSite site;
    UiHarness h(site.path);
    h.click(h.widgetCentre("menu.help"));
    h.frame();
    h.click(h.widgetCentre("menu.help.controls"));
    CHECK(h.state.ui.show_controls);
    h.moveTo(ImVec2(800.0f, 500.0f));
    h.frame();
    h.click(h.widgetCentre("menu.help"));
    h.frame();
    h.click(h.widgetCentre("menu.help.about"));
    CHECK(h.state.ui.show_about);
    h.frame();
}
