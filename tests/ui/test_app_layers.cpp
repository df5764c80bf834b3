// The app's folders are layers too (docs/development.md): every file of the
// shared UI sits in a folder of the order below, includes only from its own
// folder and those beneath it, and no module (a header with its source) reaches
// itself through any chain of includes. Read from the source tree, so a new
// include that points up, or closes a loop, fails here.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "include_lines.h"

namespace fs = std::filesystem;

namespace {

// Bottom to top.
const std::vector<std::string> kLayers = {"widgets", "document", "canvas", "canvas/tools", "state",
                                          "files",   "panels",   "menus",  "window"};

int layerIndex(const std::string& layer) {
    const auto found = std::find(kLayers.begin(), kLayers.end(), layer);
    return found == kLayers.end() ? -1 : static_cast<int>(found - kLayers.begin());
}

const fs::path kUi = fs::path(HAULPATH_SOURCE_DIR) / "app" / "ui";

// The #include targets of a file with their line numbers, a system header's
// as "<x>".
std::vector<std::pair<std::string, int>> quotedIncludes(const fs::path& file) {
    std::vector<std::pair<std::string, int>> found;
    for (const haulpath::test::Include& include : haulpath::test::includesOf(file))
        found.emplace_back(include.quoted ? include.target : "<" + include.target + ">", include.line);
    return found;
}

// A file's module: its path under app/ui without the extension, so that a
// header and its source are one ("canvas/view").
std::string moduleOf(const fs::path& relative) { return (relative.parent_path() / relative.stem()).generic_string(); }

std::string folderOf(const std::string& module) {
    const std::size_t slash = module.rfind('/');
    return slash == std::string::npos ? "" : module.substr(0, slash);
}

struct UiFiles {
    std::vector<fs::path> files;                             // relative to app/ui
    std::map<std::string, std::set<std::string>> includes;  // module -> modules it includes
};

UiFiles uiFiles() {
    UiFiles ui;
    for (const auto& entry : fs::recursive_directory_iterator(kUi)) {
        if (entry.is_regular_file()) ui.files.push_back(entry.path().lexically_relative(kUi));
    }
    std::sort(ui.files.begin(), ui.files.end());
    for (const fs::path& file : ui.files) {
        std::set<std::string>& to = ui.includes[moduleOf(file)];
        for (const auto& [target, line] : quotedIncludes(kUi / file)) {
            if (target[0] == '<' || target.rfind("haulpath/", 0) == 0) continue;
            to.insert(moduleOf(fs::path(target)));
        }
    }
    return ui;
}

}  // namespace

TEST_CASE("every UI file sits in a folder of the app's order") {
    const UiFiles ui = uiFiles();
    REQUIRE(ui.files.size() > 60);
    for (const fs::path& file : ui.files) {
        CAPTURE(file.generic_string());
        CHECK(layerIndex(folderOf(moduleOf(file))) >= 0);
        const std::string extension = file.extension().string();
        CHECK((extension == ".h" || extension == ".cpp"));
    }
}

TEST_CASE("UI includes name a file of the UI by its folder and point down the order, never up") {
    std::map<std::string, std::set<std::string>> uses;  // folder -> folders it includes
    for (const fs::path& file : uiFiles().files) {
        const std::string own = folderOf(moduleOf(file));
        for (const auto& [target, line] : quotedIncludes(kUi / file)) {
            CAPTURE(file.generic_string() + ":" + std::to_string(line) + ": " + target);
            if (target[0] == '<') {
                // Each shell brings its own GL; the UI draws through ImGui alone.
                CHECK(target.rfind("<GL/", 0) != 0);
                CHECK(target.rfind("<GLFW/", 0) != 0);
                CHECK(target.find("imgui_impl_") == std::string::npos);
                continue;
            }
            if (target.rfind("haulpath/", 0) == 0) continue;  // the core, below everything here
            CHECK(fs::is_regular_file(kUi / target));
            const std::string to = folderOf(moduleOf(fs::path(target)));
            CHECK(layerIndex(to) >= 0);
            CHECK(layerIndex(to) <= layerIndex(own));
            uses[own].insert(to);
        }
    }
    MESSAGE("the app's folders, each with those it includes:\n" << haulpath::test::drawnStructure(kLayers, uses));
}

TEST_CASE("no UI module reaches itself through a chain of includes") {
    const UiFiles ui = uiFiles();
    // Depth-first search, colouring modules: a grey module met again is a loop.
    std::map<std::string, int> colour;  // 0 unseen, 1 on the path, 2 done
    std::vector<std::string> path;
    std::vector<std::string> loops;
    std::function<void(const std::string&)> visit = [&](const std::string& module) {
        colour[module] = 1;
        path.push_back(module);
        const auto found = ui.includes.find(module);
        if (found != ui.includes.end()) {
            for (const std::string& next : found->second) {
                if (next == module) continue;  // a source including its own header
                if (colour[next] == 1) {
                    std::string loop;
                    for (auto at = std::find(path.begin(), path.end(), next); at != path.end(); ++at) loop += *at + " -> ";
                    loops.push_back(loop + next);
                } else if (colour[next] == 0) {
                    visit(next);
                }
            }
        }
        path.pop_back();
        colour[module] = 2;
    };
    for (const auto& [module, to] : ui.includes)
        if (colour[module] == 0) visit(module);
    std::ostringstream all;
    for (const std::string& loop : loops) all << "  " << loop << '\n';
    INFO("loops:\n" << all.str());
    CHECK(loops.empty());
}
