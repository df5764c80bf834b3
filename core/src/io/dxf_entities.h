#pragma once
// One DXF entity as the reader collects its groups, and what it draws: a
// line or curve (dxf_curves.h), a block reference to expand, an entity that
// is not read, or why it cannot be read. LINE, ARC, ELLIPSE, SPLINE and
// INSERT are read here from their groups, each number checked; polylines and
// circles are read with dxflib (dxf_outlines.cpp) and made curves here.
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dxf_curves.h"
#include "haulpath/scene/barrier_import.h"

namespace haulpath::dxf {

struct Entity {
    std::string type;
    CadSource source;
    bool paper_space = false;
    // For dxflib (polylines, vertices, circles): the groups it needs, their
    // numbers written afresh, lengths in metres.
    std::vector<std::pair<int, std::string>> groups;
    // For the entities read here: each number of the codes they use, as the
    // drawing writes it.
    std::vector<std::pair<int, double>> values;
    std::string name;  // group 2: a block's, or the block a reference places
    std::size_t x_count = 0, y_count = 0;
    std::optional<long> declared_vertices;  // LWPOLYLINE group 90
    bool data_before_first_x = false;
    std::string problem;
    bool overflow = false;
};

// Whether the entities of `type` are read from `values` (drawn_from_values).
bool read_from_values(const std::string& type);

// A block reference: the block placed at `at`, scaled and turned, and for a
// MINSERT copied in columns and rows.
struct InsertRef {
    std::string block;
    Vec2 at;  // in metres
    double scale_x = 1.0, scale_y = 1.0, rotation_rad = 0.0;
    long columns = 1, rows = 1;
    double column_step_m = 0.0, row_step_m = 0.0;
    bool mirrored = false;  // seen from below (extrusion 0, 0, -1)
};

struct Drawn {
    enum class Kind { Curve, Insert, Ignored, Problem };
    Kind kind = Kind::Problem;
    CadSource source;
    std::string problem;
    Curve curve;
    InsertRef insert;
};

// A LINE, ARC, ELLIPSE, SPLINE or INSERT, its lengths times `metres_per_unit`.
Drawn drawn_from_values(const Entity& entity, double metres_per_unit);

struct PolylineVertex {
    Vec2 p;
    double bulge = 0.0;
};

// A polyline's line through its vertices (arcs where a bulge says), or why
// there is none; closed when flagged or when it ends where it began.
Drawn polyline_drawn(const CadSource& source, std::vector<PolylineVertex> vertices, bool closed_flag);
Drawn circle_drawn(const CadSource& source, Vec2 centre, double radius_m);

// Whether an extrusion direction is the plan's, up or down (a mirrored entity
// is stored seen from below); the message when it is neither.
bool in_plan(const double normal[3]);
std::string not_in_plan(const double normal[3]);

}  // namespace haulpath::dxf
