#include "haulpath/report/results_table.h"

#include <algorithm>
#include <string>
#include <variant>
#include <vector>

#include "report_text.h"

namespace haulpath {
namespace {

using namespace report_text;

// Table precision: per trip, then per year (see the README's "Command line").
constexpr int kLengthDecimals = 1;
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

// The first cell is indented under the route's name line.
std::vector<std::string> variant_row(const char* name, const VariantResult& variant) {
    return {std::string("  ") + name,
            variant.form,
            fixed(variant.length_m, kLengthDecimals),
            fixed(variant.time_s, kTimeDecimals),
            fixed(variant.fuel_l, kFuelDecimals),
            fixed(variant.tyre_mm, kTyreDecimals),
            fixed(variant.cost, kMoneyDecimals)};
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

std::string routes_table(const Solution& solution) {
    TextTable table({{"route", Align::Left},
                     {"form", Align::Left},
                     {"length m", Align::Right},
                     {"time s", Align::Right},
                     {"fuel L", Align::Right},
                     {"tyre mm", Align::Right},
                     {cost_label(solution.currency, ' '), Align::Right}});
    for (std::size_t i = 0; i < solution.routes.size(); ++i) {
        const RouteResult& route = solution.routes[i];
        if (i > 0) table.add_line("");
        table.add_line(route_label(route));
        if (!route.error.empty()) {
            table.add_line("  error: " + route.error);
            continue;
        }
        table.add_row(variant_row("turntable", route.turntable));
        table.add_row(variant_row("reverse", route.reverse));
        table.add_row(saving_row(route.saving));
        if (const std::string rules = rules_line(route); !rules.empty()) table.add_line(rules);
    }
    return table.render();
}

std::string annual_table(const Solution& solution) {
    const AnnualSaving& annual = solution.annual;
    TextTable table({{"", Align::Left}, {"", Align::Right}, {"", Align::Left}});
    table.add_line("Annual saving over " + fixed(annual.trips, kAnnualTripsDecimals) + " trips a year");
    table.add_row({"  time", fixed(annual.time_h, kAnnualHoursDecimals), "h"});
    table.add_row({"  fuel", fixed(annual.fuel_l, kAnnualLitresDecimals), "L"});
    table.add_row({"  tyre", fixed(annual.tyre_mm, kAnnualTyreDecimals), "mm"});
    table.add_row({"  cost", fixed(annual.cost, kAnnualMoneyDecimals), solution.currency});
    return table.render();
}

}  // namespace

std::string report_table(const Solution& solution) {
    std::string out = "Per trip; saving = reverse - turntable\n\n";
    if (solution.routes.empty()) {
        out += "No routes: the project needs at least one entry/exit pair and one dump point.\n";
    } else {
        out += routes_table(solution);
    }
    return out + '\n' + annual_table(solution);
}

}  // namespace haulpath
