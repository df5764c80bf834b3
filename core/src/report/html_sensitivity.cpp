#include "html_sensitivity.h"

#include <algorithm>
#include <cmath>

#include "haulpath/report/chart_axis.h"
#include "html_util.h"

namespace haulpath::html {

namespace {

std::string table(const std::vector<SensitivityGroup>& groups, const std::string& currency) {
    std::string out =
        "<table class=\"results sens\"><thead><tr><th>Assumption</th><th>Case</th><th>Saving s/trip</th>"
        "<th>Range s</th><th>Fuel L/trip</th><th>Hours a year</th><th>" +
        escape(currency) + " a year</th></tr></thead><tbody>\n";
    for (const SensitivityGroup& group : groups) {
        bool first = true;
        for (const SensitivityCase& c : group.cases) {
            out += std::string("<tr") + (first ? " class=\"first\"" : "") + (c.project ? " style=\"font-weight:bold\"" : "") +
                   "><td>" + (first ? escape(group.assumption) : "") + "</td><td>" + escape(c.label) + "</td><td>" + fmt("%.1f", c.per_trip.time_s) +
                   "</td><td>" + (c.routes > 0 ? fmt("%.1f", c.min_time_s) + " to " + fmt("%.1f", c.max_time_s) : "-") +
                   (c.failed > 0 ? " (" + std::to_string(c.failed) + " unsolved)" : "") + "</td><td>" +
                   fmt("%.2f", c.per_trip.fuel_l) + "</td><td>" + grouped(c.annual.time_h) + "</td><td>" +
                   grouped(c.annual.cost) + "</td></tr>\n";
            first = false;
        }
    }
    return out + "</tbody></table>\n";
}

// Horizontal bars of the mean saving per trip, whiskers for the range.
std::string chart(const std::vector<SensitivityGroup>& groups) {
    double lo = 0.0, hi = 0.0;
    int rows = 0;
    for (const SensitivityGroup& group : groups) {
        rows += 1 + static_cast<int>(group.cases.size());
        for (const SensitivityCase& c : group.cases) {
            if (c.routes == 0) continue;
            lo = std::min({lo, c.min_time_s, c.per_trip.time_s});
            hi = std::max({hi, c.max_time_s, c.per_trip.time_s});
        }
    }
    if (!(hi > lo)) hi = lo + 1.0;
    const double w = 640.0, left = 170.0, right = 16.0, row_h = 15.0, top = 8.0, axis_h = 22.0;
    const double h = top + rows * row_h + axis_h;
    const auto sx = [&](double s) { return left + (w - left - right) * (s - lo) / (hi - lo); };
    std::string out = "<svg class=\"chart sensitivity\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " + fmt("%.0f", w) + " " +
                      fmt("%.0f", h) + "\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"9\">\n";
    // The time axis: round steps across the span, zero emphasised.
    const std::vector<double> ticks = axis_ticks(hi - lo, 9);
    const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : hi - lo;
    // Lines by index, not by adding steps: the count is the axis's, whatever the magnitudes.
    const double first = std::ceil(lo / step), last = std::floor(hi / step + 1e-9);
    const int most = 2 * static_cast<int>(ticks.size()) + 2;
    for (int k = 0; k <= most && first + k <= last; ++k) {
        const double t = (first + k) * step;
        out += "<line x1=\"" + fmt("%.1f", sx(t)) + "\" x2=\"" + fmt("%.1f", sx(t)) + "\" y1=\"" + fmt("%.1f", top) +
               "\" y2=\"" + fmt("%.1f", h - axis_h + 3) + "\" stroke=\"" + (std::fabs(t) < 1e-9 ? "#1f2430" : "#e1e4ea") +
               "\" stroke-width=\"" + (std::fabs(t) < 1e-9 ? "1" : "0.6") + "\"/>\n";
        out += "<text x=\"" + fmt("%.1f", sx(t)) + "\" y=\"" + fmt("%.1f", h - 6) +
               "\" text-anchor=\"middle\" fill=\"#555\">" + fmt("%.0f", t) + " s</text>\n";
    }
    double y = top;
    for (const SensitivityGroup& group : groups) {
        out += "<text x=\"4\" y=\"" + fmt("%.1f", y + 11) + "\" font-weight=\"bold\" fill=\"#1f2430\">" +
               escape(group.assumption) + "</text>\n";
        y += row_h;
        for (const SensitivityCase& c : group.cases) {
            out += "<text x=\"" + fmt("%.1f", left - 6) + "\" y=\"" + fmt("%.1f", y + 11) +
                   "\" text-anchor=\"end\" fill=\"#333\"" + (c.project ? " font-weight=\"bold\"" : "") + ">" +
                   escape(c.label) + "</text>\n";
            if (c.routes > 0) {
                const double x0 = sx(std::min(0.0, c.per_trip.time_s)), x1 = sx(std::max(0.0, c.per_trip.time_s));
                out += "<rect x=\"" + fmt("%.1f", x0) + "\" y=\"" + fmt("%.1f", y + 3) + "\" width=\"" +
                       fmt("%.1f", std::max(x1 - x0, 0.5)) + "\" height=\"9\" fill=\"" +
                       (c.per_trip.time_s >= 0.0 ? (c.project ? "#136f3a" : "#7fbf95") : "#d9837a") + "\"/>\n";
                out += "<line x1=\"" + fmt("%.1f", sx(c.min_time_s)) + "\" x2=\"" + fmt("%.1f", sx(c.max_time_s)) +
                       "\" y1=\"" + fmt("%.1f", y + 7.5) + "\" y2=\"" + fmt("%.1f", y + 7.5) +
                       "\" stroke=\"#1f2430\" stroke-width=\"1\"/>\n";
            }
            y += row_h;
        }
    }
    return out + "</svg>\n";
}

}  // namespace

std::string sensitivity_section(const std::vector<SensitivityGroup>& groups, const std::string& currency) {
    return "<p>The saving per trip (the mean over the routes, weighted by their share of trips, with its range "
           "as a line) when one assumption changes and the rest stay as the project sets them. In bold: the "
           "project as it stands, whose figures the report gives above.</p>\n<figure>" +
           chart(groups) + "</figure>\n" + table(groups, currency);
}

std::string capital_sensitivity_section(const std::vector<CapitalSensitivityGroup>& groups, const std::string& currency) {
    const auto years = [](const std::optional<double>& y) { return y ? fmt("%.1f", *y) : std::string("never"); };
    std::string out =
        "<p>The turntables' payback and net present value, for the site, when one capital assumption changes and the "
        "rest stay as the project sets them; payback in years, undiscounted, and discounted in brackets (never: not "
        "within the turntable's life). In bold: the project as it stands.</p>\n"
        "<table class=\"results sens\"><thead><tr><th>Assumption</th><th>Case</th><th>Net saving a year</th>"
        "<th>Payback</th><th>NPV " + escape(currency) + "</th></tr></thead><tbody>\n";
    for (const CapitalSensitivityGroup& group : groups) {
        bool first = true;
        for (const CapitalSensitivityCase& c : group.cases) {
            out += std::string("<tr") + (first ? " class=\"first\"" : "") +
                   (c.project ? " style=\"font-weight:bold\"" : "") + "><td>" + (first ? escape(group.assumption) : "") +
                   "</td><td>" + escape(c.label) + "</td><td>" + grouped(c.net_saving_per_year) + "</td><td>" +
                   years(c.payback_years) + " (" + years(c.discounted_payback_years) + ")</td><td>" + grouped(c.npv) +
                   "</td></tr>\n";
            first = false;
        }
    }
    return out + "</tbody></table>\n";
}

}  // namespace haulpath::html
