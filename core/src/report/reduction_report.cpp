#include "haulpath/report/reduction_report.h"

#include <nlohmann/json.hpp>

#include "haulpath/report/crossing_text.h"
#include "haulpath/report/results_json.h"
#include "report_text.h"

namespace haulpath {
namespace {

using namespace report_text;
using Json = nlohmann::ordered_json;

// "+3.2 s, +0.52 AUD a trip; +105.6 h, +17100 AUD a year".
std::string signed_fixed(double v, int decimals) { return (v > 0.0 ? "+" : "") + fixed(v, decimals); }

std::string cost_words(const ReductionCost& c, const std::string& currency) {
    return signed_fixed(c.time_s_per_trip, 1) + " s, " + signed_fixed(c.cost_per_trip, 2) + " " + currency +
           " a trip; " + signed_fixed(c.time_h_per_year, 1) + " h, " + signed_fixed(c.cost_per_year, 0) + " " +
           currency + " a year";
}

Json cost_json(const ReductionCost& c) {
    return {{"time_s_per_trip", c.time_s_per_trip},
            {"cost_per_trip", c.cost_per_trip},
            {"time_h_per_year", c.time_h_per_year},
            {"cost_per_year", c.cost_per_year}};
}

Json reduction_object(const CrossingReduction& r) {
    Json changes = Json::array();
    for (const CrossingChange& c : r.changes)
        changes.push_back({{"route", c.route},
                           {"change", c.description},
                           {"problems_before", c.problems_before},
                           {"problems_after", c.problems_after}});
    Json left = Json::array();
    for (const CrossingLeft& l : r.left)
        left.push_back({{"variant", l.variant == CrossingVariant::Turntable ? "turntable" : "reverse"},
                        {"what", l.what},
                        {"reason", l.reason}});
    Json out = {{"problems_before", crossing_problems(r.before)},
                {"problems_after", crossing_problems(r.after)},
                {"changes", std::move(changes)},
                {"cost", {{"turntable", cost_json(r.turntable)}, {"reverse", cost_json(r.reverse)}}},
                {"annual_saving_before", {{"time_h", r.before.annual.time_h}, {"cost", r.before.annual.cost}}},
                {"annual_saving_after", {{"time_h", r.after.annual.time_h}, {"cost", r.after.annual.cost}}},
                {"left", std::move(left)},
                {"choices_tried", r.candidates_tried}};
    return out;
}

}  // namespace

std::string reduction_text(const CrossingReduction& r) {
    const std::string& currency = r.after.currency;
    std::string out = "Reducing crossings: flagged below " + shortest(r.before.turntable_crossings.min_angle_deg) +
                      " degrees, and shared stretches, in both variants\n";
    for (const auto& [label, s] : {std::pair{"  before: ", &r.before}, std::pair{"  after:  ", &r.after}}) {
        out += std::string(label) + "with a turntable " + crossings_summary(s->turntable_crossings) + "; reversing " +
               crossings_summary(s->reverse_crossings) + '\n';
    }
    if (r.changes.empty()) {
        out += "No change: nothing the model leaves open lowers them.\n";
    } else {
        out += "Changes, in the order made (" + std::to_string(r.changes.size()) + "):\n";
        for (std::size_t i = 0; i < r.changes.size(); ++i) {
            const CrossingChange& c = r.changes[i];
            out += "  " + std::to_string(i + 1) + ". " + c.route + ": " + c.description + " (" +
                   std::to_string(c.problems_before) + " -> " + std::to_string(c.problems_after) + " left)\n";
        }
        out += "What it costs, against the layout given (weighted by trip share):\n";
        out += "  with a turntable  " + cost_words(r.turntable, currency) + '\n';
        out += "  reversing         " + cost_words(r.reverse, currency) + '\n';
        out += "  annual saving     " + fixed(r.before.annual.time_h, 1) + " h -> " + fixed(r.after.annual.time_h, 1) +
               " h, " + fixed(r.before.annual.cost, 0) + " -> " + fixed(r.after.annual.cost, 0) + " " + currency + '\n';
    }
    if (!r.left.empty()) {
        out += "Left (" + std::to_string(r.left.size()) + "):\n";
        for (const CrossingLeft& l : r.left) out += "  " + l.what + ": " + l.reason + '\n';
    }
    out += "Choices tried: " + std::to_string(r.candidates_tried) + '\n';
    return out;
}

std::string reduction_json(const CrossingReduction& r) {
    return reduction_object(r).dump(2, ' ', false, Json::error_handler_t::replace) + '\n';
}

std::string reduced_solution_json(const CrossingReduction& r) {
    Json out = Json::parse(report_json(r.after));
    out["reduction"] = reduction_object(r);
    return out.dump(2, ' ', false, Json::error_handler_t::replace) + '\n';
}

namespace {


}  // namespace

}  // namespace haulpath
