#pragma once
// Outlines drawn in CAD, taken into a scene: which layer gives barriers and
// which the site's boundary, the names and kinds the barriers take, and what a
// second import of the same drawing replaces. The drawing itself is read in io
// (io/dxf_outlines.h); this layer only needs its outlines.
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "haulpath/geom/polygon.h"
#include "haulpath/scene/scene.h"

namespace haulpath {

// Where in a drawing an outline or a problem comes from.
struct CadSource {
    std::string layer;
    std::string handle;       // the entity's handle as the drawing writes it; empty when it has none
    std::size_t entity = 0;   // its position among the drawing's entities, from 1, for one without a handle
    std::string entity_type;  // "LWPOLYLINE", "LINE", "ARC"...; "TEXT", "HATCH"... for one not read
    // The block references that placed it, innermost first: "block SHED
    // (INSERT 2E)"; empty for an entity drawn in model space.
    std::string within;
    // The entities joined to it end to end into one outline, the first few
    // as "ARC 2B", and how many in all.
    std::vector<std::string> joined;
    std::size_t joined_count = 0;

    // "layer STOCKPILE, LWPOLYLINE 2F" (or "..., LWPOLYLINE entity 7" without
    // a handle), then " in block SHED (INSERT 2E)", then " joined to ARC 2B
    // and LINE 2C".
    std::string text() const;
    // "LWPOLYLINE 2F", or "LWPOLYLINE entity 7".
    std::string entity_text() const;
};

// Of the entities joined into one outline, this many are named.
inline constexpr std::size_t kCadJoinedListed = 3;

// A closed, simple outline, its arcs already drawn as chords.
struct CadOutline {
    CadSource source;
    Polygon vertices;
    // The entities it was joined from end to end (1: drawn closed), and the
    // joints whose ends were apart and met half-way, with the widest gap.
    std::size_t pieces = 1;
    std::size_t ends_snapped = 0;
    double largest_snap_m = 0.0;
    // The kind the file gives it (a GeoJSON feature's barrier_kind); none:
    // the kind its layer's name says.
    std::optional<BarrierKind> kind;
};

// An outline left out, and why ("not closed", "crosses itself: ...").
struct CadProblem {
    CadSource source;
    std::string problem;

    std::string text() const { return source.text() + ": " + problem; }
};

// A drawing's entities of one type on one layer that are not outlines (lines,
// arcs, splines, block references, fills, text): how many, why they are not
// read, and the first few. Counted rather than listed, so that a site plan of
// a million contour lines still tells of them in a few lines.
struct CadIgnored {
    std::string layer;        // as the drawing first spells it
    std::string entity_type;  // "LINE"
    std::string reason;       // "not an outline; draw barriers as closed polylines"
    std::size_t count = 0;
    std::vector<CadSource> first;  // at most kCadIgnoredListed, in drawing order
};

// Of each type of entity not read, this many are named with their layer and
// handle; the rest are counted.
inline constexpr std::size_t kCadIgnoredListed = 3;

struct CadOutlines {
    std::vector<CadOutline> outlines;
    std::vector<CadProblem> problems;
    // In the order the drawing first uses each layer and type.
    std::vector<CadIgnored> ignored;
    // Entities not read past the most layer and type pairs a reader keeps;
    // their layers are not known.
    std::size_t ignored_unsorted = 0;
    // The drawing's unit when it is not metres, as the import tells it:
    // "drawn in millimetres ($INSUNITS 4), read as metres: each length times
    // 0.001"; empty for metres or no unit said.
    std::string units;
    // The tolerance within which ends were joined (DxfReadOptions::snap_m).
    double snap_m = 0.0;
    // Block references expanded, and the entities they placed (nested ones
    // counted where they land).
    std::size_t inserts_expanded = 0;
    std::size_t entities_placed = 0;
};

struct BarrierImportOptions {
    // Barriers from this layer only; none: from every layer but the boundary's
    // and those on which Haulpath's layout drawing writes its paths, envelopes,
    // points and crossings (scene/layout_layers.h).
    std::optional<std::string> barrier_layer;
    // The layer holding the site's boundary; none: the boundary stays as it is.
    std::optional<std::string> boundary_layer;
};

struct BarrierImportSummary {
    std::size_t barriers_added = 0;
    std::size_t barriers_replaced = 0;  // earlier imports of the same layers, removed
    std::size_t barriers_already_there = 0;  // outlines a barrier kept already has, not added again
    bool boundary_set = false;
    // The origin the site took, in the grid, when the drawing is a survey
    // grid's and the site was worked from the grid's zero (site_grid.h).
    std::optional<Vec2> origin_set;
    // The problems on the layers this import read (the others are not its business).
    std::vector<CadProblem> problems;
    // Of the outlines taken, those joined from several entities or with
    // ends snapped together: how many, from how many entities, and the
    // snaps (joining_text).
    std::size_t outlines_joined = 0;
    std::size_t pieces_joined = 0;
    std::size_t ends_snapped = 0;
    double largest_snap_m = 0.0;
    double snap_m = 0.0;
    // The entities on those layers that are not outlines: how many, and what
    // to say of them (ignored_entity_notes).
    std::size_t entities_not_read = 0;
    std::vector<std::string> notes;
};

// An import that cannot be done as asked; the scene is left as it was.
class BarrierImportError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// What an import says of the outlines it joined: "3 outlines joined end to
// end from 9 entities, 2 ends snapped together (0.030 m apart at most; ends
// are joined within 0.050 m)"; empty when none was.
std::string joining_text(const BarrierImportSummary& summary);

// The joining counts of every outline of `drawing` (the rest of the summary
// empty), for what a drawing holds before its layers are chosen.
BarrierImportSummary joined_outlines(const CadOutlines& drawing);

// "2 block references expanded"; empty when the drawing expanded none.
std::string expanded_text(const CadOutlines& drawing);

// Layer names compare as CAD compares them: ASCII letters in any case.
bool same_layer(const std::string& a, const std::string& b);

// Whether an import with `options` takes barriers or the boundary from `layer`.
bool import_reads_layer(const BarrierImportOptions& options, const std::string& layer);

// What a layer's name says of what is drawn on it: building, stockpile, berm,
// else other.
BarrierKind barrier_kind_for_layer(const std::string& layer);

// Adds the chosen outlines, in the site's grid, to `scene` as barriers (and
// the boundary), or throws
// BarrierImportError and leaves it unchanged. Barriers are named after their
// layer, numbered from 1 when a layer has several ("STOCKPILE 2"); the
// barriers of an earlier import of a layer (named the layer, or the layer and
// a number) are replaced by the layer's outlines now, so importing a drawing
// again does not duplicate it. A layer none of whose outlines can be used
// keeps its barriers.
BarrierImportSummary import_barriers(Scene& scene, const CadOutlines& drawing, const BarrierImportOptions& options);

}  // namespace haulpath
