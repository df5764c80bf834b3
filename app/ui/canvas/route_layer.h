#pragma once
// The canvas's cached layer (widgets/cached_layer.h) of the site and its
// routes: what it was drawn for, and each route and dump as it holds them.
// Drawn afresh whenever what it shows changes (the view, what is shown or
// selected, the barriers); while a handle is held, without the routes and
// dumps the edit moved, which are drawn over it (panels/site_picture.h).
#include <cstdint>
#include <optional>
#include <vector>

#include "canvas/path_drawing.h"
#include "widgets/cached_layer.h"

namespace haulpath::ui {

// What a layer was drawn for: a change in any of it draws it afresh.
struct RouteLayerKey {
    ImVec2 origin, size;
    Vec2 centre_m;
    double pixels_per_m = 0.0;
    VariantShown variant = VariantShown::Both;
    bool show_grid = false, show_arrows = false, show_plain = false, show_envelope = false, show_ground = false;
    // With envelopes shown: they are the document's at this revision, with
    // its routes solved this far (Document::solutionRevision).
    // (And with the ground shown: it is measured from them.)
    std::uint64_t envelope_revision = 0, envelope_solution_revision = 0;
    ImTextureID image = nullptr, hatch = nullptr;
    // Held by the layer's own key alone (filled when the layer is drawn), and
    // compared with the scene's in place: a frame's key does not copy them.
    Site site;
    std::vector<Barrier> barriers;
    std::vector<int> outlines_marked;  // selected or in the group (kBoundary for the boundary)
    int selected_route = -1;
    TurntableParams turntable;
    TurntableFit fit;
    std::size_t routes = 0, dumps = 0;

    // Every field but the site and the barriers.
    bool operator==(const RouteLayerKey& o) const;
};

struct RouteLayer {
    CachedLayer cached;
    RouteLayerKey key;
    std::vector<std::uint64_t> routes;      // each route's look as the layer holds it (0: not in it)
    std::vector<std::optional<Pose>> dumps;  // each dump's place as the layer holds its turntable
};

// A route's paths, plain paths and colour as one number: equal when it would
// be drawn the same.
std::uint64_t routeLook(const RouteResult& route, ImU32 colour);

}  // namespace haulpath::ui
