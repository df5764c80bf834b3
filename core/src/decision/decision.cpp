#include "haulpath/decision/decision.h"

namespace haulpath {

Decision decide(const Scene& scene, const Solution& solution) {
    Decision decision;
    CapitalCases cases = capital_cases(scene, solution);
    decision.dumps = std::move(cases.dumps);
    decision.site = std::move(cases.site);
    decision.reversing = reversing_exposure(solution);
    decision.currency = scene.costs.currency;
    decision.price_basis = scene.capital.price_basis;
    decision.left_out = solution.annual.left_out;
    return decision;
}

}  // namespace haulpath
