// Draws the bundled demo site: an aerial view of a crusher pad with a dump
// point in front of the crusher and one behind it, haul roads towards a mining
// area to the lower left and one to the right (the layout the paper's Figure 1
// describes), cleared ground, a scale bar and a north arrow. No real site
// image can be shipped, so this program makes one; its output is committed as
// assets/demo/site.png and the demo project is calibrated to it.
//
//   make_demo_site OUT.png FONT.ttf
//
// Deterministic: the same program writes the same bytes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "demo_site_layout.h"

#include <stb/stb_image_write.h>
#include <stb/stb_perlin.h>
#include <stb/stb_truetype.h>

namespace {

using namespace haulpath::demo_site;

struct Rgb {
    double r, g, b;
};

Rgb mix(Rgb a, Rgb b, double t) {
    t = std::clamp(t, 0.0, 1.0);
    return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

Rgb scale(Rgb a, double s) { return {a.r * s, a.g * s, a.b * s}; }

// Coverage of a shape from its signed distance in metres, antialiased over
// about one pixel.
double cover(double sdf_m) { return std::clamp(0.5 - sdf_m / kMetresPerPixel, 0.0, 1.0); }

double noise(double x_m, double y_m, double wavelength_m, int octave) {
    return stb_perlin_noise3(static_cast<float>(x_m / wavelength_m), static_cast<float>(y_m / wavelength_m),
                             static_cast<float>(octave) * 7.31f, 0, 0, 0);
}

double segment_distance(double px, double py, const Point& a, const Point& b) {
    const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
    const double t = std::clamp(((px - a.x_m) * dx + (py - a.y_m) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    return std::hypot(px - (a.x_m + t * dx), py - (a.y_m + t * dy));
}

double polyline_distance(double px, double py, const std::vector<Point>& line) {
    double d = INFINITY;
    for (size_t i = 1; i < line.size(); ++i) d = std::min(d, segment_distance(px, py, line[i - 1], line[i]));
    return d;
}

// Signed distance to an axis-aligned box with rounded corners.
double box_sdf(double px, double py, const Box& box, double corner_m) {
    const double qx = std::fabs(px - box.cx_m) - (box.half_w_m - corner_m);
    const double qy = std::fabs(py - box.cy_m) - (box.half_h_m - corner_m);
    const double outside = std::hypot(std::max(qx, 0.0), std::max(qy, 0.0));
    return outside + std::min(std::max(qx, qy), 0.0) - corner_m;
}

Rgb ground_at(double x, double y) {
    // Scrub: olive and red-brown earth in patches, with bushes.
    const Rgb scrub{112, 108, 72}, earth{150, 112, 78}, bush{72, 84, 52};
    const double patches = noise(x, y, 60.0, 0) * 0.5 + 0.5;
    Rgb c = mix(scrub, earth, patches);
    const double bushes = noise(x, y, 7.0, 1);
    c = mix(c, bush, std::clamp((bushes - 0.25) * 3.0, 0.0, 1.0));
    return scale(c, 0.95 + 0.08 * noise(x, y, 2.0, 2));
}

Rgb site_at(double x, double y) {
    Rgb c = ground_at(x, y);
    const Rgb gravel{196, 176, 146}, road{170, 150, 122}, berm{138, 110, 82};

    // Cleared pad edged by a low berm; the haul roads, with windrows along both
    // edges and darker wheel paths, break through the berm and run onto the pad.
    const double pad = box_sdf(x, y, kPad, 40.0);
    c = mix(c, berm, cover(pad - 4.0));
    double road_d = INFINITY;
    const Road* nearest = nullptr;
    for (const Road& r : kRoads) {
        const double d = polyline_distance(x, y, r.centre) - r.half_width_m;
        if (d < road_d) {
            road_d = d;
            nearest = &r;
        }
    }
    c = mix(c, berm, cover(road_d - 2.5) * (1.0 - cover(pad)));
    c = mix(c, scale(gravel, 0.96 + 0.06 * noise(x, y, 5.0, 3)), cover(pad));
    if (nearest) {
        const double hw = nearest->half_width_m;
        const double lane = std::fabs(std::fmod(road_d + hw, hw * 0.5) - hw * 0.25);
        Rgb surface = scale(road, 0.97 + 0.05 * noise(x, y, 4.0, 4));
        surface = mix(surface, scale(road, 0.88), 0.3 * cover(lane - 1.2));
        c = mix(c, surface, cover(road_d) * (1.0 - 0.6 * cover(pad + 10.0)));
    }

    // The product stockpile and the conveyor that feeds it.
    const double pile = std::hypot(x - kStockpile.x_m, y - kStockpile.y_m);
    const Rgb ore{120, 98, 86};
    c = mix(c, scale(ore, 0.75 + 0.35 * (1.0 - pile / kStockpileRadiusM)), cover(pile - kStockpileRadiusM));
    const double belt = segment_distance(x, y, kConveyor[0], kConveyor[1]);
    c = mix(c, Rgb{40, 40, 44}, 0.45 * cover(segment_distance(x - 1.5, y + 1.5, kConveyor[0], kConveyor[1]) - 2.0));
    c = mix(c, Rgb{92, 98, 106}, cover(belt - 1.6));

    // The crusher: a shadow, the building, and the dump hoppers front and rear.
    c = mix(c, Rgb{70, 62, 52}, 0.55 * cover(box_sdf(x - 3.0, y + 3.0, kCrusher, 1.0)));
    const double roof = box_sdf(x, y, kCrusher, 1.0);
    Rgb roof_colour = mix(Rgb{150, 160, 170}, Rgb{120, 130, 142}, std::fmod(std::fabs(x - kCrusher.cx_m), 3.0) < 1.5);
    c = mix(c, roof_colour, cover(roof));
    for (const Box& hopper : kHoppers) c = mix(c, Rgb{58, 52, 48}, cover(box_sdf(x, y, hopper, 0.5)));
    return c;
}

struct Canvas {
    int width, height;
    std::vector<unsigned char> rgb;

    void blend(int px, int py, Rgb c, double alpha) {
        if (px < 0 || py < 0 || px >= width || py >= height) return;
        unsigned char* p = &rgb[3 * (static_cast<size_t>(py) * width + px)];
        const double a = std::clamp(alpha, 0.0, 1.0);
        p[0] = static_cast<unsigned char>(std::lround(p[0] + (c.r - p[0]) * a));
        p[1] = static_cast<unsigned char>(std::lround(p[1] + (c.g - p[1]) * a));
        p[2] = static_cast<unsigned char>(std::lround(p[2] + (c.b - p[2]) * a));
    }

    void rect(int x0, int y0, int x1, int y1, Rgb c, double alpha = 1.0) {
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) blend(x, y, c, alpha);
    }
};

struct Font {
    std::vector<unsigned char> data;
    stbtt_fontinfo info{};
};

void text(Canvas& canvas, const Font& font, double x_px, double baseline_px, double size_px, const std::string& s,
          Rgb colour) {
    const float scale_px = stbtt_ScaleForPixelHeight(&font.info, static_cast<float>(size_px));
    double pen = x_px;
    for (char ch : s) {
        int w = 0, h = 0, xoff = 0, yoff = 0, advance = 0, lsb = 0;
        unsigned char* bitmap = stbtt_GetCodepointBitmap(&font.info, 0, scale_px, ch, &w, &h, &xoff, &yoff);
        const int ox = static_cast<int>(std::lround(pen)) + xoff;
        const int oy = static_cast<int>(std::lround(baseline_px)) + yoff;
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) canvas.blend(ox + i, oy + j, colour, bitmap[j * w + i] / 255.0);
        stbtt_FreeBitmap(bitmap, nullptr);
        stbtt_GetCodepointHMetrics(&font.info, ch, &advance, &lsb);
        pen += advance * scale_px;
    }
}

double text_width(const Font& font, double size_px, const std::string& s) {
    const float scale_px = stbtt_ScaleForPixelHeight(&font.info, static_cast<float>(size_px));
    double w = 0.0;
    for (char ch : s) {
        int advance = 0, lsb = 0;
        stbtt_GetCodepointHMetrics(&font.info, ch, &advance, &lsb);
        w += advance * scale_px;
    }
    return w;
}

// The scale bar: 50 m in alternating 10 m blocks on a white panel, labelled.
void scale_bar(Canvas& canvas, const Font& font) {
    const int x0 = static_cast<int>(kScaleBarA.x_px), y0 = static_cast<int>(kScaleBarA.y_px);
    const int len = static_cast<int>(std::lround(kScaleBarB.x_px - kScaleBarA.x_px));
    canvas.rect(x0 - 16, y0 - 44, x0 + len + 46, y0 + 22, {255, 255, 255}, 0.85);
    const int block = len / 5;
    for (int i = 0; i < 5; ++i)
        canvas.rect(x0 + i * block, y0 - 4, x0 + (i + 1) * block, y0 + 4, i % 2 ? Rgb{255, 255, 255} : Rgb{20, 20, 20});
    canvas.rect(x0, y0 - 5, x0 + len, y0 - 4, {20, 20, 20});
    canvas.rect(x0, y0 + 4, x0 + len, y0 + 5, {20, 20, 20});
    for (int i : {0, len}) canvas.rect(x0 + i - 1, y0 - 10, x0 + i + 1, y0 + 5, {20, 20, 20});
    text(canvas, font, x0 - 4, y0 - 16, 18, "0", {20, 20, 20});
    text(canvas, font, x0 + len - 8, y0 - 16, 18, "50 m", {20, 20, 20});
}

void north_arrow(Canvas& canvas, const Font& font) {
    const double cx = canvas.width - 70.0, top = 40.0, bottom = 120.0;
    for (int y = static_cast<int>(top); y < static_cast<int>(bottom); ++y) {
        const double half = 18.0 * (y - top) / (bottom - top);
        for (int x = static_cast<int>(cx - half) - 1; x <= static_cast<int>(cx + half) + 1; ++x) {
            const double inside = std::min(half - std::fabs(x - cx) + 0.5, 1.0);
            if (inside > 0.0) canvas.blend(x, y, x < cx ? Rgb{20, 20, 20} : Rgb{250, 250, 250}, inside);
        }
    }
    text(canvas, font, cx - text_width(font, 30, "N") / 2.0, top - 6.0, 30, "N", {250, 250, 250});
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: make_demo_site OUT.png FONT.ttf\n");
        return 2;
    }
    Font font;
    std::ifstream in(argv[2], std::ios::binary);
    font.data.assign(std::istreambuf_iterator<char>(in), {});
    if (font.data.empty() || !stbtt_InitFont(&font.info, font.data.data(), 0)) {
        std::fprintf(stderr, "make_demo_site: %s: cannot read the font\n", argv[2]);
        return 2;
    }

    Canvas canvas{kWidthPx, kHeightPx, std::vector<unsigned char>(3u * kWidthPx * kHeightPx)};
    for (int py = 0; py < kHeightPx; ++py)
        for (int px = 0; px < kWidthPx; ++px) {
            const double x_m = (px + 0.5 - kOriginPx.x_px) * kMetresPerPixel;
            const double y_m = (kOriginPx.y_px - (py + 0.5)) * kMetresPerPixel;
            // Quantised slightly so the PNG stays small.
            const Rgb c = site_at(x_m, y_m);
            unsigned char* p = &canvas.rgb[3 * (static_cast<size_t>(py) * kWidthPx + px)];
            p[0] = static_cast<unsigned char>(std::clamp(std::lround(c.r / 4.0) * 4, 0L, 255L));
            p[1] = static_cast<unsigned char>(std::clamp(std::lround(c.g / 4.0) * 4, 0L, 255L));
            p[2] = static_cast<unsigned char>(std::clamp(std::lround(c.b / 4.0) * 4, 0L, 255L));
        }
    scale_bar(canvas, font);
    north_arrow(canvas, font);
    text(canvas, font, 24, 44, 26, "Demo crusher pad (synthetic site)", {250, 250, 250});

    if (!stbi_write_png(argv[1], kWidthPx, kHeightPx, 3, canvas.rgb.data(), 3 * kWidthPx)) {
        std::fprintf(stderr, "make_demo_site: %s: cannot write\n", argv[1]);
        return 1;
    }
    return 0;
}
