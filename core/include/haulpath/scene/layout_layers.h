#pragma once
// The layers of the layout drawing Haulpath writes (report/dxf_export.h),
// named in one place so that an import of that drawing knows them: the
// barriers and the boundary it can take back, and the layers of what was
// worked out (paths, envelopes, points, crossings), which are not barriers.
#include <string>

namespace haulpath {

inline constexpr const char* kLayoutPointsLayer = "POINTS";
inline constexpr const char* kLayoutBarriersLayer = "BARRIERS";
inline constexpr const char* kLayoutBoundaryLayer = "BOUNDARY";
inline constexpr const char* kLayoutCrossingsLayer = "CROSSINGS";
// The ground each variant needs about the dumps (decision/ground_freed.h), and
// the circles it is measured within.
inline constexpr const char* kLayoutGroundTurntableLayer = "GROUND-TURNTABLE";
inline constexpr const char* kLayoutGroundReverseLayer = "GROUND-REVERSE";

// The layer that holds one route's variant, e.g. "WEST-FRONT-TURNTABLE":
// letters and digits upper-cased, anything else (one UTF-8 character at a
// time) an underscore.
std::string layout_route_layer(const std::string& pair, const std::string& dump, const std::string& variant);
// The layer that holds its swept envelope, e.g. "WEST-FRONT-TURNTABLE-ENVELOPE".
std::string layout_envelope_layer(const std::string& pair, const std::string& dump, const std::string& variant);

// Whether `layer` is one the layout drawing writes what Haulpath worked out
// on, in any case: the points, the crossings, the ground, or a route's path or envelope
// ("...-TURNTABLE", "...-REVERSE", each with "-ENVELOPE" or not).
bool is_layout_output_layer(const std::string& layer);

}  // namespace haulpath
