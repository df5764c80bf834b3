// Files: the project file, atomic writes, site images (checks, sizes, paths,
// decoding, GDAL's rasters and where images lie), outlines from DXF, GeoJSON.
#pragma once

#include "haulpath/io/atomic_file.h"
#include "haulpath/io/bounded_file.h"
#include "haulpath/io/dxf_outlines.h"
#include "haulpath/io/geojson_outlines.h"
#include "haulpath/io/image_path.h"
#include "haulpath/io/image_placement.h"
#include "haulpath/io/image_pixels.h"
#include "haulpath/io/image_size.h"
#include "haulpath/io/project_file.h"
#include "haulpath/io/world_file.h"
