#include "haulpath/report/results_csv.h"

#include <string>
#include <vector>

#include "report_text.h"

namespace haulpath {
namespace {

using namespace report_text;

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

std::string report_csv(const Solution& solution) {
    std::string out = csv_line({"pair", "dump", "variant", "form", "rule", "length_m", "time_s", "fuel_l", "tyre_mm",
                                cost_label(solution.currency, '_')});
    for (const RouteResult& route : solution.routes) out += csv_route(route);
    return out + csv_annual(solution.annual);
}

}  // namespace haulpath
