#include "haulpath/scene/solution.h"

#include "haulpath/site/body.h"

namespace haulpath {

const char* section_name(SectionKind kind) {
    switch (kind) {
        case SectionKind::Inbound: return "inbound";
        case SectionKind::Reverse: return "reverse";
        case SectionKind::Outbound: break;
    }
    return "outbound";
}

TurntableFit turntable_fit(const TruckParams& truck, const TurntableParams& turntable) {
    return {body_reach_m(body_shape(truck)), 0.5 * turntable.diameter_m};
}

}  // namespace haulpath
