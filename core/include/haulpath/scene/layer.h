// A project as the solver sees it: the scene (site, pairs, dumps, routes, rules), each route solved
// and costed, the whole solution and where its routes cross, edits that keep it whole, barriers from CAD, the layout drawing's layers.
#pragma once

#include "haulpath/scene/barrier_import.h"
#include "haulpath/scene/calibration.h"
#include "haulpath/scene/crossings.h"
#include "haulpath/scene/deadline.h"
#include "haulpath/scene/envelopes.h"
#include "haulpath/scene/ignored_entities.h"
#include "haulpath/scene/layout_layers.h"
#include "haulpath/scene/limits.h"
#include "haulpath/scene/model_notes.h"
#include "haulpath/scene/no_path_words.h"
#include "haulpath/scene/outline_edits.h"
#include "haulpath/scene/parallel_for.h"
#include "haulpath/scene/reduce_crossings.h"
#include "haulpath/scene/route.h"
#include "haulpath/scene/scene.h"
#include "haulpath/scene/scene_edits.h"
#include "haulpath/scene/sensitivity.h"
#include "haulpath/scene/solution.h"
#include "haulpath/scene/solve.h"
#include "haulpath/scene/solve_cache.h"
