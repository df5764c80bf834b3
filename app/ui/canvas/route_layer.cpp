#include "canvas/route_layer.h"

#include <cstring>

namespace haulpath::ui {

namespace {

// FNV-1a over the bytes of each value: a route drawn differently gives a
// different number but for a chance of one in 2^64.
struct Look {
    std::uint64_t hash = 1469598103934665603ull;
    template <class T>
    void add(const T& value) {
        unsigned char bytes[sizeof(T)];
        std::memcpy(bytes, &value, sizeof(T));
        for (unsigned char b : bytes) hash = (hash ^ b) * 1099511628211ull;
    }
    void add(const Path& path) {
        add(path.start.x_m);
        add(path.start.y_m);
        add(path.start.heading_rad);
        add(path.turning_radius_m);
        add(path.segments.size());
        for (const Segment& s : path.segments) {
            add(s.steer);
            add(s.gear);
            add(s.length_m);
        }
    }
    void add(const VariantResult& variant) {
        add(variant.solved());
        add(variant.sections.size());
        for (const Section& s : variant.sections) {
            add(s.kind);
            add(s.gear);
            add(s.path);
        }
        add(variant.planning.status);
        add(variant.planning.plain.size());
        for (const Path& p : variant.planning.plain) add(p);
    }
};

}  // namespace

bool RouteLayerKey::operator==(const RouteLayerKey& o) const {
    return origin.x == o.origin.x && origin.y == o.origin.y && size.x == o.size.x && size.y == o.size.y &&
           centre_m.x_m == o.centre_m.x_m && centre_m.y_m == o.centre_m.y_m && pixels_per_m == o.pixels_per_m &&
           variant == o.variant && show_grid == o.show_grid && show_arrows == o.show_arrows &&
           show_plain == o.show_plain && show_envelope == o.show_envelope && show_ground == o.show_ground &&
           envelope_revision == o.envelope_revision &&
           envelope_solution_revision == o.envelope_solution_revision && image == o.image && hatch == o.hatch &&
           outlines_marked == o.outlines_marked && selected_route == o.selected_route &&
           turntable == o.turntable && fit.body_reach_m == o.fit.body_reach_m && fit.radius_m == o.fit.radius_m &&
           routes == o.routes && dumps == o.dumps;
}

std::uint64_t routeLook(const RouteResult& route, ImU32 colour) {
    Look look;
    look.add(colour);
    look.add(route.turntable);
    look.add(route.reverse);
    // 0 stands for a route not in the layer.
    return look.hash == 0 ? 1 : look.hash;
}

}  // namespace haulpath::ui
