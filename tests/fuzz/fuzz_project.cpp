// libFuzzer target: any bytes as a project file, through the loader, the
// solver, every report and the writer (project_pipeline.h). Built with clang
// (HAULPATH_BUILD_FUZZ=ON); tools/fuzz.sh builds and runs it.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "haulpath/scene/parallel_for.h"
#include "project_pipeline.h"

// tools/fuzz.sh runs two processes a core already: a solve's own threads
// would only contend with them (each solve starting and joining its own).
extern "C" int LLVMFuzzerInitialize(int*, char***) {
    haulpath::set_worker_threads(1);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    haulpath::fuzz::PipelineOptions options;
    // The client report solves the scene again for its sensitivity: for a
    // sixteenth of the inputs, picked by their bytes so a run replays alike.
    options.html = size > 0 && data[size / 2] % 16 == 0;
    try {
        haulpath::fuzz::run_pipeline(text, options);
    } catch (const haulpath::fuzz::Broken& broken) {
        std::fprintf(stderr, "broken promise: %s\n", broken.what());
        std::abort();
    }
    return 0;
}
