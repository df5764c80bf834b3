#include "html_decision.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "haulpath/report/chart_axis.h"
#include "html_util.h"

namespace haulpath::html {
namespace {

// 10 px DejaVu Sans, as the speed charts: about 6.4 px a character.
constexpr double kCashFlowCharPx = 6.4;

std::string chart_text(double x, double y, const char* anchor, const char* fill, const std::string& label) {
    return "<text x=\"" + fmt("%.1f", x) + "\" y=\"" + fmt("%.1f", y) + "\" text-anchor=\"" + anchor + "\" fill=\"" +
           fill + "\">" + escape(label) + "</text>\n";
}

std::string card(const std::string& value, const std::string& unit, const std::string& basis) {
    return "<div class=\"card\"><div class=\"value\">" + escape(value) + "</div><div class=\"unit\">" + escape(unit) +
           "</div><div class=\"basis\">" + escape(basis) + "</div></div>\n";
}

// The site's two cumulative discounted costs over the years of its life.
std::string cash_flow_chart(const CapitalCase& c, const std::string& currency) {
    const double years = static_cast<double>(c.reverse_cost_discounted.size() - 1);
    double most = 1.0;
    for (double v : c.reverse_cost_discounted) most = std::max(most, v);
    for (double v : c.turntable_cost_discounted) most = std::max(most, v);
    const std::vector<double> money_ticks = axis_ticks(most, 5);
    // Room on the left for the widest amount.
    std::size_t widest = 4;
    for (double tick : money_ticks) widest = std::max(widest, grouped(tick).size());
    const double w = 640.0, h = 230.0, left = 10.0 + kCashFlowCharPx * static_cast<double>(widest), right = 12.0,
                 top = 26.0, bottom = 22.0;
    const auto sx = [&](double year) { return left + (w - left - right) * year / years; };
    const auto sy = [&](double value) { return h - bottom - (h - bottom - top) * value / most; };
    std::string out = "<svg class=\"chart\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " + fmt("%.0f", w) + " " +
                      fmt("%.0f", h) + "\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"10\">\n";
    for (double tick : money_ticks) {
        out += "<line x1=\"" + fmt("%.1f", left) + "\" x2=\"" + fmt("%.1f", w - right) + "\" y1=\"" + fmt("%.1f", sy(tick)) +
               "\" y2=\"" + fmt("%.1f", sy(tick)) + "\" stroke=\"#d5d9e0\" stroke-width=\"0.6\"/>\n";
        out += chart_text(left - 5.0, sy(tick) + 3.5, "end", "#555", grouped(tick));
    }
    // As many year labels as fit, each some four characters wide.
    const int max_ticks = std::max(2, static_cast<int>((w - left - right) / (4.0 * kCashFlowCharPx + 8.0)));
    for (double tick : axis_ticks(years, max_ticks)) out += chart_text(sx(tick), h - 6.0, "middle", "#555", fmt("%g", tick));
    out += chart_text(left - 5.0, h - 6.0, "end", "#555", "year");
    const auto curve = [&](const std::vector<double>& values, const char* colour, bool dashed) {
        out += std::string("<polyline fill=\"none\" stroke=\"") + colour + "\" stroke-width=\"2\"" +
               (dashed ? " stroke-dasharray=\"5 3\"" : "") + " points=\"";
        for (std::size_t t = 0; t < values.size(); ++t)
            out += fmt("%.1f", sx(static_cast<double>(t))) + "," + fmt("%.1f", sy(values[t])) + " ";
        out += "\"/>\n";
    };
    curve(c.reverse_cost_discounted, "#d9703c", true);
    curve(c.turntable_cost_discounted, "#136f3a", false);
    if (c.discounted_payback_years) {
        const double x = sx(*c.discounted_payback_years);
        out += "<line x1=\"" + fmt("%.1f", x) + "\" x2=\"" + fmt("%.1f", x) + "\" y1=\"" + fmt("%.1f", top) + "\" y2=\"" +
               fmt("%.1f", h - bottom) + "\" stroke=\"#8a6d00\" stroke-width=\"1\" stroke-dasharray=\"2 2\"/>\n";
        const std::string label = "pays back, year " + fmt("%.1f", *c.discounted_payback_years);
        const bool fits_right = x + 4.0 + kCashFlowCharPx * static_cast<double>(label.size()) < w - right;
        out += chart_text(fits_right ? x + 4.0 : x - 4.0, top + 10.0, fits_right ? "start" : "end", "#8a6d00", label);
    }
    out += chart_text(left, 12.0, "start", "#555",
                "cumulative discounted cost, " + currency + ": reversing in (dashed), with the turntable (solid)");
    out += "</svg>\n";
    return out;
}

}  // namespace

std::string decision_section(const Decision& d) {
    if (d.dumps.empty()) return "";
    const CapitalCase& site = d.dumps.size() == 1 ? d.dumps.front() : d.site;
    const std::string rate = fmt("%g%%", 100.0 * site.discount_rate);
    std::string out = "<h2>The decision</h2>\n";
    out += "<p class=\"basis\">" + std::to_string(site.turntables) + (site.turntables == 1 ? " turntable" : " turntables") +
           ", one at each dump; costs: " + escape(d.price_basis) + ".</p>\n";
    out += "<div class=\"headline\">\n";
    out += card(site.simple_payback_years ? fmt("%.1f", *site.simple_payback_years) + " years" : "never", "payback",
                payback_text(site));
    out += card(grouped(site.npv), d.currency + " net present value",
                "over " + fmt("%g", site.life_years) + " years at " + rate + " real; " + return_text(site));
    out += card(grouped(site.net_saving_per_year), d.currency + " net saving a year",
                "operating " + grouped(site.operating_saving_per_year) + " less maintenance " +
                    grouped(site.maintenance_per_year) + " and energy " + grouped(site.energy_per_year));
    const ReversingExposure& r = d.reversing;
    out += card(grouped(r.reverse.reversing_movements_per_year - r.turntable.reversing_movements_per_year),
                "reversing movements removed a year",
                grouped(r.reverse.reversing_km_per_year - r.turntable.reversing_km_per_year) + " km and " +
                    fmt("%.0f", r.reverse.reversing_h_per_year - r.turntable.reversing_h_per_year) +
                    " h of reversing a year");
    const GroundFreed& g = d.ground;
    if (g.dumps_measured > 0) {
        const double freed_m2 = g.site_freed_m2;
        out += card(grouped(std::fabs(freed_m2)), freed_m2 >= 0.0 ? "m\u00b2 of ground freed" : "m\u00b2 more ground",
                    "within " + fmt("%g", g.radius_m) + " m of each dump: " + grouped(g.site_turntable.area_m2) +
                        " m\u00b2 with turntables, " + grouped(g.site_reverse.area_m2) + " m\u00b2 reversing" +
                        (site.ground_saving != 0.0 ? "; " + grouped(std::fabs(site.ground_saving)) + " " + d.currency +
                                                         (site.ground_saving > 0.0 ? " off the capital" : " on the capital")
                                                   : std::string()));
    }
    out += "</div>\n";
    out += "<p>" + escape(reversing_line(r)) + " " + escape(ground_line(g)) + "</p>\n";
    if (d.dumps.size() > 1) {
        out += "<table class=\"params\"><tbody>\n";
        for (const CapitalCase& c : d.dumps)
            out += "<tr><td>" + escape(c.name) + "</td><td>" + escape(payback_text(c)) + "</td><td>NPV " +
                   grouped(c.npv) + " " + escape(d.currency) + "</td></tr>\n";
        out += "</tbody></table>\n";
    }
    out += "<figure>" + cash_flow_chart(site, d.currency) +
           "<figcaption>The two variants' cumulative costs, discounted at " + rate +
           ": the turntable's starts at its capital and crosses the other where it pays back.</figcaption></figure>\n";
    return out;
}

}  // namespace haulpath::html
