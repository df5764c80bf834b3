// haulpath: the interactive app in a GLFW window, drawn by our fixed-function
// GL renderer (gl_renderer.h, which runs on libGL here and on OSMesa in the
// off-screen shell); ImGui's GLFW backend brings the input.
//
//   haulpath [PROJECT]
//   haulpath --bench-frames N PROJECT
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "window/app_ui.h"
#include "assets.h"
#include "widgets/colours.h"
#include "files/project_files.h"
#include "files/recovery.h"
#include "gl_renderer.h"
#include "gl_textures.h"
#include "widgets/key_taps.h"
#include "widgets/keys.h"
#include "document/settings.h"
#include "widgets/theme.h"

namespace {

namespace ui = haulpath::ui;

static_assert(ui::keys::kDelete == GLFW_KEY_DELETE && ui::keys::kHome == GLFW_KEY_HOME &&
                  ui::keys::kSpace == GLFW_KEY_SPACE && ui::keys::kZ == GLFW_KEY_Z && ui::keys::kN == GLFW_KEY_N &&
                  ui::keys::kEscape == GLFW_KEY_ESCAPE && ui::keys::kEnter == GLFW_KEY_ENTER &&
                  ui::keys::kLeftShift == GLFW_KEY_LEFT_SHIFT && ui::keys::kRightSuper == GLFW_KEY_RIGHT_SUPER &&
                  ui::keys::kRightControl == GLFW_KEY_RIGHT_CONTROL && ui::keys::kLeftAlt == GLFW_KEY_LEFT_ALT,
              "the UI's key codes must be GLFW's");

// Frames to draw after the last input before waiting: hover effects and
// tables settle over a frame or two.
constexpr int kSettleFrames = 3;

struct Shell {
    ui::AppState app;
    int events = 0;  // counts GLFW input events, to know when to stop waiting
    ui::KeyTaps taps;
};

Shell& shellOf(GLFWwindow* window) { return *static_cast<Shell*>(glfwGetWindowUserPointer(window)); }

// Installed before ImGui's backend, which chains to them.
void installEventCounters(GLFWwindow* window) {
    glfwSetCursorPosCallback(window, [](GLFWwindow* w, double, double) { ++shellOf(w).events; });
    glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int, int, int) { ++shellOf(w).events; });
    glfwSetScrollCallback(window, [](GLFWwindow* w, double, double) { ++shellOf(w).events; });
    glfwSetKeyCallback(window, [](GLFWwindow* w, int, int, int, int) { ++shellOf(w).events; });
    glfwSetCharCallback(window, [](GLFWwindow* w, unsigned) { ++shellOf(w).events; });
    glfwSetWindowSizeCallback(window, [](GLFWwindow* w, int, int) { ++shellOf(w).events; });
    glfwSetDropCallback(window, [](GLFWwindow* w, int count, const char** paths) {
        Shell& shell = shellOf(w);
        for (int i = 0; i < count; ++i) shell.app.dropped_paths.emplace_back(paths[i]);
        ++shell.events;
    });
}

// Installed over ImGui's key callback (which it then calls): key events reach
// the UI sorted into frames (widgets/key_taps.h), so that a chord tapped
// faster than a frame is seen whole, with its modifiers.
void installKeyTaps(GLFWwindow* window) {
    glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int scancode, int action, int mods) {
        if (action == GLFW_REPEAT || shellOf(w).taps.pass({key, scancode, mods, action == GLFW_PRESS}))
            ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
    });
}

// True when keys were passed: the next frame must be drawn to see them.
bool passDueKeys(GLFWwindow* window) {
    const std::vector<ui::KeyTaps::Event> due = shellOf(window).taps.takeDue();
    for (const ui::KeyTaps::Event& e : due)
        ImGui_ImplGlfw_KeyCallback(window, e.key, e.scancode, e.down ? GLFW_PRESS : GLFW_RELEASE, e.mods);
    return !due.empty();
}

void usage(std::FILE* out) {
    std::fputs("Usage: haulpath [PROJECT]\n"
               "       haulpath --bench-frames N PROJECT\n"
               "Opens PROJECT (the bundled demo when none is given) in the interactive editor.\n"
               "--bench-frames drags a dump handle for N frames and prints frame times.\n",
               out);
}

void renderFrame(GLFWwindow* window, const haulpath::shell::GlRenderer& renderer) {
    ImGui::Render();
    int width_px = 0, height_px = 0;
    glfwGetFramebufferSize(window, &width_px, &height_px);
    glViewport(0, 0, width_px, height_px);
    const float* clear = ui::colours::kClearRgba;
    glClearColor(clear[0], clear[1], clear[2], clear[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    renderer.render(ImGui::GetDrawData());
    glfwSwapBuffers(window);
}

// The scripted drag of --bench-frames: press on the first dump's knob, move it
// round a circle, release at the end.
void scriptBenchInput(const ui::AppState& app, int frame, int frames, ImVec2& press_at) {
    ImGuiIO& io = ImGui::GetIO();
    if (app.doc.scene().dumps.empty()) return;
    if (frame < 2) {
        press_at = app.ui.view.worldToScreen(app.doc.scene().dumps[0].pose.position());
        io.MousePos = press_at;
        io.MouseDown[0] = false;
        return;
    }
    const double angle = 2.0 * 3.14159265358979 * (frame - 2) / 120.0;
    io.MousePos = ImVec2(press_at.x + static_cast<float>(60.0 * std::sin(angle)),
                         press_at.y + static_cast<float>(40.0 * (1.0 - std::cos(angle))));
    io.MouseDown[0] = frame < frames - 1;
}

double percentile(std::vector<double> values, double fraction) {
    std::sort(values.begin(), values.end());
    const auto index = static_cast<std::size_t>(std::lround(fraction * (values.size() - 1)));
    return values[index];
}

}  // namespace

int main(int argc, char** argv) {
    std::string project_path;
    int bench_frames = 0;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--help" || arg == "-h") {
            usage(stdout);
            return 0;
        } else if (arg == "--bench-frames" && i + 1 < argc) {
            bench_frames = std::atoi(argv[++i]);
            if (bench_frames < 3) {
                std::fputs("haulpath: --bench-frames needs a number of at least 3\n", stderr);
                return 2;
            }
        } else if (!arg.empty() && arg[0] == '-') {
            std::fprintf(stderr, "haulpath: unknown option '%s'\n", arg.c_str());
            usage(stderr);
            return 2;
        } else if (project_path.empty()) {
            project_path = arg;
        } else {
            usage(stderr);
            return 2;
        }
    }
    if (bench_frames > 0 && project_path.empty()) {
        std::fputs("haulpath: --bench-frames needs a PROJECT\n", stderr);
        return 2;
    }

    if (!glfwInit()) {
        std::fputs("haulpath: cannot open a window (no display?); try haulpath-cli\n", stderr);
        return 1;
    }
    const std::string config_dir = bench_frames > 0 ? std::string() : ui::configDirectory();
    const ui::Settings settings = ui::loadSettings(config_dir);
    const int width_px = bench_frames > 0 ? 1600 : settings.window_width_px;
    const int height_px = bench_frames > 0 ? 1000 : settings.window_height_px;
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    GLFWwindow* window = glfwCreateWindow(width_px, height_px, "Haulpath", nullptr, nullptr);
    if (!window) {
        std::fputs("haulpath: cannot create an OpenGL window\n", stderr);
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(bench_frames > 0 ? 0 : 1);

    Shell shell;
    glfwSetWindowUserPointer(window, &shell);
    installEventCounters(window);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ui::applyTheme();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    installKeyTaps(window);
    // Reset before ImGui's context goes: it frees the font texture through it.
    std::optional<haulpath::shell::GlRenderer> renderer;
    try {
        renderer.emplace();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "haulpath: %s\n", e.what());
        return 1;
    }

    ui::AppState& app = shell.app;
    app.textures = haulpath::shell::glTextureUploader();
    app.demo_project_path = haulpath::shell::demoProjectPath();
    app.cli_path = haulpath::shell::cliPath();
    app.announce_first_solve = bench_frames == 0;
    ui::initApp(app, project_path, config_dir);
    if (!app.files.error.empty() && bench_frames > 0) {
        std::fprintf(stderr, "haulpath: %s\n", app.files.error.c_str());
        return 2;
    }

    std::vector<double> frame_ms;
    std::vector<double> ui_ms;  // drawApp alone, to tell our work from the renderer's
    ImVec2 press_at;
    std::string title;
    int idle_frames = 0;
    for (int frame = 0; !app.quit_confirmed; ++frame) {
        if (bench_frames > 0 && frame >= bench_frames) break;
        const auto start = std::chrono::steady_clock::now();
        const int events_before = shell.events;
        if (bench_frames > 0 || idle_frames < kSettleFrames || ImGui::IsAnyMouseDown() || shell.taps.waiting()) {
            glfwPollEvents();
        } else {
            // Idle: asleep until an event, or until the recovery copy is due.
            const double wait_s = ui::secondsUntilRecovery(app, ImGui::GetTime());
            if (std::isfinite(wait_s)) {
                glfwWaitEventsTimeout(wait_s + 0.05);
            } else {
                glfwWaitEvents();
            }
        }
        idle_frames = shell.events != events_before ? 0 : idle_frames + 1;
        if (glfwWindowShouldClose(window)) {
            glfwSetWindowShouldClose(window, GLFW_FALSE);
            ui::requestAction(app, ui::PendingAction::Quit);
            idle_frames = 0;
        }

        ImGui_ImplGlfw_NewFrame();
        if (bench_frames > 0) scriptBenchInput(app, frame, bench_frames, press_at);
        ImGui::NewFrame();
        const auto ui_start = std::chrono::steady_clock::now();
        ui::drawApp(app);
        ImGui::EndFrame();
        ui_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - ui_start).count());
        renderFrame(window, *renderer);
        if (passDueKeys(window)) idle_frames = 0;

        const std::string new_title = ui::windowTitle(app);
        if (new_title != title) {
            title = new_title;
            glfwSetWindowTitle(window, title.c_str());
        }
        frame_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }

    if (bench_frames > 0) {
        // The first frames build the font texture and settle the tables.
        const std::size_t skip = std::min<std::size_t>(2, frame_ms.size() - 1);
        const std::vector<double> measured(frame_ms.begin() + skip, frame_ms.end());
        const std::vector<double> ui_measured(ui_ms.begin() + skip, ui_ms.end());
        std::printf("frames %zu  median %.2f ms  p95 %.2f ms  max %.2f ms  (UI alone: median %.2f ms, p95 %.2f ms)\n",
                    measured.size(), percentile(measured, 0.5), percentile(measured, 0.95), percentile(measured, 1.0),
                    percentile(ui_measured, 0.5), percentile(ui_measured, 0.95));
        if (!app.doc.scene().dumps.empty()) {
            std::printf("dump '%s' dragged to x %.1f m, y %.1f m\n", app.doc.scene().dumps[0].name.c_str(),
                        app.doc.scene().dumps[0].pose.x_m, app.doc.scene().dumps[0].pose.y_m);
        }
    } else {
        int w = 0, h = 0;
        glfwGetWindowSize(window, &w, &h);
        ui::shutdownApp(app, w, h);
    }

    renderer.reset();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    glfwTerminate();
    return 0;
}
