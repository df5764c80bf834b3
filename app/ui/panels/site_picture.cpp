#include "panels/site_picture.h"

#include <algorithm>
#include <optional>

#include "canvas/backdrop.h"
#include "canvas/conflict_markers.h"
#include "canvas/crowded.h"
#include "canvas/envelope_drawing.h"
#include "canvas/ground_drawing.h"
#include "canvas/outline_drawing.h"
#include "widgets/colours.h"

namespace haulpath::ui {

namespace {

int selectedOutlineIndex(const Selection& selection) {
    return selection.kind == ItemKind::Outline ? selection.index : -2;
}

RouteLayerKey keyOf(const AppState& state, int selected_route, const Solution& solution) {
    const UiState& ui = state.ui;
    const Scene& scene = state.doc.scene();
    RouteLayerKey key;
    key.origin = ui.view.origin();
    key.size = ui.view.size();
    key.centre_m = ui.view.screenToWorld(ui.view.origin());
    key.pixels_per_m = ui.view.pixelsPerMetre();
    key.variant = ui.variant;
    key.show_grid = ui.show_grid;
    key.show_arrows = ui.show_arrows;
    key.show_plain = ui.show_plain;
    key.show_envelope = ui.show_envelope;
    key.show_ground = ui.show_ground;
    // The envelopes, and the ground from them, are worked out again at every
    // revision (document/derived.h).
    const bool derived_shown = ui.show_envelope || ui.show_ground;
    key.envelope_revision = derived_shown ? state.doc.revision() : 0;
    key.envelope_solution_revision = derived_shown ? state.doc.solutionRevision() : 0;
    key.image = state.site_image.texture;
    key.hatch = state.hatch_pattern.id;
    key.outlines_marked.push_back(selectedOutlineIndex(ui.selection));
    for (const Selection& s : ui.group)
        if (s.kind == ItemKind::Outline) key.outlines_marked.push_back(s.index);
    key.selected_route = selected_route;
    key.turntable = scene.turntable;
    key.fit = solution.turntable_fit;
    key.routes = solution.routes.size();
    key.dumps = scene.dumps.size();
    return key;
}

// The part of the site under the routes: the image or grid, and the barriers.
void drawBackdrop(ImDrawList* draw, AppState& state) {
    const UiState& ui = state.ui;
    const Scene& scene = state.doc.scene();
    const bool image_shown = state.site_image.texture != nullptr;
    if (image_shown) drawSiteImage(draw, ui.view, state.site_image, scene.site.calibration);
    if (!image_shown || ui.show_grid) drawGrid(draw, ui.view, scene.site.origin);
    drawOutlines(draw, ui.view, scene, ui.selection, ui.group, state.derived.barrierFills(state.doc), state.hatch_pattern,
                 state.textures);
}

void drawDumpTurntable(ImDrawList* draw, const AppState& state, const DumpPoint& dump, const Solution& solution) {
    drawTurntable(draw, state.ui.view, dump, state.doc.scene().turntable);
    drawTurntableMisfit(draw, state.ui.view, dump, solution.turntable_fit);
}

// What is drawn of the routes: `in` picks them (all when empty), the selected
// one apart. Every route passed is looked at for the cursor, drawn or not
// (`draw` null).
struct RoutePass {
    const std::vector<char>* in = nullptr;
    bool selected = false;  // the selected route alone
};

void drawRoutes(ImDrawList* draw, const AppState& state, const Solution& solution, const std::vector<int>& colour_of_route,
                int selected_route, const RoutePass& pass, ImVec2 cursor, PathHit& hit) {
    const UiState& ui = state.ui;
    const bool crowded_site = crowded(solution);
    // Thin lines are drawn without anti-aliasing: they are a quarter of the vertices.
    const ImDrawListFlags flags = draw ? draw->Flags : 0;
    if (draw && !pass.selected && crowded_site) draw->Flags &= ~ImDrawListFlags_AntiAliasedLines;
    for (std::size_t r = 0; r < solution.routes.size(); ++r) {
        const bool selected = static_cast<int>(r) == selected_route;
        if (selected != pass.selected) continue;
        const bool drawn = !pass.in || (*pass.in)[r];
        RouteDrawStyle style;
        style.colour = colours::route(colour_of_route[r]);
        style.selected = selected;
        style.dimmed = selected_route >= 0 && !selected;
        // On a crowded site the others are thin lines, with arrows on the
        // selected route alone.
        style.thin = !selected && crowded_site;
        style.arrows = ui.show_arrows && !style.thin;
        drawRoute(drawn ? draw : nullptr, ui.view, solution.routes[r], static_cast<int>(r), ui.variant, style, cursor, hit);
    }
    if (draw) draw->Flags = flags;
}

void drawPlainRoutes(ImDrawList* draw, const AppState& state, const Solution& solution,
                     const std::vector<int>& colour_of_route, const std::vector<char>* in) {
    // With Plain off, a variant with no clear path still shows where it
    // would run, so that the route does not vanish from the canvas.
    for (std::size_t r = 0; r < solution.routes.size(); ++r)
        if (!in || (*in)[r])
            drawPlainRoute(draw, state.ui.view, solution.routes[r], state.ui.variant, colours::route(colour_of_route[r]),
                           !state.ui.show_plain);
}

bool samePose(const Pose& a, const Pose& b) {
    return a.x_m == b.x_m && a.y_m == b.y_m && a.heading_rad == b.heading_rad;
}

}  // namespace

void drawSiteAndRoutes(AppState& state, RouteLayer& layer, const LayerPainter& painter, ImDrawList* draw,
                       const std::vector<int>& colour_of_route, int selected_route, ImVec2 cursor, PathHit& hit) {
    const Scene& scene = state.doc.scene();
    const Solution& solution = state.doc.solution();
    const UiState& ui = state.ui;
    const bool turntables = showsTurntable(ui.variant);

    if (!painter.available()) {
        drawBackdrop(draw, state);
        if (turntables)
            for (const DumpPoint& dump : scene.dumps) drawDumpTurntable(draw, state, dump, solution);
        if (ui.show_ground) drawGround(draw, ui.view, state.derived.ground(state.doc, !ImGui::IsAnyMouseDown()), ui.variant, state.hatch_pattern.id);
        if (ui.show_envelope) drawEnvelopes(draw, ui.view, state.derived.envelopes(state.doc), ui.variant, colour_of_route);
        drawPlainRoutes(draw, state, solution, colour_of_route, nullptr);
        drawRoutes(draw, state, solution, colour_of_route, selected_route, {}, cursor, hit);
        drawRoutes(draw, state, solution, colour_of_route, selected_route, {nullptr, true}, cursor, hit);
        return;
    }

    // What the layer holds and what has changed since: a route or dump it
    // holds that changed would show where it was, so it is drawn afresh
    // without them; one it left out is drawn over it.
    std::vector<std::uint64_t> looks(solution.routes.size());
    for (std::size_t r = 0; r < solution.routes.size(); ++r)
        looks[r] = routeLook(solution.routes[r], colours::route(colour_of_route[r]));
    RouteLayerKey key = keyOf(state, selected_route, solution);
    // Filled for what shows now (if perhaps not yet drawn by the shell).
    const bool comparable = key == layer.key && layer.key.site == scene.site && layer.key.barriers == scene.barriers &&
                            layer.routes.size() == looks.size() &&
                            layer.dumps.size() == scene.dumps.size();
    std::vector<char> live(looks.size(), 0), dump_live(scene.dumps.size(), 0);
    std::size_t live_count = 0;
    bool stale = false;
    if (comparable) {
        // A route still to be solved again after the edit will change: left
        // out with those that did, so that the picture is not drawn again
        // for each as it catches up.
        for (std::size_t r = 0; r < looks.size(); ++r) {
            live[r] = looks[r] != layer.routes[r] || state.doc.routeBehind(r);
            stale = stale || (live[r] && layer.routes[r] != 0);
            live_count += live[r];
        }
        for (std::size_t d = 0; d < scene.dumps.size(); ++d) {
            const std::optional<Pose>& held_pose = layer.dumps[d];
            dump_live[d] = !held_pose || !samePose(scene.dumps[d].pose, *held_pose);
            stale = stale || (dump_live[d] && held_pose);
            live_count += dump_live[d];
        }
    }
    // Drawn afresh when anything it shows but the routes and dumps changed;
    // when they did and nothing is held (an edit let go, or made at once),
    // with them all; while one is held, without those that changed; and
    // whenever most of them changed.
    const bool held = ImGui::IsAnyMouseDown();
    const bool most = 4 * live_count > looks.size() + scene.dumps.size();
    const bool afresh = !comparable || !layer.cached.painted || stale || (live_count > 0 && !held) || most;
    if (!comparable || !held || most) {
        std::fill(live.begin(), live.end(), 0);
        std::fill(dump_live.begin(), dump_live.end(), 0);
    }

    CachedLayer& cached = layer.cached;
    // The canvas's clip as the window's list has it (within the window's own).
    cached.min = draw->GetClipRectMin();
    cached.max = draw->GetClipRectMax();
    if (afresh) {
        if (!cached.list) cached.list = std::make_unique<ImDrawList>(ImGui::GetDrawListSharedData());
        ImDrawList* list = cached.list.get();
        list->_ResetForNewFrame();
        list->Flags = draw->Flags;
        list->PushTextureID(ImGui::GetIO().Fonts->TexID);
        list->PushClipRect(cached.min, cached.max, false);
        drawBackdrop(list, state);
        layer.dumps.assign(scene.dumps.size(), std::nullopt);
        for (std::size_t d = 0; d < scene.dumps.size(); ++d) {
            if (dump_live[d]) continue;
            if (turntables) drawDumpTurntable(list, state, scene.dumps[d], solution);
            layer.dumps[d] = scene.dumps[d].pose;
        }
        if (ui.show_ground) drawGround(list, ui.view, state.derived.ground(state.doc, !ImGui::IsAnyMouseDown()), ui.variant, state.hatch_pattern.id);
        if (ui.show_envelope) drawEnvelopes(list, ui.view, state.derived.envelopes(state.doc), ui.variant, colour_of_route);
        std::vector<char> kept(looks.size(), 0);
        for (std::size_t r = 0; r < looks.size(); ++r) kept[r] = !live[r];
        drawPlainRoutes(list, state, solution, colour_of_route, &kept);
        // Every route is looked at for the cursor below, in or out of the layer.
        PathHit unused;
        drawRoutes(list, state, solution, colour_of_route, selected_route, {&kept, false}, cursor, unused);
        list->PopClipRect();
        list->PopTextureID();
        cached.redraw = true;
        cached.painted = false;
        layer.key = std::move(key);
        layer.key.site = scene.site;
        layer.key.barriers = scene.barriers;
        layer.routes.assign(looks.size(), 0);
        for (std::size_t r = 0; r < looks.size(); ++r)
            if (kept[r]) layer.routes[r] = looks[r];
    }
    draw->AddCallback(painter.callback, &cached);
    draw->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
    // What changed since, over the layer: its turntables, then its routes.
    if (turntables)
        for (std::size_t d = 0; d < scene.dumps.size(); ++d)
            if (dump_live[d]) drawDumpTurntable(draw, state, scene.dumps[d], solution);
    drawPlainRoutes(draw, state, solution, colour_of_route, &live);
    drawRoutes(draw, state, solution, colour_of_route, selected_route, {&live, false}, cursor, hit);
    drawRoutes(draw, state, solution, colour_of_route, selected_route, {nullptr, true}, cursor, hit);
}

}  // namespace haulpath::ui
