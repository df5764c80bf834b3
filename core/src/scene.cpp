#include "haulpath/scene.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace haulpath {

namespace {

// Shared by the const and the editing look-up: `Routes` is either constness.
template <class Routes>
auto find_route(Routes& routes, const std::string& pair, const std::string& dump) {
    return std::find_if(routes.begin(), routes.end(),
                        [&](const RouteSettings& route) { return route.pair == pair && route.dump == dump; });
}

}  // namespace

double Calibration::metres_per_pixel() const {
    // Not finite when the two points coincide; the project file rejects that.
    return distance_m / std::hypot(bx_px - ax_px, by_px - ay_px);
}

const RouteSettings* Scene::route_settings(const std::string& pair, const std::string& dump) const {
    const auto found = find_route(routes, pair, dump);
    return found == routes.end() ? nullptr : &*found;
}

RouteSettings& Scene::route_settings_for_edit(const std::string& pair, const std::string& dump) {
    const auto found = find_route(routes, pair, dump);
    if (found != routes.end()) return *found;
    RouteSettings created;
    created.pair = pair;
    created.dump = dump;
    routes.push_back(std::move(created));
    return routes.back();
}

}  // namespace haulpath
