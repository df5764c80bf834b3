#include "html_speed_chart.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "haulpath/report/chart_axis.h"
#include "haulpath/trip/speed_trace.h"
#include "html_util.h"

namespace haulpath::html {
namespace {

// A time axis as wide as the chart has room for this many labels.
constexpr int kMaxTimeTicks = 12;

const char* band_colour(const PhaseBand& band) {
    switch (band.kind) {
        case PhaseKind::Accelerate: return "#7aa6d8";
        case PhaseKind::Cruise: return "#9aa3b2";
        case PhaseKind::Decelerate: return "#c9a063";
        case PhaseKind::Rotate: return "#8e6bbf";
        case PhaseKind::GearChange: return "#b5838d";
        case PhaseKind::Tip: return "#5aa469";
    }
    return "#999";
}

std::string band_label(const PhaseBand& band) { return band_is_reversing(band) ? "reverse" : phase_name(band.kind); }

}  // namespace

std::string speed_chart(const RouteResult& r, const TruckParams& truck, Rgb8 colour) {
    const double w = 640.0, h = 210.0, left = 46.0, right = 12.0, top = 10.0, plot_h = 120.0, band_h = 18.0;
    const SpeedTrace tt = speed_trace(r.turntable.phases), rv = speed_trace(r.reverse.phases);
    const double span_s = std::max({tt.total_s, rv.total_s, 1.0});
    const double v_max = truck.max_forward_speed_kmh * 1.15, v_min = -truck.max_reverse_speed_kmh * 1.6;
    auto sx = [&](double t_s) { return left + (w - left - right) * t_s / span_s; };
    auto sy = [&](double v_kmh) { return top + plot_h * (v_max - v_kmh) / (v_max - v_min); };
    std::string out = "<svg class=\"chart\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " + fmt("%.0f", w) + " " +
                      fmt("%.0f", h) + "\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"10\">\n";
    // Axes and grid.
    for (double v : {truck.max_forward_speed_kmh, 0.0, -truck.max_reverse_speed_kmh}) {
        out += "<line x1=\"" + fmt("%.1f", left) + "\" x2=\"" + fmt("%.1f", w - right) + "\" y1=\"" + fmt("%.1f", sy(v)) +
               "\" y2=\"" + fmt("%.1f", sy(v)) + "\" stroke=\"#d5d9e0\" stroke-width=\"" + (v == 0.0 ? "1.2" : "0.6") + "\"/>\n";
        out += "<text x=\"" + fmt("%.1f", left - 5) + "\" y=\"" + fmt("%.1f", sy(v) + 3.5) + "\" text-anchor=\"end\" fill=\"#555\">" +
               fmt("%.1f", v) + "</text>\n";
    }
    for (double t : axis_ticks(span_s, kMaxTimeTicks))
        out += "<text x=\"" + fmt("%.1f", sx(t)) + "\" y=\"" + fmt("%.1f", h - 4.0) + "\" text-anchor=\"middle\" fill=\"#555\">" +
               fmt("%.0f", t) + " s</text>\n";
    out += "<text x=\"8\" y=\"" + fmt("%.1f", top + 10) + "\" fill=\"#555\">km/h</text>\n";
    // Phase bands: turntable above, reversing below.
    int row = 0;
    for (const SpeedTrace* trace : {&tt, &rv}) {
        const double y = top + plot_h + 6.0 + row * (band_h + 3.0);
        for (const PhaseBand& band : trace->bands) {
            const double x0 = sx(band.start_s), x1 = sx(band.end_s);
            out += "<rect x=\"" + fmt("%.2f", x0) + "\" y=\"" + fmt("%.1f", y) + "\" width=\"" +
                   fmt("%.2f", std::max(x1 - x0, 0.5)) + "\" height=\"" + fmt("%.1f", band_h) + "\" fill=\"" +
                   band_colour(band) + "\"/>\n";
            const std::string label = band_label(band);
            if (x1 - x0 > 6.2 * static_cast<double>(label.size()))
                out += "<text x=\"" + fmt("%.1f", 0.5 * (x0 + x1)) + "\" y=\"" + fmt("%.1f", y + 12.5) +
                       "\" text-anchor=\"middle\" fill=\"white\">" + label + "</text>\n";
        }
        out += "<text x=\"" + fmt("%.1f", left - 5) + "\" y=\"" + fmt("%.1f", y + 12.5) + "\" text-anchor=\"end\" fill=\"#555\">" +
               (row == 0 ? "turnt." : "revers.") + "</text>\n";
        ++row;
    }
    // The two speed traces.
    for (const auto& [tr, dashed] : {std::pair{&tt, false}, std::pair{&rv, true}}) {
        out += "<polyline fill=\"none\" stroke=\"" + css_colour(colour) + "\" stroke-width=\"2\"";
        if (dashed) out += " stroke-dasharray=\"5 3\" opacity=\"0.75\"";
        out += " points=\"";
        for (const SpeedPoint& p : tr->points) out += fmt("%.1f", sx(p.time_s)) + "," + fmt("%.1f", sy(p.speed_kmh)) + " ";
        out += "\"/>\n";
    }
    out += "</svg>\n";
    return out;
}

}  // namespace haulpath::html
