// Plane geometry: vectors, poses and angles, paths as lists of arcs and straights,
// and the numerical helpers the layers above share. Includes nothing of Haulpath.
#pragma once

#include "haulpath/geom/distance.h"
#include "haulpath/geom/fast_math.h"
#include "haulpath/geom/geometry.h"
#include "haulpath/geom/golden_section.h"
#include "haulpath/geom/path.h"
#include "haulpath/geom/polygon.h"
