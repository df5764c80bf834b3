#include "haulpath/scene/outline_edits.h"

#include <algorithm>
#include <cmath>

#include "haulpath/scene/limits.h"
#include "haulpath/scene/scene_edits.h"

namespace haulpath {

namespace {

Polygon* outline_for_edit(Scene& scene, int which) {
    if (which == kBoundary) return scene.site.boundary ? &*scene.site.boundary : nullptr;
    if (which < 0 || which >= static_cast<int>(scene.barriers.size())) return nullptr;
    return &scene.barriers[which].vertices;
}

// Replaces the outline with `vertices` when they make one.
bool replace(Scene& scene, int which, const Polygon& vertices) {
    Polygon* target = outline_for_edit(scene, which);
    if (target == nullptr || outline_problem(vertices)) return false;
    *target = vertices;
    return true;
}

bool name_taken(const Scene& scene, const std::string& name, int except) {
    for (std::size_t i = 0; i < scene.barriers.size(); ++i) {
        if (static_cast<int>(i) != except && scene.barriers[i].name == name) return true;
    }
    return false;
}

}  // namespace

const Polygon* outline(const Scene& scene, int which) {
    if (which == kBoundary) return scene.site.boundary ? &*scene.site.boundary : nullptr;
    if (which < 0 || which >= static_cast<int>(scene.barriers.size())) return nullptr;
    return &scene.barriers[which].vertices;
}

std::optional<std::string> outline_problem(const Polygon& vertices) {
    if (vertices.size() > limits::kMaxOutlineVertices) {
        return "more than " + std::to_string(limits::kMaxOutlineVertices) + " vertices";
    }
    for (const Vec2& v : vertices) {
        if (!limits::kCoordinateM.contains(v.x_m) || !limits::kCoordinateM.contains(v.y_m)) {
            return "a vertex outside the coordinates a project may hold (" + limits::kCoordinateM.text() + ")";
        }
    }
    return polygon_problem(vertices);
}

std::string unique_barrier_name(const Scene& scene, const std::string& stem) {
    for (std::size_t n = scene.barriers.size() + 1;; ++n) {
        const std::string name = stem + " " + std::to_string(n);
        if (!name_taken(scene, name, -1)) return name;
    }
}

int add_barrier(Scene& scene, const std::string& stem, BarrierKind kind, const Polygon& vertices) {
    if (scene.barriers.size() >= limits::kMaxBarriers || outline_problem(vertices)) return -1;
    scene.barriers.push_back({unique_barrier_name(scene, stem), kind, vertices});
    return static_cast<int>(scene.barriers.size()) - 1;
}

int duplicate_barrier(Scene& scene, int index, Vec2 by_m) {
    if (index < 0 || index >= static_cast<int>(scene.barriers.size())) return -1;
    const Barrier& original = scene.barriers[index];
    Polygon vertices = original.vertices;
    for (Vec2& v : vertices) v = v + by_m;
    const BarrierKind kind = original.kind;
    return add_barrier(scene, copy_stem(original.name), kind, vertices);
}

bool delete_barrier(Scene& scene, int index) {
    if (index < 0 || index >= static_cast<int>(scene.barriers.size())) return false;
    scene.barriers.erase(scene.barriers.begin() + index);
    return true;
}

bool rename_barrier(Scene& scene, int index, const std::string& name) {
    if (index < 0 || index >= static_cast<int>(scene.barriers.size())) return false;
    if (name.empty() || name.size() > limits::kMaxNameBytes || name_taken(scene, name, index)) return false;
    scene.barriers[index].name = name;
    return true;
}

bool set_boundary(Scene& scene, const std::optional<Polygon>& vertices) {
    if (vertices && outline_problem(*vertices)) return false;
    scene.site.boundary = vertices;
    return true;
}

bool move_vertex(Scene& scene, int which, int vertex, Vec2 to_m) {
    const Polygon* current = outline(scene, which);
    if (current == nullptr || vertex < 0 || vertex >= static_cast<int>(current->size())) return false;
    Polygon moved = *current;
    moved[vertex] = to_m;
    return replace(scene, which, moved);
}

bool insert_vertex(Scene& scene, int which, int position, Vec2 at_m) {
    const Polygon* current = outline(scene, which);
    if (current == nullptr) return false;
    Polygon grown = *current;
    position = std::max(0, std::min(position, static_cast<int>(grown.size())));
    grown.insert(grown.begin() + position, at_m);
    return replace(scene, which, grown);
}

bool delete_vertex(Scene& scene, int which, int vertex) {
    const Polygon* current = outline(scene, which);
    if (current == nullptr || vertex < 0 || vertex >= static_cast<int>(current->size())) return false;
    Polygon fewer = *current;
    fewer.erase(fewer.begin() + vertex);
    return replace(scene, which, fewer);
}

bool move_outline(Scene& scene, int which, Vec2 by_m) {
    const Polygon* current = outline(scene, which);
    if (current == nullptr || !std::isfinite(by_m.x_m) || !std::isfinite(by_m.y_m)) return false;
    Polygon moved = *current;
    for (Vec2& v : moved) v = v + by_m;
    return replace(scene, which, moved);
}

bool turn_outline(Scene& scene, int which, Vec2 centre_m, double turn_rad) {
    const Polygon* current = outline(scene, which);
    if (current == nullptr || !std::isfinite(centre_m.x_m) || !std::isfinite(centre_m.y_m) || !std::isfinite(turn_rad))
        return false;
    const double c = std::cos(turn_rad), s = std::sin(turn_rad);
    Polygon turned = *current;
    for (Vec2& v : turned) {
        const Vec2 d = v - centre_m;
        v = Vec2{centre_m.x_m + c * d.x_m - s * d.y_m, centre_m.y_m + s * d.x_m + c * d.y_m};
    }
    return replace(scene, which, turned);
}

}  // namespace haulpath
