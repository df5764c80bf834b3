#include "html_map.h"

#include <algorithm>
#include <cmath>

#include "haulpath/report/html_report.h"
#include "haulpath/io/image_size.h"
#include "html_util.h"

namespace haulpath::html {
namespace {

std::string points_attr(const Path& path) {
    std::string out;
    for (const Pose& p : path.sample(1.0)) out += fmt("%.2f", p.x_m) + "," + fmt("%.2f", -p.y_m) + " ";
    return out;
}

std::string circle(Vec2 at, double r_m, const std::string& fill, const std::string& stroke, double stroke_m) {
    return "<circle cx=\"" + fmt("%.2f", at.x_m) + "\" cy=\"" + fmt("%.2f", -at.y_m) + "\" r=\"" + fmt("%.2f", r_m) +
           "\" fill=\"" + fill + "\" stroke=\"" + stroke + "\" stroke-width=\"" + fmt("%.2f", stroke_m) + "\"/>\n";
}

// A directed point: a dot and a tick in its bearing.
std::string pose_marker(const Pose& p, const std::string& colour, double size_m) {
    const Vec2 tip = p.position() + (2.6 * size_m) * direction(p.heading_rad);
    return "<line x1=\"" + fmt("%.2f", p.x_m) + "\" y1=\"" + fmt("%.2f", -p.y_m) + "\" x2=\"" + fmt("%.2f", tip.x_m) +
           "\" y2=\"" + fmt("%.2f", -tip.y_m) + "\" stroke=\"white\" stroke-width=\"" + fmt("%.2f", 0.5 * size_m) +
           "\" stroke-linecap=\"round\"/>\n" + circle(p.position(), size_m, colour, "white", 0.35 * size_m);
}

std::string svg_text(double x, double y, double size, const std::string& text, const std::string& anchor = "start") {
    return "<text x=\"" + fmt("%.2f", x) + "\" y=\"" + fmt("%.2f", y) + "\" font-size=\"" + fmt("%.2f", size) +
           "\" text-anchor=\"" + anchor + "\" fill=\"white\" stroke=\"rgba(0,0,0,0.6)\" stroke-width=\"" +
           fmt("%.2f", size * 0.12) + "\" paint-order=\"stroke\">" + escape(text) + "</text>\n";
}

// A scale bar of a round length about a fifth of the frame, bottom left.
std::string scale_bar(const Frame& f) {
    double bar_m = 10.0;
    for (double candidate : {10.0, 20.0, 25.0, 50.0, 100.0, 200.0, 250.0, 500.0, 1000.0})
        if (candidate <= 0.22 * f.width_m()) bar_m = candidate;
    const double unit = f.width_m() / 100.0;
    const double x0 = f.min_x_m + 3.0 * unit, y0 = -f.min_y_m - 4.0 * unit;
    std::string out = "<rect x=\"" + fmt("%.2f", x0 - unit) + "\" y=\"" + fmt("%.2f", y0 - 4.2 * unit) +
                      "\" width=\"" + fmt("%.2f", bar_m + 2.0 * unit) + "\" height=\"" + fmt("%.2f", 5.6 * unit) +
                      "\" fill=\"rgba(255,255,255,0.85)\" rx=\"" + fmt("%.2f", 0.6 * unit) + "\"/>\n";
    for (int i = 0; i < 5; ++i)
        out += "<rect x=\"" + fmt("%.2f", x0 + i * bar_m / 5.0) + "\" y=\"" + fmt("%.2f", y0 - 0.5 * unit) +
               "\" width=\"" + fmt("%.2f", bar_m / 5.0) + "\" height=\"" + fmt("%.2f", unit) + "\" fill=\"" +
               (i % 2 ? "white" : "#222") + "\" stroke=\"#222\" stroke-width=\"" + fmt("%.2f", 0.15 * unit) + "\"/>\n";
    out += "<text x=\"" + fmt("%.2f", x0) + "\" y=\"" + fmt("%.2f", y0 - 1.4 * unit) + "\" font-size=\"" +
           fmt("%.2f", 2.2 * unit) + "\" fill=\"#222\">0</text>\n";
    out += "<text x=\"" + fmt("%.2f", x0 + bar_m) + "\" y=\"" + fmt("%.2f", y0 - 1.4 * unit) + "\" font-size=\"" +
           fmt("%.2f", 2.2 * unit) + "\" fill=\"#222\" text-anchor=\"end\">" + fmt("%.0f", bar_m) + " m</text>\n";
    return out;
}

std::string north_arrow(const Frame& f) {
    const double unit = f.width_m() / 100.0;
    const double cx = f.max_x_m - 5.0 * unit, top = -f.max_y_m + 3.0 * unit;
    return "<polygon points=\"" + fmt("%.2f", cx) + "," + fmt("%.2f", top + 2.5 * unit) + " " +
           fmt("%.2f", cx - 1.6 * unit) + "," + fmt("%.2f", top + 8.0 * unit) + " " + fmt("%.2f", cx) + "," +
           fmt("%.2f", top + 6.6 * unit) + " " + fmt("%.2f", cx + 1.6 * unit) + "," + fmt("%.2f", top + 8.0 * unit) +
           "\" fill=\"white\" stroke=\"#222\" stroke-width=\"" + fmt("%.2f", 0.2 * unit) + "\"/>\n" +
           svg_text(cx, top + 2.0 * unit, 2.6 * unit, "N", "middle");
}

}  // namespace

std::optional<SiteImage> site_image(const Scene& scene, const std::string& bytes) {
    const std::optional<ImageSize> size = image_size(bytes);
    const double mpp = scene.site.calibration.metres_per_pixel();
    if (!size || !std::isfinite(mpp) || mpp <= 0.0) return std::nullopt;
    // The image's top-left and bottom-right corners in the world.
    const Vec2 top_left = world_from_image_pixel(scene.site.calibration, 0.0, 0.0);
    const Vec2 bottom_right = world_from_image_pixel(scene.site.calibration, size->width_px, size->height_px);
    const Frame extent{top_left.x_m, bottom_right.x_m, bottom_right.y_m, top_left.y_m};
    return SiteImage{std::string("data:") + image_mime_type(bytes) + ";base64," + base64(bytes), extent};
}

Frame paths_frame(const Scene& scene, const Solution& solution) {
    Frame f{INFINITY, -INFINITY, INFINITY, -INFINITY};
    auto take = [&](const Pose& p) {
        f.min_x_m = std::min(f.min_x_m, p.x_m);
        f.max_x_m = std::max(f.max_x_m, p.x_m);
        f.min_y_m = std::min(f.min_y_m, p.y_m);
        f.max_y_m = std::max(f.max_y_m, p.y_m);
    };
    for (const RouteResult& r : solution.routes)
        for (const VariantResult* v : {&r.turntable, &r.reverse})
            for (const Section& s : v->sections)
                for (const Pose& p : s.path.sample(5.0)) take(p);
    for (const EntryExitPair& p : scene.pairs) {
        take(p.entry);
        take(p.exit);
    }
    for (const DumpPoint& d : scene.dumps) take(d.pose);
    if (!std::isfinite(f.min_x_m)) return {-100.0, 100.0, -100.0, 100.0};
    const double margin_m = 20.0;
    return {f.min_x_m - margin_m, f.max_x_m + margin_m, f.min_y_m - margin_m, f.max_y_m + margin_m};
}

// The map of one variant: the site, every route's path in its colour (reverse
// gear dashed), the directed points, the turntables to scale.
std::string map_svg(const Scene& scene, const Solution& solution, bool with_image, const Frame& frame, Variant variant) {
    const double unit = frame.width_m() / 100.0;
    std::string out = "<svg class=\"map\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" + fmt("%.2f", frame.min_x_m) +
                      " " + fmt("%.2f", -frame.max_y_m) + " " + fmt("%.2f", frame.width_m()) + " " +
                      fmt("%.2f", frame.height_m()) + "\" font-family=\"DejaVu Sans, sans-serif\">\n";
    if (with_image) {
        out += "<use href=\"#site-image\"/>\n";
    } else {
        out += "<rect x=\"" + fmt("%.2f", frame.min_x_m) + "\" y=\"" + fmt("%.2f", -frame.max_y_m) + "\" width=\"" +
               fmt("%.2f", frame.width_m()) + "\" height=\"" + fmt("%.2f", frame.height_m()) + "\" fill=\"#2b303b\"/>\n";
    }
    if (variant == Variant::Turntable)
        for (const DumpPoint& d : scene.dumps)
            out += circle(d.pose.position(), 0.5 * scene.turntable.diameter_m, "rgba(40,50,70,0.55)", "white", 0.3 * unit);
    const double stroke_m = 0.55 * unit;
    for (size_t i = 0; i < solution.routes.size(); ++i) {
        const RouteResult& r = solution.routes[i];
        const VariantResult& v = variant == Variant::Turntable ? r.turntable : r.reverse;
        const std::string colour = css_colour(route_colour(static_cast<int>(i)));
        for (const Section& s : v.sections) {
            out += "<polyline points=\"" + points_attr(s.path) + "\" fill=\"none\" stroke=\"" + colour +
                   "\" stroke-width=\"" + fmt("%.2f", stroke_m) + "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"";
            if (s.gear == Gear::Reverse)
                out += " stroke-dasharray=\"" + fmt("%.2f", 1.6 * unit) + " " + fmt("%.2f", unit) + "\"";
            out += "/>\n";
        }
        if (variant == Variant::Reverse && r.error.empty())
            out += pose_marker(v.reverse_point, colour, 0.9 * unit);
    }
    for (const EntryExitPair& p : scene.pairs) {
        out += pose_marker(p.entry, "#4fc3f7", 1.1 * unit);
        out += pose_marker(p.exit, "#ff8a65", 1.1 * unit);
        out += svg_text(p.entry.x_m + 2.0 * unit, -p.entry.y_m + 3.5 * unit, 2.4 * unit, p.name);
    }
    for (const DumpPoint& d : scene.dumps) {
        out += pose_marker(d.pose, "#f5f5f5", 1.1 * unit);
        out += svg_text(d.pose.x_m + 2.0 * unit, -d.pose.y_m - 1.8 * unit, 2.4 * unit, d.name);
    }
    out += scale_bar(frame) + north_arrow(frame) + "</svg>\n";
    return out;
}

}  // namespace haulpath::html
