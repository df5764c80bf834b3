#include "html_speed_chart.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "haulpath/trip/speed_profile.h"
#include "html_util.h"

namespace haulpath::html {
namespace {

// Speed (km/h, negative in reverse) against time, with the phases marked.
struct Trace {
    std::vector<std::pair<double, double>> points;  // (time s, speed km/h)
    double total_s = 0.0;
};

Trace trace(const VariantResult& v) {
    Trace t;
    t.points.push_back({0.0, 0.0});
    for (const Phase& p : v.phases) {
        const double sign = p.gear == Gear::Reverse ? -3.6 : 3.6;
        t.points.push_back({t.total_s, sign * p.start_speed_mps});
        t.total_s += p.duration_s;
        t.points.push_back({t.total_s, sign * p.end_speed_mps});
    }
    if (!v.phases.empty()) t.points.front().second = t.points[1].second;
    return t;
}

const char* phase_colour(const Phase& p) {
    switch (p.kind) {
        case PhaseKind::Accelerate: return "#7aa6d8";
        case PhaseKind::Cruise: return "#9aa3b2";
        case PhaseKind::Decelerate: return "#c9a063";
        case PhaseKind::Rotate: return "#8e6bbf";
        case PhaseKind::Tip: return "#5aa469";
    }
    return "#999";
}

std::string phase_label(const Phase& p) {
    if (p.kind == PhaseKind::Cruise && p.gear == Gear::Reverse) return "reverse";
    return phase_name(p.kind);
}

}  // namespace

std::string speed_chart(const RouteResult& r, const TruckParams& truck, Rgb8 colour) {
    const double w = 640.0, h = 210.0, left = 46.0, right = 12.0, top = 10.0, plot_h = 120.0, band_h = 18.0;
    const Trace tt = trace(r.turntable), rv = trace(r.reverse);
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
    double tick_s = 10.0;
    for (double candidate : {10.0, 20.0, 30.0, 60.0, 120.0})
        if (span_s / candidate >= 5.0) tick_s = candidate;
    for (double t = 0.0; t <= span_s + 1e-9; t += tick_s)
        out += "<text x=\"" + fmt("%.1f", sx(t)) + "\" y=\"" + fmt("%.1f", h - 4.0) + "\" text-anchor=\"middle\" fill=\"#555\">" +
               fmt("%.0f", t) + " s</text>\n";
    out += "<text x=\"8\" y=\"" + fmt("%.1f", top + 10) + "\" fill=\"#555\">km/h</text>\n";
    // Phase bands: turntable above, reversing below.
    int row = 0;
    for (const VariantResult* v : {&r.turntable, &r.reverse}) {
        double t = 0.0;
        const double y = top + plot_h + 6.0 + row * (band_h + 3.0);
        for (const Phase& p : v->phases) {
            const double x0 = sx(t), x1 = sx(t + p.duration_s);
            out += "<rect x=\"" + fmt("%.2f", x0) + "\" y=\"" + fmt("%.1f", y) + "\" width=\"" +
                   fmt("%.2f", std::max(x1 - x0, 0.5)) + "\" height=\"" + fmt("%.1f", band_h) + "\" fill=\"" +
                   phase_colour(p) + "\"/>\n";
            const std::string label = phase_label(p);
            if (x1 - x0 > 6.2 * static_cast<double>(label.size()))
                out += "<text x=\"" + fmt("%.1f", 0.5 * (x0 + x1)) + "\" y=\"" + fmt("%.1f", y + 12.5) +
                       "\" text-anchor=\"middle\" fill=\"white\">" + label + "</text>\n";
            t += p.duration_s;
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
        for (const auto& [t, v] : tr->points) out += fmt("%.1f", sx(t)) + "," + fmt("%.1f", sy(v)) + " ";
        out += "\"/>\n";
    }
    out += "</svg>\n";
    return out;
}

}  // namespace haulpath::html
