#pragma once
// Shared by the rendered-image tests: golden comparison with a stated
// tolerance, colour probes, and the shared UI harness rendered off-screen.
#include <doctest/doctest.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "haulpath/scene/solution.h"
#include "image.h"
#include "offscreen_renderer.h"
#include "ui_harness.h"

namespace haulpath::test {

using shell::Rgba8Image;

// Golden images match when at most kGoldenChangedBudget of their pixels differ
// by more than kGoldenChannelTolerance in any channel (0..255). The tolerance
// absorbs rounding in another Mesa or CPU (llvmpipe's vector width changes the
// last bit of blending); the budget absorbs a glyph or an antialiased edge
// moving by a pixel. A path moved by a pixel, a changed colour or a missing
// label exceeds both.
constexpr int kGoldenChannelTolerance = 24;
constexpr double kGoldenChangedBudget = 0.005;

struct ImageDifference {
    bool same_size = true;
    long changed_px = 0;   // pixels beyond the channel tolerance
    int max_delta = 0;     // largest channel difference
    Rgba8Image diff;       // the golden dimmed to grey, changed pixels in magenta
};

inline ImageDifference compareImages(const Rgba8Image& actual, const Rgba8Image& golden) {
    ImageDifference result;
    if (actual.width_px != golden.width_px || actual.height_px != golden.height_px) {
        result.same_size = false;
        return result;
    }
    result.diff = golden;
    for (int y = 0; y < golden.height_px; ++y) {
        for (int x = 0; x < golden.width_px; ++x) {
            const std::uint8_t* a = actual.pixel(x, y);
            const std::uint8_t* g = golden.pixel(x, y);
            int delta = 0;
            for (int c = 0; c < 3; ++c) delta = std::max(delta, std::abs(int(a[c]) - int(g[c])));
            result.max_delta = std::max(result.max_delta, delta);
            std::uint8_t* d = result.diff.pixel(x, y);
            if (delta > kGoldenChannelTolerance) {
                ++result.changed_px;
                d[0] = 255, d[1] = 0, d[2] = 255;
            } else {
                const auto grey = static_cast<std::uint8_t>((g[0] + g[1] + g[2]) / 12);
                d[0] = d[1] = d[2] = grey;
            }
            d[3] = 255;
        }
    }
    return result;
}

inline std::string goldenPath(const std::string& name) {
    return std::string(HAULPATH_TEST_DATA_DIR) + "/golden/" + name + ".png";
}

// Where failing tests leave their images (the build tree, never the sources).
inline std::string renderOutputPath(const std::string& file) {
    std::filesystem::create_directories(HAULPATH_RENDER_OUTPUT_DIR);
    return std::string(HAULPATH_RENDER_OUTPUT_DIR) + "/" + file;
}

// Regenerating goldens is a deliberate act: `cmake --build build --target
// update-goldens` sets this; ctest never does.
inline bool updatingGoldens() {
    const char* flag = std::getenv("HAULPATH_UPDATE_GOLDENS");
    return flag && std::string(flag) == "1";
}

inline void checkGolden(const std::string& name, const Rgba8Image& actual) {
    const std::string golden_path = goldenPath(name);
    if (updatingGoldens()) {
        shell::writePngAtomically(golden_path, actual);
        MESSAGE("golden updated: " << golden_path);
        return;
    }
    Rgba8Image golden;
    const bool golden_read = shell::readImage(golden_path, golden);
    const ImageDifference difference = golden_read ? compareImages(actual, golden) : ImageDifference{};
    const long budget_px = std::lround(kGoldenChangedBudget * actual.width_px * actual.height_px);
    const bool ok = golden_read && difference.same_size && difference.changed_px <= budget_px;
    if (!ok) {
        const std::string actual_path = renderOutputPath(name + ".actual.png");
        shell::writePngAtomically(actual_path, actual);
        std::string report = "golden " + golden_path + (golden_read ? "" : " cannot be read") + "\n  actual: " + actual_path;
        if (golden_read && difference.same_size) {
            const std::string diff_path = renderOutputPath(name + ".diff.png");
            shell::writePngAtomically(diff_path, difference.diff);
            report += "\n  diff:   " + diff_path + "\n  " + std::to_string(difference.changed_px) +
                      " pixels differ by more than " + std::to_string(kGoldenChannelTolerance) + " (budget " +
                      std::to_string(budget_px) + "), largest difference " + std::to_string(difference.max_delta);
        } else if (golden_read) {
            report += "\n  size " + std::to_string(actual.width_px) + "x" + std::to_string(actual.height_px) +
                      ", golden " + std::to_string(golden.width_px) + "x" + std::to_string(golden.height_px);
        }
        FAIL_CHECK(report);
    }
}

// ---------------------------------------------------------------- colour probes

inline int colourDistance(const std::uint8_t* pixel, ImU32 colour) {
    const int dr = int(pixel[0]) - int((colour >> IM_COL32_R_SHIFT) & 0xFF);
    const int dg = int(pixel[1]) - int((colour >> IM_COL32_G_SHIFT) & 0xFF);
    const int db = int(pixel[2]) - int((colour >> IM_COL32_B_SHIFT) & 0xFF);
    return static_cast<int>(std::lround(std::sqrt(double(dr * dr + dg * dg + db * db))));
}

// Antialiased strokes are exact only near their middle, so a mark counts as
// drawn when a pixel this close to the point has its colour.
constexpr int kProbeRadiusPx = 3;
constexpr int kProbeColourTolerance = 40;

inline bool colourNear(const Rgba8Image& image, ImVec2 at, ImU32 colour, int radius_px = kProbeRadiusPx,
                       int tolerance = kProbeColourTolerance) {
    const int cx = static_cast<int>(std::floor(at.x)), cy = static_cast<int>(std::floor(at.y));
    for (int y = cy - radius_px; y <= cy + radius_px; ++y) {
        for (int x = cx - radius_px; x <= cx + radius_px; ++x) {
            if (x < 0 || y < 0 || x >= image.width_px || y >= image.height_px) continue;
            if (colourDistance(image.pixel(x, y), colour) <= tolerance) return true;
        }
    }
    return false;
}

inline float distancePx(ImVec2 a, ImVec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Screen points of every drawn section of a route: the variants `shown` selects.
inline std::vector<ImVec2> routeScreenPoints(const ui::View& view, const RouteResult& route, ui::VariantShown shown,
                                             double step_m) {
    std::vector<ImVec2> points;
    for (const VariantResult* variant : {&route.turntable, &route.reverse}) {
        const bool reverse = variant == &route.reverse;
        if ((reverse && shown == ui::VariantShown::Turntable) || (!reverse && shown == ui::VariantShown::Reverse)) continue;
        for (const Section& section : variant->sections) {
            for (const Pose& pose : section.path.sample(step_m)) points.push_back(view.worldToScreen(pose.position()));
        }
    }
    return points;
}

struct RouteColourCheck {
    int probed = 0;   // points clear of other marks
    int matched = 0;  // of those, drawn in the route's colour
    double fraction() const { return probed == 0 ? 0.0 : double(matched) / probed; }
};

// Probes each route's sampled path points that lie inside `clip`, away from
// every other route's path and from `marks` (handles, labels, the legend).
inline std::vector<RouteColourCheck> checkRouteColours(const Rgba8Image& image, const ui::View& view,
                                                       const Solution& solution, const std::vector<ImU32>& colours,
                                                       ui::VariantShown shown, const std::vector<ImVec2>& marks,
                                                       ImVec2 clip_min, ImVec2 clip_max) {
    constexpr float kClearOfOthersPx = 10.0f;
    constexpr float kClearOfMarksPx = 22.0f;
    const double step_m = view.metresFromPixels(3.0);
    std::vector<std::vector<ImVec2>> points;
    for (const auto& route : solution.routes) points.push_back(routeScreenPoints(view, route, shown, step_m));
    std::vector<RouteColourCheck> checks(points.size());
    for (std::size_t r = 0; r < points.size(); ++r) {
        for (const ImVec2 p : points[r]) {
            if (p.x < clip_min.x + 4 || p.y < clip_min.y + 4 || p.x > clip_max.x - 4 || p.y > clip_max.y - 4) continue;
            bool clear = true;
            for (std::size_t o = 0; o < points.size() && clear; ++o) {
                if (o == r) continue;
                for (const ImVec2 q : points[o]) {
                    if (distancePx(p, q) < kClearOfOthersPx) {
                        clear = false;
                        break;
                    }
                }
            }
            for (const ImVec2 m : marks) clear = clear && distancePx(p, m) >= kClearOfMarksPx;
            if (!clear) continue;
            ++checks[r].probed;
            if (colourNear(image, p, colours[r])) ++checks[r].matched;
        }
    }
    return checks;
}

// The screen positions of everything drawn over the paths: point handles and
// their bearing knobs, reverse points and waypoints.
inline std::vector<ImVec2> markPositions(const ui::View& view, const Scene& scene, const Solution& solution) {
    std::vector<ImVec2> marks;
    const auto add = [&](const Pose& pose, float arm_px) {
        const ImVec2 c = view.worldToScreen(pose.position());
        const ImVec2 d = view.screenDirection(pose.heading_rad);
        for (float t = 0.0f; t <= arm_px + 8.0f; t += 6.0f) marks.push_back(ImVec2(c.x + t * d.x, c.y + t * d.y));
        // The name label sits below and to the right.
        for (float dx = 10.0f; dx <= 110.0f; dx += 12.0f) marks.push_back(ImVec2(c.x + dx, c.y + 16.0f));
    };
    for (const auto& pair : scene.pairs) {
        add(pair.entry, 36.0f);
        add(pair.exit, 36.0f);
    }
    for (const auto& dump : scene.dumps) add(dump.pose, 36.0f);
    for (const auto& route : solution.routes) add(route.reverse.reverse_point, 30.0f);
    for (const auto& settings : scene.routes) {
        for (const auto* list : {&settings.waypoints.inbound_turntable, &settings.waypoints.inbound_reverse,
                                 &settings.waypoints.outbound}) {
            for (const Pose& pose : *list) add(pose, 28.0f);
        }
    }
    return marks;
}

// Points covering what the canvas draws in its corners over the paths: the
// legend (top left), the north arrow (top right), the scale bar (bottom left)
// and the status line (bottom right).
inline std::vector<ImVec2> canvasOverlayMarks(const ui::View& view, std::size_t routes) {
    std::vector<ImVec2> marks;
    const ImVec2 o = view.origin(), s = view.size();
    const auto box = [&](float x0, float y0, float x1, float y1) {
        for (float y = y0; y <= y1; y += 10.0f) {
            for (float x = x0; x <= x1; x += 10.0f) marks.push_back(ImVec2(x, y));
        }
    };
    box(o.x, o.y, o.x + 320.0f, o.y + 16.0f + static_cast<float>(routes + 3) * 24.0f);
    box(o.x + s.x - 90.0f, o.y, o.x + s.x, o.y + 110.0f);
    box(o.x, o.y + s.y - 80.0f, o.x + 280.0f, o.y + s.y);
    box(o.x + s.x - 520.0f, o.y + s.y - 70.0f, o.x + s.x, o.y + s.y);
    return marks;
}

// ---------------------------------------------------------------- draw data

// 16-bit indices reach this many vertices from a command's VtxOffset.
constexpr int kIndexableVertices = 1 << 16;

// What one frame hands the renderer.
struct DrawDataStats {
    long vertices = 0;        // over every draw list
    int largest_list = 0;     // vertices in the largest list
    int largest_reach = 0;    // most vertices any command's indices span from its VtxOffset
    bool split = false;       // some command starts past vertex 0 (VtxOffset > 0)
    bool consistent = true;   // every index, from its command's VtxOffset, names a vertex of the list
};

inline DrawDataStats drawDataStats(const ImDrawData* data) {
    DrawDataStats stats;
    for (int n = 0; n < data->CmdListsCount; ++n) {
        const ImDrawList* list = data->CmdLists[n];
        stats.vertices += list->VtxBuffer.Size;
        stats.largest_list = std::max(stats.largest_list, list->VtxBuffer.Size);
        for (const ImDrawCmd& cmd : list->CmdBuffer) {
            if (cmd.UserCallback != nullptr) continue;
            stats.split = stats.split || cmd.VtxOffset > 0;
            if (cmd.IdxOffset + cmd.ElemCount > static_cast<unsigned>(list->IdxBuffer.Size)) {
                stats.consistent = false;
                continue;
            }
            for (unsigned i = cmd.IdxOffset; i < cmd.IdxOffset + cmd.ElemCount; ++i) {
                const unsigned index = list->IdxBuffer[static_cast<int>(i)];
                stats.largest_reach = std::max(stats.largest_reach, static_cast<int>(index) + 1);
                if (cmd.VtxOffset + index >= static_cast<unsigned>(list->VtxBuffer.Size)) stats.consistent = false;
            }
        }
    }
    return stats;
}

// A frame any renderer could draw: its lists are whole, and no command needs
// more than 16-bit indices reach. A list past 65,536 vertices is allowed only
// where the renderer declared it honours VtxOffset, which splits it.
inline void checkDrawable(const ImDrawData* data) {
    const DrawDataStats stats = drawDataStats(data);
    CHECK(stats.consistent);
    CHECK(stats.largest_reach <= kIndexableVertices);
    if (!(ImGui::GetIO().BackendFlags & ImGuiBackendFlags_RendererHasVtxOffset)) {
        CHECK(stats.largest_list <= kIndexableVertices);
    }
}

// ---------------------------------------------------------------- the UI harness, rendered

// UiHarness (ui_harness.h) drives the app; this renders its frames through the
// off-screen shell. Declare it after the harness, whose ImGui context it uses.
class HarnessRenderer {
public:
    explicit HarnessRenderer(UiHarness& harness)
        : harness_(harness), renderer_(static_cast<int>(ImGui::GetIO().DisplaySize.x),
                                       static_cast<int>(ImGui::GetIO().DisplaySize.y)) {
        // The harness opened the project with no GL; load the site image again onto this one.
        ui::releaseSiteImage(harness_.state.site_image, harness_.state.textures);
        harness_.state.site_image = ui::SiteImage{};
        harness_.state.textures = renderer_.textures();
        harness_.frame();
    }
    ~HarnessRenderer() { ui::releaseSiteImage(harness_.state.site_image, harness_.state.textures); }
    HarnessRenderer(const HarnessRenderer&) = delete;
    HarnessRenderer& operator=(const HarnessRenderer&) = delete;

    // Draws one more frame of the harness and returns it.
    Rgba8Image frame() {
        harness_.frame();
        return renderer_.render();
    }

private:
    UiHarness& harness_;
    shell::OffscreenRenderer renderer_;
};

}  // namespace haulpath::test
