#include "haulpath/scene/solution.h"

namespace haulpath {

const char* section_name(SectionKind kind) {
    switch (kind) {
        case SectionKind::Inbound: return "inbound";
        case SectionKind::Reverse: return "reverse";
        case SectionKind::Outbound: break;
    }
    return "outbound";
}

}  // namespace haulpath
