#pragma once
// World files (.pgw, .jgw, .wld) beside a site image: six numbers that place
// the image's pixels in the world (ESRI's world file format). Only north-up,
// square pixels map to a Calibration.
#include <optional>
#include <string>

#include "haulpath/scene/calibration.h"

namespace haulpath {

struct WorldFileResult {
    std::optional<Calibration> calibration;  // set when a usable world file was found
    std::string error;                       // set when one was found but cannot be used
};

// Looks for the world file of `image_path` (".png" pairs with ".pgw", ".jpg"
// with ".jgw", any image with ".wld"). Neither field is set when there is none.
WorldFileResult read_world_file(const std::string& image_path);

}  // namespace haulpath
