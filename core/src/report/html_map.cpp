#include "html_map.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "haulpath/report/crossing_text.h"
#include "haulpath/report/route_palette.h"
#include "haulpath/report/route_tags.h"
#include "html_util.h"

namespace haulpath::html {
namespace {

// A path's arcs are drawn as chords that stray at most this fraction of the
// map's larger side from them, with at most kMaxChordsPerTurn a full turn
// (and kMaxChordsPerArc an arc), and its straights as their two ends: the
// points are bounded by the path's segments, whatever the site's extent.
constexpr double kChordToleranceOfFrame = 1.0 / 4000.0;
constexpr int kMaxChordsPerTurn = 256;
constexpr int kMaxChordsPerArc = 4 * kMaxChordsPerTurn;

std::vector<Pose> path_points(const Path& path, double tolerance_m) {
    std::vector<Pose> points{path.start};
    Pose pose = path.start;
    const double r = path.turning_radius_m;
    for (const Segment& seg : path.segments) {
        if (!(seg.length_m > kLengthEpsM)) continue;
        int pieces = 1;
        if (seg.steer != Steer::Straight && r > 0.0) {
            const double turn_rad = seg.length_m / r;
            double step_rad = tolerance_m < r ? 2.0 * std::acos(1.0 - tolerance_m / r) : kPi;
            step_rad = std::max({step_rad, 2.0 * kPi / kMaxChordsPerTurn, turn_rad / kMaxChordsPerArc});
            pieces = std::max(1, static_cast<int>(std::ceil(turn_rad / step_rad)));
        }
        for (int i = 1; i <= pieces; ++i) {
            Segment part = seg;
            part.length_m = seg.length_m * i / pieces;
            points.push_back(advance(pose, part, r));
        }
        pose = points.back();
    }
    return points;
}

double chord_tolerance_m(const Frame& f) { return kChordToleranceOfFrame * std::max(f.width_m(), f.height_m()); }

std::string points_attr(const Path& path, const Frame& f) {
    std::string out;
    for (const Pose& p : path_points(path, chord_tolerance_m(f)))
        out += fmt("%.2f", f.svg_x(p.x_m)) + "," + fmt("%.2f", f.svg_y(p.y_m)) + " ";
    return out;
}

std::string circle(const Frame& f, Vec2 at, double r_m, const std::string& fill, const std::string& stroke,
                   double stroke_m) {
    return "<circle cx=\"" + fmt("%.2f", f.svg_x(at.x_m)) + "\" cy=\"" + fmt("%.2f", f.svg_y(at.y_m)) + "\" r=\"" +
           fmt("%.2f", r_m) + "\" fill=\"" + fill + "\" stroke=\"" + stroke + "\" stroke-width=\"" +
           fmt("%.2f", stroke_m) + "\"/>\n";
}

// A route's number in a disc of its colour (route_tags.h).
std::string route_number(const Frame& f, Vec2 at, const std::string& colour, double unit, std::size_t number) {
    const double x = f.svg_x(at.x_m), y = f.svg_y(at.y_m), size = 2.2 * unit;
    return circle(f, at, 1.6 * unit, colour, "#10121a", 0.3 * unit) + "<text x=\"" + fmt("%.2f", x) + "\" y=\"" +
           fmt("%.2f", y + 0.36 * size) + "\" font-size=\"" + fmt("%.2f", size) +
           "\" text-anchor=\"middle\" font-weight=\"600\" fill=\"#10121a\">" + std::to_string(number) + "</text>\n";
}

// A directed point: a dot and a tick in its bearing.
std::string pose_marker(const Frame& f, const Pose& p, const std::string& colour, double size_m) {
    const Vec2 tip = p.position() + (2.6 * size_m) * direction(p.heading_rad);
    return "<line x1=\"" + fmt("%.2f", f.svg_x(p.x_m)) + "\" y1=\"" + fmt("%.2f", f.svg_y(p.y_m)) + "\" x2=\"" +
           fmt("%.2f", f.svg_x(tip.x_m)) + "\" y2=\"" + fmt("%.2f", f.svg_y(tip.y_m)) +
           "\" stroke=\"white\" stroke-width=\"" + fmt("%.2f", 0.5 * size_m) + "\" stroke-linecap=\"round\"/>\n" +
           circle(f, p.position(), size_m, colour, "white", 0.35 * size_m);
}

// Text at SVG coordinates (metres from the frame's top-left corner).
std::string svg_text(double x, double y, double size, const std::string& text, const std::string& anchor = "start") {
    return "<text x=\"" + fmt("%.2f", x) + "\" y=\"" + fmt("%.2f", y) + "\" font-size=\"" + fmt("%.2f", size) +
           "\" text-anchor=\"" + anchor + "\" fill=\"white\" stroke=\"rgba(0,0,0,0.6)\" stroke-width=\"" +
           fmt("%.2f", size * 0.12) + "\" paint-order=\"stroke\">" + escape(text) + "</text>\n";
}

// The round length (1, 2, 2.5 or 5 times a power of ten) at most `limit_m`.
double round_length_m(double limit_m) {
    const double decade = std::pow(10.0, std::floor(std::log10(limit_m)));
    double best = decade;
    for (double factor : {2.0, 2.5, 5.0})
        if (factor * decade <= limit_m) best = factor * decade;
    return best;
}

std::string length_label(double length_m) {
    return length_m >= 1000.0 ? fmt("%g km", length_m / 1000.0) : fmt("%g m", length_m);
}

// The band under a map that holds its scale bar and north arrow, so that
// neither covers the site: its height, in the map's units.
constexpr double kBandUnits = 10.0;

// Dark text on the band's white.
std::string band_text(double x, double y, double size, const std::string& text, const std::string& anchor = "start") {
    return "<text x=\"" + fmt("%.2f", x) + "\" y=\"" + fmt("%.2f", y) + "\" font-size=\"" + fmt("%.2f", size) +
           "\" text-anchor=\"" + anchor + "\" fill=\"#222\">" + escape(text) + "</text>\n";
}

// A scale bar of a round length about a fifth of the frame, at the band's
// left.
std::string scale_bar(const Frame& f) {
    const double bar_m = round_length_m(0.22 * f.width_m());
    const double unit = f.width_m() / 100.0;
    const double x0 = 3.0 * unit, y0 = f.height_m() + 6.5 * unit;
    std::string out;
    for (int i = 0; i < 5; ++i)
        out += "<rect x=\"" + fmt("%.2f", x0 + i * bar_m / 5.0) + "\" y=\"" + fmt("%.2f", y0 - 0.5 * unit) +
               "\" width=\"" + fmt("%.2f", bar_m / 5.0) + "\" height=\"" + fmt("%.2f", unit) + "\" fill=\"" +
               (i % 2 ? "white" : "#222") + "\" stroke=\"#222\" stroke-width=\"" + fmt("%.2f", 0.15 * unit) + "\"/>\n";
    out += band_text(x0, y0 - 1.4 * unit, 2.2 * unit, "0");
    out += band_text(x0 + bar_m, y0 - 1.4 * unit, 2.2 * unit, length_label(bar_m), "end");
    return out;
}

// Pointing to true north, at the band's right: turned clockwise by its
// bearing on the grid, with a thin line for the grid's north (GN) when they
// differ.
std::string north_arrow(const Frame& f, double north_deg) {
    const double unit = f.width_m() / 100.0;
    const double cx = f.width_m() - 5.0 * unit, top = f.height_m() - 0.3 * unit, cy = top + 5.3 * unit;
    std::string grid;
    if (std::fabs(north_deg) > 0.05)
        grid = "<line x1=\"" + fmt("%.2f", cx) + "\" y1=\"" + fmt("%.2f", cy) + "\" x2=\"" + fmt("%.2f", cx) +
               "\" y2=\"" + fmt("%.2f", top + 1.0 * unit) + "\" stroke=\"#999\" stroke-width=\"" +
               fmt("%.2f", 0.15 * unit) + "\"/>\n" + band_text(cx - 4.0 * unit, cy + 0.8 * unit, 1.8 * unit, "GN", "end");
    return grid + "<g transform=\"rotate(" + fmt("%.2f", north_deg) + " " + fmt("%.2f", cx) + " " + fmt("%.2f", cy) +
           ")\"><polygon points=\"" + fmt("%.2f", cx) + "," + fmt("%.2f", top + 2.5 * unit) + " " +
           fmt("%.2f", cx - 1.6 * unit) + "," + fmt("%.2f", top + 8.0 * unit) + " " + fmt("%.2f", cx) + "," +
           fmt("%.2f", top + 6.6 * unit) + " " + fmt("%.2f", cx + 1.6 * unit) + "," + fmt("%.2f", top + 8.0 * unit) +
           "\" fill=\"#222\" stroke=\"#222\" stroke-width=\"" + fmt("%.2f", 0.2 * unit) + "\"/>\n" +
           band_text(cx, top + 2.0 * unit, 2.6 * unit, "N", "middle") + "</g>\n";
}

}  // namespace

std::optional<SiteImage> site_image(const Scene& scene, const ReportImage& image) {
    const double mpp = scene.site.calibration.metres_per_pixel();
    if (image.bytes.empty() || !image.check.ok() || !std::isfinite(mpp) || mpp <= 0.0) return std::nullopt;
    // The corners of the whole image as the file holds it: the embedded copy
    // may be smaller, and is stretched over the same rectangle.
    const ImageSize size = image.check.size;
    const Vec2 top_left = world_from_image_pixel(scene.site.calibration, 0.0, 0.0);
    const Vec2 bottom_right = world_from_image_pixel(scene.site.calibration, size.width_px, size.height_px);
    const Frame extent{top_left.x_m, bottom_right.x_m, bottom_right.y_m, top_left.y_m};
    if (!(extent.width_m() > 0.0 && extent.height_m() > 0.0) || !std::isfinite(extent.width_m()) ||
        !std::isfinite(extent.height_m()))
        return std::nullopt;
    return SiteImage{"data:" + image.mime_type + ";base64," + base64(image.bytes), extent};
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
                for (const Pose& p : path_points(s.path, 0.0)) take(p);
    for (const EntryExitPair& p : scene.pairs) {
        take(p.entry);
        take(p.exit);
    }
    for (const DumpPoint& d : scene.dumps) take(d.pose);
    if (!std::isfinite(f.min_x_m)) return {-100.0, 100.0, -100.0, 100.0};
    const double margin_m = 20.0;
    return {f.min_x_m - margin_m, f.max_x_m + margin_m, f.min_y_m - margin_m, f.max_y_m + margin_m};
}

std::string site_image_defs(const SiteImage& image, const Frame& frame) {
    return "<svg width=\"0\" height=\"0\" style=\"position:absolute\"><defs><image id=\"site-image\" href=\"" +
           image.data_uri + "\" x=\"" + fmt("%.3f", frame.svg_x(image.extent.min_x_m)) + "\" y=\"" +
           fmt("%.3f", frame.svg_y(image.extent.max_y_m)) + "\" width=\"" + fmt("%.3f", image.extent.width_m()) +
           "\" height=\"" + fmt("%.3f", image.extent.height_m()) + "\" preserveAspectRatio=\"none\"/></defs></svg>\n";
}

std::string polygon_points(const Polygon& outline, const Frame& f) {
    std::string out;
    for (const Vec2& v : outline) {
        if (!out.empty()) out += ' ';
        out += fmt("%.2f", f.svg_x(v.x_m)) + "," + fmt("%.2f", f.svg_y(v.y_m));
    }
    return out;
}

const char* barrier_fill(BarrierKind kind) {
    switch (kind) {
        case BarrierKind::Building: return "150,170,205";
        case BarrierKind::Stockpile: return "215,140,80";
        case BarrierKind::Berm: return "200,175,120";
        case BarrierKind::Other: break;
    }
    return "215,120,200";
}

// The boundary dashed, each barrier filled and hatched in its kind's colour and
// named, as the canvas draws them.
std::string outlines_svg(const Scene& scene, const Frame& f, double unit, Variant variant) {
    // Each map is its own SVG in one page: ids must differ between them.
    const std::string hatch = variant == Variant::Turntable ? "hatch-turntable" : "hatch-reverse";
    std::string out;
    if (scene.site.boundary) {
        out += "<polygon points=\"" + polygon_points(*scene.site.boundary, f) +
               "\" fill=\"none\" stroke=\"#ffd65a\" stroke-width=\"" + fmt("%.2f", 0.4 * unit) +
               "\" stroke-dasharray=\"" + fmt("%.2f", 1.5 * unit) + " " + fmt("%.2f", 1.5 * unit) + "\"/>\n";
    }
    if (scene.barriers.empty()) return out;
    const std::string step = fmt("%.2f", 1.2 * unit);
    out += "<defs><pattern id=\"" + hatch + "\" patternUnits=\"userSpaceOnUse\" width=\"" + step + "\" height=\"" +
           step + "\" patternTransform=\"rotate(45)\"><line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"" + step +
           "\" stroke=\"rgba(20,20,20,0.55)\" stroke-width=\"" + fmt("%.2f", 0.25 * unit) + "\"/></pattern></defs>\n";
    for (const Barrier& b : scene.barriers) {
        const std::string points = polygon_points(b.vertices, f);
        const std::string rgb = barrier_fill(b.kind);
        out += "<polygon points=\"" + points + "\" fill=\"rgba(" + rgb + ",0.55)\" stroke=\"rgb(" + rgb +
               ")\" stroke-width=\"" + fmt("%.2f", 0.3 * unit) + "\"/>\n";
        out += "<polygon points=\"" + points + "\" fill=\"url(#" + hatch + ")\" stroke=\"none\"/>\n";
    }
    return out;
}

// The ground the variant needs about each dump, hatched across the barriers'
// hatch (the other diagonal) in a blue that reads on pale ground and dark,
// its edge dashed, and the radius it is measured within as a faint ring.
std::string ground_svg(const GroundFreed& ground, const Frame& f, double unit, Variant variant) {
    const std::string id = variant == Variant::Turntable ? "ground-turntable" : "ground-reverse";
    const std::string step = fmt("%.2f", 1.0 * unit);
    std::string out = "<defs><pattern id=\"" + id + "\" patternUnits=\"userSpaceOnUse\" width=\"" + step +
                      "\" height=\"" + step + "\" patternTransform=\"rotate(-45)\"><line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"" +
                      step + "\" stroke=\"rgba(25,105,210,0.85)\" stroke-width=\"" + fmt("%.2f", 0.2 * unit) +
                      "\"/></pattern></defs>\n";
    for (const DumpGround& d : ground.dumps) {
        if (!d.measured()) continue;
        out += circle(f, d.within.centre, d.within.radius_m, "none", "rgba(25,105,210,0.45)", 0.15 * unit);
        const VariantGround& g = variant == Variant::Turntable ? d.turntable : d.reverse;
        // One path of every outline, filled even-odd, so that holes stay open.
        std::string path;
        for (const Polygon& outline : g.outlines) {
            for (std::size_t i = 0; i < outline.size(); ++i)
                path += (i == 0 ? "M" : "L") + fmt("%.2f", f.svg_x(outline[i].x_m)) + "," + fmt("%.2f", f.svg_y(outline[i].y_m));
            path += "Z";
        }
        if (path.empty()) continue;
        out += "<path d=\"" + path + "\" fill=\"rgba(25,105,210,0.16)\" fill-rule=\"evenodd\" stroke=\"none\"/>\n";
        out += "<path d=\"" + path + "\" fill=\"url(#" + id + ")\" fill-rule=\"evenodd\" stroke=\"rgba(25,105,210,0.9)\" stroke-width=\"" +
               fmt("%.2f", 0.15 * unit) + "\" stroke-dasharray=\"" + fmt("%.2f", 0.6 * unit) + " " + fmt("%.2f", 0.4 * unit) +
               "\"/>\n";
    }
    return out;
}

// Red rings where a variant's body comes nearer an obstacle than the margin.
std::string conflicts_svg(const Solution& solution, const Frame& f, double unit, Variant variant) {
    std::string out;
    for (const RouteResult& r : solution.routes) {
        const VariantResult& v = variant == Variant::Turntable ? r.turntable : r.reverse;
        for (const Conflict& c : v.clearance.conflicts) {
            out += circle(f, c.at, 1.4 * unit, "none", "#ff463c", 0.45 * unit);
            out += svg_text(f.svg_x(c.at.x_m) + 1.8 * unit, f.svg_y(c.at.y_m) - 1.8 * unit, 2.0 * unit,
                            c.obstacle_name + (c.overlapping ? ": overlaps" : " " + fmt("%.2f", c.clearance_m) + " m"));
        }
    }
    return out;
}

// Each crossing of the variant's routes a ring with its angle, red when below
// the rule; each shared stretch marked at its ends.
std::string crossings_svg(const Solution& solution, const Frame& f, double unit, Variant variant) {
    const RouteCrossings& c = solution.crossings(variant == Variant::Turntable ? CrossingVariant::Turntable
                                                                                : CrossingVariant::Reverse);
    std::string out;
    for (std::size_t k = 0; k < listed_of(c.crossings.size(), kCrossingsListed); ++k) {
        const RouteCrossing& x = c.crossings[k];
        const char* colour = x.flagged ? "#ff463c" : "#ffd54f";
        out += circle(f, x.at, 1.2 * unit, "rgba(0,0,0,0.35)", colour, 0.4 * unit);
        out += "<text x=\"" + fmt("%.2f", f.svg_x(x.at.x_m) + 1.7 * unit) + "\" y=\"" +
               fmt("%.2f", f.svg_y(x.at.y_m) + 0.7 * unit) + "\" font-size=\"" + fmt("%.2f", 2.0 * unit) +
               "\" fill=\"" + colour + "\">" + (x.touching ? std::string("touch") : fmt("%.0f", x.angle_deg) + "&#176;") +
               "</text>\n";
    }
    for (std::size_t k = 0; k < listed_of(c.shared.size(), kCrossingsListed); ++k) {
        const SharedStretch& s = c.shared[k];
        out += "<line x1=\"" + fmt("%.2f", f.svg_x(s.from.x_m)) + "\" y1=\"" + fmt("%.2f", f.svg_y(s.from.y_m)) +
               "\" x2=\"" + fmt("%.2f", f.svg_x(s.to.x_m)) + "\" y2=\"" + fmt("%.2f", f.svg_y(s.to.y_m)) +
               "\" stroke=\"#ff463c\" stroke-width=\"" + fmt("%.2f", 0.3 * unit) + "\" stroke-dasharray=\"" +
               fmt("%.2f", 0.8 * unit) + "\"/>\n";
    }
    return out;
}

// The map of one variant: the site, every route's path in its colour (reverse
// gear dashed), the directed points, the turntables to scale.
std::string map_svg(const Scene& scene, const Solution& solution, bool with_image, const Frame& frame, Variant variant,
                    const GroundFreed* ground) {
    const double unit = frame.width_m() / 100.0;
    // The site, and under it the band of the scale bar and north arrow.
    std::string out = "<svg class=\"map\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " +
                      fmt("%.2f", frame.width_m()) + " " + fmt("%.2f", frame.height_m() + kBandUnits * unit) +
                      "\" font-family=\"DejaVu Sans, sans-serif\">\n";
    if (with_image) {
        out += "<use href=\"#site-image\"/>\n";
    } else {
        out += "<rect x=\"0\" y=\"0\" width=\"" + fmt("%.2f", frame.width_m()) + "\" height=\"" +
               fmt("%.2f", frame.height_m()) + "\" fill=\"#2b303b\"/>\n";
    }
    out += outlines_svg(scene, frame, unit, variant);
    if (ground) out += ground_svg(*ground, frame, unit, variant);
    if (variant == Variant::Turntable)
        for (const DumpPoint& d : scene.dumps)
            out += circle(frame, d.pose.position(), 0.5 * scene.turntable.diameter_m, "rgba(40,50,70,0.55)", "white",
                          0.3 * unit);
    const double stroke_m = 0.55 * unit;
    for (size_t i = 0; i < solution.routes.size(); ++i) {
        const RouteResult& r = solution.routes[i];
        const VariantResult& v = variant == Variant::Turntable ? r.turntable : r.reverse;
        const std::string colour = css_colour(route_colour(static_cast<int>(i)));
        for (const Section& s : v.sections) {
            out += "<polyline points=\"" + points_attr(s.path, frame) + "\" fill=\"none\" stroke=\"" + colour +
                   "\" stroke-width=\"" + fmt("%.2f", stroke_m) + "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"";
            if (s.gear == Gear::Reverse)
                out += " stroke-dasharray=\"" + fmt("%.2f", 1.6 * unit) + " " + fmt("%.2f", unit) + "\"";
            out += "/>\n";
        }
        if (variant == Variant::Reverse && r.reverse.solved())
            out += pose_marker(frame, v.reverse_point, colour, 0.9 * unit);
    }
    // Colours repeat past the palette: each route's number on its inbound leg.
    if (solution.routes.size() > static_cast<std::size_t>(kRoutePaletteSize)) {
        for (size_t i = 0; i < solution.routes.size(); ++i) {
            const RouteResult& r = solution.routes[i];
            const std::optional<Pose> at = route_tag_pose(variant == Variant::Turntable ? r.turntable : r.reverse);
            if (!at) continue;
            out += route_number(frame, at->position(), css_colour(route_colour(static_cast<int>(i))), unit, i + 1);
        }
    }
    for (const EntryExitPair& p : scene.pairs) {
        out += pose_marker(frame, p.entry, "#4fc3f7", 1.1 * unit);
        out += pose_marker(frame, p.exit, "#ff8a65", 1.1 * unit);
        out += svg_text(frame.svg_x(p.entry.x_m) + 2.0 * unit, frame.svg_y(p.entry.y_m) + 3.5 * unit, 2.4 * unit,
                        p.name);
    }
    for (const DumpPoint& d : scene.dumps) {
        out += pose_marker(frame, d.pose, "#f5f5f5", 1.1 * unit);
        out += svg_text(frame.svg_x(d.pose.x_m) + 2.0 * unit, frame.svg_y(d.pose.y_m) - 1.8 * unit, 2.4 * unit, d.name);
    }
    out += conflicts_svg(solution, frame, unit, variant);
    out += crossings_svg(solution, frame, unit, variant);
    // Over whatever of the image or the paths reaches below the frame.
    out += "<rect x=\"0\" y=\"" + fmt("%.2f", frame.height_m()) + "\" width=\"" + fmt("%.2f", frame.width_m()) +
           "\" height=\"" + fmt("%.2f", kBandUnits * unit) + "\" fill=\"white\"/>\n";
    out += scale_bar(frame) + north_arrow(frame, scene.site.north_deg) + "</svg>\n";
    return out;
}

}  // namespace haulpath::html
