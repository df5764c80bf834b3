#pragma once
// The report's maps: the site image with every route's path for one variant,
// drawn as SVG in metres (internal to core).
#include <optional>
#include <string>

#include "haulpath/decision/ground_freed.h"
#include "haulpath/report/html_report.h"
#include "haulpath/scene/scene.h"
#include "haulpath/scene/solution.h"

namespace haulpath::html {

// The part of the world a map shows, in metres. SVG coordinates are metres
// from its top-left corner (y down), so they stay small and exact in a
// browser's single precision however far the site lies from the origin.
struct Frame {
    double min_x_m, max_x_m, min_y_m, max_y_m;
    double width_m() const { return max_x_m - min_x_m; }
    double height_m() const { return max_y_m - min_y_m; }
    double svg_x(double x_m) const { return x_m - min_x_m; }
    double svg_y(double y_m) const { return max_y_m - y_m; }
};

struct SiteImage {
    std::string data_uri;
    Frame extent;  // the whole image, placed by the calibration from its full size
};

// The image placed by the project's calibration, or none when there is none
// or the calibration cannot place it.
std::optional<SiteImage> site_image(const Scene& scene, const ReportImage& image);
// Without an image, the paths' extent with a margin.
Frame paths_frame(const Scene& scene, const Solution& solution);

// The image as #site-image, defined once in the page and drawn by each map.
std::string site_image_defs(const SiteImage& image, const Frame& frame);

enum class Variant { Turntable, Reverse };

// With `ground`, the variant's ground about each dump hatched under the paths.
std::string map_svg(const Scene& scene, const Solution& solution, bool with_image, const Frame& frame, Variant variant,
                    const GroundFreed* ground = nullptr);

}  // namespace haulpath::html
