#include "haulpath/report/route_tags.h"

#include <algorithm>

#include "haulpath/report/route_palette.h"

namespace haulpath {

bool route_colours_repeat(const std::vector<int>& colour_indices) {
    std::vector<bool> seen(kRoutePaletteSize, false);
    for (int index : colour_indices) {
        const int colour = ((index % kRoutePaletteSize) + kRoutePaletteSize) % kRoutePaletteSize;
        if (seen[colour]) return true;
        seen[colour] = true;
    }
    return false;
}

std::optional<Pose> route_tag_pose(const VariantResult& variant) {
    if (variant.sections.empty()) return std::nullopt;
    const auto inbound = std::find_if(variant.sections.begin(), variant.sections.end(),
                                      [](const Section& s) { return s.kind == SectionKind::Inbound; });
    const Path& path = (inbound != variant.sections.end() ? *inbound : variant.sections.front()).path;
    const double length_m = path.length_m();
    if (!(length_m > 0.0)) return std::nullopt;
    return path.pose_at(0.5 * length_m);
}

}  // namespace haulpath
