#include "haulpath/io/world_file.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

namespace haulpath {

WorldFileResult read_world_file(const std::string& image_path) {
    namespace fs = std::filesystem;
    const fs::path image(image_path);
    std::string ext = image.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    // ".png" pairs with ".pgw", ".jpg" with ".jgw": first and last letter, then 'w'.
    std::vector<fs::path> candidates;
    if (ext.size() == 4) candidates.push_back(fs::path(image).replace_extension(std::string(".") + ext[1] + ext[3] + "w"));
    if (ext == ".jpeg") candidates.push_back(fs::path(image).replace_extension(".jgw"));
    candidates.push_back(fs::path(image).replace_extension(".wld"));
    WorldFileResult result;
    for (const fs::path& candidate : candidates) {
        std::ifstream in(candidate);
        if (!in) continue;
        // The six lines: pixel size in x (A), rotation terms (D, B), pixel size
        // in y (E, negative for north-up), and the centre of the top-left pixel (C, F).
        double a = 0, d = 0, b = 0, e = 0, c = 0, f = 0;
        if (!(in >> a >> d >> b >> e >> c >> f) || !(a > 0.0) || !std::isfinite(a) || !std::isfinite(c) ||
            !std::isfinite(f) || !std::isfinite(d) || !std::isfinite(b) || !std::isfinite(e)) {
            result.error = candidate.string() + ": not a world file (six numbers, a positive pixel size first)";
            return result;
        }
        if (d != 0.0 || b != 0.0 || std::fabs(e + a) > 1e-9 * a) {
            result.error = candidate.string() + ": rotated or non-square pixels are not supported; set the scale by hand";
            return result;
        }
        // C and F place the centre of the top-left pixel; calibration pixels count from its corner.
        result.calibration = north_up_calibration(a, 0.5 - c / a, 0.5 + f / a);
        return result;
    }
    return result;
}

}  // namespace haulpath
