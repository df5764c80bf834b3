// File > Export: the app writes the same files as haulpath-cli export/report.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "files/barrier_import_dialog.h"
#include "files/exports.h"
#include "files/image_export.h"
#include "haulpath/report/dxf_export.h"
#include "haulpath/report/html_report.h"
#include "haulpath/decision/decision.h"
#include "haulpath/report/results_csv.h"
#include "haulpath/report/results_json.h"
#include "haulpath/report/results_table.h"
#include "temp_dir.h"
#include "ui_harness.h"
#include "test_files.h"

using haulpath::test::kDemo;
using haulpath::test::read_file;

using namespace haulpath;
using namespace haulpath::test;

namespace {

// The results files as the command line writes them: with their decision.
std::string csvOf(UiHarness& h) {
    const Decision decision = decide(h.state.doc.scene(), h.state.doc.solution());
    return report_csv(h.state.doc.solution(), &decision);
}
std::string jsonOf(UiHarness& h) {
    const Decision decision = decide(h.state.doc.scene(), h.state.doc.solution());
    return report_json(h.state.doc.solution(), &decision);
}

}  // namespace

TEST_CASE("each export writes what the command line writes, of the scene on screen") {
    UiHarness h(kDemo);
    // An edit first: the export is of the scene as it now is.
    h.state.doc.edit(ui::kAllParts, [](Scene& s) { s.dumps[0].pose.x_m += 5.0; });
    h.frame();
    REQUIRE(ui::exportTo(h.state, ui::BrowsePurpose::ExportCsv, h.tempPath("r.csv")));
    CHECK(read_file(h.tempPath("r.csv")) == csvOf(h));
    REQUIRE(ui::exportTo(h.state, ui::BrowsePurpose::ExportJson, h.tempPath("r.json")));
    CHECK(read_file(h.tempPath("r.json")) == jsonOf(h));
    REQUIRE(ui::exportTo(h.state, ui::BrowsePurpose::ExportDxf, h.tempPath("r.dxf")));
    CHECK(read_file(h.tempPath("r.dxf")) == export_dxf(h.state.doc.scene(), h.state.doc.solution()));
    REQUIRE(ui::exportTo(h.state, ui::BrowsePurpose::ExportReport, h.tempPath("r.html")));
    const std::string html = read_file(h.tempPath("r.html"));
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
    CHECK(read_file(h.tempPath("results.csv")) == csvOf(h));
}

TEST_CASE("an export onto the open project is refused, however it is named, and Save As onto another is not") {
    SmallSite site;
    UiHarness h(site.path);
    const std::string bytes = read_file(site.path);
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
            CHECK(read_file(site.path) == bytes);
        }
    }
    h.frame();  // the refusal shows in the error dialog
    CHECK(ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel));

    const std::string other = h.tempPath("other.json");
    writeSmallProject(other);
    h.state.doc.edit(ui::kAllParts, [](Scene& s) { s.dumps[0].pose.x_m = 7.0; });
    REQUIRE(ui::saveProjectTo(h.state, other));
    CHECK(load_project(other).scene.dumps[0].pose.x_m == 7.0);
    CHECK(read_file(site.path) == bytes);
}

namespace {

// The demo copied into a folder of its own, so that a write that should have
// been refused cannot harm the bundled files.
struct DemoCopy {
    TempDir dir{"haulpath-demo-copy"};
    std::string project = dir / "demo.json";
    std::string image = dir / "site.png";
    DemoCopy() {
        std::filesystem::copy_file(kDemo, project);
        std::filesystem::copy_file(std::string(HAULPATH_ASSETS_DIR) + "/demo/site.png", image);
    }
};

// Opens the browser for `purpose` in `folder`, types `name` and presses Enter.
void chooseInBrowser(UiHarness& h, ui::BrowsePurpose purpose, const std::string& folder, const std::string& name) {
    ui::openFileBrowser(h.state.ui.browser, purpose, folder, "");
    h.frame();
    h.frame();  // a popup settles its place over its first frames
    h.typeInto("browser.name", name);
}

bool shown(UiHarness& h, const std::string& widget) {
    h.state.ui.widget_rects.erase(widget);
    h.frame();
    return h.state.ui.widget_rects.count(widget) == 1;
}

}  // namespace

TEST_CASE("no dialog writes over the project's own inputs: the project file, its site image, a drawing imported") {
    DemoCopy demo;
    UiHarness h(demo.project);
    const std::string project_bytes = read_file(demo.project), image_bytes = read_file(demo.image);
    const std::string folder = demo.dir.path().string();

    // File > Export > Canvas as PNG, onto the site image: refused in the
    // browser, which stays open to take another name.
    chooseInBrowser(h, ui::BrowsePurpose::ExportImage, folder, "site.png");
    CHECK(h.state.ui.browser.open);
    CHECK(h.state.ui.browser.error == "site.png is the project's site image: choose another name.");
    CHECK_FALSE(shown(h, "browser.replace"));
    h.tapKey(ui::keys::kEscape);
    CHECK_FALSE(h.state.ui.browser.open);
    // However it is spelled, and by whichever way it is asked for.
    const std::string dotted = folder + "/./site.png";
    CHECK_FALSE(ui::exportImage(h.state, dotted));
    CHECK(h.state.files.error == dotted + ": cannot write: it is the project's site image");
    h.state.files.error.clear();
    const std::string linked = demo.dir / "link.png";
    std::filesystem::create_symlink(demo.image, linked);
    CHECK_FALSE(ui::exportTo(h.state, ui::BrowsePurpose::ExportReport, linked));
    CHECK(h.state.files.error == linked + ": cannot write: it is the project's site image");
    h.state.files.error.clear();
    CHECK_FALSE(ui::saveProjectTo(h.state, demo.image));
    CHECK(h.state.files.error == demo.image + ": cannot save: it is the project's site image");
    h.state.files.error.clear();
    h.frame();

    // The project file under an export's name.
    chooseInBrowser(h, ui::BrowsePurpose::ExportCsv, folder, "demo.json");
    CHECK(h.state.ui.browser.error == "demo.json is the project file: choose another name.");
    h.tapKey(ui::keys::kEscape);

    // A drawing imported into the project is one of its inputs from then on.
    const std::string drawing = demo.dir / "barriers.dxf";
    REQUIRE(ui::exportTo(h.state, ui::BrowsePurpose::ExportDxf, drawing));
    const std::string drawing_bytes = read_file(drawing);
    REQUIRE(ui::importBarriers(h.state, drawing, BarrierImportOptions{}));
    CHECK_FALSE(ui::exportTo(h.state, ui::BrowsePurpose::ExportDxf, drawing));
    CHECK(h.state.files.error == drawing + ": cannot write: it is a drawing imported into the project");
    h.state.files.error.clear();
    h.frame();
    chooseInBrowser(h, ui::BrowsePurpose::ExportDxf, folder, "barriers");
    CHECK(h.state.ui.browser.error == "barriers.dxf is a drawing imported into the project: choose another name.");
    h.tapKey(ui::keys::kEscape);

    CHECK(read_file(demo.project) == project_bytes);
    CHECK(read_file(demo.image) == image_bytes);
    CHECK(read_file(drawing) == drawing_bytes);
}

TEST_CASE("a file that exists is replaced only once the user says so, for an export and for Save As") {
    DemoCopy demo;
    UiHarness h(demo.project);
    const std::string folder = demo.dir.path().string();
    const std::string results = demo.dir / "results.csv";
    {
        std::ofstream(results) << "the user's own\n";
    }
    chooseInBrowser(h, ui::BrowsePurpose::ExportCsv, folder, "results");
    CHECK(h.state.ui.browser.open);
    REQUIRE(shown(h, "browser.replace"));
    CHECK(read_file(results) == "the user's own\n");
    // Enter again does not answer the question; Keep it leaves the file.
    h.click(h.widgetCentre("browser.name"));
    h.tapKey(ui::keys::kEnter);
    CHECK(read_file(results) == "the user's own\n");
    h.click(h.widgetCentre("browser.keep"));
    CHECK_FALSE(shown(h, "browser.replace"));
    CHECK(h.state.ui.browser.open);
    CHECK(read_file(results) == "the user's own\n");
    // Asked again, and answered Replace.
    h.click(h.widgetCentre("browser.name"));
    h.tapKey(ui::keys::kEnter);
    REQUIRE(shown(h, "browser.replace"));
    h.click(h.widgetCentre("browser.replace"));
    h.frame();
    CHECK_FALSE(h.state.ui.browser.open);
    CHECK(read_file(results) == csvOf(h));

    // Save As onto another project: asked, kept, then replaced.
    const std::string other = demo.dir / "other.json";
    writeSmallProject(other);
    const std::string other_bytes = read_file(other);
    chooseInBrowser(h, ui::BrowsePurpose::SaveProject, folder, "other.json");
    REQUIRE(shown(h, "browser.replace"));
    h.click(h.widgetCentre("browser.keep"));
    h.tapKey(ui::keys::kEscape);
    CHECK(read_file(other) == other_bytes);
    CHECK(h.state.doc.path == demo.project);
    chooseInBrowser(h, ui::BrowsePurpose::SaveProject, folder, "other.json");
    REQUIRE(shown(h, "browser.replace"));
    h.click(h.widgetCentre("browser.replace"));
    h.frame();
    CHECK(h.state.doc.path == other);
    CHECK(load_project(other).scene.dumps.size() == load_project(demo.project).scene.dumps.size());

    // A new name is written at once.
    chooseInBrowser(h, ui::BrowsePurpose::ExportJson, folder, "fresh");
    CHECK_FALSE(h.state.ui.browser.open);
    CHECK(read_file(demo.dir / "fresh.json") == jsonOf(h));
}

TEST_CASE("a canvas image of a project opened by a relative path shows its site image") {
    DemoCopy demo;
    UiHarness h(kDemo);
    h.state.cli_path = HAULPATH_CLI_PATH;
    h.state.ui.image_export.size_px[0] = 320;
    h.state.ui.image_export.size_px[1] = 200;
    const std::filesystem::path before = std::filesystem::current_path();
    std::filesystem::current_path(demo.dir.path());
    const bool opened = ui::openProject(h.state, "demo.json");
    h.frame();
    const bool drawn = opened && ui::exportImage(h.state, demo.dir / "relative.png");
    std::filesystem::current_path(before);
    REQUIRE(drawn);
    CHECK(h.state.doc.path == demo.project);

    // The same as when opened by its full path, and not as without the image.
    REQUIRE(ui::openProject(h.state, demo.project));
    h.frame();
    REQUIRE(ui::exportImage(h.state, demo.dir / "absolute.png"));
    CHECK(read_file(demo.dir / "relative.png") == read_file(demo.dir / "absolute.png"));
    std::filesystem::rename(demo.image, demo.dir / "moved.png");
    REQUIRE(ui::exportImage(h.state, demo.dir / "no-image.png"));
    CHECK(read_file(demo.dir / "no-image.png") != read_file(demo.dir / "absolute.png"));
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
    const std::string html = read_file(h.tempPath("named.html"));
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
    CHECK(pngSize(read_file(h.tempPath("canvas.png"))) == std::pair<unsigned, unsigned>{640, 400});
    CHECK(h.state.ui.status == "Exported " + h.tempPath("canvas.png") + " (640x400)");
    h.state.ui.image_export.whole_window = true;
    h.state.ui.image_export.size_px[0] = 1024;
    h.state.ui.image_export.size_px[1] = 700;
    REQUIRE(ui::exportImage(h.state, h.tempPath("window.png")));
    CHECK(pngSize(read_file(h.tempPath("window.png"))) == std::pair<unsigned, unsigned>{1024, 700});
    CHECK(read_file(h.tempPath("window.png")) != read_file(h.tempPath("canvas.png")));
    // As on screen: zoomed in on the canvas, the image follows the zoom.
    h.state.ui.view.zoomAt(ImVec2(h.state.ui.view.origin().x + 100.0f, h.state.ui.view.origin().y + 100.0f), 4.0);
    h.state.ui.image_export.as_on_screen = true;
    REQUIRE(ui::exportImage(h.state, h.tempPath("window-zoomed.png")));
    CHECK(pngSize(read_file(h.tempPath("window-zoomed.png"))) == std::pair<unsigned, unsigned>{1024, 700});
    CHECK(read_file(h.tempPath("window-zoomed.png")) != read_file(h.tempPath("window.png")));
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
    const std::string page = read_file(opened);
    CHECK(page.find("<title>Pad &quot;7&quot; study — turntable savings</title>") != std::string::npos);
    CHECK(page.find("<svg class=\"map\"") != std::string::npos);
    CHECK(h.state.ui.status.rfind("The report is open in the browser", 0) == 0);

    // No browser to be had: where the page is, so that it can still be printed.
    h.state.browser_opener = h.tempPath("no-such-opener");
    CHECK_FALSE(ui::printReport(h.state));
    CHECK(h.state.files.error.find(": open it in a browser to print it (no desktop browser could be started)") !=
          std::string::npos);
}
