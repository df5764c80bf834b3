#include "panels/sensitivity_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "widgets/colours.h"
#include "widgets/short_money.h"
#include "haulpath/scene/sensitivity.h"
#include "widgets/wrapped_text.h"

namespace haulpath::ui {

namespace {

// The largest and smallest figure the bars must show, zero included.
void barRange(const std::vector<SensitivityGroup>& groups, double& lo, double& hi) {
    lo = 0.0;
    hi = 0.0;
    for (const SensitivityGroup& g : groups)
        for (const SensitivityCase& c : g.cases) {
            if (c.routes == 0) continue;
            lo = std::min({lo, c.min_time_s, c.per_trip.time_s});
            hi = std::max({hi, c.max_time_s, c.per_trip.time_s});
        }
    if (!(hi > lo)) hi = lo + 1.0;
}

// One case: its label, a bar of the mean saving per trip with the range over
// the routes as a line, and the figures.
void caseRow(const SensitivityCase& c, double lo, double hi, const std::string& currency) {
    const float line_h = ImGui::GetTextLineHeightWithSpacing();
    const float label_w = ImGui::GetFontSize() * 9.0f;
    const float full_w = ImGui::GetContentRegionAvail().x;
    const float bar_w = std::max(60.0f, full_w - label_w - ImGui::GetFontSize() * 5.5f);
    if (c.project) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.55f, 0.9f, 0.65f, 1.0f));
    ImGui::TextUnformatted(c.label.c_str());
    if (c.project) ImGui::PopStyleColor();
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("%.1f s a trip (%.1f to %.1f s over %d routes)\n%.2f L, %.1f h and %.0f %s a year%s",
                          c.per_trip.time_s, c.min_time_s, c.max_time_s, c.routes, c.per_trip.fuel_l, c.annual.time_h,
                          c.annual.cost, currency.c_str(), c.project ? "\nthe project as it stands" : "");
    }
    ImGui::SameLine(label_w);
    const ImVec2 at = ImGui::GetCursorScreenPos();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const auto x = [&](double s) { return at.x + static_cast<float>((s - lo) / (hi - lo)) * bar_w; };
    draw->AddLine(ImVec2(x(0.0), at.y), ImVec2(x(0.0), at.y + line_h), IM_COL32(200, 200, 210, 160));
    if (c.routes > 0) {
        const float x0 = x(std::min(0.0, c.per_trip.time_s)), x1 = x(std::max(0.0, c.per_trip.time_s));
        const ImU32 fill = c.per_trip.time_s < 0.0 ? colours::kError : c.project ? colours::kOk : IM_COL32(90, 150, 110, 255);
        draw->AddRectFilled(ImVec2(x0, at.y + 3.0f), ImVec2(std::max(x1, x0 + 1.0f), at.y + line_h - 4.0f), fill);
        const float mid = at.y + 0.5f * line_h - 0.5f;
        draw->AddLine(ImVec2(x(c.min_time_s), mid), ImVec2(x(c.max_time_s), mid), colours::kText);
    }
    ImGui::Dummy(ImVec2(bar_w, line_h - ImGui::GetStyle().ItemSpacing.y));
    ImGui::SameLine();
    if (c.routes > 0) {
        ImGui::Text("%6.1f s", c.per_trip.time_s);
    } else {
        ImGui::TextDisabled("unsolved");
    }
}

std::string yearsText(const std::optional<double>& years) {
    if (!years) return "never";
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", *years);
    return text;
}

// The decision's cases: the site's payback (and discounted) and NPV as each
// of its assumptions changes, a table a group.
void capitalGroups(const std::vector<CapitalSensitivityGroup>& groups, const std::string& currency) {
    ImGui::Spacing();
    ImGui::Separator();
    ImGui::TextUnformatted("What the decision hangs on");
    textWrapped("The site's payback in years, undiscounted (discounted), and its NPV in " + currency +
                    " when one assumption changes. Green: the project as it stands.",
                ImGui::GetColorU32(ImGuiCol_TextDisabled));
    for (const CapitalSensitivityGroup& group : groups) {
        ImGui::Spacing();
        ImGui::TextUnformatted(group.assumption.c_str());
        textWrapped(group.note, ImGui::GetColorU32(ImGuiCol_TextDisabled));
        if (!ImGui::BeginTable(group.assumption.c_str(), 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit))
            continue;
        for (const char* heading : {"", "net/year", "payback", "NPV"}) ImGui::TableSetupColumn(heading);
        ImGui::TableHeadersRow();
        for (const CapitalSensitivityCase& c : group.cases) {
            ImGui::TableNextRow();
            const ImVec4 colour = c.project ? ImVec4(0.55f, 0.9f, 0.65f, 1.0f) : ImGui::GetStyleColorVec4(ImGuiCol_Text);
            ImGui::TableNextColumn();
            ImGui::TextColored(colour, "%s", c.label.c_str());
            ImGui::TableNextColumn();
            ImGui::TextColored(colour, "%s", shortMoney(c.net_saving_per_year).c_str());
            ImGui::TableNextColumn();
            ImGui::TextColored(colour, "%s (%s)", yearsText(c.payback_years).c_str(),
                               yearsText(c.discounted_payback_years).c_str());
            ImGui::TableNextColumn();
            ImGui::TextColored(c.npv < 0.0 ? ImVec4(1.0f, 0.45f, 0.4f, 1.0f) : colour, "%s", shortMoney(c.npv).c_str());
        }
        ImGui::EndTable();
    }
}

}  // namespace

void drawSensitivityPanel(AppState& state) {
    const Scene& scene = state.doc.scene();
    // Twenty solves of the whole site: not on every frame of a drag.
    const SensitivityCases& view = state.derived.sensitivity(state.doc, !ImGui::IsAnyItemActive());
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("The saving per trip when one assumption changes and the rest stay as the project sets them: "
                        "the mean over the routes (bar) and its range (line). Green: the project as it stands.");
    ImGui::PopTextWrapPos();
    if (view.working) {
        ImGui::TextDisabled("Working out the cases: %d of %d done...", view.cases_done, kSensitivityCases);
    } else if (view.stale) {
        ImGui::TextDisabled("(updates when you let go)");
    }
    if (!view.worked_out) return;
    double lo = 0.0, hi = 0.0;
    barRange(view.groups, lo, hi);
    for (const SensitivityGroup& group : view.groups) {
        ImGui::Spacing();
        ImGui::TextUnformatted(group.assumption.c_str());
        textWrapped(group.note, ImGui::GetColorU32(ImGuiCol_TextDisabled));
        ImGui::PushID(group.assumption.c_str());
        for (const SensitivityCase& c : group.cases) {
            ImGui::PushID(c.label.c_str());
            caseRow(c, lo, hi, scene.costs.currency);
            ImGui::PopID();
        }
        ImGui::PopID();
    }
    if (!view.capital.empty()) capitalGroups(view.capital, scene.costs.currency);
    recordWidget(state.ui, "sensitivity.capital");
}

}  // namespace haulpath::ui
