// make_busy_site PAIRS DUMPS OUT.json: writes the busy crusher pad of
// tests/support/busy_site.h as a project, so that the app's frames can be
// measured on it (haulpath --bench-frames N OUT.json). Refuses to replace a
// file that is there.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

#include "busy_site.h"
#include "haulpath/io/project_file.h"

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fputs("usage: make_busy_site PAIRS DUMPS OUT.json\n", stderr);
        return 2;
    }
    const int pairs = std::atoi(argv[1]), dumps = std::atoi(argv[2]);
    if (pairs < 1 || pairs > 99 || dumps < 1 || dumps > 99) {
        std::fputs("make_busy_site: PAIRS and DUMPS must be from 1 to 99\n", stderr);
        return 2;
    }
    const std::string out = argv[3];
    if (std::filesystem::exists(out)) {
        std::fprintf(stderr, "make_busy_site: %s exists; not replaced\n", out.c_str());
        return 1;
    }
    try {
        haulpath::Scene scene = haulpath::test::busy_site(HAULPATH_DEMO_PROJECT, pairs, dumps);
        // The demo's image, by its full path: the new project is elsewhere.
        scene.site.image = (std::filesystem::path(HAULPATH_DEMO_PROJECT).parent_path() / scene.site.image).string();
        haulpath::save_project(scene, out);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "make_busy_site: %s\n", e.what());
        return 1;
    }
    std::printf("wrote %s: %d pairs x %d dumps\n", out.c_str(), pairs, dumps);
    return 0;
}
