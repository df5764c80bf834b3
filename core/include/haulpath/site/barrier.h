#pragma once
// What trucks must not touch (the paper's "barriers on the image to define
// no-go regions"): named outlines of buildings, stockpiles and berms, and the
// site's boundary, the drivable area the body must stay within.
#include <string>

#include "haulpath/geom/polygon.h"

namespace haulpath {

enum class BarrierKind { Building, Stockpile, Berm, Other };

// "building", "stockpile", "berm", "other", as files and the UI name them.
const char* barrier_kind_name(BarrierKind kind);

struct Barrier {
    std::string name;
    BarrierKind kind = BarrierKind::Other;
    Polygon vertices;  // a simple polygon, either winding
};

bool operator==(const Barrier& a, const Barrier& b);
inline bool operator!=(const Barrier& a, const Barrier& b) { return !(a == b); }

}  // namespace haulpath
