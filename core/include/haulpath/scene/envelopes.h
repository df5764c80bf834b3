#pragma once
// Each solved route's swept envelopes, one per variant over all its sections,
// for the canvas's "Show: envelope" and the DXF. Worked on demand, not by
// solve(): the clearance is exact without them.
#include <vector>

#include "haulpath/scene/scene.h"
#include "haulpath/scene/solution.h"
#include "haulpath/site/envelope.h"

namespace haulpath {

// The union of the regions the body sweeps along every section of the variant.
Envelope variant_envelope(const VariantResult& variant, const BodyShape& body,
                          double tolerance_m = kEnvelopeToleranceM);

struct RouteEnvelopes {
    Envelope turntable;
    Envelope reverse;
};

// One per solution route, in its order; a route that could not be solved has
// empty envelopes.
std::vector<RouteEnvelopes> route_envelopes(const Scene& scene, const Solution& solution,
                                            double tolerance_m = kEnvelopeToleranceM);

}  // namespace haulpath
