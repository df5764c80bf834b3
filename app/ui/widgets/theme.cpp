#include "widgets/theme.h"

#include <imgui.h>

#include <cstdio>

namespace haulpath::ui {

void applyTheme() {
    ImGuiIO& io = ImGui::GetIO();
    // Settings live in the user's config folder (settings.h), never imgui.ini here.
    io.IniFilename = nullptr;
    io.LogFilename = nullptr;

    static const ImWchar kRanges[] = {0x0020, 0x00FF, 0x2190, 0x21FF, 0x2013, 0x2014, 0x00B0, 0x00B0, 0};
    ImFontConfig config;
    config.OversampleH = 2;
    if (std::FILE* probe = std::fopen(kFontPath, "rb")) {
        std::fclose(probe);
        io.Fonts->AddFontFromFileTTF(kFontPath, kFontSizePx, &config, kRanges);
    } else {
        io.Fonts->AddFontDefault();
    }

    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.WindowRounding = 0.0f;
    style.ChildRounding = 3.0f;
    style.FrameRounding = 3.0f;
    style.GrabRounding = 3.0f;
    style.TabRounding = 3.0f;
    style.WindowBorderSize = 1.0f;
    style.FramePadding = ImVec2(7.0f, 4.0f);
    style.ItemSpacing = ImVec2(8.0f, 6.0f);
    style.CellPadding = ImVec2(6.0f, 3.0f);
    style.WindowPadding = ImVec2(10.0f, 8.0f);
    style.ScrollbarSize = 13.0f;

    ImVec4* c = style.Colors;
    const ImVec4 accent(0.26f, 0.52f, 0.86f, 1.0f);
    c[ImGuiCol_WindowBg] = ImVec4(0.105f, 0.115f, 0.14f, 1.0f);
    c[ImGuiCol_ChildBg] = ImVec4(0.0f, 0.0f, 0.0f, 0.0f);
    c[ImGuiCol_PopupBg] = ImVec4(0.12f, 0.13f, 0.16f, 0.98f);
    c[ImGuiCol_Border] = ImVec4(0.22f, 0.24f, 0.29f, 1.0f);
    c[ImGuiCol_MenuBarBg] = ImVec4(0.135f, 0.145f, 0.175f, 1.0f);
    c[ImGuiCol_FrameBg] = ImVec4(0.17f, 0.185f, 0.22f, 1.0f);
    c[ImGuiCol_FrameBgHovered] = ImVec4(0.22f, 0.24f, 0.29f, 1.0f);
    c[ImGuiCol_FrameBgActive] = ImVec4(0.25f, 0.28f, 0.34f, 1.0f);
    c[ImGuiCol_TitleBg] = c[ImGuiCol_MenuBarBg];
    c[ImGuiCol_TitleBgActive] = c[ImGuiCol_MenuBarBg];
    c[ImGuiCol_Header] = ImVec4(accent.x, accent.y, accent.z, 0.35f);
    c[ImGuiCol_HeaderHovered] = ImVec4(accent.x, accent.y, accent.z, 0.55f);
    c[ImGuiCol_HeaderActive] = ImVec4(accent.x, accent.y, accent.z, 0.75f);
    c[ImGuiCol_Button] = ImVec4(0.20f, 0.22f, 0.27f, 1.0f);
    c[ImGuiCol_ButtonHovered] = ImVec4(accent.x, accent.y, accent.z, 0.65f);
    c[ImGuiCol_ButtonActive] = accent;
    c[ImGuiCol_CheckMark] = ImVec4(0.55f, 0.75f, 1.0f, 1.0f);
    c[ImGuiCol_Tab] = ImVec4(0.15f, 0.165f, 0.20f, 1.0f);
    c[ImGuiCol_TabHovered] = ImVec4(accent.x, accent.y, accent.z, 0.65f);
    c[ImGuiCol_TabActive] = ImVec4(0.22f, 0.30f, 0.44f, 1.0f);
    c[ImGuiCol_TableHeaderBg] = ImVec4(0.15f, 0.165f, 0.20f, 1.0f);
    c[ImGuiCol_TableRowBgAlt] = ImVec4(1.0f, 1.0f, 1.0f, 0.025f);
    c[ImGuiCol_Separator] = c[ImGuiCol_Border];
    c[ImGuiCol_ModalWindowDimBg] = ImVec4(0.0f, 0.0f, 0.0f, 0.55f);
}

}  // namespace haulpath::ui
