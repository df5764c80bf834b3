#pragma once
// Small scenes shared by core, UI and render tests.
#include <string>

#include "haulpath/scene/scene.h"

namespace haulpath::test {

// One pair in the south-west, one dump at the origin exiting south.
inline Scene small_site_scene() {
    Scene scene;
    EntryExitPair pair;
    pair.name = "West";
    pair.entry = {-200.0, -120.0, heading_from_bearing_rad(60.0)};
    pair.exit = {-210.0, -100.0, heading_from_bearing_rad(240.0)};
    scene.pairs.push_back(pair);
    DumpPoint dump;
    dump.name = "Front";
    dump.pose = {0.0, 0.0, heading_from_bearing_rad(180.0)};
    scene.dumps.push_back(dump);
    return scene;
}

// Three pairs facing north under three dumps exiting south: nine routes, one
// more than the palette has colours.
inline Scene nine_route_scene() {
    Scene scene;
    for (int p = 0; p < 3; ++p) {
        EntryExitPair pair;
        pair.name = "P" + std::to_string(p + 1);
        pair.entry = {-400.0 + 150.0 * p, -300.0, heading_from_bearing_rad(0.0)};
        pair.exit = {-420.0 + 150.0 * p, -300.0, heading_from_bearing_rad(180.0)};
        scene.pairs.push_back(pair);
    }
    for (int d = 0; d < 3; ++d) {
        DumpPoint dump;
        dump.name = "D" + std::to_string(d + 1);
        dump.pose = {-300.0 + 200.0 * d, 100.0, heading_from_bearing_rad(180.0)};
        scene.dumps.push_back(dump);
    }
    return scene;
}

}  // namespace haulpath::test
