#include "panels/results_table.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <vector>

#include "haulpath/report/crossing_text.h"

#include "document/route_colours.h"
#include "panels/crossing_actions.h"
#include "widgets/colours.h"
#include "canvas/route_numbers.h"
#include "widgets/line_wrap.h"

namespace haulpath::ui {

namespace {

// Each column's user id, which sorting goes by: the clearance and crossing
// columns are there only on some sites.
enum Column {
    kRoute, kTimeTurntable, kTimeReverse, kTimeSaving, kFuelTurntable, kFuelReverse, kFuelSaving,
    kTyreSaving, kCostSaving,
    // On a site with barriers or a boundary: each variant's least clearance.
    kClearanceTurntable, kClearanceReverse,
    // With two routes or more: the crossings each variant takes part in.
    kCrossingsTurntable, kCrossingsReverse
};

double sortValue(const Solution& solution, int route, int column) {
    const RouteResult& r = solution.routes[route];
    const auto crossings = [&](const RouteCrossings& c) {
        return route < static_cast<int>(c.per_route.size()) ? c.per_route[route] : 0;
    };
    switch (column) {
        case kCrossingsTurntable: return crossings(solution.turntable_crossings);
        case kCrossingsReverse: return crossings(solution.reverse_crossings);
        case kTimeTurntable: return r.turntable.time_s;
        case kTimeReverse: return r.reverse.time_s;
        case kTimeSaving: return r.saving.time_s;
        case kFuelTurntable: return r.turntable.fuel_l;
        case kFuelReverse: return r.reverse.fuel_l;
        case kFuelSaving: return r.saving.fuel_l;
        case kTyreSaving: return r.saving.tyre_mm;
        case kCostSaving: return r.saving.cost;
        case kClearanceTurntable: return r.turntable.clearance.min_m;
        case kClearanceReverse: return r.reverse.clearance.min_m;
        default: return 0.0;
    }
}

std::vector<int> sortedOrder(const Solution& solution, const ImGuiTableSortSpecs* specs) {
    std::vector<int> order(solution.routes.size());
    std::iota(order.begin(), order.end(), 0);
    if (!specs || specs->SpecsCount == 0) return order;
    const ImGuiTableColumnSortSpecs& spec = specs->Specs[0];
    const bool ascending = spec.SortDirection == ImGuiSortDirection_Ascending;
    const int column = static_cast<int>(spec.ColumnUserID);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        const RouteResult& ra = solution.routes[a];
        const RouteResult& rb = solution.routes[b];
        if (column == kRoute) {
            const std::string ka = ra.pair + "\x1f" + ra.dump, kb = rb.pair + "\x1f" + rb.dump;
            return ascending ? ka < kb : kb < ka;
        }
        const double va = sortValue(solution, a, column), vb = sortValue(solution, b, column);
        return ascending ? va < vb : vb < va;
    });
    return order;
}

void savingText(double value, const char* format) {
    const ImVec4 colour = value > 0.0 ? ImVec4(0.5f, 0.9f, 0.6f, 1.0f) : value < 0.0 ? ImVec4(1.0f, 0.5f, 0.45f, 1.0f)
                                                                                      : ImVec4(0.8f, 0.8f, 0.8f, 1.0f);
    ImGui::TextColored(colour, format, value);
}

// The least clearance, red when the body comes nearer than the margin anywhere.
void clearanceCell(const VariantClearance& c) {
    if (c.min_m == INFINITY) {
        ImGui::TextDisabled("-");
    } else if (!c.ok()) {
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%.2f", c.min_m);
    } else {
        ImGui::Text("%.2f", c.min_m);
    }
    if (!ImGui::IsItemHovered() || c.min_m == INFINITY) return;
    ImGui::BeginTooltip();
    ImGui::Text("%.2f m to %s, %.0f m into the trip", c.min_m, c.obstacle_name.c_str(), c.along_m);
    if (!c.ok()) ImGui::Text("%zu conflict%s: nearer than the margin", c.conflicts.size(), c.conflicts.size() == 1 ? "" : "s");
    ImGui::EndTooltip();
}

// The crossings a route's variant takes part in, red when any is below the
// rule; on hover, each of them.
void crossingsCell(const Solution& solution, CrossingVariant variant, int route) {
    const RouteCrossings& c = solution.crossings(variant);
    if (route >= static_cast<int>(c.per_route.size())) return;
    if (!c.complete()) {
        // Counts of a part of the pairs would read as the route's.
        ImGui::TextDisabled("...");
        return;
    }
    if (c.per_route_flagged[route] > 0) {
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%d", c.per_route[route]);
    } else {
        ImGui::Text("%d", c.per_route[route]);
    }
    if (!ImGui::IsItemHovered() || c.per_route[route] + c.per_route_shared[route] == 0) return;
    ImGui::BeginTooltip();
    for (const RouteCrossing& x : c.crossings)
        if (x.route_a == route || x.route_b == route) ImGui::TextUnformatted(crossing_line(solution, variant, x).c_str());
    for (const SharedStretch& s : c.shared)
        if (s.route_a == route || s.route_b == route) ImGui::TextUnformatted(shared_line(solution, variant, s).c_str());
    ImGui::EndTooltip();
}

// "Crossings with turntable: 2, 2 below 70°; reversing: ...", amber with the
// Reduce crossings button before it when any is flagged or a stretch is
// shared; each of them on hover.
void crossingsLine(AppState& state) {
    const Solution& solution = state.doc.solution();
    if (solution.routes.size() < 2) return;
    std::string line = "Crossings";
    bool alarm = false;
    const auto being_found = [](const RouteCrossings& c) { return c.found() && !c.complete(); };
    if (being_found(solution.turntable_crossings) || being_found(solution.reverse_crossings)) {
        if (state.doc.routesBehind() > 0) {
            ImGui::TextDisabled("Crossings: found again once every route is solved after the edit");
        } else {
            ImGui::TextDisabled("Crossings: still being found, %zu pairs of routes to go",
                                state.doc.crossingPairsPending());
        }
        return;
    }
    for (const CrossingVariant variant : {CrossingVariant::Turntable, CrossingVariant::Reverse}) {
        const RouteCrossings& c = solution.crossings(variant);
        if (!c.found()) {
            ImGui::TextDisabled("Crossings %s", c.not_found.c_str());
            return;
        }
        char text[160];
        std::snprintf(text, sizeof text, "%s %s: %zu, %d below %.0f\xc2\xb0", variant == CrossingVariant::Turntable ? "" : ";",
                      variant == CrossingVariant::Turntable ? "with turntable" : "reversing", c.crossings.size(),
                      c.flagged, c.min_angle_deg);
        line += text;
        if (!c.shared.empty()) line += ", " + std::to_string(c.shared.size()) + " shared stretch" + (c.shared.size() == 1 ? "" : "es");
        alarm = alarm || c.flagged > 0 || !c.shared.empty();
    }
    line += "  (hover for each)";
    if (alarm) {
        if (ImGui::SmallButton("Reduce crossings")) {
            reduceCrossings(state);
            return;
        }
        recordWidget(state.ui, "button.reduce_crossings");
        if (ImGui::IsItemHovered()) {
            ImGui::BeginTooltip();
            ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32.0f);
            ImGui::TextUnformatted("Change the layout (new waypoints, automatic reverse points pinned elsewhere) to "
                                   "remove crossings below the rule and shared stretches, or raise their angles, at "
                                   "the least added cost. Entries, exits, dumps, your waypoints and pinned reverse "
                                   "points stay. One undo step.");
            ImGui::PopTextWrapPos();
            ImGui::EndTooltip();
        }
        ImGui::SameLine();
        ImGui::TextColored(ImVec4(1.0f, 0.7f, 0.4f, 1.0f), "%s", line.c_str());
    } else {
        ImGui::TextDisabled("%s", line.c_str());
    }
    if (!ImGui::IsItemHovered()) return;
    ImGui::BeginTooltip();
    // A tooltip of a few screens at most: the CLI and the reports list them all.
    constexpr std::size_t kLinesShown = 40;
    for (const CrossingVariant variant : {CrossingVariant::Turntable, CrossingVariant::Reverse}) {
        const RouteCrossings& c = solution.crossings(variant);
        ImGui::TextDisabled("%s:", crossing_variant_words(variant));
        std::size_t shown = 0;
        for (const RouteCrossing& x : c.crossings) {
            if (shown++ == kLinesShown) break;
            ImGui::BulletText("%s", crossing_line(solution, variant, x).c_str());
        }
        for (const SharedStretch& s : c.shared) {
            if (shown++ >= kLinesShown) break;
            ImGui::BulletText("%s", shared_line(solution, variant, s).c_str());
        }
        const std::size_t all = c.crossings.size() + c.shared.size();
        if (all > kLinesShown)
            ImGui::TextDisabled("... and %zu more (File > Export lists them all)", all - kLinesShown);
    }
    ImGui::EndTooltip();
}

}  // namespace

// The widths below which the table's headers would be cut.
constexpr float kRouteColumnW = 150.0f;
constexpr float kFigureColumnW = 78.0f;

void drawResultsTable(AppState& state) {
    const Solution& solution = state.doc.solution();
    if (state.doc.routesPending() > 0) {
        // No figures until every route has them: a part of the routes would
        // give a part of the year's saving.
        ImGui::TextDisabled("Solving %zu routes: %zu solved so far; the figures follow when all are.",
                            state.doc.routesTotal(), state.doc.routesTotal() - state.doc.routesPending());
        return;
    }
    const std::vector<int> colour_of_route = routeColourIndices(state.ui.route_colours, solution);
    const bool numbers = routeNumbersShown(state.ui.show_route_numbers, colour_of_route);
    const AnnualSaving& annual = solution.annual;
    const char* currency = solution.currency.c_str();
    // A drag on a large site solves its routes over a few frames: until
    // then some show their figures from before it, and so does the total.
    const std::size_t behind = state.doc.routesBehind();
    if (behind > 0)
        ImGui::TextDisabled("Solving %zu routes again after the edit: until they are, their figures and the total's "
                            "share of them are from before it.",
                            behind);

    ImGui::Text("Annual saving with a turntable over %.0f trips:", annual.trips);
    char figures[160];
    std::snprintf(figures, sizeof figures, "%.1f h    %.0f L fuel    %.2f mm tyre    %.0f %s", annual.time_h,
                  annual.fuel_l, annual.tyre_mm, annual.cost, currency);
    sameLineOrWrap(ImGui::CalcTextSize(figures).x);
    if (behind > 0) {
        ImGui::TextDisabled("%s", figures);
    } else {
        ImGui::TextColored(ImVec4(0.55f, 0.9f, 0.65f, 1.0f), "%s", figures);
    }
    // What the figures cover: every route, or which are left out and why.
    const std::string coverage = annual_coverage(annual);
    if (annual.left_out.empty()) {
        const std::string text = "(" + coverage + ")";
        sameLineOrWrap(ImGui::CalcTextSize(text.c_str()).x);
        ImGui::TextDisabled("%s", text.c_str());
    } else {
        std::string names;
        for (const RouteResult& route : solution.routes) {
            if (route.error.empty()) continue;
            names += (names.empty() ? "" : ", ") + route.pair + " \xe2\x86\x92 " + route.dump;
        }
        ImGui::TextColored(ImVec4(1.0f, 0.7f, 0.4f, 1.0f), "%s; left out: %s", coverage.c_str(), names.c_str());
        if (ImGui::IsItemHovered()) {
            std::string reasons;
            for (const std::string& left : annual.left_out) reasons += (reasons.empty() ? "" : "\n") + left;
            ImGui::SetTooltip("%s", reasons.c_str());
        }
    }

    crossingsLine(state);

    const TurntableFit& fit = solution.turntable_fit;
    if (!fit.fits()) {
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f),
                           "The truck does not fit the turntable: its corners reach %.2f m from the centre, the disc's "
                           "radius is %.2f m",
                           fit.body_reach_m, fit.radius_m);
    }

    const bool clearance = solution.clearance_checked();
    const bool crossings = solution.routes.size() >= 2;
    const int columns = kCostSaving + 1 + (clearance ? 2 : 0) + (crossings ? 2 : 0);
    // Where the columns would squeeze their headers ("tur..."), they keep a
    // readable width and the table scrolls sideways instead.
    const float readable_w = kRouteColumnW + (columns - 1) * kFigureColumnW;
    const bool narrow = ImGui::GetContentRegionAvail().x < readable_w;
    const ImGuiTableFlags flags = ImGuiTableFlags_Sortable | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                  ImGuiTableFlags_BordersOuterH | ImGuiTableFlags_ScrollY |
                                  (narrow ? ImGuiTableFlags_ScrollX | ImGuiTableFlags_SizingFixedFit
                                          : ImGuiTableFlags_SizingStretchProp);
    const ImGuiTableColumnFlags sizing = narrow ? ImGuiTableColumnFlags_WidthFixed : 0;
    const auto weight = [&](float stretch) { return narrow ? kFigureColumnW : stretch; };
    if (!ImGui::BeginTable("results", columns, flags, ImGui::GetContentRegionAvail())) return;
    ImGui::TableSetupScrollFreeze(narrow ? 1 : 0, 2);
    // Weights given, not measured: a route's error message must not widen its column.
    ImGui::TableSetupColumn("Route", ImGuiTableColumnFlags_DefaultSort | sizing, narrow ? kRouteColumnW : 1.7f, kRoute);
    int id = kTimeTurntable;
    for (const char* name : {"turntable", "reversing", "saved", "turntable", "reversing", "saved", "saved"}) {
        ImGui::TableSetupColumn(name, sizing, weight(1.0f), id++);
    }
    ImGui::TableSetupColumn("saved ", sizing, weight(1.3f), kCostSaving);
    // A group row over the sortable header row names the quantity and unit.
    const std::string cost_group = std::string("Cost, ") + currency;
    std::vector<const char*> groups = {"", "Time (s)", "", "", "Fuel (L)", "", "", "Tyre (mm)", cost_group.c_str()};
    if (clearance) {
        ImGui::TableSetupColumn("turntable ", sizing, weight(1.0f), kClearanceTurntable);
        ImGui::TableSetupColumn("reversing ", sizing, weight(1.0f), kClearanceReverse);
        groups.insert(groups.end(), {"Clearance (m)", ""});
    }
    if (crossings) {
        ImGui::TableSetupColumn("turntable  ", sizing, weight(1.0f), kCrossingsTurntable);
        ImGui::TableSetupColumn("reversing  ", sizing, weight(1.0f), kCrossingsReverse);
        groups.insert(groups.end(), {"Crossings", ""});
    }
    ImGui::TableNextRow(ImGuiTableRowFlags_Headers);
    for (int column = 0; column < columns; ++column) {
        ImGui::TableSetColumnIndex(column);
        ImGui::TextDisabled("%s", groups[column]);
    }
    ImGui::TableHeadersRow();

    // Only the rows in view are drawn: a site of a thousand routes has a
    // thousand rows, every one a line high.
    const std::vector<int> order = sortedOrder(solution, ImGui::TableGetSortSpecs());
    ImGuiListClipper clipper;
    clipper.Begin(static_cast<int>(order.size()));
    while (clipper.Step())
    for (int row = clipper.DisplayStart; row < clipper.DisplayEnd; ++row) {
        const int r = order[static_cast<std::size_t>(row)];
        const RouteResult& route = solution.routes[r];
        const RouteKey key{route.pair, route.dump};
        const bool selected = state.ui.selected_route == key;
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::PushID(r);
        const ImVec2 swatch = ImGui::GetCursorScreenPos();
        const float h = ImGui::GetTextLineHeight();
        float swatch_w = 14.0f;
        if (numbers) {
            const float radius = routeNumberRadiusPx(r + 1);
            swatch_w = std::max(swatch_w, 2.0f * radius);
            drawRouteNumber(ImGui::GetWindowDrawList(), ImVec2(swatch.x + 0.5f * swatch_w, swatch.y + 0.5f * h),
                            colours::route(colour_of_route[r]), r + 1);
        } else {
            ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(swatch.x, swatch.y + 3),
                                                      ImVec2(swatch.x + swatch_w, swatch.y + h - 3),
                                                      colours::route(colour_of_route[r]), 2.0f);
        }
        ImGui::SetCursorScreenPos(ImVec2(swatch.x + swatch_w + 6.0f, swatch.y));
        const std::string label = route.pair + "  \xe2\x86\x92  " + route.dump;
        if (ImGui::Selectable(label.c_str(), selected, ImGuiSelectableFlags_SpanAllColumns)) {
            state.ui.selected_route = key;
        }
        if (!route.error.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", route.error.c_str());
        ImGui::PopID();
        if (!route.error.empty() && route.turntable.error.empty() && route.reverse.error.empty()) {
            // The message takes the place of the figures, across their columns.
            ImGui::TableNextColumn();
            const ImVec2 at = ImGui::GetCursorScreenPos();
            const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
            ImGui::PushClipRect(at, ImVec2(right, at.y + h), false);
            const std::string text = "error: " + route.error;
            ImGui::GetWindowDrawList()->AddText(at, ImGui::GetColorU32(ImVec4(1.0f, 0.45f, 0.4f, 1.0f)), text.c_str());
            ImGui::PopClipRect();
            ImGui::Dummy(ImVec2(0.0f, h));
            continue;
        }
        // A variant with no figures says so in its cells (why, on hover); the
        // route then has no saving.
        const bool has_saving = route.error.empty();
        const auto variant_cell = [](const VariantResult& v, const char* format, double value) {
            ImGui::TableNextColumn();
            if (v.solved()) {
                ImGui::Text(format, value);
                return;
            }
            ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s",
                               v.planning.status == PlanStatus::NoPath ? "no path" : "none");
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", v.error.c_str());
        };
        const auto saving_cell = [&](double value, const char* format) {
            ImGui::TableNextColumn();
            if (has_saving) {
                savingText(value, format);
            } else {
                ImGui::TextDisabled("-");
                if (ImGui::IsItemHovered()) ImGui::SetTooltip("no saving: %s", route.error.c_str());
            }
        };
        variant_cell(route.turntable, "%.1f", route.turntable.time_s);
        variant_cell(route.reverse, "%.1f", route.reverse.time_s);
        saving_cell(route.saving.time_s, "%.1f");
        variant_cell(route.turntable, "%.2f", route.turntable.fuel_l);
        variant_cell(route.reverse, "%.2f", route.reverse.fuel_l);
        saving_cell(route.saving.fuel_l, "%.2f");
        saving_cell(route.saving.tyre_mm, "%.6f");
        saving_cell(route.saving.cost, "%.2f");
        if (clearance) {
            ImGui::TableNextColumn();
            if (route.turntable.solved()) clearanceCell(route.turntable.clearance);
            ImGui::TableNextColumn();
            if (route.reverse.solved()) clearanceCell(route.reverse.clearance);
        }
        if (crossings) {
            ImGui::TableNextColumn();
            if (route.turntable.solved()) crossingsCell(solution, CrossingVariant::Turntable, r);
            ImGui::TableNextColumn();
            if (route.reverse.solved()) crossingsCell(solution, CrossingVariant::Reverse, r);
        }
    }
    ImGui::EndTable();
}

}  // namespace haulpath::ui
