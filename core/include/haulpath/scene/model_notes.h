#pragma once
// What a solve of a scene rests on, in words: the rules in force (as the project
// sets them) and the assumptions that are Haulpath's own rather than the
// paper's. The client report prints both, so a figure quoted from it carries
// what it hangs on.
#include <string>
#include <vector>

#include "haulpath/scene/scene.h"

namespace haulpath {

struct ModelNote {
    std::string topic;  // "Reverse point", "Turntable rotation", ...
    std::string text;   // one or two sentences
};

std::vector<ModelNote> rules_in_force(const Scene& scene);
std::vector<ModelNote> our_assumptions(const Scene& scene);

}  // namespace haulpath
