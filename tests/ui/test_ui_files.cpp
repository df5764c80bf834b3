// Files, settings and recovery through the shared UI, with no display.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "files/recovery.h"
#include "document/settings.h"
#include "ui_harness.h"
#include "test_files.h"

using haulpath::test::read_file;

namespace {

using haulpath::test::SmallSite;
using haulpath::test::UiHarness;
using haulpath::test::writeSmallProject;
namespace ui = haulpath::ui;

}  // namespace

TEST_CASE("an invalid project shows its error and keeps the current scene") {
    SmallSite project;
    UiHarness h(project.path);
    const std::string bad = h.tempPath("bad.json");
    std::ofstream(bad) << R"({"haulpath_project": 1, "pairs": [], "dumps": [{"name": "A", "x_m": 0, "y_m": 0, "bearing_deg": "north"}]})";
    CHECK_FALSE(ui::openProject(h.state, bad));
    CHECK(h.state.files.error.find("/dumps/0/bearing_deg") != std::string::npos);
    CHECK(h.state.doc.path == project.path);
    REQUIRE(h.state.doc.scene().dumps.size() == 1);
    CHECK(h.state.doc.scene().dumps[0].name == "Front");
    h.frame();
    CHECK(ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel));
}

TEST_CASE("edits mark the title unsaved; New asks first; Discard starts a new project") {
    SmallSite project;
    UiHarness h(project.path);
    CHECK(ui::windowTitle(h.state).find("unsaved") == std::string::npos);
    h.state.doc.edit(ui::kAllParts, [](haulpath::Scene& s) { s.dumps[0].pose.x_m += 5.0; });
    h.frame();
    CHECK(h.state.doc.dirty());
    CHECK(ui::windowTitle(h.state).find("unsaved") != std::string::npos);

    ui::requestAction(h.state, ui::PendingAction::New);
    CHECK(h.state.files.prompt_open);
    CHECK(h.state.doc.scene().dumps.size() == 1);  // nothing discarded yet
    h.frame();
    CHECK(ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel));

    // The same answer a click on Discard gives.
    h.state.files.prompt_open = false;
    ui::newProject(h.state);
    CHECK(h.state.doc.scene().dumps.empty());
    CHECK(h.state.doc.path.empty());
}

TEST_CASE("settings round-trip through the config folder") {
    const std::string dir = (std::filesystem::temp_directory_path() / ("haulpath_ui_settings_test_" + std::to_string(getpid()))).string();
    std::filesystem::create_directories(dir);
    ui::Settings settings;
    settings.window_width_px = 1234;
    settings.window_height_px = 777;
    settings.show_grid = false;
    settings.show_route_numbers = true;
    settings.variant_shown = 1;
    ui::addRecentFile(settings, "/a/one.json");
    ui::addRecentFile(settings, "/b/two.json");
    ui::addRecentFile(settings, "/a/one.json");
    REQUIRE(ui::saveSettings(settings, dir));
    const ui::Settings loaded = ui::loadSettings(dir);
    CHECK(loaded.window_width_px == 1234);
    CHECK(loaded.window_height_px == 777);
    CHECK_FALSE(loaded.show_grid);
    CHECK(loaded.show_route_numbers);
    CHECK(loaded.variant_shown == 1);
    REQUIRE(loaded.recent_files.size() == 2);
    CHECK(loaded.recent_files[0] == "/a/one.json");
    CHECK(loaded.recent_files[1] == "/b/two.json");
    std::filesystem::remove_all(dir);
}

TEST_CASE("unsaved work is copied every 30 s and offered back after a crash") {
    SmallSite project;
    UiHarness h(project.path);
    h.state.doc.edit(ui::kAllParts, [](haulpath::Scene& s) { s.dumps[0].pose.x_m = 42.0; });
    h.frame();
    REQUIRE(h.state.doc.dirty());
    const double start_s = h.state.files.last_recovery_s;
    ui::updateRecovery(h.state, start_s + 10.0);
    CHECK_FALSE(ui::recoveryAvailable(h.state));
    ui::updateRecovery(h.state, start_s + ui::kRecoveryIntervalS + 1.0);
    REQUIRE(ui::recoveryAvailable(h.state));

    // A later session finds the copy.
    h.state.doc.edit(ui::kAllParts, [](haulpath::Scene& s) { s.dumps[0].pose.x_m = 0.0; });
    REQUIRE(ui::recoverProject(h.state));
    CHECK(h.state.doc.scene().dumps[0].pose.x_m == 42.0);
    CHECK(h.state.doc.path == project.path);
    CHECK(h.state.doc.dirty());

    // Saving clears it.
    REQUIRE(ui::saveProjectTo(h.state, h.tempPath("saved.json")));
    CHECK_FALSE(ui::recoveryAvailable(h.state));
}

TEST_CASE("Save in the prompt of an untitled project asks for a file, then carries out the action") {
    SmallSite project;
    UiHarness h(project.path);
    ui::newProject(h.state);
    h.frame();
    h.state.doc.edit(ui::kAllParts, [](haulpath::Scene& s) { s.dumps.push_back({"D", {1.0, 2.0, 0.0}}); });
    h.frame();
    REQUIRE(h.state.doc.dirty());
    h.state.files.after_save = ui::PendingAction::Quit;
    h.state.ui.browser.open = true;
    h.state.ui.browser.just_opened = true;
    h.state.ui.browser.purpose = ui::BrowsePurpose::SaveProject;
    h.state.ui.browser.directory = std::filesystem::path(h.tempPath("x")).parent_path().string();
    h.state.ui.browser.file_name = "untitled_saved";
    h.frame();
    // Enter in the name field chooses the file.
    h.frame();  // a popup settles its place over its first frames
    h.click(h.widgetCentre("browser.name"));
    h.tapKey(ui::keys::kEnter);
    CHECK(h.state.doc.path == h.tempPath("untitled_saved.json"));
    CHECK_FALSE(h.state.doc.dirty());
    CHECK(h.state.quit_confirmed);
}

namespace {

// Runs in `dir` as the working folder, and back.
struct WorkingFolder {
    std::filesystem::path previous = std::filesystem::current_path();
    explicit WorkingFolder(const std::filesystem::path& dir) { std::filesystem::current_path(dir); }
    ~WorkingFolder() { std::filesystem::current_path(previous); }
    WorkingFolder(const WorkingFolder&) = delete;
    WorkingFolder& operator=(const WorkingFolder&) = delete;
};

}  // namespace

TEST_CASE("a save that fails after a change of folder shows why and changes nothing") {
    SmallSite project;
    UiHarness h(project.path);
    h.state.doc.edit(ui::kSitePart, [](haulpath::Scene& s) { s.site.image = "site.png"; });
    h.frame();
    const std::string bytes = read_file(project.path);

    // Save As into a folder that does not exist: the image path would move with it.
    const std::string missing = h.tempPath("no/such/folder/site.json");
    bool saved = true;
    CHECK_NOTHROW(saved = ui::saveProjectTo(h.state, missing));
    CHECK_FALSE(saved);
    CHECK(h.state.files.error == missing + ": cannot save: No such file or directory");
    CHECK(h.state.doc.path == project.path);
    CHECK(h.state.doc.scene().site.image == "site.png");
    CHECK(h.state.doc.dirty());
    CHECK(read_file(project.path) == bytes);
    h.frame();  // the error dialog, drawn without a throw
    CHECK(ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel));
    h.state.files.error.clear();
    h.frame();

    // A project opened by a relative name is held by its full path, so that
    // the working folder going away later changes nothing it does.
    const std::filesystem::path gone = h.tempPath("gone");
    std::filesystem::create_directories(gone);
    {
        WorkingFolder in(gone);
        writeSmallProject("relative.json");
        REQUIRE(ui::openProject(h.state, "relative.json"));
        CHECK(h.state.doc.path == (gone / "relative.json").string());
        h.state.doc.edit(ui::kSitePart, [](haulpath::Scene& s) { s.site.image = "site.png"; });
        std::filesystem::remove_all(gone);
        const std::string elsewhere = h.tempPath("elsewhere.json");
        CHECK_NOTHROW(saved = ui::saveProjectTo(h.state, elsewhere));
        CHECK(saved);
        CHECK(h.state.doc.path == elsewhere);
        // The image where it was, as the new folder reaches it.
        CHECK(h.state.doc.scene().site.image == "gone/site.png");
    }
}

TEST_CASE("settings and recovery copies that cannot be written are said on the status line") {
    SmallSite project;
    UiHarness h(project.path);
    const std::string config = h.state.config_dir;
    h.state.config_dir = h.tempPath("no_config_folder");

    // The save itself succeeds; the settings failure follows it.
    REQUIRE(ui::saveProjectTo(h.state, h.tempPath("saved.json")));
    CHECK(h.state.ui.status == "Saved saved.json; settings not saved: " +
                                   h.tempPath("no_config_folder") + "/settings.txt: cannot write: No such file or directory");
    std::string error;
    CHECK_FALSE(ui::saveSettings(h.state.settings, h.tempPath("no_config_folder"), &error));
    CHECK(error == h.tempPath("no_config_folder") + "/settings.txt: cannot write: No such file or directory");

    h.state.doc.edit(ui::kAllParts, [](haulpath::Scene& s) { s.dumps[0].pose.x_m = 42.0; });
    h.frame();
    CHECK_NOTHROW(ui::updateRecovery(h.state, h.state.files.last_recovery_s + ui::kRecoveryIntervalS + 1.0));
    CHECK(h.state.ui.status.rfind("Recovery copy not written: " + h.tempPath("no_config_folder") + "/recovery", 0) == 0);
    CHECK_FALSE(ui::recoveryAvailable(h.state));
    h.state.config_dir = config;
}

TEST_CASE("the recovery copy records the project's absolute path, and is found from another folder") {
    SmallSite project;
    UiHarness h(project.path);
    const std::filesystem::path folder = std::filesystem::path(project.path).parent_path();
    const std::string name = std::filesystem::path(project.path).filename().string();
    {
        WorkingFolder in(folder);
        REQUIRE(ui::openProject(h.state, name));
        h.state.doc.edit(ui::kAllParts, [](haulpath::Scene& s) { s.dumps[0].pose.x_m = 42.0; });
        h.frame();
        ui::updateRecovery(h.state, h.state.files.last_recovery_s + ui::kRecoveryIntervalS + 1.0);
    }
    REQUIRE(ui::recoveryAvailable(h.state));
    const std::string absolute = (std::filesystem::absolute(folder) / name).lexically_normal().string();
    CHECK(read_file(h.state.config_dir + "/recovery-source.txt") == absolute + "\n");
    // Nothing else in the config folder: no temporaries left.
    for (const auto& entry : std::filesystem::directory_iterator(h.state.config_dir)) {
        const std::string file = entry.path().filename().string();
        CHECK((file == "recovery.json" || file == "recovery-source.txt" || file == "settings.txt"));
    }

    WorkingFolder elsewhere(std::filesystem::path(h.tempPath("x")).parent_path());
    REQUIRE(ui::recoverProject(h.state));
    CHECK(h.state.doc.path == absolute);
    CHECK(h.state.doc.scene().dumps[0].pose.x_m == 42.0);
}

TEST_CASE("recent files are kept by canonical path, once each; the missing ones can be removed") {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("haulpath_ui_recent_test_" + std::to_string(getpid()));
    fs::create_directories(dir / "sub");
    const fs::path file = dir / "site.json";
    std::ofstream(file) << "{}";
    fs::create_symlink(file, dir / "link.json");
    const std::string canonical = fs::canonical(file).string();

    ui::Settings settings;
    ui::addRecentFile(settings, file.string());
    ui::addRecentFile(settings, (dir / "sub" / ".." / "site.json").string());
    ui::addRecentFile(settings, (dir / "link.json").string());
    const fs::path before = fs::current_path();
    fs::current_path(dir);
    ui::addRecentFile(settings, "site.json");
    fs::current_path(before);
    REQUIRE(settings.recent_files.size() == 1);
    CHECK(settings.recent_files[0] == canonical);

    // A list written before canonical paths, naming the file twice, reads as one.
    const fs::path config = dir / "config";
    fs::create_directories(config);
    ui::Settings old;
    old.recent_files = {file.string(), (dir / "sub" / ".." / "site.json").string(), (dir / "gone.json").string()};
    REQUIRE(ui::saveSettings(old, config.string()));
    ui::Settings loaded = ui::loadSettings(config.string());
    REQUIRE(loaded.recent_files.size() == 2);
    CHECK(loaded.recent_files[0] == canonical);
    CHECK(ui::removeMissingRecentFiles(loaded) == 1);
    REQUIRE(loaded.recent_files.size() == 1);
    CHECK(loaded.recent_files[0] == canonical);
    fs::remove_all(dir);
}
