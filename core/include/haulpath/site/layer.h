// The site around the paths: barriers and the boundary, the truck's body, how close it comes to
// them along a path, exactly, the region it sweeps, and paths planned round them (and kept).
#pragma once

#include "haulpath/site/barrier.h"
#include "haulpath/site/body.h"
#include "haulpath/site/clearance.h"
#include "haulpath/site/clear_reverse.h"
#include "haulpath/site/cornered.h"
#include "haulpath/site/envelope.h"
#include "haulpath/site/region_union.h"
#include "haulpath/site/gap_passes.h"
#include "haulpath/site/leg_planner.h"
#include "haulpath/site/plan_memo.h"
#include "haulpath/site/reverse_arc_memo.h"
#include "haulpath/site/via_corners.h"
#include "haulpath/site/walled_apart.h"
