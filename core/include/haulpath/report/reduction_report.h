#pragma once
// What reducing the crossings did (scene/reduce_crossings.h), for the command
// line and the app: the crossings before and after, each change, what it
// costs per trip and per year in each variant and in the saving, and what
// is left, with why.
#include <string>

#include "haulpath/scene/reduce_crossings.h"

namespace haulpath {

std::string reduction_text(const CrossingReduction& reduction);

// The same as JSON, full precision.
std::string reduction_json(const CrossingReduction& reduction);

// The reduced layout's results (report_json) with the reduction as "reduction".
std::string reduced_solution_json(const CrossingReduction& reduction);

}  // namespace haulpath
