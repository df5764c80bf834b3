#pragma once
// Barriers and the boundary from GIS: the polygons of a GeoJSON file, in the
// site's grid, as outlines to import like a CAD drawing's (the same checks,
// the same report of what could not be read). A feature's layer is its
// "layer" property, else its "name"; the layout Haulpath exports as GeoJSON
// comes back as it went out: its barriers under their names and kinds, its
// boundary on BOUNDARY, its envelopes and the ground about its dumps on the
// layers the DXF layout writes them on (left out by default), its points and
// paths not outlines.
#include <string>

#include "haulpath/io/dxf_outlines.h"

namespace haulpath {

// A file that cannot be read as GeoJSON outlines throws DxfError ("FILE: ...").
CadOutlines parse_geojson_outlines(const std::string& text, const std::string& file_label,
                                   const DxfReadOptions& options = {});

// A drawing for barriers, told by its content: GeoJSON when it begins with
// '{', else DXF.
CadOutlines read_drawing_outlines(const std::string& path, const DxfReadOptions& options = {});

}  // namespace haulpath
