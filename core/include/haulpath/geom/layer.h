// Plane geometry: vectors, poses and angles, paths of arcs and straights and where two meet,
// region fills as trapezoids, and numeric helpers the layers above share. Includes nothing of Haulpath.
#pragma once

#include "haulpath/geom/distance.h"
#include "haulpath/geom/fast_math.h"
#include "haulpath/geom/geometry.h"
#include "haulpath/geom/golden_section.h"
#include "haulpath/geom/outline_gap.h"
#include "haulpath/geom/path.h"
#include "haulpath/geom/path_crossings.h"
#include "haulpath/geom/polygon.h"
#include "haulpath/geom/trapezoids.h"
