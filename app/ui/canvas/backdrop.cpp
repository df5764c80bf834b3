#include "canvas/backdrop.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "widgets/colours.h"
#include "canvas/route_numbers.h"
#include "haulpath/report/chart_axis.h"

namespace haulpath::ui {

namespace {

constexpr float kMarginPx = 16.0f;
constexpr double kGridMajorMinPx = 90.0;
constexpr double kScaleBarMaxPx = 160.0;
// More grid lines than any screen needs at the steps above (one in 12 px or
// more): a bound that holds whatever the viewport.
constexpr double kMaxGridLines = 2000.0;

std::string lengthLabel(double length_m) {
    char text[32];
    if (std::fabs(length_m) >= 1000.0) {
        std::snprintf(text, sizeof text, "%g km", length_m / 1000.0);
    } else {
        std::snprintf(text, sizeof text, "%g m", length_m);
    }
    return text;
}

// A grid line's coordinate: as a length near zero, and in whole metres (with
// the decimals the lines' spacing needs) in a survey grid's millions, where
// kilometres to a few figures would name two lines alike.
std::string coordinateLabel(double at_m, double spacing_m) {
    if (std::fabs(at_m) < 1e5) return lengthLabel(at_m);
    const int decimals = spacing_m >= 1.0 ? 0 : std::min(6, static_cast<int>(std::ceil(-std::log10(spacing_m))));
    char text[48];
    std::snprintf(text, sizeof text, "%.*f m", decimals, at_m);
    return text;
}

}  // namespace

void drawLabel(ImDrawList* draw, ImVec2 at_px, ImU32 colour, const char* text) {
    for (const ImVec2 d : {ImVec2(-1, 0), ImVec2(1, 0), ImVec2(0, -1), ImVec2(0, 1)}) {
        draw->AddText(ImVec2(at_px.x + d.x, at_px.y + d.y), colours::kHalo, text);
    }
    draw->AddText(at_px, colour, text);
}

void drawSiteImage(ImDrawList* draw, const View& view, const SiteImage& image, const Calibration& calibration) {
    if (!image.texture) return;
    const ScreenPoint a = view.worldToScreenExact(world_from_image_pixel(calibration, 0.0, 0.0));
    const ScreenPoint b = view.worldToScreenExact(world_from_image_pixel(calibration, image.width_px, image.height_px));
    if (!(b.x_px > a.x_px && b.y_px > a.y_px)) return;
    // Only the part in the viewport, its texture coordinates cut to match: at
    // a close zoom the whole image would be a quad far wider than float
    // vertices and the rasteriser hold precisely.
    const double x0 = std::max(a.x_px, static_cast<double>(view.origin().x));
    const double y0 = std::max(a.y_px, static_cast<double>(view.origin().y));
    const double x1 = std::min(b.x_px, static_cast<double>(view.origin().x + view.size().x));
    const double y1 = std::min(b.y_px, static_cast<double>(view.origin().y + view.size().y));
    if (x1 <= x0 || y1 <= y0) return;
    const auto u = [&](double x) { return static_cast<float>((x - a.x_px) / (b.x_px - a.x_px)); };
    const auto v = [&](double y) { return static_cast<float>((y - a.y_px) / (b.y_px - a.y_px)); };
    draw->AddImage(image.texture, ImVec2(static_cast<float>(x0), static_cast<float>(y0)),
                   ImVec2(static_cast<float>(x1), static_cast<float>(y1)), ImVec2(u(x0), v(y0)), ImVec2(u(x1), v(y1)));
}

// Minor lines at a fifth of the major step, when they stay 12 px apart.
double gridStepM(const View& view) {
    const double major_m = nice_step(view.metresFromPixels(kGridMajorMinPx) * 2.2);
    const double minor_m = major_m / 5.0;
    return view.pixelsFromMetres(minor_m) >= 12.0 ? minor_m : major_m;
}

void drawGrid(ImDrawList* draw, const View& view, Vec2 origin_m) {
    const ImVec2 lo = view.origin();
    const ImVec2 hi(lo.x + view.size().x, lo.y + view.size().y);
    const double major_m = nice_step(view.metresFromPixels(kGridMajorMinPx) * 2.2);
    const double minor_m = major_m / 5.0;
    const double step_m = gridStepM(view);
    const bool draw_minor = step_m < major_m;
    // The lines are the grid's (the scene holds positions less its origin).
    const Vec2 world_lo = view.screenToWorld(ImVec2(lo.x, hi.y)) + origin_m;
    const Vec2 world_hi = view.screenToWorld(ImVec2(hi.x, lo.y)) + origin_m;
    // Lines by index, not by adding steps, so far from the origin every line
    // stays on its multiple and the count is known before drawing.
    const auto lines = [&](double from_m, double to_m, auto&& line) {
        const double first = std::floor(from_m / step_m), last = std::floor(to_m / step_m);
        if (!(last - first <= kMaxGridLines)) return;
        for (double i = first; i <= last; ++i) line(i * step_m, !draw_minor || std::fmod(i, 5.0) == 0.0);
    };
    lines(world_lo.x_m, world_hi.x_m, [&](double x_m, bool major) {
        const float x_px = view.worldToScreen({x_m - origin_m.x_m, 0.0}).x;
        draw->AddLine(ImVec2(x_px, lo.y), ImVec2(x_px, hi.y), major ? colours::kGridMajor : colours::kGridMinor);
        if (major) {
            const std::string label = coordinateLabel(std::round(x_m / minor_m) * minor_m, minor_m);
            draw->AddText(ImVec2(x_px + 4.0f, hi.y - 20.0f), colours::kGridLabel, label.c_str());
        }
    });
    lines(world_lo.y_m, world_hi.y_m, [&](double y_m, bool major) {
        const float y_px = view.worldToScreen({0.0, y_m - origin_m.y_m}).y;
        draw->AddLine(ImVec2(lo.x, y_px), ImVec2(hi.x, y_px), major ? colours::kGridMajor : colours::kGridMinor);
        if (major) {
            const std::string label = coordinateLabel(std::round(y_m / minor_m) * minor_m, minor_m);
            draw->AddText(ImVec2(lo.x + 6.0f, y_px - 18.0f), colours::kGridLabel, label.c_str());
        }
    });
}

void drawScaleBar(ImDrawList* draw, const View& view) {
    const double length_m = nice_step(view.metresFromPixels(kScaleBarMaxPx));
    const float length_px = static_cast<float>(view.pixelsFromMetres(length_m));
    const ImVec2 base(view.origin().x + kMarginPx + 50.0f, view.origin().y + view.size().y - kMarginPx - 30.0f);
    const float height_px = 7.0f;
    draw->AddRectFilled(ImVec2(base.x - 6, base.y - 24), ImVec2(base.x + length_px + 40, base.y + height_px + 6),
                        colours::kPanelShade, 4.0f);
    constexpr int kParts = 4;
    for (int i = 0; i < kParts; ++i) {
        const float x0 = base.x + length_px * i / kParts, x1 = base.x + length_px * (i + 1) / kParts;
        draw->AddRectFilled(ImVec2(x0, base.y), ImVec2(x1, base.y + height_px),
                            i % 2 == 0 ? IM_COL32(240, 240, 240, 255) : IM_COL32(30, 30, 30, 255));
    }
    draw->AddRect(ImVec2(base.x, base.y), ImVec2(base.x + length_px, base.y + height_px), IM_COL32(240, 240, 240, 255));
    draw->AddText(ImVec2(base.x - 2.0f, base.y - 20.0f), colours::kText, "0");
    const std::string label = lengthLabel(length_m);
    draw->AddText(ImVec2(base.x + length_px - 8.0f, base.y - 20.0f), colours::kText, label.c_str());
}

void drawNorthArrow(ImDrawList* draw, const View& view, double north_deg) {
    const ImVec2 centre(view.origin().x + view.size().x - kMarginPx - 26.0f, view.origin().y + kMarginPx + 40.0f);
    draw->AddCircleFilled(centre, 26.0f, colours::kPanelShade, 32);
    // Offsets from the centre, for an arrow pointing up, turned clockwise on
    // the screen (y down) by the bearing of true north.
    const double a = north_deg * kPi / 180.0;
    const float c = static_cast<float>(std::cos(a)), s = static_cast<float>(std::sin(a));
    const auto at = [&](float dx, float dy) { return ImVec2(centre.x + dx * c - dy * s, centre.y + dx * s + dy * c); };
    const bool turned = std::fabs(north_deg) > 0.05;
    if (turned) {
        draw->AddLine(centre, ImVec2(centre.x, centre.y - 22.0f), colours::kTextDim, 1.0f);
        const ImVec2 gn = ImGui::CalcTextSize("GN");
        draw->AddText(ImVec2(centre.x - 0.5f * gn.x, centre.y + 26.0f), colours::kTextDim, "GN");
    }
    draw->AddTriangleFilled(at(0.0f, -18.0f), at(-8.0f, 14.0f), at(0.0f, 6.0f), IM_COL32(240, 240, 240, 255));
    draw->AddTriangleFilled(at(0.0f, -18.0f), at(0.0f, 6.0f), at(8.0f, 14.0f), IM_COL32(150, 155, 165, 255));
    const ImVec2 text_size = ImGui::CalcTextSize("N");
    const ImVec2 label = at(0.0f, -26.0f - 0.5f * text_size.y);
    draw->AddText(ImVec2(label.x - 0.5f * text_size.x, label.y - 0.5f * text_size.y), colours::kText, "N");
}

// The most of the canvas's height the legend may cover.
constexpr float kLegendMaxShare = 0.45f;

void drawLegend(ImDrawList* draw, const View& view, const Solution& solution, const std::vector<int>& colour_of_route,
                VariantShown shown, bool numbers) {
    const float line_h = ImGui::GetTextLineHeight() + 4.0f;
    // A canvas too small for the legend keeps the map; the results name the routes.
    if (view.size().y * kLegendMaxShare < 2.0f * line_h) return;
    const ImVec2 at(view.origin().x + kMarginPx, view.origin().y + kMarginPx);
    // The line styles of the variants shown, and the crossing rings when the
    // variants shown have any.
    const bool turntable = shown != VariantShown::Reverse, reverse = shown != VariantShown::Turntable;
    const auto any_crossing = [&](bool flagged) {
        for (const RouteCrossings* c : {turntable ? &solution.turntable_crossings : nullptr,
                                        reverse ? &solution.reverse_crossings : nullptr}) {
            if (!c) continue;
            for (const RouteCrossing& x : c->crossings)
                if (x.flagged == flagged) return true;
        }
        return false;
    };
    const bool flagged_rings = any_crossing(true), other_rings = any_crossing(false);
    char flagged_label[48], other_label[48];
    std::snprintf(flagged_label, sizeof flagged_label, "crossing below %.0f\xc2\xb0", solution.turntable_crossings.min_angle_deg);
    std::snprintf(other_label, sizeof other_label, "crossing at %.0f\xc2\xb0 or more", solution.turntable_crossings.min_angle_deg);
    // The legend keeps to the upper part of the canvas. Short of room it
    // leaves out the line styles first, then counts the routes it has no room
    // for on one line (the results list them all).
    const int room = static_cast<int>(kLegendMaxShare * view.size().y / line_h);
    const int routes = static_cast<int>(solution.routes.size());
    const int all_styles = (turntable ? 1 : 0) + (reverse ? 2 : 0) + (flagged_rings ? 1 : 0) + (other_rings ? 1 : 0);
    const bool styles = routes + all_styles <= room;
    const int style_rows = styles ? all_styles : 0;
    const int listed = styles || routes <= room ? routes : std::max(0, room - 1);
    char more[64];
    std::snprintf(more, sizeof more, "+ %d more routes (see the results)", routes - listed);
    const int rows = listed + (listed < routes ? 1 : 0) + style_rows;
    float width_px = 210.0f;
    for (int i = 0; i < listed; ++i) {
        const auto& route = solution.routes[i];
        width_px = std::max(width_px, 48.0f + ImGui::CalcTextSize((route.pair + "  \xe2\x86\x92  " + route.dump).c_str()).x + 16.0f);
    }
    if (listed < routes) width_px = std::max(width_px, ImGui::CalcTextSize(more).x + 16.0f);
    draw->AddRectFilled(ImVec2(at.x - 8, at.y - 6), ImVec2(at.x + width_px, at.y + rows * line_h + 4),
                        colours::kPanelShade, 5.0f);
    float y = at.y;
    for (int i = 0; i < listed; ++i) {
        const auto& route = solution.routes[i];
        const ImU32 colour = colours::route(colour_of_route[i]);
        draw->AddLine(ImVec2(at.x, y + 0.5f * line_h), ImVec2(at.x + 32, y + 0.5f * line_h), colour, 3.0f);
        if (numbers) drawRouteNumber(draw, ImVec2(at.x + 16, y + 0.5f * line_h), colour, i + 1);
        draw->AddText(ImVec2(at.x + 42, y), colours::kText, (route.pair + "  \xe2\x86\x92  " + route.dump).c_str());
        y += line_h;
    }
    if (listed < routes) {
        draw->AddText(ImVec2(at.x, y), colours::kTextDim, more);
        y += line_h;
    }
    const auto sample_line = [&](const char* label, float on_px, float off_px) {
        const float mid = y + 0.5f * line_h;
        for (float x = 0; x < 32.0f; x += on_px + off_px) {
            draw->AddLine(ImVec2(at.x + x, mid), ImVec2(at.x + std::min(x + on_px, 32.0f), mid), colours::kTextDim,
                          2.5f);
        }
        draw->AddText(ImVec2(at.x + 42, y), colours::kTextDim, label);
        y += line_h;
    };
    if (!styles) return;
    if (turntable) sample_line("with turntable", 32.0f, 0.0f);
    if (reverse) {
        sample_line("reversing in", 11.0f, 7.0f);
        sample_line("in reverse gear", 3.0f, 4.0f);
    }
    const auto ring = [&](const char* label, ImU32 colour) {
        const ImVec2 c(at.x + 16.0f, y + 0.5f * line_h);
        draw->AddCircle(c, 6.0f, colour, 16, 2.0f);
        draw->AddText(ImVec2(at.x + 42, y), colours::kTextDim, label);
        y += line_h;
    };
    if (flagged_rings) ring(flagged_label, colours::kCrossingFlagged);
    if (other_rings) ring(other_label, colours::kCrossingAccepted);
}

}  // namespace haulpath::ui
