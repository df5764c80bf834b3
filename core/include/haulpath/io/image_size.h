#pragma once
// The pixel size of a PNG or JPEG from its header, without decoding it: enough
// to place a site image in world coordinates.
#include <optional>
#include <string>

namespace haulpath {

struct ImageSize {
    int width_px = 0;
    int height_px = 0;
};

std::optional<ImageSize> image_size(const std::string& bytes);

// "image/png", "image/jpeg", or "" when the bytes are neither.
const char* image_mime_type(const std::string& bytes);

}  // namespace haulpath
