#pragma once
// The layout as a DXF drawing for CAD: every route and variant on its own layer,
// arcs as ARC entities and straights as LINEs, in metres, with the directed
// points (entries, exits, dumps, waypoints, reverse points) marked and named;
// each variant's swept envelope (site/envelope.h), the barriers and the site's
// boundary as closed polylines on layers of their own.
#include <string>
#include <vector>

#include "haulpath/scene/envelopes.h"
#include "haulpath/scene/scene.h"
#include "haulpath/scene/solution.h"

namespace haulpath {

// AutoCAD R12 ASCII DXF, the version every CAD reader imports; with the
// routes' envelopes (route_envelopes()) when the caller has them, else
// working them out.
std::string export_dxf(const Scene& scene, const Solution& solution,
                       const std::vector<RouteEnvelopes>* envelopes = nullptr);

// The layer that holds one route's variant, e.g. "WEST-FRONT-TURNTABLE".
std::string dxf_layer_name(const std::string& pair, const std::string& dump, const std::string& variant);
// The layer that holds its swept envelope, e.g. "WEST-FRONT-TURNTABLE-ENVELOPE":
// outer outlines and holes, each a closed polyline.
std::string dxf_envelope_layer_name(const std::string& pair, const std::string& dump, const std::string& variant);

}  // namespace haulpath
