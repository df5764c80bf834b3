#pragma once
// Route colours after the paper's figures (red, green, yellow, purple first,
// then more hues that stay apart from those), shared by every picture of a
// solution: the app's canvas, rendered images and the HTML report.
#include <cstdint>

namespace haulpath {

struct Rgb8 {
    std::uint8_t r, g, b;
};

// How many colours there are before they repeat (route_tags.h numbers the
// routes on a map then).
constexpr int kRoutePaletteSize = 8;

inline Rgb8 route_colour(int index) {
    static constexpr Rgb8 kPalette[kRoutePaletteSize] = {
        {239, 68, 68}, {52, 199, 89}, {250, 204, 21}, {168, 85, 247},
        {6, 182, 212}, {249, 115, 22}, {236, 72, 153}, {132, 204, 22},
    };
    return kPalette[((index % kRoutePaletteSize) + kRoutePaletteSize) % kRoutePaletteSize];
}

}  // namespace haulpath
