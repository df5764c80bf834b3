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
    if (a.name != b.name || a.kind != b.kind || a.vertices.size() != b.vertices.size()) return false;
    for (std::size_t i = 0; i < a.vertices.size(); ++i)
        if (a.vertices[i].x_m != b.vertices[i].x_m || a.vertices[i].y_m != b.vertices[i].y_m) return false;
    return true;
}

}  // namespace haulpath
