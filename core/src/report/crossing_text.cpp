#include "haulpath/report/crossing_text.h"

#include "report_text.h"

namespace haulpath {
namespace {

using namespace report_text;

constexpr int kAngleDecimals = 1;
constexpr int kGapDecimals = 2;

// "West -> Front outbound", with ", reversing" when its truck reverses there.
std::string route_section(const Solution& solution, CrossingVariant variant, int route, int section) {
    const RouteResult& r = solution.routes[route];
    const VariantResult& v = r.variant(variant);
    std::string text = route_label(r);
    if (section >= 0 && section < static_cast<int>(v.sections.size())) {
        text += std::string(" ") + section_name(v.sections[section].kind);
        if (v.sections[section].gear == Gear::Reverse) text += ", reversing";
    }
    return text;
}

std::string point(Vec2 p) { return "(" + fixed(p.x_m, kLengthDecimals) + ", " + fixed(p.y_m, kLengthDecimals) + ")"; }

std::string counted(int count, const char* one, const char* many) {
    return std::to_string(count) + " " + (count == 1 ? one : many);
}

}  // namespace

std::string crossings_summary(const RouteCrossings& c) {
    if (!c.found()) return c.not_found;
    std::string text = counted(static_cast<int>(c.crossings.size()), "crossing", "crossings");
    if (!c.crossings.empty()) text += ", " + std::to_string(c.flagged) + " below " + shortest(c.min_angle_deg) + " degrees";
    text += "; " + counted(static_cast<int>(c.shared.size()), "shared stretch", "shared stretches");
    if (c.side_by_side > 0) text += " (" + std::to_string(c.side_by_side) + " side by side)";
    return text;
}

std::string unlisted_words(const RouteCrossings& c, std::size_t cap) {
    const std::size_t crossings = c.crossings.size(), shared = c.shared.size();
    if (crossings <= cap && shared <= cap) return "";
    const auto part = [&](std::size_t count, const char* one, const char* many) {
        return count <= cap ? counted(static_cast<int>(count), one, many)
                            : std::to_string(cap) + " of " + std::to_string(count) + " " + many;
    };
    return part(crossings, "crossing", "crossings") + " and " + part(shared, "shared stretch", "shared stretches") +
           " are listed, the first by route";
}

std::string crossing_line(const Solution& solution, CrossingVariant variant, const RouteCrossing& c) {
    std::string text = route_section(solution, variant, c.route_a, c.section_a) + " x " +
                       route_section(solution, variant, c.route_b, c.section_b) + ": ";
    text += c.touching ? std::string("touching") : fixed(c.angle_deg, kAngleDecimals) + " degrees";
    if (c.flagged) text += " (below " + shortest(solution.crossings(variant).min_angle_deg) + ")";
    return text + " at " + point(c.at + solution.origin);
}

std::string shared_line(const Solution& solution, CrossingVariant variant, const SharedStretch& s) {
    std::string text = route_section(solution, variant, s.route_a, s.section_a) + " and " +
                       route_section(solution, variant, s.route_b, s.section_b) + ": ";
    text += s.side_by_side ? "side by side for " + fixed(s.length_m(), kLengthDecimals) + " m, " +
                                 fixed(s.gap_m, kGapDecimals) + " m apart"
                           : "one path for " + fixed(s.length_m(), kLengthDecimals) + " m";
    text += s.same_direction ? ", driven the same way" : ", driven opposite ways";
    return text + ", from " + point(s.from + solution.origin) + " to " + point(s.to + solution.origin);
}

}  // namespace haulpath
