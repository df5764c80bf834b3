// Point names on the canvas: twelve pairs queued two metres apart would pile
// their names on one another; each name drawn overlaps no other, the ones with
// no free place are left out, and the selected point's name is always shown.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "haulpath/io/project_file.h"
#include "temp_dir.h"
#include "test_files.h"
#include "ui_harness.h"

using haulpath::test::kDemo;
using haulpath::test::TempDir;
using haulpath::test::UiHarness;
namespace ui = haulpath::ui;

namespace {

bool overlap(const ui::WidgetRect& a, const ui::WidgetRect& b) {
    return a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y;
}

}  // namespace

TEST_CASE("crowded point names: none drawn over another, the rest left out, the selected one always shown") {
    haulpath::Scene scene = haulpath::load_project(kDemo).scene;
    scene.routes.clear();
    const haulpath::EntryExitPair west = scene.pairs[0];
    scene.pairs.clear();
    for (int k = 0; k < 12; ++k) {
        haulpath::EntryExitPair pair = west;
        pair.name = "Queue " + std::to_string(k + 1);
        pair.entry.x_m -= 2.0 * k;
        pair.exit.x_m -= 2.0 * k;
        scene.pairs.push_back(pair);
    }
    const TempDir dir;
    haulpath::save_project(scene, dir.file("queue.json"));
    UiHarness h(dir.file("queue.json"));
    h.frame();
    const std::vector<ui::WidgetRect> names = h.state.ui.labels_placed;
    // 24 entries and exits and the two dumps: some names found a place, not all.
    CHECK(names.size() >= 4);
    CHECK(names.size() < 26);
    for (std::size_t i = 0; i < names.size(); ++i)
        for (std::size_t j = i + 1; j < names.size(); ++j) {
            CAPTURE(i);
            CAPTURE(j);
            CHECK_FALSE(overlap(names[i], names[j]));
        }

    // A queued entry in the middle, whose name found no free place, selected:
    // its name is then at one of the places a name may take beside its point
    // (right or left, above or below, or stacked at most two lines down).
    const auto name_shown = [&](const std::vector<ui::WidgetRect>& placed) {
        const ImVec2 p = h.state.ui.view.worldToScreen(h.state.doc.scene().pairs[5].entry.position());
        const ImVec2 size = ImGui::CalcTextSize("Queue 6 in");
        const ImVec2 places[] = {{p.x + 12.0f, p.y + 8.0f},          {p.x + 12.0f, p.y - 8.0f - size.y},
                                 {p.x - 12.0f - size.x, p.y + 8.0f}, {p.x - 12.0f - size.x, p.y - 8.0f - size.y},
                                 {p.x + 12.0f, p.y + 9.0f + size.y}, {p.x + 12.0f, p.y + 10.0f + 2.0f * size.y}};
        for (const ui::WidgetRect& r : placed)
            for (const ImVec2& place : places)
                if (std::fabs(r.min.x - place.x) < 0.5f && std::fabs(r.min.y - place.y) < 0.5f &&
                    std::fabs(r.max.x - r.min.x - size.x) < 0.5f)
                    return true;
        return false;
    };
    REQUIRE_FALSE(name_shown(names));
    ui::Selection entry;
    entry.kind = ui::ItemKind::Entry;
    entry.index = 5;
    h.state.ui.selection = entry;
    h.frame();
    CHECK(name_shown(h.state.ui.labels_placed));
}
