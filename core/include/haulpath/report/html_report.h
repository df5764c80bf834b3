#pragma once
// The client report: one self-contained HTML page (images embedded) with the
// site and paths for both variants, the results table, the savings per trip
// and per year, the speed profile of each route, the parameters used and the
// model's assumptions. Pictures are SVG over the embedded site image, so the
// page prints crisply to A4.
#include <string>

#include "haulpath/scene/scene.h"
#include "haulpath/scene/solution.h"

namespace haulpath {

struct HtmlReportInput {
    std::string title;             // shown as the report's heading, e.g. the project's file name
    std::string site_image_bytes;  // the PNG or JPEG file, or empty for none
};

std::string report_html(const Scene& scene, const Solution& solution, const HtmlReportInput& input);

// Standard base64 (RFC 4648), for data: URIs.
std::string base64(const std::string& bytes);

}  // namespace haulpath
