#include "haulpath/report/results_table.h"

#include <algorithm>
#include <string>
#include <cmath>
#include <utility>
#include <variant>
#include <vector>

#include "haulpath/report/crossing_text.h"
#include "haulpath/report/decision_report.h"
#include "report_text.h"

namespace haulpath {
namespace {

using namespace report_text;

// Table precision: per trip, then per year (see docs/command-line.md).
constexpr int kTimeDecimals = 1;
constexpr int kFuelDecimals = 2;
constexpr int kTyreDecimals = 6;  // a trip wears ~1e-4 mm
constexpr int kMoneyDecimals = 2;
constexpr int kAnnualTripsDecimals = 0;
constexpr int kAnnualHoursDecimals = 1;
constexpr int kAnnualLitresDecimals = 0;
constexpr int kAnnualTyreDecimals = 1;
constexpr int kAnnualMoneyDecimals = 0;


enum class Align { Left, Right };

struct Column {
    std::string title;
    Align align = Align::Left;
};

// Rows padded to common column widths, with free text lines (route names,
// errors) between them that take no part in the widths.
class TextTable {
public:
    explicit TextTable(std::vector<Column> columns) : columns_(std::move(columns)) {}

    void add_row(std::vector<std::string> cells) {
        cells.resize(columns_.size());
        entries_.emplace_back(std::move(cells));
    }
    void add_line(std::string text) { entries_.emplace_back(std::move(text)); }

    std::string render() const {
        const std::vector<std::size_t> widths = column_widths();
        std::string out;
        if (has_header()) out += render_row(titles(), widths);
        for (const Entry& entry : entries_) {
            if (const auto* text = std::get_if<std::string>(&entry)) {
                out += *text + '\n';
            } else {
                out += render_row(std::get<Cells>(entry), widths);
            }
        }
        return out;
    }

private:
    using Cells = std::vector<std::string>;
    using Entry = std::variant<std::string, Cells>;
    static constexpr const char* kGap = "  ";

    bool has_header() const {
        return std::any_of(columns_.begin(), columns_.end(),
                           [](const Column& column) { return !column.title.empty(); });
    }

    Cells titles() const {
        Cells cells;
        for (const Column& column : columns_) cells.push_back(column.title);
        return cells;
    }

    std::vector<std::size_t> column_widths() const {
        std::vector<std::size_t> widths(columns_.size(), 0);
        auto widen = [&widths](const Cells& cells) {
            for (std::size_t i = 0; i < cells.size(); ++i) widths[i] = std::max(widths[i], cells[i].size());
        };
        if (has_header()) widen(titles());
        for (const Entry& entry : entries_)
            if (const auto* cells = std::get_if<Cells>(&entry)) widen(*cells);
        return widths;
    }

    std::string render_row(const Cells& cells, const std::vector<std::size_t>& widths) const {
        std::string line;
        for (std::size_t i = 0; i < cells.size(); ++i) {
            if (i > 0) line += kGap;
            const std::string padding(widths[i] - cells[i].size(), ' ');
            line += columns_[i].align == Align::Left ? cells[i] + padding : padding + cells[i];
        }
        // Left-aligned or empty cells at the end would leave trailing blanks.
        line.erase(line.find_last_not_of(' ') + 1);
        return line + '\n';
    }

    std::vector<Column> columns_;
    std::vector<Entry> entries_;
};

constexpr int kClearanceDecimals = 2;
// Conflicts listed under a route, per variant; the rest are counted.
constexpr std::size_t kConflictsShown = 3;

// The least clearance, marked "!" when the body comes nearer than the margin.
std::string clearance_cell(const VariantClearance& c) {
    if (!c.checked) return "";
    if (c.min_m == INFINITY) return "-";
    return fixed(c.min_m, kClearanceDecimals) + (c.ok() ? "" : " !");
}

// Crossings a route takes part in, "2 !" when any is below the rule; shown
// when the solution has routes to cross.
bool crossings_shown(const Solution& solution) { return solution.shows_crossings(); }

std::string crossings_cell(const RouteCrossings& c, std::size_t route) {
    if (route >= c.per_route.size()) return "";
    return std::to_string(c.per_route[route]) + (c.per_route_flagged[route] > 0 ? " !" : "");
}

// The first cell is indented under the route's name line.
std::vector<std::string> variant_row(const char* name, const VariantResult& variant, bool with_clearance) {
    std::vector<std::string> row = {std::string("  ") + name,
                                    variant.form,
                                    fixed(variant.length_m, kLengthDecimals),
                                    fixed(variant.time_s, kTimeDecimals),
                                    fixed(variant.fuel_l, kFuelDecimals),
                                    fixed(variant.tyre_mm, kTyreDecimals),
                                    fixed(variant.cost, kMoneyDecimals)};
    if (with_clearance) row.push_back(clearance_cell(variant.clearance));
    return row;
}

// "  conflicts, reversing: 0.40 m from Crusher at 212.3 m; ..." for each variant that has any.
std::vector<std::string> conflict_lines(const RouteResult& route) {
    std::vector<std::string> lines;
    for (const auto& [label, variant] : {std::pair{"with turntable", &route.turntable}, std::pair{"reversing", &route.reverse}}) {
        const std::vector<Conflict>& conflicts = variant->clearance.conflicts;
        if (conflicts.empty()) continue;
        std::string line = std::string("  conflicts, ") + label + ":";
        for (std::size_t i = 0; i < conflicts.size() && i < kConflictsShown; ++i) {
            const Conflict& c = conflicts[i];
            line += std::string(i ? ";" : "") + " " +
                    (c.overlapping ? (c.obstacle == kBoundary ? "outside the boundary" : "into " + c.obstacle_name)
                                   : fixed(c.clearance_m, kClearanceDecimals) + " m from " + c.obstacle_name) +
                    " at " + fixed(c.along_m, kLengthDecimals) + " m";
        }
        if (conflicts.size() > kConflictsShown) line += "; and " + std::to_string(conflicts.size() - kConflictsShown) + " more";
        lines.push_back(line);
    }
    return lines;
}

std::vector<std::string> saving_row(const Saving& saving) {
    return {"  saving",
            "",
            "",
            fixed(saving.time_s, kTimeDecimals),
            fixed(saving.fuel_l, kFuelDecimals),
            fixed(saving.tyre_mm, kTyreDecimals),
            fixed(saving.cost, kMoneyDecimals)};
}

// Which rules produced the two paths, under the rows they explain; free text,
// so a long rule does not widen the columns.
std::string rules_line(const RouteResult& route) {
    if (route.turntable.rule.empty() && route.reverse.rule.empty()) return "";
    const auto shown = [](const std::string& rule) { return rule.empty() ? std::string("-") : rule; };
    return "  rules: turntable " + shown(route.turntable.rule) + "; reverse " + shown(route.reverse.rule);
}

// How the paths were found round the barriers, when the solver planned them.
std::string planning_line(const RouteResult& route) {
    if (!route.turntable.planning.active) return "";
    std::string line = "  paths: turntable " + planning_text(route.turntable.planning) + "; reverse " +
                       planning_text(route.reverse.planning);
    // Each end placed where the body is not clear, once for both variants.
    std::vector<std::string> placed;
    for (const VariantResult* v : {&route.turntable, &route.reverse})
        for (const std::string& words : v->planning.placed_not_clear)
            if (std::find(placed.begin(), placed.end(), words) == placed.end()) placed.push_back(words);
    for (const std::string& words : placed) line += "\n  placed where not clear: " + words;
    return line;
}

std::string routes_table(const Solution& solution) {
    std::vector<Column> columns = {{"route", Align::Left},
                                   {"form", Align::Left},
                                   {"length m", Align::Right},
                                   {"time s", Align::Right},
                                   {"fuel L", Align::Right},
                                   {"tyre mm", Align::Right},
                                   {cost_label(solution.currency, ' '), Align::Right}};
    // Only a site with barriers or a boundary has clearances to show.
    const bool with_clearance = solution.clearance_checked();
    if (with_clearance) columns.push_back({"clearance m", Align::Right});
    const bool with_crossings = crossings_shown(solution);
    if (with_crossings) columns.push_back({"crossings", Align::Right});
    TextTable table(std::move(columns));
    // The row of a variant, with its crossings when shown.
    const auto row_of = [&](const char* name, const VariantResult& variant, std::size_t i) {
        std::vector<std::string> row = variant_row(name, variant, with_clearance);
        if (with_crossings) {
            row.resize(with_clearance ? 8 : 7);
            row.push_back(crossings_cell(&variant == &solution.routes[i].turntable ? solution.turntable_crossings
                                                                                    : solution.reverse_crossings,
                                         i));
        }
        return row;
    };
    for (std::size_t i = 0; i < solution.routes.size(); ++i) {
        const RouteResult& route = solution.routes[i];
        if (i > 0) table.add_line("");
        table.add_line(route_label(route));
        if (!route.error.empty()) {
            // Each variant with its figures or why it has none; no saving.
            if (route.turntable.error.empty() && route.reverse.error.empty()) {
                table.add_line("  error: " + route.error);
                continue;
            }
            for (const auto& [name, variant] : {std::pair{"turntable", &route.turntable}, std::pair{"reverse", &route.reverse}}) {
                if (variant->solved()) {
                    table.add_row(row_of(name, *variant, i));
                } else {
                    table.add_line(std::string("  ") + name + ": " + variant->error);
                }
            }
            table.add_line("  saving: none, as one variant has no figures");
            for (const std::string& line : conflict_lines(route)) table.add_line(line);
            continue;
        }
        table.add_row(row_of("turntable", route.turntable, i));
        table.add_row(row_of("reverse", route.reverse, i));
        table.add_row(saving_row(route.saving));
        if (const std::string rules = rules_line(route); !rules.empty()) table.add_line(rules);
        if (const std::string planning = planning_line(route); !planning.empty()) table.add_line(planning);
        for (const std::string& line : conflict_lines(route)) table.add_line(line);
    }
    return table.render();
}

// Crossings listed per variant in the table; the JSON lists more (crossing_text.h).
constexpr std::size_t kCrossingsShown = 12;

// Where the routes cross, each variant: a summary line, then each crossing
// and shared stretch.
std::string crossings_block(const Solution& solution) {
    std::string out = "Crossings between routes (flagged below " +
                      shortest(solution.turntable_crossings.min_angle_deg) + " degrees)\n";
    for (const CrossingVariant variant : {CrossingVariant::Turntable, CrossingVariant::Reverse}) {
        const RouteCrossings& c = solution.crossings(variant);
        out += std::string("  ") + crossing_variant_words(variant) + ": " + crossings_summary(c) + '\n';
        std::size_t shown = 0;
        for (const RouteCrossing& crossing : c.crossings)
            if (shown++ < kCrossingsShown) out += "    " + crossing_line(solution, variant, crossing) + '\n';
        for (const SharedStretch& stretch : c.shared)
            if (shown++ < kCrossingsShown) out += "    " + shared_line(solution, variant, stretch) + '\n';
        const bool json_lists_all = c.crossings.size() <= kCrossingsListedInJson && c.shared.size() <= kCrossingsListedInJson;
        if (shown > kCrossingsShown)
            out += "    and " + std::to_string(shown - kCrossingsShown) + " more (" +
                   (json_lists_all ? std::string("all")
                                   : "the first " + std::to_string(kCrossingsListedInJson) + " of each kind") +
                   " in --format json)\n";
    }
    return out;
}

std::string annual_table(const Solution& solution) {
    const AnnualSaving& annual = solution.annual;
    TextTable table({{"", Align::Left}, {"", Align::Right}, {"", Align::Left}});
    table.add_line("Annual saving over " + fixed(annual.trips, kAnnualTripsDecimals) + " trips a year");
    table.add_row({"  time", fixed(annual.time_h, kAnnualHoursDecimals), "h"});
    table.add_row({"  fuel", fixed(annual.fuel_l, kAnnualLitresDecimals), "L"});
    table.add_row({"  tyre", fixed(annual.tyre_mm, kAnnualTyreDecimals), "mm"});
    table.add_row({"  cost", fixed(annual.cost, kAnnualMoneyDecimals), solution.currency});
    table.add_line("  " + annual_coverage(annual));
    for (const std::string& left : annual.left_out) table.add_line("    left out: " + left);
    return table.render();
}

}  // namespace

std::string report_table(const Solution& solution, const Decision* decision) {
    std::string out = "Per trip; saving = reverse - turntable\n\n";
    if (solution.routes.empty()) {
        out += "No routes: the project needs at least one entry/exit pair and one dump point.\n";
    } else {
        out += routes_table(solution);
        if (crossings_shown(solution)) out += '\n' + crossings_block(solution);
    }
    const TurntableFit& fit = solution.turntable_fit;
    if (!fit.fits()) {
        out += "\nnote: the truck does not fit the turntable: centred on it, its corners reach " +
               fixed(fit.body_reach_m, 2) + " m from the centre, beyond the disc's " + fixed(fit.radius_m, 2) +
               " m radius\n";
    }
    out += '\n' + annual_table(solution);
    if (decision && !decision->dumps.empty()) out += '\n' + decision_table(*decision);
    return out;
}

}  // namespace haulpath
