#include "haulpath/site/barrier.h"

namespace haulpath {

const char* barrier_kind_name(BarrierKind kind) {
    switch (kind) {
        case BarrierKind::Building: return "building";
        case BarrierKind::Stockpile: return "stockpile";
        case BarrierKind::Berm: return "berm";
        case BarrierKind::Other: break;
    }
    return "other";
}

bool operator==(const Barrier& a, const Barrier& b) {
    return a.name == b.name && a.kind == b.kind && a.vertices == b.vertices;
}

}  // namespace haulpath
