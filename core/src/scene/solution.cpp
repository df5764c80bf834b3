#include "haulpath/scene/solution.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "haulpath/site/body.h"

namespace haulpath {

const char* section_name(SectionKind kind) {
    switch (kind) {
        case SectionKind::Inbound: return "inbound";
        case SectionKind::Reverse: return "reverse";
        case SectionKind::Outbound: break;
    }
    return "outbound";
}

TripPlace VariantResult::place_at(double along_m) const {
    for (std::size_t s = 0; s < sections.size(); ++s) {
        const double length_m = sections[s].path.length_m();
        if (along_m <= length_m || s + 1 == sections.size()) return {static_cast<int>(s), std::min(along_m, length_m)};
        along_m -= length_m;
    }
    return {};
}

Pose VariantResult::pose_at(double along_m) const {
    for (const Section& s : sections) {
        if (along_m <= s.path.length_m()) return s.path.pose_at(along_m);
        along_m -= s.path.length_m();
    }
    return sections.empty() ? Pose{} : sections.back().path.end_pose();
}

double VariantResult::section_start_m(int section) const {
    double start_m = 0.0;
    for (int s = 0; s < section && s < static_cast<int>(sections.size()); ++s) start_m += sections[s].path.length_m();
    return start_m;
}

const char* crossing_variant_words(CrossingVariant variant) {
    return variant == CrossingVariant::Turntable ? "with a turntable" : "reversing";
}

std::string planning_text(const VariantPlanning& planning) {
    switch (planning.status) {
        case PlanStatus::Direct: return "direct";
        case PlanStatus::Planned: {
            const int n = planning.via_count();
            const std::string moved = planning.reverse_point_moved ? ", reverse point moved" : "";
            if (n == 0) return "planned" + (moved.empty() ? std::string(", another word") : moved);
            return "planned, " + std::to_string(n) + (n == 1 ? " via-point" : " via-points") + moved;
        }
        case PlanStatus::NoPath: break;
    }
    return "no clear path";
}

TurntableFit turntable_fit(const TruckParams& truck, const TurntableParams& turntable) {
    return {body_reach_m(body_shape(truck)), 0.5 * turntable.diameter_m};
}

std::string annual_coverage(const AnnualSaving& annual) {
    const auto routes = [](int n) { return std::to_string(n) + (n == 1 ? " route" : " routes"); };
    if (annual.routes_total == 0) return "over no route: the project has none";
    if (annual.routes_counted == 0) return "over no route: none has a saving";
    if (annual.routes_counted == annual.routes_total)
        return annual.routes_total == 1 ? "over its one route" : "over all " + routes(annual.routes_total);
    const int left = annual.routes_total - annual.routes_counted;
    char trips[32];
    std::snprintf(trips, sizeof trips, "%.0f", annual.trips_not_counted);
    return "over " + std::to_string(annual.routes_counted) + " of " + routes(annual.routes_total) + " (" +
           std::to_string(left) + " left out: " + (left == 1 ? "its " : "their ") + trips +
           " trips a year are not counted)";
}

}  // namespace haulpath
