#pragma once
// The client's decision, all of it: the capital case per dump and for the
// site, and the reversing the turntable removes.
#include <string>
#include <vector>

#include "haulpath/decision/capital_case.h"
#include "haulpath/decision/reversing_exposure.h"
#include "haulpath/scene/scene.h"
#include "haulpath/scene/solution.h"

namespace haulpath {

struct Decision {
    std::vector<CapitalCase> dumps;  // in the scene's order
    CapitalCase site;
    ReversingExposure reversing;
    std::string currency;
    std::string price_basis;
    // The routes whose saving is not known, and so not counted (the annual
    // saving's left_out).
    std::vector<std::string> left_out;
};

Decision decide(const Scene& scene, const Solution& solution);

}  // namespace haulpath
