#include "colours.h"

namespace haulpath::ui::colours {

ImU32 route(int index, int alpha) {
    struct Rgb {
        int r, g, b;
    };
    // Red, green, yellow and purple as in the paper's figures, then more hues
    // that stay apart from those and from the handle colours.
    static constexpr Rgb kPalette[] = {
        {239, 68, 68}, {52, 199, 89}, {250, 204, 21}, {168, 85, 247},
        {6, 182, 212}, {249, 115, 22}, {236, 72, 153}, {132, 204, 22},
    };
    constexpr int kCount = static_cast<int>(sizeof(kPalette) / sizeof(kPalette[0]));
    const Rgb& c = kPalette[((index % kCount) + kCount) % kCount];
    return IM_COL32(c.r, c.g, c.b, alpha);
}

}  // namespace haulpath::ui::colours
