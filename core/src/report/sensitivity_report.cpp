#include "haulpath/report/sensitivity_report.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "report_text.h"

namespace haulpath {

namespace {

using namespace report_text;

std::string padded(const std::string& text, std::size_t width, bool right) {
    if (text.size() >= width) return text;
    const std::string pad(width - text.size(), ' ');
    return right ? pad + text : text + pad;
}

std::string range_text(const SensitivityCase& c) {
    if (c.routes == 0) return "-";
    return fixed(c.min_time_s, 1) + " to " + fixed(c.max_time_s, 1);
}

}  // namespace

std::string optional_years(const std::optional<double>& years) { return years ? fixed(*years, 1) : "never"; }

std::string sensitivity_table(const std::vector<SensitivityGroup>& groups, const std::string& currency,
                              const CapitalGroups* capital) {
    // Per trip: the trip-weighted mean over the routes and the range; per year:
    // hours and money. '*' marks the case that is the project as it stands.
    const std::size_t label_w = 30;
    std::string out = "Saving with a turntable as one assumption at a time changes (* the project)\n\n";
    out += padded("case", label_w, false) + padded("s/trip", 9, true) + padded("range s", 18, true) +
           padded("L/trip", 9, true) + padded("h/year", 10, true) + padded(currency + "/year", 14, true) + "\n";
    for (const SensitivityGroup& group : groups) {
        out += "\n" + group.assumption + " (" + group.note + ")\n";
        for (const SensitivityCase& c : group.cases) {
            std::string label = std::string(c.project ? "* " : "  ") + c.label;
            if (c.failed > 0) label += " (" + std::to_string(c.failed) + " unsolved)";
            out += padded(label, label_w, false) + padded(fixed(c.per_trip.time_s, 1), 9, true) +
                   padded(range_text(c), 18, true) + padded(fixed(c.per_trip.fuel_l, 2), 9, true) +
                   padded(fixed(c.annual.time_h, 1), 10, true) + padded(fixed(c.annual.cost, 0), 14, true) + "\n";
        }
    }
    if (!capital) return out;
    // The site's decision: payback undiscounted and discounted ("never"
    // within the life), and its NPV.
    out += "\nThe decision as one capital assumption at a time changes (* the project)\n\n";
    out += padded("case", label_w, false) + padded("net/year", 14, true) + padded("payback y", 11, true) +
           padded("disc. y", 9, true) + padded("NPV " + currency, 16, true) + "\n";
    for (const CapitalSensitivityGroup& group : *capital) {
        out += "\n" + group.assumption + " (" + group.note + ")\n";
        for (const CapitalSensitivityCase& c : group.cases) {
            out += padded(std::string(c.project ? "* " : "  ") + c.label, label_w, false) +
                   padded(fixed(c.net_saving_per_year, 0), 14, true) + padded(optional_years(c.payback_years), 11, true) +
                   padded(optional_years(c.discounted_payback_years), 9, true) + padded(fixed(c.npv, 0), 16, true) + "\n";
        }
    }
    return out;
}

std::string sensitivity_json(const std::vector<SensitivityGroup>& groups, const std::string& currency,
                             const CapitalGroups* capital) {
    using Json = nlohmann::ordered_json;
    Json list = Json::array();
    for (const SensitivityGroup& group : groups) {
        Json cases = Json::array();
        for (const SensitivityCase& c : group.cases) {
            cases.push_back({{"label", c.label},
                             {"project", c.project},
                             {"routes", c.routes},
                             {"failed", c.failed},
                             {"per_trip",
                              {{"time_s", c.per_trip.time_s},
                               {"fuel_l", c.per_trip.fuel_l},
                               {"tyre_mm", c.per_trip.tyre_mm},
                               {"cost", c.per_trip.cost}}},
                             {"min_time_s", c.min_time_s},
                             {"max_time_s", c.max_time_s},
                             {"annual",
                              {{"trips", c.annual.trips},
                               {"time_h", c.annual.time_h},
                               {"fuel_l", c.annual.fuel_l},
                               {"tyre_mm", c.annual.tyre_mm},
                               {"cost", c.annual.cost}}}});
        }
        list.push_back({{"assumption", group.assumption}, {"note", group.note}, {"cases", std::move(cases)}});
    }
    Json root = {{"currency", currency}, {"sensitivity", std::move(list)}};
    if (capital) {
        const auto years = [](const std::optional<double>& y) { return y ? Json(*y) : Json(nullptr); };
        Json capital_list = Json::array();
        for (const CapitalSensitivityGroup& group : *capital) {
            Json cases = Json::array();
            for (const CapitalSensitivityCase& c : group.cases)
                cases.push_back({{"label", c.label},
                                 {"project", c.project},
                                 {"net_saving_per_year", c.net_saving_per_year},
                                 {"npv", c.npv},
                                 {"payback_years", years(c.payback_years)},
                                 {"discounted_payback_years", years(c.discounted_payback_years)}});
            capital_list.push_back({{"assumption", group.assumption}, {"note", group.note}, {"cases", std::move(cases)}});
        }
        root["capital"] = std::move(capital_list);
    }
    return root.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

std::string sensitivity_csv(const std::vector<SensitivityGroup>& groups, const std::string& currency,
                            const CapitalGroups* capital) {
    // The capital's cases, when given, are rows of their own with four
    // columns of their own after the saving's.
    const std::string decision_columns = capital ? ",net_saving_per_year,npv,payback_years,discounted_payback_years" : "";
    const std::string decision_empty = capital ? ",,,," : "";
    std::string out = "assumption,case,project,routes,failed,time_s,fuel_l,tyre_mm," + cost_label(currency, '_') +
                      ",min_time_s,max_time_s,annual_time_h,annual_fuel_l,annual_tyre_mm,annual_" +
                      cost_label(currency, '_') + decision_columns + "\n";
    for (const SensitivityGroup& group : groups) {
        for (const SensitivityCase& c : group.cases) {
            const std::vector<std::string> fields = {
                group.assumption, c.label, c.project ? "yes" : "no", std::to_string(c.routes), std::to_string(c.failed),
                shortest(c.per_trip.time_s), shortest(c.per_trip.fuel_l), shortest(c.per_trip.tyre_mm),
                shortest(c.per_trip.cost), shortest(c.min_time_s), shortest(c.max_time_s), shortest(c.annual.time_h),
                shortest(c.annual.fuel_l), shortest(c.annual.tyre_mm), shortest(c.annual.cost)};
            for (std::size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + csv_field(fields[i]);
            out += decision_empty + "\n";
        }
    }
    if (!capital) return out;
    const auto years = [](const std::optional<double>& y) { return y ? shortest(*y) : std::string(); };
    for (const CapitalSensitivityGroup& group : *capital) {
        for (const CapitalSensitivityCase& c : group.cases) {
            out += csv_field(group.assumption) + "," + csv_field(c.label) + "," + (c.project ? "yes" : "no") +
                   ",,,,,,,,,,,,," + shortest(c.net_saving_per_year) + "," + shortest(c.npv) + "," +
                   years(c.payback_years) + "," + years(c.discounted_payback_years) + "\n";
        }
    }
    return out;
}

}  // namespace haulpath
