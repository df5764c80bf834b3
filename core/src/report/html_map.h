#pragma once
// The report's maps: the site image with every route's path for one variant,
// drawn as SVG in metres (internal to core).
#include <optional>
#include <string>

#include "haulpath/scene/scene.h"
#include "haulpath/scene/solution.h"

namespace haulpath::html {

// The part of the world a map shows, in metres (SVG y runs down: y_svg = -y_m).
struct Frame {
    double min_x_m, max_x_m, min_y_m, max_y_m;
    double width_m() const { return max_x_m - min_x_m; }
    double height_m() const { return max_y_m - min_y_m; }
};

struct SiteImage {
    std::string data_uri;
    Frame extent;
};

// The image placed by the project's calibration, or none when it has no size.
std::optional<SiteImage> site_image(const Scene& scene, const std::string& bytes);
// Without an image, the paths' extent with a margin.
Frame paths_frame(const Scene& scene, const Solution& solution);

enum class Variant { Turntable, Reverse };

// The site image must be defined once in the page as #site-image.
std::string map_svg(const Scene& scene, const Solution& solution, bool with_image, const Frame& frame, Variant variant);

}  // namespace haulpath::html
