#include "widgets/colours.h"

#include "haulpath/report/route_palette.h"

namespace haulpath::ui::colours {

ImU32 route(int index, int alpha) {
    const Rgb8 c = route_colour(index);
    return IM_COL32(c.r, c.g, c.b, alpha);
}

}  // namespace haulpath::ui::colours
