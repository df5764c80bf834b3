// File > Import barriers through the shared UI, with no display: one undo
// step, problems and the entities not read in the messages, a refused import
// changing nothing.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "dxf_writer.h"
#include "temp_dir.h"
#include "files/barrier_import_dialog.h"
#include "files/exports.h"
#include "ui_harness.h"

namespace {

using haulpath::test::DxfDrawing;
using haulpath::test::SmallSite;
using haulpath::test::UiHarness;
namespace ui = haulpath::ui;

std::string writeDrawing(const UiHarness& h) {
    DxfDrawing drawing;
    drawing.lwpolyline("STOCKPILE", "B1", {{-100, 50}, {-80, 50}, {-80, 70}, {-100, 70}}, true);
    drawing.circle("STOCKPILE", "B2", -150, 80, 10);
    drawing.lwpolyline("PAD", "B3", {{-300, -150}, {150, -150}, {150, 150}, {-300, 150}}, true);
    drawing.lwpolyline("BERM", "B4", {{0, 100}, {40, 100}, {40, 110}}, false);
    const std::string path = h.tempPath("site.dxf");
    std::ofstream(path) << drawing.text();
    return path;
}

}  // namespace

TEST_CASE("importing barriers is one undo step; its problems go to the messages") {
    SmallSite site;
    UiHarness h(site.path);
    const std::string drawing = writeDrawing(h);
    const haulpath::Scene before = h.state.doc.scene();
    const std::size_t steps = h.state.doc.undoCount();

    haulpath::BarrierImportOptions options;
    options.boundary_layer = "PAD";
    REQUIRE(ui::importBarriers(h.state, drawing, options));
    h.frame();
    CHECK(h.state.doc.undoCount() == steps + 1);
    CHECK(h.state.doc.dirty());
    REQUIRE(h.state.doc.scene().barriers.size() == 2);
    CHECK(h.state.doc.scene().barriers[0].name == "STOCKPILE 1");
    CHECK(h.state.doc.scene().site.boundary);
    REQUIRE(h.state.files.warnings.size() == 1);
    CHECK(h.state.files.warnings[0] == "site.dxf: layer BERM, LWPOLYLINE B4: not closed: its ends are 41.231 m apart");
    CHECK(h.state.ui.status == "Imported 2 barriers and the boundary from site.dxf; 1 left out, see Messages");

    h.state.doc.undo();
    h.frame();
    CHECK(h.state.doc.scene() == before);
    CHECK_FALSE(h.state.doc.dirty());
    h.state.doc.redo();
    h.frame();
    CHECK(h.state.doc.scene().barriers.size() == 2);

    // Again: the layer's barriers are replaced, not doubled; the scene is as
    // it was, so the history gains no step.
    REQUIRE(ui::importBarriers(h.state, drawing, options));
    h.frame();
    CHECK(h.state.doc.scene().barriers.size() == 2);
    CHECK(h.state.doc.undoCount() == steps + 1);
}

TEST_CASE("a refused import or an unreadable drawing shows why and changes nothing") {
    SmallSite site;
    UiHarness h(site.path);
    const std::string drawing = writeDrawing(h);
    const std::size_t steps = h.state.doc.undoCount();
    haulpath::BarrierImportOptions options;
    options.boundary_layer = "STOCKPILE";
    CHECK_FALSE(ui::importBarriers(h.state, drawing, options));
    CHECK(h.state.files.error == drawing + ": layer STOCKPILE: 2 closed outlines; the boundary must be exactly one");
    h.state.files.error.clear();
    const std::string text = h.tempPath("notes.dxf");
    std::ofstream(text) << "hello\n";
    CHECK_FALSE(ui::importBarriers(h.state, text, {}));
    CHECK(h.state.files.error == text + ": not a DXF drawing: it does not begin with a group code");
    CHECK_FALSE(ui::beginBarrierImport(h.state, text));
    h.frame();
    CHECK(h.state.doc.undoCount() == steps);
    CHECK(h.state.doc.scene().barriers.empty());
}

TEST_CASE("the chooser lists the drawing's layers and imports with the layers chosen") {
    SmallSite site;
    UiHarness h(site.path);
    const std::string drawing = writeDrawing(h);
    REQUIRE(ui::beginBarrierImport(h.state, drawing));
    const ui::BarrierImportChoice& choice = h.state.files.barrier_import;
    CHECK(choice.open);
    CHECK(choice.layers == std::vector<std::string>{"STOCKPILE", "PAD", "BERM"});
    h.frame();
    CHECK(ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel));
    // What the Import button does with "Barriers from STOCKPILE".
    haulpath::BarrierImportOptions options;
    options.barrier_layer = choice.layers[0];
    REQUIRE(ui::applyBarrierImport(h.state, choice.path, choice.outlines, options));
    CHECK(h.state.doc.scene().barriers.size() == 2);
    CHECK(h.state.files.warnings.empty());
}

TEST_CASE("entities that are not outlines reach the messages and the status, also when nothing can be imported") {
    SmallSite site;
    UiHarness h(site.path);
    DxfDrawing drawing;
    drawing.lwpolyline("STOCKPILE", "B1", {{-100, 50}, {-80, 50}, {-80, 70}, {-100, 70}}, true);
    drawing.label("Barriers", "2A");
    drawing.raw("0\nHATCH\n5\n2B\n8\nBarriers\n");
    const std::string path = h.tempPath("lines.dxf");
    std::ofstream(path) << drawing.text();

    REQUIRE(ui::importBarriers(h.state, path, {}));
    h.frame();
    CHECK(h.state.files.warnings ==
          std::vector<std::string>{"lines.dxf: layer Barriers, TEXT 2A: not an outline, not read",
                                   "lines.dxf: layer Barriers, HATCH 2B: a fill, not read; draw barriers as closed "
                                   "polylines, or as lines and arcs that meet end to end"});
    CHECK(h.state.ui.status == "Imported 1 barrier from lines.dxf; 2 other entities not read, see Messages");

    // Refused: the messages say what the layer held instead.
    h.state.files.warnings.clear();
    const std::size_t steps = h.state.doc.undoCount();
    haulpath::BarrierImportOptions options;
    options.barrier_layer = "Barriers";
    CHECK_FALSE(ui::importBarriers(h.state, path, options));
    CHECK(h.state.files.error == path + ": layer Barriers: no closed outline to import (see the problems above)");
    CHECK(h.state.files.warnings.size() == 2);
    CHECK(h.state.doc.undoCount() == steps);

    // A drawing of text alone opens no chooser, and says why.
    h.state.files.warnings.clear();
    h.state.files.error.clear();
    DxfDrawing only_text;
    only_text.label("Barriers", "3A");
    const std::string text_path = h.tempPath("only-text.dxf");
    std::ofstream(text_path) << only_text.text();
    CHECK_FALSE(ui::beginBarrierImport(h.state, text_path));
    CHECK(h.state.files.error == text_path + ": no closed outline to import");
    CHECK(h.state.files.warnings ==
          std::vector<std::string>{"only-text.dxf: layer Barriers, TEXT 3A: not an outline, not read"});
}

TEST_CASE("the demo's exported layout, imported with the dialog's own choice, gives back its barriers and boundary") {
    const std::string demo = std::string(HAULPATH_ASSETS_DIR) + "/demo/demo.json";
    UiHarness h(demo);
    const haulpath::Scene original = h.state.doc.scene();
    std::vector<double> times_s;
    for (const haulpath::RouteResult& r : h.state.doc.solution().routes) {
        REQUIRE(r.error.empty());
        times_s.push_back(r.turntable.time_s + r.reverse.time_s);
    }
    const std::string layout = h.tempPath("layout.dxf");
    REQUIRE(ui::exportTo(h.state, ui::BrowsePurpose::ExportDxf, layout));

    // Into the demo itself: the dialog offers BOUNDARY for the boundary and
    // leaves Haulpath's own layers out; nothing is added twice.
    const auto importWithDialog = [&] {
        REQUIRE(ui::beginBarrierImport(h.state, layout));
        const ui::BarrierImportChoice& choice = h.state.files.barrier_import;
        REQUIRE(choice.boundary_layer > 0);
        CHECK(choice.layers[static_cast<std::size_t>(choice.boundary_layer - 1)] == "BOUNDARY");
        CHECK(choice.barrier_layer == 0);
        h.frame();
        h.frame();
        h.click(h.widgetCentre("import.do"));
        h.frame();
        CHECK_FALSE(h.state.files.barrier_import.open);
        CHECK(h.state.files.error.empty());
    };
    importWithDialog();
    CHECK(h.state.doc.scene().barriers == original.barriers);
    CHECK(h.state.doc.scene().site.boundary == original.site.boundary);
    CHECK(h.state.ui.status == "Imported 0 barriers (4 more already in the project) and the boundary from layout.dxf");

    // Into the demo with its barriers and boundary gone: the same outlines
    // again, and every route solved to the same figures.
    h.state.doc.edit(ui::kBarriersPart | ui::kSitePart, [](haulpath::Scene& s) {
        s.barriers.clear();
        s.site.boundary.reset();
    });
    h.frame();
    importWithDialog();
    const haulpath::Scene& back = h.state.doc.scene();
    REQUIRE(back.barriers.size() == original.barriers.size());
    for (std::size_t i = 0; i < back.barriers.size(); ++i) {
        REQUIRE(back.barriers[i].vertices.size() == original.barriers[i].vertices.size());
        for (std::size_t k = 0; k < back.barriers[i].vertices.size(); ++k) {
            CHECK(std::fabs(back.barriers[i].vertices[k].x_m - original.barriers[i].vertices[k].x_m) <= 1e-6);
            CHECK(std::fabs(back.barriers[i].vertices[k].y_m - original.barriers[i].vertices[k].y_m) <= 1e-6);
        }
    }
    REQUIRE(back.site.boundary);
    CHECK(back.site.boundary->size() == original.site.boundary->size());
    const auto& routes = h.state.doc.solution().routes;
    REQUIRE(routes.size() == times_s.size());
    for (std::size_t i = 0; i < routes.size(); ++i) {
        CHECK(routes[i].error.empty());
        CHECK(routes[i].turntable.time_s + routes[i].reverse.time_s == doctest::Approx(times_s[i]).epsilon(1e-6));
    }
}

TEST_CASE("the chooser's snapping tolerance reads the drawing again: lines 3 cm apart join at 0.05 m, not at 0.01 m") {
    SmallSite site;
    UiHarness h(site.path);
    DxfDrawing drawing;
    drawing.line("SHED", "C1", -100, 50, -80, 50);
    drawing.line("SHED", "C2", -80, 50, -80, 70);
    drawing.line("SHED", "C3", -80, 70, -100, 70);
    drawing.line("SHED", "C4", -100, 70, -100, 50.03);
    const std::string path = h.tempPath("shed.dxf");
    std::ofstream(path) << drawing.text();

    REQUIRE(ui::beginBarrierImport(h.state, path));
    h.frame();
    h.frame();
    CHECK(h.state.files.barrier_import.outlines.outlines.size() == 1);
    h.typeInto("import.snap", "0.01");
    h.frame();
    const ui::BarrierImportChoice& choice = h.state.files.barrier_import;
    REQUIRE(choice.open);
    CHECK(choice.snap_m == 0.01);
    CHECK(choice.outlines.outlines.empty());
    REQUIRE(choice.outlines.problems.size() == 1);
    CHECK(choice.outlines.problems[0].problem ==
          "not closed: its ends are 0.030 m apart, more than the 0.010 m within which ends are joined");
    // Back to 5 cm, and imported: one barrier, and the status says what was snapped.
    h.typeInto("import.snap", "0.05");
    h.frame();
    h.frame();
    CHECK(h.state.files.barrier_import.outlines.outlines.size() == 1);
    const std::size_t barriers = h.state.doc.scene().barriers.size();
    h.click(h.widgetCentre("import.do"));
    h.frame();
    CHECK(h.state.doc.scene().barriers.size() == barriers + 1);
    CHECK(h.state.ui.status ==
          "Imported 1 barrier from shed.dxf; 1 outline joined end to end from 4 entities, 1 end snapped to the next "
          "(0.030 m apart at most; ends are joined within 0.050 m)");
    // A tolerance out of its range is refused by the field, the drawing not read again.
    REQUIRE(ui::beginBarrierImport(h.state, path));
    h.frame();
    h.frame();
    h.typeInto("import.snap", "5");
    h.frame();
    CHECK(h.state.files.barrier_import.snap_m == kDefaultSnapM);
    CHECK(h.state.ui.field_error.message.find("from 0 to 1 m") != std::string::npos);
}
