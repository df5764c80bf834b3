// How a route approaches its dump: the turntable entry rules, and the reverse point
// rules with the searches and the objective that place a truck's reverse point.
#pragma once

#include "haulpath/approach/approach_rules.h"
#include "haulpath/approach/reverse_heading.h"
#include "haulpath/approach/reverse_objective.h"
#include "haulpath/approach/reverse_rule.h"
#include "haulpath/approach/reverse_search.h"
#include "haulpath/approach/reverse_search_edge.h"
#include "haulpath/approach/reverse_search_edge_walk.h"
#include "haulpath/approach/turntable_entry.h"
