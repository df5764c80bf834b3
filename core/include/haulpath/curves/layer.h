// Shortest curvature-constrained paths between poses: the Dubins words, an arc and
// a line (or two arcs) to a point, and the one-cusp forms of Reeds and Shepp.
#pragma once

#include "haulpath/curves/dubins.h"
#include "haulpath/curves/one_cusp.h"
#include "haulpath/curves/point_approach.h"
