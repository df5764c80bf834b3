#pragma once
// Drives the shared UI with no display: an ImGui context with its font atlas
// built in memory (no GL), a fixed display size, and scripted mouse and keys.
#include <imgui.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "haulpath/io/project_file.h"
#include "window/app_ui.h"
#include "files/project_files.h"
#include "canvas/handles.h"
#include "widgets/keys.h"
#include "test_scenes.h"
#include "widgets/theme.h"

namespace haulpath::test {

class UiHarness {
public:
    // Opens `project_path` with settings and recovery copies in a fresh folder.
    explicit UiHarness(const std::string& project_path) {
        // A folder of its own, whatever else runs beside it (ctest runs cases in parallel).
        std::string pattern = (std::filesystem::temp_directory_path() / "haulpath_ui_test_XXXXXX").string();
        if (!::mkdtemp(pattern.data())) throw std::runtime_error("cannot make a temporary folder");
        temp_dir_ = pattern;
        ImGui::CreateContext();
        ui::applyTheme();
        unsigned char* pixels = nullptr;
        int width = 0, height = 0;
        ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
        ImGuiIO& io = ImGui::GetIO();
        // As both shells' renderer does (app/shell_common/gl_renderer): large
        // draw lists are split rather than refused.
        io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
        io.DisplaySize = ImVec2(1600.0f, 1000.0f);
        io.DeltaTime = 1.0f / 60.0f;
        ui::keys::mapImGuiKeys();
        state.ui.record_widgets = true;
        ui::initApp(state, project_path, temp_dir_.string());
        frame();
        frame();
    }
    ~UiHarness() {
        ImGui::DestroyContext();
        std::error_code ignored;
        std::filesystem::remove_all(temp_dir_, ignored);
    }
    UiHarness(const UiHarness&) = delete;
    UiHarness& operator=(const UiHarness&) = delete;

    void frame() {
        ImGui::NewFrame();
        ui::drawApp(state);
        ImGui::Render();
        // Key presses last one frame, as a real key tap would at 60 frames a second.
        ImGuiIO& io = ImGui::GetIO();
        for (int key : pressed_keys_) io.KeysDown[key] = false;
        pressed_keys_.clear();
    }
    void moveTo(ImVec2 p) {
        ImGui::GetIO().MousePos = p;
        frame();
    }
    void press() {
        ImGui::GetIO().MouseDown[0] = true;
        frame();
    }
    void release() {
        ImGui::GetIO().MouseDown[0] = false;
        frame();
    }
    // Press at `from`, move in `steps` to `to`, release.
    void drag(ImVec2 from, ImVec2 to, int steps = 8) {
        moveTo(from);
        press();
        for (int i = 1; i <= steps; ++i) {
            const float t = static_cast<float>(i) / steps;
            moveTo(ImVec2(from.x + t * (to.x - from.x), from.y + t * (to.y - from.y)));
        }
        release();
    }
    void click(ImVec2 p) {
        moveTo(p);
        press();
        release();
    }
    void setShift(bool down) {
        ImGui::GetIO().KeyShift = down;
        ImGui::GetIO().KeysDown[ui::keys::kLeftShift] = down;
    }
    void setCtrl(bool down) {
        ImGui::GetIO().KeyCtrl = down;
        ImGui::GetIO().KeysDown[ui::keys::kLeftControl] = down;
    }
    void setAlt(bool down) { ImGui::GetIO().KeyAlt = down; }
    void tapKey(int key) {
        ImGui::GetIO().KeysDown[key] = true;
        pressed_keys_.push_back(key);
        frame();
        frame();
    }
    void type(const std::string& text) {
        for (char c : text) {
            ImGui::GetIO().AddInputCharacter(static_cast<unsigned>(c));
            frame();
        }
    }
    // Clicks a recorded text field, selects what it holds and types over it;
    // Enter applies it, as a user would.
    void typeInto(const std::string& field, const std::string& text) {
        typeWithoutApplying(field, text);
        tapKey(ui::keys::kEnter);
    }
    // The same, leaving the field still being typed in.
    void typeWithoutApplying(const std::string& field, const std::string& text) {
        click(widgetCentre(field));
        ImGui::GetIO().KeyCtrl = true;
        tapKey(ui::keys::kA);
        ImGui::GetIO().KeyCtrl = false;
        type(text);
    }
    ImVec2 widgetCentre(const std::string& name) const {
        const auto& r = state.ui.widget_rects.at(name);
        return ImVec2(0.5f * (r.min.x + r.max.x), 0.5f * (r.min.y + r.max.y));
    }
    std::string tempPath(const std::string& name) const { return (temp_dir_ / name).string(); }

    ui::AppState state;

private:
    std::filesystem::path temp_dir_;
    std::vector<int> pressed_keys_;
};

// Where a pose's position knob and bearing knob are on the screen.
inline ImVec2 screenOf(const UiHarness& h, const Pose& pose) { return h.state.ui.view.worldToScreen(pose.position()); }

inline ImVec2 bearingKnobOf(const UiHarness& h, const Pose& pose, float arm_px = ui::HandleStyle{}.arm_px) {
    const ImVec2 centre = screenOf(h, pose);
    const ImVec2 dir = h.state.ui.view.screenDirection(pose.heading_rad);
    return ImVec2(centre.x + arm_px * dir.x, centre.y + arm_px * dir.y);
}

// The Parameters tab opened: the tab bar shows a newly chosen tab a frame
// later, and its widgets settle the frame after.
inline void openParameters(UiHarness& h) {
    h.click(h.widgetCentre("tab.parameters"));
    h.frame();
    h.frame();
}

// The small site (test_scenes.h) written to `path`.
inline std::string writeSmallProject(const std::string& path) {
    save_project(small_site_scene(), path);
    return path;
}

// The small site in a temporary file of its own (one per process, as ctest
// runs test cases side by side), removed afterwards.
struct SmallSite {
    std::string path = (std::filesystem::temp_directory_path() /
                        ("haulpath_ui_small_site_" + std::to_string(getpid()) + ".json")).string();
    SmallSite() { writeSmallProject(path); }
    ~SmallSite() { std::filesystem::remove(path); }
    SmallSite(const SmallSite&) = delete;
    SmallSite& operator=(const SmallSite&) = delete;
};

}  // namespace haulpath::test
