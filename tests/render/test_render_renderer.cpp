// The fixed-function GL renderer (app/shell_common/gl_renderer.h) under
// OSMesa: it declares VtxOffset support, so ImGui splits a draw list past
// 65,536 vertices, and it draws every part of a split list, channels merged
// (as the canvas uses them) in their order, each where it belongs.
#include <doctest/doctest.h>
#include <imgui.h>

#include <cstring>
#include <vector>

#include "gl_renderer.h"
#include "offscreen_app.h"
#include "render_support.h"

namespace {

namespace shell = haulpath::shell;
using haulpath::test::colourNear;
using haulpath::test::drawDataStats;

constexpr int kWidthPx = 1024;
constexpr int kHeightPx = 512;
// 100 rows of 256 cells of 4 px, four vertices each: 102,400 vertices in one list.
constexpr int kCellPx = 4;
constexpr int kColumns = kWidthPx / kCellPx;
constexpr int kRows = 100;

constexpr ImU32 kEvenRow = IM_COL32(40, 90, 230, 255);
constexpr ImU32 kOddRow = IM_COL32(230, 60, 40, 255);
constexpr ImU32 kUnder = IM_COL32(255, 255, 255, 255);
constexpr ImU32 kOver = IM_COL32(30, 200, 60, 255);

// A cell's top-left corner.
ImVec2 cellAt(int row, int column) {
    return ImVec2(static_cast<float>(column * kCellPx), static_cast<float>(row * kCellPx));
}

// One frame: even rows in channel 0, odd rows in channel 1, switching with
// every row; then, past the split, a rectangle in each channel at one place.
void drawCells() {
    ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f));
    ImGui::SetNextWindowSize(ImVec2(kWidthPx, kHeightPx));
    ImGui::Begin("cells", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoInputs |
                     ImGuiWindowFlags_NoSavedSettings);
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->PushClipRect(ImVec2(0.0f, 0.0f), ImVec2(kWidthPx, kHeightPx));
    draw->ChannelsSplit(2);
    for (int row = 0; row < kRows; ++row) {
        const bool odd = row % 2 == 1;
        draw->ChannelsSetCurrent(odd ? 1 : 0);
        for (int column = 0; column < kColumns; ++column) {
            const ImVec2 at = cellAt(row, column);
            draw->AddRectFilled(at, ImVec2(at.x + kCellPx, at.y + kCellPx), odd ? kOddRow : kEvenRow);
        }
    }
    // Channel 1 lies over channel 0 after the merge, though drawn first here.
    const ImVec2 lo(100.0f, static_cast<float>(kRows + 2) * kCellPx), hi(300.0f, lo.y + 100.0f);
    draw->ChannelsSetCurrent(1);
    draw->AddRectFilled(lo, hi, kOver);
    draw->ChannelsSetCurrent(0);
    draw->AddRectFilled(ImVec2(lo.x - 50.0f, lo.y), ImVec2(hi.x + 50.0f, hi.y), kUnder);
    draw->ChannelsMerge();
    draw->PopClipRect();
    ImGui::End();
}

}  // namespace

TEST_CASE("the renderer names itself and lets ImGui split large draw lists") {
    shell::ImGuiContextOwner imgui;
    {
        shell::OffscreenRenderer renderer(kWidthPx, kHeightPx);
        const ImGuiIO& io = ImGui::GetIO();
        CHECK((io.BackendFlags & ImGuiBackendFlags_RendererHasVtxOffset) != 0);
        REQUIRE(io.BackendRendererName != nullptr);
        CHECK(std::strcmp(io.BackendRendererName, shell::kGlRendererName) == 0);
        CHECK(io.Fonts->TexID != nullptr);
    }
    // Gone with the renderer, so another may take its place.
    CHECK(ImGui::GetIO().BackendRendererName == nullptr);
    CHECK((ImGui::GetIO().BackendFlags & ImGuiBackendFlags_RendererHasVtxOffset) == 0);
    CHECK(ImGui::GetIO().Fonts->TexID == nullptr);
}

TEST_CASE("a list of 102,400 vertices in two merged channels draws every cell in its colour and order") {
    shell::ImGuiContextOwner imgui;
    shell::OffscreenRenderer renderer(kWidthPx, kHeightPx);
    shell::Rgba8Image image;
    for (int frame = 0; frame < 2; ++frame) {
        ImGui::NewFrame();
        drawCells();
        ImGui::Render();
        image = renderer.render();
    }
    const haulpath::test::DrawDataStats stats = drawDataStats(ImGui::GetDrawData());
    CHECK(stats.largest_list > haulpath::test::kIndexableVertices);
    CHECK(stats.split);
    CHECK(stats.consistent);
    CHECK(stats.largest_reach <= haulpath::test::kIndexableVertices);

    int wrong = 0;
    for (int row = 0; row < kRows; ++row) {
        for (int column = 0; column < kColumns; ++column) {
            const ImVec2 at = cellAt(row, column);
            const ImU32 expected = row % 2 == 1 ? kOddRow : kEvenRow;
            if (!colourNear(image, ImVec2(at.x + 2.0f, at.y + 2.0f), expected, 0, 4)) ++wrong;
        }
    }
    CHECK(wrong == 0);
    const float y = static_cast<float>(kRows + 2) * kCellPx + 50.0f;
    CHECK(colourNear(image, ImVec2(200.0f, y), kOver, 0, 4));
    CHECK(colourNear(image, ImVec2(70.0f, y), kUnder, 0, 4));
    CHECK(colourNear(image, ImVec2(330.0f, y), kUnder, 0, 4));
}
