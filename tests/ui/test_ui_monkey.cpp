// A monkey at the keyboard and mouse: thousands of seeded random frames of
// wheel, drags, clicks, double-clicks, keys and typing against the demo and a
// large generated site. After every frame the app must be alive and its scene
// one the project file accepts; at the end, undoing everything must give back
// the scene it started from. Runs under the sanitizers like every UI test.
#include <doctest/doctest.h>

#include <filesystem>
#include <random>
#include <string>

#include "haulpath/io/project_file.h"
#include "ui_harness.h"

namespace fs = std::filesystem;
using haulpath::Scene;
using haulpath::test::UiHarness;
namespace ui = haulpath::ui;

namespace {

// The menu bar stays out of reach, and so do the file shortcuts: the monkey
// edits, it never opens or saves files.
constexpr float kMenuBarPx = 24.0f;

std::string copyOfDemo(const std::string& folder) {
    fs::create_directories(folder);
    for (const char* file : {"demo.json", "site.png"})
        fs::copy_file(fs::path(HAULPATH_ASSETS_DIR) / "demo" / file, fs::path(folder) / file,
                      fs::copy_options::overwrite_existing);
    return (fs::path(folder) / "demo.json").string();
}

std::string generatedSite(const std::string& folder, int pairs, int dumps) {
    fs::create_directories(folder);
    Scene scene;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> spread(-400.0, 400.0), turn(0.0, 6.28);
    for (int p = 0; p < pairs; ++p)
        scene.pairs.push_back({"P" + std::to_string(p), {spread(rng), spread(rng), turn(rng)}, {spread(rng), spread(rng), turn(rng)}});
    for (int d = 0; d < dumps; ++d) scene.dumps.push_back({"D" + std::to_string(d), {spread(rng) / 4, spread(rng) / 4, turn(rng)}});
    const std::string path = (fs::path(folder) / "large.json").string();
    haulpath::save_project(scene, path);
    return path;
}

class Monkey {
public:
    Monkey(UiHarness& h, unsigned seed) : h_(h), rng_(seed) {}

    void step() {
        ImGuiIO& io = ImGui::GetIO();
        const ImVec2 size = io.DisplaySize;
        const auto anywhere = [&] {
            return ImVec2(uniform(0.0f, size.x), uniform(kMenuBarPx, size.y));
        };
        switch (pick(12)) {
            case 0:
            case 1: h_.moveTo(anywhere()); break;
            case 2: h_.drag(anywhere(), anywhere(), 1 + static_cast<int>(pick(6))); break;
            case 3: {  // a drag that starts on a point's knob
                const Scene& scene = h_.state.doc.scene();
                if (!scene.dumps.empty()) {
                    const ImVec2 from = haulpath::test::screenOf(h_, scene.dumps[pick(scene.dumps.size())].pose);
                    h_.drag(from, ImVec2(from.x + uniform(-300, 300), from.y + uniform(-300, 300)), 4);
                }
                break;
            }
            case 4: h_.click(anywhere()); break;
            case 5: {  // a double-click
                const ImVec2 at = anywhere();
                h_.click(at);
                h_.click(at);
                break;
            }
            case 6: {  // the wheel, far in or far out
                h_.moveTo(anywhere());
                io.MouseWheel = uniform(-6.0f, 6.0f);
                h_.frame();
                break;
            }
            case 7: {  // right- or middle-drag pans
                const int button = 1 + static_cast<int>(pick(2));
                h_.moveTo(anywhere());
                io.MouseDown[button] = true;
                h_.moveTo(anywhere());
                io.MouseDown[button] = false;
                h_.frame();
                break;
            }
            case 8: {
                static const int kKeys[] = {ui::keys::kDelete, ui::keys::kHome,      ui::keys::kEnter, ui::keys::kEscape,
                                            ui::keys::kTab,    ui::keys::kBackspace, ui::keys::kLeft,  ui::keys::kRight,
                                            ui::keys::kUp,     ui::keys::kDown,      ui::keys::kSpace};
                h_.tapKey(kKeys[pick(sizeof kKeys / sizeof kKeys[0])]);
                break;
            }
            case 9: {  // undo and redo
                h_.setCtrl(true);
                h_.tapKey(pick(2) ? ui::keys::kZ : ui::keys::kY);
                h_.setCtrl(false);
                break;
            }
            case 10: {  // typing, wherever the focus is
                static const std::string kChars = "0123456789.-e+ ";
                std::string text;
                for (std::size_t n = pick(7); n > 0; --n) text += kChars[pick(kChars.size())];
                h_.type(text);
                break;
            }
            default: h_.frame(); break;
        }
    }

private:
    std::size_t pick(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
    float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng_); }

    UiHarness& h_;
    std::mt19937 rng_;
};

// The scene as a file: what the app holds must load again, every value
// within the file's ranges.
void checkSceneValid(const Scene& scene, int frame) {
    CAPTURE(frame);
    try {
        haulpath::parse_project(haulpath::serialize_project(scene), "monkey.json", "");
    } catch (const std::exception& error) {
        FAIL("the app holds a scene the file refuses: " << error.what());
    }
}

void runMonkey(const std::string& project, unsigned seed, int steps) {
    UiHarness h(project);
    const Scene start = h.state.doc.scene();
    Monkey monkey(h, seed);
    Scene previous = start;
    int changes = 0;
    for (int i = 0; i < steps; ++i) {
        monkey.step();
        if (!(h.state.doc.scene() == previous)) {
            ++changes;
            previous = h.state.doc.scene();
        }
        REQUIRE_FALSE(h.state.quit_confirmed);
        if (i % 25 == 0) checkSceneValid(h.state.doc.scene(), i);
        // The solution always covers every route of the scene.
        REQUIRE(h.state.doc.solution().routes.size() ==
                h.state.doc.scene().pairs.size() * h.state.doc.scene().dumps.size());
    }
    checkSceneValid(h.state.doc.scene(), steps);
    // Let go of everything, close what is open, then undo it all.
    ImGui::GetIO().MouseDown[0] = ImGui::GetIO().MouseDown[1] = ImGui::GetIO().MouseDown[2] = false;
    h.tapKey(ui::keys::kEscape);
    h.click(ImVec2(5.0f, 900.0f));
    // The monkey reached the scene: it moved, turned, added and deleted things.
    MESSAGE(changes << " of " << steps << " steps changed the scene; " << h.state.doc.undoCount()
                    << " steps of history left to undo");
    CHECK(changes >= steps / 20);
    for (int i = 0; i < 2000 && h.state.doc.canUndo(); ++i) h.state.doc.undo();
    CHECK(h.state.doc.scene() == start);
}

}  // namespace

TEST_CASE("a monkey on the demo: 3000 random frames, the app alive and its scene valid throughout") {
    const std::string folder = (fs::temp_directory_path() / ("haulpath_monkey_demo_" + std::to_string(getpid()))).string();
    runMonkey(copyOfDemo(folder), 1, 3000);
    fs::remove_all(folder);
}

TEST_CASE("a monkey on the demo, another seed") {
    const std::string folder = (fs::temp_directory_path() / ("haulpath_monkey_demo2_" + std::to_string(getpid()))).string();
    runMonkey(copyOfDemo(folder), 2, 3000);
    fs::remove_all(folder);
}

TEST_CASE("a monkey on a generated site of 20 pairs and 10 dumps") {
    const std::string folder = (fs::temp_directory_path() / ("haulpath_monkey_large_" + std::to_string(getpid()))).string();
    // Its 200 routes' crossings are found on every solve, so each step costs
    // what a step on the demo costs fifty times over: fewer steps than there.
    runMonkey(generatedSite(folder, 20, 10), 3, 800);
    fs::remove_all(folder);
}
