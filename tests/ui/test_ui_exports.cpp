// File > Export: the app writes the same files as haulpath-cli export/report.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "files/exports.h"
#include "files/image_export.h"
#include "haulpath/report/dxf_export.h"
#include "haulpath/report/html_report.h"
#include "haulpath/report/results_csv.h"
#include "haulpath/report/results_json.h"
#include "haulpath/report/results_table.h"
#include "ui_harness.h"

using namespace haulpath;
using namespace haulpath::test;

namespace {

const std::string kDemo = std::string(HAULPATH_ASSETS_DIR) + "/demo/demo.json";

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

TEST_CASE("each export writes what the command line writes, of the scene on screen") {
    UiHarness h(kDemo);
    // An edit first: the export is of the scene as it now is.
    h.state.doc.edit(ui::kAllParts, [](Scene& s) { s.dumps[0].pose.x_m += 5.0; });
    h.frame();
    REQUIRE(ui::exportTo(h.state, ui::BrowsePurpose::ExportCsv, h.tempPath("r.csv")));
    CHECK(slurp(h.tempPath("r.csv")) == report_csv(h.state.doc.solution()));
    REQUIRE(ui::exportTo(h.state, ui::BrowsePurpose::ExportJson, h.tempPath("r.json")));
    CHECK(slurp(h.tempPath("r.json")) == report_json(h.state.doc.solution()));
    REQUIRE(ui::exportTo(h.state, ui::BrowsePurpose::ExportDxf, h.tempPath("r.dxf")));
    CHECK(slurp(h.tempPath("r.dxf")) == export_dxf(h.state.doc.scene(), h.state.doc.solution()));
    REQUIRE(ui::exportTo(h.state, ui::BrowsePurpose::ExportReport, h.tempPath("r.html")));
    const std::string html = slurp(h.tempPath("r.html"));
    // The site image, found beside the project, as JPEG: smaller than its PNG.
    CHECK(html.find("href=\"data:image/jpeg;base64,") != std::string::npos);
    CHECK(h.state.ui.status == "Exported " + h.tempPath("r.html"));
}

TEST_CASE("an export that cannot be written shows why and leaves nothing") {
    UiHarness h(kDemo);
    const std::string bad = h.tempPath("no/such/folder/r.dxf");
    CHECK_FALSE(ui::exportTo(h.state, ui::BrowsePurpose::ExportDxf, bad));
    CHECK(h.state.files.error == bad + ": cannot write: No such file or directory");
    CHECK_FALSE(std::filesystem::exists(bad));
}

TEST_CASE("the file browser's choice for an export writes it, adding the extension") {
    UiHarness h(kDemo);
    ui::openFileBrowser(h.state.ui.browser, ui::BrowsePurpose::ExportCsv,
                        std::filesystem::path(h.tempPath("x")).parent_path().string(), "results");
    h.frame();
    h.frame();  // a popup settles its place over its first frames
    h.click(h.widgetCentre("browser.name"));
    h.tapKey(ui::keys::kEnter);
    h.frame();
    CHECK(slurp(h.tempPath("results.csv")) == report_csv(h.state.doc.solution()));
}

TEST_CASE("an export onto the open project is refused, however it is named, and Save As onto another is not") {
    SmallSite site;
    UiHarness h(site.path);
    const std::string bytes = slurp(site.path);
    const std::filesystem::path dir = std::filesystem::path(site.path).parent_path();
    const std::string name = std::filesystem::path(site.path).filename().string();
    const std::string soft = h.tempPath("soft.json"), hard = h.tempPath("hard.json");
    std::filesystem::create_symlink(site.path, soft);
    std::filesystem::create_hard_link(site.path, hard);
    for (const std::string& path : {site.path, (dir / "." / name).string(), soft, hard}) {
        for (ui::BrowsePurpose purpose : {ui::BrowsePurpose::ExportCsv, ui::BrowsePurpose::ExportJson,
                                          ui::BrowsePurpose::ExportDxf, ui::BrowsePurpose::ExportReport}) {
            CAPTURE(path);
            h.state.files.error.clear();
            CHECK_FALSE(ui::exportTo(h.state, purpose, path));
            CHECK(h.state.files.error == path + ": cannot write: it is the project file");
            CHECK(slurp(site.path) == bytes);
        }
    }
    h.frame();  // the refusal shows in the error dialog
    CHECK(ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel));

    const std::string other = h.tempPath("other.json");
    writeSmallProject(other);
    h.state.doc.edit(ui::kAllParts, [](Scene& s) { s.dumps[0].pose.x_m = 7.0; });
    REQUIRE(ui::saveProjectTo(h.state, other));
    CHECK(load_project(other).scene.dumps[0].pose.x_m == 7.0);
    CHECK(slurp(site.path) == bytes);
}

TEST_CASE("the project's name, client and author typed under Parameters head the report, one undo step each") {
    UiHarness h(kDemo);
    h.click(h.widgetCentre("tab.parameters"));
    h.frame();
    h.click(h.widgetCentre("project.header"));
    h.frame();
    const std::size_t steps = h.state.doc.undoCount();
    h.typeInto("project.name", "North pad");
    h.typeInto("project.client", "Iron & Co");
    h.typeInto("project.author", "J. Planner");
    CHECK(h.state.doc.scene().site.name == "North pad");
    CHECK(h.state.doc.scene().site.client == "Iron & Co");
    CHECK(h.state.doc.scene().site.author == "J. Planner");
    CHECK(h.state.doc.undoCount() == steps + 3);

    REQUIRE(ui::exportTo(h.state, ui::BrowsePurpose::ExportReport, h.tempPath("named.html")));
    const std::string html = slurp(h.tempPath("named.html"));
    CHECK(html.find("<h1>What a turntable saves: North pad</h1>") != std::string::npos);
    CHECK(html.find("For Iron &amp; Co · Prepared by J. Planner · " + report_date_today()) != std::string::npos);
    h.state.doc.undo();
    CHECK(h.state.doc.scene().site.author.empty());
}

namespace {

// Width and height from a PNG's IHDR chunk, read from its bytes (PNG spec 11.2.2).
std::pair<unsigned, unsigned> pngSize(const std::string& bytes) {
    REQUIRE(bytes.size() > 24);
    REQUIRE(bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
    REQUIRE(bytes.compare(12, 4, "IHDR") == 0);
    const auto be32 = [&](std::size_t at) {
        unsigned value = 0;
        for (std::size_t i = 0; i < 4; ++i) value = (value << 8) | static_cast<unsigned char>(bytes[at + i]);
        return value;
    };
    return {be32(16), be32(20)};
}

}  // namespace

TEST_CASE("File > Export image draws the scene as it is now, at the size chosen, canvas or whole window") {
    UiHarness h(kDemo);
    h.state.cli_path = HAULPATH_CLI_PATH;
    h.state.ui.image_export.size_px[0] = 640;
    h.state.ui.image_export.size_px[1] = 400;
    // An unsaved edit is in the picture: it is drawn from the scene, not the file.
    h.state.doc.edit(ui::kAllParts, [](Scene& s) { s.dumps[0].pose.x_m += 30.0; });
    h.frame();
    REQUIRE(ui::exportImage(h.state, h.tempPath("canvas.png")));
    CHECK(pngSize(slurp(h.tempPath("canvas.png"))) == std::pair<unsigned, unsigned>{640, 400});
    CHECK(h.state.ui.status == "Exported " + h.tempPath("canvas.png") + " (640x400)");
    h.state.ui.image_export.whole_window = true;
    h.state.ui.image_export.size_px[0] = 1024;
    h.state.ui.image_export.size_px[1] = 700;
    REQUIRE(ui::exportImage(h.state, h.tempPath("window.png")));
    CHECK(pngSize(slurp(h.tempPath("window.png"))) == std::pair<unsigned, unsigned>{1024, 700});
    CHECK(slurp(h.tempPath("window.png")) != slurp(h.tempPath("canvas.png")));
    // As on screen: zoomed in on the canvas, the image follows the zoom.
    h.state.ui.view.zoomAt(ImVec2(h.state.ui.view.origin().x + 100.0f, h.state.ui.view.origin().y + 100.0f), 4.0);
    h.state.ui.image_export.as_on_screen = true;
    REQUIRE(ui::exportImage(h.state, h.tempPath("window-zoomed.png")));
    CHECK(pngSize(slurp(h.tempPath("window-zoomed.png"))) == std::pair<unsigned, unsigned>{1024, 700});
    CHECK(slurp(h.tempPath("window-zoomed.png")) != slurp(h.tempPath("window.png")));
    h.state.ui.image_export.as_on_screen = false;

    // Onto the project itself: refused. No renderer: said, nothing written.
    CHECK_FALSE(ui::exportImage(h.state, h.state.doc.path));
    CHECK(h.state.files.error == h.state.doc.path + ": cannot write: it is the project file");
    h.state.cli_path.clear();
    CHECK_FALSE(ui::exportImage(h.state, h.tempPath("none.png")));
    CHECK(h.state.files.error.find("haulpath-cli was not found") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(h.tempPath("none.png")));
}

TEST_CASE("runProgram runs a program, waits, and gives its exit code and output") {
    std::string output;
    CHECK(ui::runProgram({"/bin/sh", "-c", "echo made; exit 3"}, output) == 3);
    CHECK(output == "made\n");
    CHECK(ui::runProgram({"/nonexistent/program"}, output) != 0);
}

TEST_CASE("Print report writes the client report of the scene on screen and hands it to the browser") {
    UiHarness h(kDemo);
    h.state.doc.edit(ui::kSitePart, [](haulpath::Scene& s) { s.site.name = "Pad \"7\" study"; });
    // A stand-in for the desktop's opener: it keeps a copy of the page it is given.
    const std::string opened = h.tempPath("opened.html");
    const std::string opener = h.tempPath("opener.sh");
    {
        std::ofstream script(opener);
        script << "#!/bin/sh\ncp \"$1\" '" << opened << "'\n";
    }
    std::filesystem::permissions(opener, std::filesystem::perms::owner_all);
    h.state.browser_opener = opener;
    REQUIRE(ui::printReport(h.state));
    const std::string page = slurp(opened);
    CHECK(page.find("<title>Pad &quot;7&quot; study — turntable savings</title>") != std::string::npos);
    CHECK(page.find("<svg class=\"map\"") != std::string::npos);
    CHECK(h.state.ui.status.rfind("The report is open in the browser", 0) == 0);

    // No browser to be had: where the page is, so that it can still be printed.
    h.state.browser_opener = h.tempPath("no-such-opener");
    CHECK_FALSE(ui::printReport(h.state));
    CHECK(h.state.files.error.find(": open it in a browser to print it (no desktop browser could be started)") !=
          std::string::npos);
}
