#pragma once
// The layout as GeoJSON for GIS: the pairs, dumps, reverse points and
// waypoints as points, the barriers, boundary and swept envelopes as
// polygons, and every route's sections for both variants as lines, each
// feature with its properties (route, variant, section, gear, length, time,
// clearance), in the site's grid. GeoJSON's own standard (RFC 7946) knows
// only longitude and latitude; a mine's grid is named the way GDAL and the
// GIS programs read it, in the 2008 specification's "crs" member, when the
// coordinate system is known.
#include <string>

#include "haulpath/scene/scene.h"
#include "haulpath/scene/solution.h"

namespace haulpath {

// Arcs are drawn as chords none of which lies further than this from them.
inline constexpr double kGeoJsonChordM = 0.01;

// `crs`: the grid as an authority and a code, "EPSG:7850" (the site image's,
// ImageCheck::crs_code); empty when not known, and then no "crs" is written.
std::string export_geojson(const Scene& scene, const Solution& solution, const std::string& crs = "");

}  // namespace haulpath
