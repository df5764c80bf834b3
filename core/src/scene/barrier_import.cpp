#include "haulpath/scene/barrier_import.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "haulpath/scene/ignored_entities.h"
#include "haulpath/scene/layout_layers.h"
#include "haulpath/scene/limits.h"
#include "haulpath/scene/site_grid.h"

namespace haulpath {

namespace {

std::string lower(std::string text) {
    for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

bool contains_any(const std::string& text, std::initializer_list<const char*> words) {
    for (const char* word : words)
        if (text.find(word) != std::string::npos) return true;
    return false;
}

// At most `bytes` bytes of `text`, not cutting a UTF-8 character in two.
std::string truncated(const std::string& text, std::size_t bytes) {
    if (text.size() <= bytes) return text;
    std::size_t end = bytes;
    while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
    return text.substr(0, end);
}

// The part of a barrier's name its layer gives, leaving room for " 500".
std::string name_base(const std::string& layer) {
    const std::string base = layer.empty() ? std::string("layer") : layer;
    return truncated(base, limits::kMaxNameBytes - 4);
}

// Whether an existing barrier's name is one an import of `base` gives: the
// base itself, or the base, a space and a number.
bool named_from(const std::string& name, const std::string& base) {
    if (same_layer(name, base)) return true;
    if (name.size() < base.size() + 2 || name[base.size()] != ' ') return false;
    if (!same_layer(name.substr(0, base.size()), base)) return false;
    const std::string number = name.substr(base.size() + 1);
    return number.find_first_not_of("0123456789") == std::string::npos && number[0] != '0';
}

std::size_t count_on(const std::vector<CadProblem>& problems, const std::string& layer) {
    return static_cast<std::size_t>(std::count_if(problems.begin(), problems.end(),
                                                  [&](const CadProblem& p) { return same_layer(p.source.layer, layer); }));
}

bool any_ignored_on(const std::vector<CadIgnored>& ignored, const std::string& layer) {
    return std::any_of(ignored.begin(), ignored.end(), [&](const CadIgnored& i) { return same_layer(i.layer, layer); });
}

// The same outline: its vertices in the same order from the same first one,
// each within what a drawing's six decimals keep of a coordinate.
bool same_outline(const Polygon& a, const Polygon& b) {
    constexpr double kWithinM = 1e-6;
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::fabs(a[i].x_m - b[i].x_m) > kWithinM || std::fabs(a[i].y_m - b[i].y_m) > kWithinM) return false;
    return true;
}

// An outline joined from several entities, or with ends snapped, counted.
void count_joined(const CadOutline& outline, BarrierImportSummary& summary) {
    if (outline.pieces <= 1 && outline.ends_snapped == 0) return;
    ++summary.outlines_joined;
    summary.pieces_joined += outline.pieces;
    summary.ends_snapped += outline.ends_snapped;
    summary.largest_snap_m = std::max(summary.largest_snap_m, outline.largest_snap_m);
}

}  // namespace

std::string CadSource::entity_text() const {
    const std::string type = entity_type.empty() ? std::string("entity") : entity_type;
    if (!handle.empty()) return type + " " + handle;
    return type + " entity " + std::to_string(entity);
}

std::string CadSource::text() const {
    std::string text = "layer " + layer + ", " + entity_text();
    if (!within.empty()) text += " in " + within;
    if (joined_count > 0) {
        text += " joined to ";
        for (std::size_t i = 0; i < joined.size(); ++i) {
            if (i > 0) text += i + 1 == joined.size() && joined_count == joined.size() ? " and " : ", ";
            text += joined[i];
        }
        if (joined_count > joined.size()) text += " and " + std::to_string(joined_count - joined.size()) + " more";
    }
    return text;
}

BarrierImportSummary joined_outlines(const CadOutlines& drawing) {
    BarrierImportSummary summary;
    summary.snap_m = drawing.snap_m;
    for (const CadOutline& outline : drawing.outlines) count_joined(outline, summary);
    return summary;
}

std::string expanded_text(const CadOutlines& drawing) {
    const std::size_t n = drawing.inserts_expanded;
    if (n == 0) return "";
    return std::to_string(n) + (n == 1 ? " block reference expanded" : " block references expanded");
}

std::string joining_text(const BarrierImportSummary& summary) {
    if (summary.outlines_joined == 0) return "";
    const auto plural = [](std::size_t n, const char* one, const char* many) {
        return std::to_string(n) + " " + (n == 1 ? one : many);
    };
    char snap[64];
    std::snprintf(snap, sizeof snap, "ends are joined within %.3f m", summary.snap_m);
    std::string text = plural(summary.outlines_joined, "outline", "outlines") + " joined end to end from " +
                       plural(summary.pieces_joined, "entity", "entities");
    if (summary.ends_snapped == 0) return text + ", every end on the next (" + snap + ")";
    char widest[48];
    std::snprintf(widest, sizeof widest, "%.3f m", summary.largest_snap_m);
    return text + ", " + plural(summary.ends_snapped, "end", "ends") + " snapped to the next (" + widest +
           " apart at most; " + snap + ")";
}

bool same_layer(const std::string& a, const std::string& b) { return a.size() == b.size() && lower(a) == lower(b); }

BarrierKind barrier_kind_for_layer(const std::string& layer) {
    const std::string name = lower(layer);
    if (contains_any(name, {"build", "bldg"})) return BarrierKind::Building;
    if (contains_any(name, {"stockpile", "stock pile", "stock_pile", "stock-pile"})) return BarrierKind::Stockpile;
    if (contains_any(name, {"berm", "bund", "windrow"})) return BarrierKind::Berm;
    return BarrierKind::Other;
}

bool import_reads_layer(const BarrierImportOptions& options, const std::string& layer) {
    const bool boundary = options.boundary_layer && same_layer(layer, *options.boundary_layer);
    return boundary || (options.barrier_layer ? same_layer(layer, *options.barrier_layer) : !is_layout_output_layer(layer));
}

namespace {

// The import itself, of outlines already less the site's origin.
BarrierImportSummary import_held(Scene& scene, const CadOutlines& drawing, const BarrierImportOptions& options) {
    const std::optional<std::string>& barrier_layer = options.barrier_layer;
    const std::optional<std::string>& boundary_layer = options.boundary_layer;
    if (barrier_layer && boundary_layer && same_layer(*barrier_layer, *boundary_layer))
        throw BarrierImportError("layer " + *barrier_layer + " cannot give both the barriers and the boundary");

    const auto is_boundary = [&](const std::string& layer) { return boundary_layer && same_layer(layer, *boundary_layer); };
    // By default every layer but the boundary's and those Haulpath's own
    // layout drawing writes what it worked out on, so that the drawing it
    // exported gives back its barriers, not its paths and envelopes.
    const auto is_barrier = [&](const std::string& layer) {
        return barrier_layer ? same_layer(layer, *barrier_layer) : !is_boundary(layer) && !is_layout_output_layer(layer);
    };

    BarrierImportSummary summary;
    for (const CadProblem& problem : drawing.problems)
        if (import_reads_layer(options, problem.source.layer)) summary.problems.push_back(problem);
    // Told, not refused: a LINE beside the boundary's polyline is a drawing's
    // annotation as often as a mistake, and the outline taken is still whole.
    const IgnoredEntityNotes ignored = ignored_entity_notes(drawing, options);
    summary.entities_not_read = ignored.entities;
    summary.notes = ignored.lines;

    // The boundary: exactly one closed outline on its layer, and nothing there
    // that failed, so that the one taken is surely the one meant.
    std::optional<Polygon> boundary;
    if (boundary_layer) {
        std::vector<const CadOutline*> found;
        for (const CadOutline& outline : drawing.outlines)
            if (is_boundary(outline.source.layer)) found.push_back(&outline);
        const std::size_t failed = count_on(drawing.problems, *boundary_layer);
        if (found.size() > 1)
            throw BarrierImportError("layer " + *boundary_layer + ": " + std::to_string(found.size()) +
                                     " closed outlines; the boundary must be exactly one");
        if (failed > 0)
            throw BarrierImportError("layer " + *boundary_layer + ": " + std::to_string(failed) +
                                     (failed == 1 ? " outline has a problem" : " outlines have problems") +
                                     "; the boundary must be exactly one closed outline");
        if (found.empty()) throw BarrierImportError("layer " + *boundary_layer + ": no closed outline for the boundary");
        boundary = found.front()->vertices;
    }

    summary.snap_m = drawing.snap_m;
    for (const CadOutline& outline : drawing.outlines)
        if (is_barrier(outline.source.layer) || is_boundary(outline.source.layer)) count_joined(outline, summary);

    // The barrier outlines, layer by layer in the order the drawing first uses
    // each layer (named as the drawing first spells it).
    std::vector<std::string> layers;
    std::map<std::string, std::vector<const CadOutline*>> by_layer;  // by lower-case name
    for (const CadOutline& outline : drawing.outlines) {
        if (!is_barrier(outline.source.layer)) continue;
        auto& list = by_layer[lower(outline.source.layer)];
        if (list.empty()) layers.push_back(outline.source.layer);
        list.push_back(&outline);
    }
    if (barrier_layer && layers.empty())
        throw BarrierImportError("layer " + *barrier_layer + ": no closed outline to import" +
                                 (count_on(drawing.problems, *barrier_layer) > 0 || any_ignored_on(drawing.ignored, *barrier_layer)
                                      ? " (see the problems above)"
                                      : ""));
    if (layers.empty() && !boundary) throw BarrierImportError("no closed outline to import");

    std::vector<Barrier> kept;
    for (const Barrier& barrier : scene.barriers) {
        const bool replaced = std::any_of(layers.begin(), layers.end(),
                                          [&](const std::string& layer) { return named_from(barrier.name, name_base(layer)); });
        if (replaced) {
            ++summary.barriers_replaced;
        } else {
            kept.push_back(barrier);
        }
    }
    std::set<std::string> taken;
    for (const Barrier& barrier : kept) taken.insert(lower(barrier.name));

    std::vector<Barrier> added;
    for (const std::string& layer : layers) {
        // An outline a barrier the import keeps already has is that barrier,
        // drawn back (the layout drawing Haulpath exported, imported again).
        std::vector<const CadOutline*> outlines;
        for (const CadOutline* outline : by_layer[lower(layer)]) {
            const bool there = std::any_of(kept.begin(), kept.end(),
                                           [&](const Barrier& b) { return same_outline(b.vertices, outline->vertices); });
            if (there) {
                ++summary.barriers_already_there;
            } else {
                outlines.push_back(outline);
            }
        }
        const std::string base = name_base(layer);
        std::size_t number = outlines.size() == 1 ? 0 : 1;  // a layer's only outline takes the layer's name
        for (const CadOutline* outline : outlines) {
            std::string name;
            // Numbers skip names a barrier drawn in Haulpath already has.
            do {
                name = number == 0 ? base : base + " " + std::to_string(number);
                ++number;
            } while (taken.count(lower(name)) != 0);
            taken.insert(lower(name));
            added.push_back({name, outline->kind.value_or(barrier_kind_for_layer(layer)), outline->vertices});
        }
    }
    if (kept.size() + added.size() > limits::kMaxBarriers)
        throw BarrierImportError("the drawing's outlines would make " + std::to_string(kept.size() + added.size()) +
                                 " barriers; a project holds at most " + std::to_string(limits::kMaxBarriers));

    summary.barriers_added = added.size();
    kept.insert(kept.end(), added.begin(), added.end());
    scene.barriers = std::move(kept);
    if (boundary) {
        scene.site.boundary = std::move(boundary);
        summary.boundary_set = true;
    }
    return summary;
}

}  // namespace

BarrierImportSummary import_barriers(Scene& scene, const CadOutlines& drawing, const BarrierImportOptions& options) {
    // The drawing is in the site's grid. A site still worked from the grid's
    // zero takes an origin near a drawing in a survey grid first (with the
    // positions it has), so that its geometry is worked near zero.
    Scene staged = scene;
    std::optional<Vec2> origin_set;
    if (staged.site.origin == Vec2{}) {
        std::vector<Vec2> positions;
        for (const CadOutline& outline : drawing.outlines)
            if (import_reads_layer(options, outline.source.layer))
                positions.insert(positions.end(), outline.vertices.begin(), outline.vertices.end());
        if (!positions.empty()) {
            const Scene grid = scene_in_grid(staged);
            for (const EntryExitPair& pair : grid.pairs) {
                positions.push_back(pair.entry.position());
                positions.push_back(pair.exit.position());
            }
            for (const DumpPoint& dump : grid.dumps) positions.push_back(dump.pose.position());
            const Vec2 origin = origin_for(positions);
            if (origin != Vec2{}) {
                if (const std::optional<std::string> problem = set_site_origin(staged, origin))
                    throw BarrierImportError("the drawing is far from the site: working both from an origin near "
                                             "the drawing puts " + *problem);
                origin_set = origin;
            }
        }
    }
    // Each outline less the origin, or left out when it is then farther from
    // it than a site's positions may be.
    CadOutlines held = drawing;
    held.outlines.clear();
    std::size_t far = 0;
    for (const CadOutline& outline : drawing.outlines) {
        CadOutline moved = outline;
        bool fits = true;
        for (Vec2& v : moved.vertices) {
            v = site_from_grid(staged.site, v);
            fits = fits && limits::kCoordinateM.contains(v.x_m) && limits::kCoordinateM.contains(v.y_m);
        }
        if (fits) {
            held.outlines.push_back(std::move(moved));
        } else {
            held.problems.push_back(
                {outline.source, "more than " + within_text() + " from the site's origin " + grid_text(staged.site.origin)});
            if (import_reads_layer(options, outline.source.layer)) ++far;
        }
    }
    BarrierImportSummary summary;
    try {
        summary = import_held(staged, held, options);
    } catch (const BarrierImportError& error) {
        // A refusal for want of outlines names those too far to be taken:
        // a drawing in a survey grid beside a site that is not in it.
        if (far == 0) throw;
        throw BarrierImportError(std::string(error.what()) + ": " +
                                 std::to_string(far) + (far == 1 ? " outline lies" : " outlines lie") +
                                 " more than " + within_text() + " from the site's origin " +
                                 grid_text(staged.site.origin) +
                                 ", as a drawing in a survey grid does beside a site that is not; place the site in "
                                 "the drawing's grid first (Set origin)");
    }
    summary.origin_set = origin_set;
    scene = std::move(staged);
    return summary;
}

}  // namespace haulpath
