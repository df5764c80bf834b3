#include "haulpath/report.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

namespace haulpath {
namespace {

// ---------------------------------------------------------------- numbers

// A solver bug could leave a NaN; std::to_chars may spell it "-nan", one
// spelling reads better.
std::string non_finite_text(double value) {
    if (std::isnan(value)) return "nan";
    return value > 0.0 ? "inf" : "-inf";
}

// Room for any double in fixed notation: up to 309 integer digits for the
// largest, ~330 characters for the smallest subnormal, plus sign and point.
constexpr std::size_t kFixedChars = 400;

// Fixed-point text with `decimals` digits. std::to_chars ignores the locale, so
// a host program that sets a decimal-comma locale cannot change the report.
// A value that rounds to zero prints unsigned ("0.0", never "-0.0").
std::string fixed(double value, int decimals) {
    if (!std::isfinite(value)) return non_finite_text(value);
    std::array<char, kFixedChars> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                      std::chars_format::fixed, decimals);
    std::string text(buffer.data(), result.ptr);
    if (text[0] == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
    return text;
}

// Shortest fixed-point text that reads back as the same double: CSV feeds
// further calculation, so it keeps every digit that matters and no more, and
// never uses an exponent (0.0001, not 1e-04) so it stays readable in a sheet.
std::string shortest(double value) {
    if (!std::isfinite(value)) return non_finite_text(value);
    if (value == 0.0) value = 0.0;  // drops the sign of -0.0
    std::array<char, kFixedChars> buffer{};
    const auto result =
        std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, std::chars_format::fixed);
    return std::string(buffer.data(), result.ptr);
}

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

const char* gear_name(Gear gear) { return gear == Gear::Forward ? "forward" : "reverse"; }

std::string route_label(const RouteResult& route) { return route.pair + " -> " + route.dump; }

// "cost AUD" in the table, "cost_AUD" in the CSV header; just "cost" without a currency.
std::string cost_label(const std::string& currency, char separator) {
    return currency.empty() ? "cost" : "cost" + std::string(1, separator) + currency;
}

// ---------------------------------------------------------------- table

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

// ---------------------------------------------------------------- JSON

// Ordered, so keys come out in the documented reading order.
using Json = nlohmann::ordered_json;

Json pose_json(const Pose& pose) {
    return {{"x_m", pose.x_m}, {"y_m", pose.y_m}, {"bearing_deg", bearing_deg_from_heading(pose.heading_rad)}};
}

Json section_json(const Section& section) {
    return {{"name", section.name},
            {"form", section.form},
            {"length_m", section.path.length_m()},
            {"direction", gear_name(section.gear)},
            {"start", pose_json(section.path.start)},
            {"end", pose_json(section.path.end_pose())}};
}

Json phase_json(const Phase& phase) {
    return {{"kind", phase_name(phase.kind)},
            {"gear", gear_name(phase.gear)},
            {"loaded", phase.loaded},
            {"duration_s", phase.duration_s},
            {"distance_m", phase.distance_m},
            {"start_speed_mps", phase.start_speed_mps},
            {"end_speed_mps", phase.end_speed_mps},
            {"fuel_l", phase.fuel_l},
            {"tyre_mm", phase.tyre_mm}};
}

// The fields both variants share; each caller adds its own before the lists.
Json variant_summary_json(const VariantResult& variant) {
    return {{"time_s", variant.time_s},
            {"fuel_l", variant.fuel_l},
            {"tyre_mm", variant.tyre_mm},
            {"cost", variant.cost},
            {"length_m", variant.length_m},
            {"form", variant.form},
            {"rule", variant.rule}};
}

void add_lists(Json& out, const VariantResult& variant) {
    out["sections"] = Json::array();
    for (const Section& section : variant.sections) out["sections"].push_back(section_json(section));
    out["phases"] = Json::array();
    for (const Phase& phase : variant.phases) out["phases"].push_back(phase_json(phase));
}

Json turntable_json(const VariantResult& variant) {
    Json out = variant_summary_json(variant);
    out["rotation_s"] = variant.rotation_s;
    out["rotation_deg"] = deg_from_rad(variant.rotation_rad);
    add_lists(out, variant);
    return out;
}

Json reverse_json(const VariantResult& variant) {
    Json out = variant_summary_json(variant);
    out["reverse_point"] = pose_json(variant.reverse_point);
    out["reverse_point_pinned"] = variant.reverse_point_pinned;
    add_lists(out, variant);
    return out;
}

Json saving_json(const Saving& saving) {
    return {{"time_s", saving.time_s},
            {"fuel_l", saving.fuel_l},
            {"tyre_mm", saving.tyre_mm},
            {"cost", saving.cost}};
}

// A route that failed carries only its error: its variants are empty, and zeros
// would read as real results.
Json route_json(const RouteResult& route) {
    Json out = {{"pair", route.pair}, {"dump", route.dump}, {"trip_share", route.trip_share}};
    if (!route.error.empty()) {
        out["error"] = route.error;
        return out;
    }
    out["turntable"] = turntable_json(route.turntable);
    out["reverse"] = reverse_json(route.reverse);
    out["saving"] = saving_json(route.saving);
    return out;
}

Json annual_json(const AnnualSaving& annual) {
    return {{"trips", annual.trips},
            {"time_h", annual.time_h},
            {"fuel_l", annual.fuel_l},
            {"tyre_mm", annual.tyre_mm},
            {"cost", annual.cost}};
}

// ---------------------------------------------------------------- CSV

// RFC 4180: a field with a comma, quote or line break is quoted, quotes doubled.
std::string csv_field(const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) {
        if (c == '"') quoted += '"';
        quoted += c;
    }
    return quoted + '"';
}

std::string csv_line(const std::vector<std::string>& fields) {
    std::string line;
    for (std::size_t i = 0; i < fields.size(); ++i) {
        if (i > 0) line += ',';
        line += csv_field(fields[i]);
    }
    return line + '\n';
}

std::string csv_variant(const RouteResult& route, const char* name, const VariantResult& variant) {
    return csv_line({route.pair, route.dump, name, variant.form, variant.rule, shortest(variant.length_m),
                     shortest(variant.time_s), shortest(variant.fuel_l), shortest(variant.tyre_mm),
                     shortest(variant.cost)});
}

std::string csv_route(const RouteResult& route) {
    if (!route.error.empty()) {
        return csv_line({route.pair, route.dump, "error", route.error, "", "", "", "", "", ""});
    }
    const Saving& saving = route.saving;
    return csv_variant(route, "turntable", route.turntable) + csv_variant(route, "reverse", route.reverse) +
           csv_line({route.pair, route.dump, "saving", "", "", "", shortest(saving.time_s), shortest(saving.fuel_l),
                     shortest(saving.tyre_mm), shortest(saving.cost)});
}

// One more row in the same columns keeps the file a single rectangular table,
// so the annual time is given in seconds like every other row.
std::string csv_annual(const AnnualSaving& annual) {
    constexpr double kSecondsPerHour = 3600.0;
    return csv_line({"", "", "annual", "", "", "", shortest(annual.time_h * kSecondsPerHour),
                     shortest(annual.fuel_l), shortest(annual.tyre_mm), shortest(annual.cost)});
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

std::string report_json(const Solution& solution) {
    Json out = {{"currency", solution.currency}, {"routes", Json::array()}};
    for (const RouteResult& route : solution.routes) out["routes"].push_back(route_json(route));
    out["annual"] = annual_json(solution.annual);
    // Replace, not throw, on a stray invalid UTF-8 byte: a report must not fail
    // over a name.
    return out.dump(2, ' ', false, Json::error_handler_t::replace) + '\n';
}

std::string report_csv(const Solution& solution) {
    std::string out = csv_line({"pair", "dump", "variant", "form", "rule", "length_m", "time_s", "fuel_l", "tyre_mm",
                                cost_label(solution.currency, '_')});
    for (const RouteResult& route : solution.routes) out += csv_route(route);
    return out + csv_annual(solution.annual);
}

}  // namespace haulpath
