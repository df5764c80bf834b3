// libFuzzer target: any bytes as a drawing for barriers (DXF, or GeoJSON when
// it begins with '{'), through the reader, the joining and the import
// (drawing_pipeline.h). Built with clang (HAULPATH_BUILD_FUZZ=ON);
// tools/fuzz.sh builds and runs it.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "drawing_pipeline.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    // The tolerance a user may set, from none to its most, picked by the
    // input's last byte so that a run replays alike.
    const double snap_m = size > 0 ? (data[size - 1] % 4) * (haulpath::limits::kSnapM.max / 3.0) : haulpath::kDefaultSnapM;
    try {
        haulpath::fuzz::run_drawing_pipeline(text, snap_m);
    } catch (const haulpath::fuzz::Broken& broken) {
        std::fprintf(stderr, "broken promise: %s\n", broken.what());
        std::abort();
    }
    return 0;
}
