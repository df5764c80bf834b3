#include "haulpath/io/dxf_outlines.h"

#include <dl_creationadapter.h>
#include <dl_dxf.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string_view>
#include <variant>

#include "dxf_ignored.h"
#include "haulpath/io/bounded_file.h"
#include "haulpath/geom/geometry.h"
#include "haulpath/scene/limits.h"

// dxflib turns the groups of each entity into polylines, vertices with their
// bulges, flags and circles. It trusts its input, though: a vertex count
// (LWPOLYLINE group 90) sizes an allocation, a bulge before the first vertex
// is written before that allocation, a line longer than its buffer or a read
// error loops for ever, and it parses handles as decimal. So the file is split
// into its groups here first (the framing of a DXF: a code line, a value line),
// and dxflib is handed, one outline at a time, only the entities that can be
// outlines, only on the layers wanted, each checked and with its numbers
// written afresh. The work and the memory are then bounded by the file's size.

namespace haulpath {

namespace {

constexpr std::size_t kMostVertices = limits::kMaxOutlineVertices;

std::string_view trimmed(std::string_view text) {
    const std::size_t begin = text.find_first_not_of(" \t\r\n");
    if (begin == std::string_view::npos) return {};
    const std::size_t end = text.find_last_not_of(" \t\r\n");
    return text.substr(begin, end - begin + 1);
}

std::optional<double> parse_number(std::string_view text) {
    text = trimmed(text);
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
    return value;
}

std::optional<long> parse_whole(std::string_view text) {
    text = trimmed(text);
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    long value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
}

// A number as dxflib reads it back exactly, whatever the locale.
std::string number_text(double value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

// A value shown in a message: cut short, and any byte that is not printable
// ASCII (a binary file's) shown as '?'.
std::string quoted(std::string_view text) {
    const std::size_t most = 40;
    std::string shown(text.substr(0, most));
    for (char& c : shown)
        if (c < ' ' || c > '~') c = '?';
    return "\"" + shown + (text.size() > most ? "...\"" : "\"");
}

std::string metres(double value_m) {
    char text[48];
    std::snprintf(text, sizeof text, "%.3f m", value_m);
    return text;
}

// ---------------------------------------------------------------- groups

struct Group {
    int code = 0;
    std::string_view value;
    std::size_t line = 0;  // of the code, from 1
};

// The file as its groups: a code line (a whole number) and a value line.
class GroupReader {
public:
    GroupReader(const std::string& text, const std::string& label) : text_(text), label_(label) {}

    bool next(Group& group) {
        std::string_view code_line;
        if (!line(code_line)) return false;
        group.line = line_number_;
        const std::optional<long> code = parse_whole(code_line);
        if (!code || *code < -5 || *code > 1071) {
            if (line_number_ == 1) throw DxfError(label_ + ": not a DXF drawing: it does not begin with a group code");
            throw DxfError(label_ + ": line " + std::to_string(line_number_) + ": expected a group code, got " +
                           quoted(trimmed(code_line)));
        }
        group.code = static_cast<int>(*code);
        if (!line(group.value))
            throw DxfError(label_ + ": line " + std::to_string(line_number_) + ": group code " + std::to_string(*code) +
                           " has no value: the file is cut short");
        return true;
    }

private:
    bool line(std::string_view& out) {
        if (at_ >= text_.size()) return false;
        const std::size_t end = text_.find('\n', at_);
        const std::size_t stop = end == std::string::npos ? text_.size() : end;
        out = std::string_view(text_).substr(at_, stop - at_);
        if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
        at_ = end == std::string::npos ? text_.size() : end + 1;
        ++line_number_;
        return true;
    }

    const std::string& text_;
    const std::string& label_;
    std::size_t at_ = 0;
    std::size_t line_number_ = 0;
};

// ---------------------------------------------------------------- dxflib

// What dxflib made of one outline's groups.
struct DxfShape {
    bool polyline = false;
    bool circle = false;
    int flags = 0;
    struct Vertex {
        double x_m, y_m, bulge;
    };
    std::vector<Vertex> vertices;
    double centre_x_m = 0.0, centre_y_m = 0.0, radius_m = 0.0;
    double extrusion[3] = {0.0, 0.0, 1.0};
};

class ShapeAdapter : public DL_CreationAdapter {
public:
    DxfShape shape;

    void addPolyline(const DL_PolylineData& data) override {
        shape = DxfShape{};
        shape.polyline = true;
        shape.flags = data.flags;
        getExtrusion()->getDirection(shape.extrusion);
    }
    void addVertex(const DL_VertexData& data) override {
        if (shape.polyline) shape.vertices.push_back({data.x, data.y, data.bulge});
    }
    void addCircle(const DL_CircleData& data) override {
        shape = DxfShape{};
        shape.circle = true;
        shape.centre_x_m = data.cx;
        shape.centre_y_m = data.cy;
        shape.radius_m = data.radius;
        getExtrusion()->getDirection(shape.extrusion);
    }
};

// ---------------------------------------------------------------- outlines

struct Vertex {
    Vec2 p;
    double bulge = 0.0;
};

// Appends the chords of the arc from `from` to `to` (bulge: the tangent of a
// quarter of its signed turn, positive counter-clockwise), `from` itself first
// and `to` left to the next vertex. False once `polygon` would pass the limit.
bool append_segment(Polygon& polygon, Vec2 from, Vec2 to, double bulge) {
    polygon.push_back(from);
    const double chord_m = norm(to - from);
    if (bulge == 0.0 || chord_m == 0.0) return polygon.size() <= kMostVertices;
    const double sweep_rad = 4.0 * std::atan(bulge);
    const double abs_bulge = std::fabs(bulge);
    // r = c (1 + b^2) / 4|b| and the centre's offset from the chord's middle,
    // c (1 - b^2) / 4b, written so that no b^2 can overflow.
    const double radius_m = 0.25 * chord_m * (abs_bulge + 1.0 / abs_bulge);
    const double offset_m = 0.25 * chord_m * (1.0 / bulge - bulge);
    const Vec2 along = (1.0 / chord_m) * (to - from);
    const Vec2 centre = 0.5 * (from + to) + offset_m * perp(along);
    const std::size_t room = kMostVertices + 1 - std::min(polygon.size(), kMostVertices + 1);
    const std::size_t chords = arc_chord_count(radius_m, std::fabs(sweep_rad), room + 1);
    const double start_rad = std::atan2(from.y_m - centre.y_m, from.x_m - centre.x_m);
    for (std::size_t i = 1; i < chords; ++i) {
        const double angle_rad = start_rad + sweep_rad * static_cast<double>(i) / static_cast<double>(chords);
        polygon.push_back(centre + radius_m * Vec2{std::cos(angle_rad), std::sin(angle_rad)});
        if (polygon.size() > kMostVertices) return false;
    }
    return polygon.size() <= kMostVertices;
}

std::string more_than_vertices(bool after_arcs) {
    return "more than " + std::to_string(kMostVertices) + " vertices" +
           (after_arcs ? " once its arcs are drawn as chords within " + metres(kArcSagittaM) : std::string()) +
           ", the most an outline may have";
}

// The outline a polyline's vertices make, or why they make none.
std::variant<Polygon, std::string> polyline_outline(std::vector<Vertex> raw, bool closed_flag) {
    if (raw.size() > kMostVertices) return more_than_vertices(false);
    // A vertex repeated at once draws nothing; its bulge was on a chord of no length.
    std::vector<Vertex> vertices;
    for (const Vertex& v : raw) {
        if (!vertices.empty() && vertices.back().p == v.p) {
            vertices.back().bulge = v.bulge;
        } else {
            vertices.push_back(v);
        }
    }
    // Ending where it began closes it, as a CAD user draws a shape by hand.
    bool closed = closed_flag;
    if (vertices.size() >= 2 && vertices.front().p == vertices.back().p) {
        vertices.pop_back();
        closed = true;
    }
    if (!closed) {
        if (vertices.size() < 2) return std::string("not closed");
        return "not closed: its ends are " + metres(norm(vertices.back().p - vertices.front().p)) + " apart";
    }
    Polygon polygon;
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        const Vertex& v = vertices[i];
        if (!append_segment(polygon, v.p, vertices[(i + 1) % vertices.size()].p, v.bulge)) return more_than_vertices(true);
    }
    return polygon;
}

std::variant<Polygon, std::string> circle_outline(Vec2 centre, double radius_m) {
    if (!(radius_m > 0.0)) return "a circle of radius " + metres(radius_m);
    const std::size_t chords = std::max<std::size_t>(3, arc_chord_count(radius_m, 2.0 * kPi, kMostVertices + 1));
    if (chords > kMostVertices) return more_than_vertices(true);
    Polygon polygon;
    for (std::size_t i = 0; i < chords; ++i) {
        const double angle_rad = 2.0 * kPi * static_cast<double>(i) / static_cast<double>(chords);
        polygon.push_back(centre + radius_m * Vec2{std::cos(angle_rad), std::sin(angle_rad)});
    }
    return polygon;
}

std::optional<std::string> outline_problem(const Polygon& polygon) {
    for (Vec2 p : polygon) {
        if (!limits::kGridCoordinateM.contains(p.x_m) || !limits::kGridCoordinateM.contains(p.y_m))
            return "a vertex at (" + number_text(p.x_m) + ", " + number_text(p.y_m) + ") is outside the " +
                   limits::kGridCoordinateM.text() + " a project allows";
    }
    const std::optional<std::string> problem = polygon_problem(polygon);
    if (!problem) return std::nullopt;
    if (problem->rfind("fewer than", 0) == 0) return *problem;
    return "crosses itself: " + *problem;
}

// ---------------------------------------------------------------- the reader

// The groups dxflib is given, of the entities it is given; the rest it does not
// need. 210, 220, 230: the extrusion direction (a mirrored entity has z -1).
bool forwarded(int code) {
    switch (code) {
        case 10: case 20: case 30: case 40: case 42: case 70: case 90: case 210: case 220: case 230: return true;
        default: return false;
    }
}

bool whole_number_code(int code) { return code == 70 || code == 90; }

struct Entity {
    std::string type;
    CadSource source;
    bool paper_space = false;
    std::vector<std::pair<int, std::string>> groups;  // forwarded, numbers written afresh
    std::size_t x_count = 0, y_count = 0;
    std::optional<long> declared_vertices;  // LWPOLYLINE group 90
    bool data_before_first_x = false;
    std::string problem;
    bool overflow = false;
};

// The lengths a site plan is drawn in, by their $INSUNITS code, and a metre's
// worth of each (exact by definition: the international inch, foot, yard and
// mile; the US survey foot is 1200/3937 m). Astronomical and atomic units are
// left out: no site plan is drawn in them.
struct DrawingUnit {
    long code;
    const char* name;
    double metres;
};
constexpr DrawingUnit kDrawingUnits[] = {
    {1, "inches", 0.0254},          {2, "feet", 0.3048},
    {3, "miles", 1609.344},         {4, "millimetres", 0.001},
    {5, "centimetres", 0.01},       {6, "metres", 1.0},
    {7, "kilometres", 1000.0},      {9, "mils", 0.0000254},
    {10, "yards", 0.9144},          {14, "decimetres", 0.1},
    {15, "decametres", 10.0},       {16, "hectometres", 100.0},
    {21, "US survey feet", 1200.0 / 3937.0}, {22, "US survey inches", 100.0 / 3937.0},
    {23, "US survey yards", 3600.0 / 3937.0}, {24, "US survey miles", 6336000.0 / 3937.0},
};

const DrawingUnit* drawing_unit(long code) {
    for (const DrawingUnit& unit : kDrawingUnits)
        if (unit.code == code) return &unit;
    return nullptr;
}

// An R12 POLYLINE read so far: its VERTEX entities follow it up to its SEQEND.
// At namespace scope, so that std::optional may build one inside OutlineReader.
struct Polyline {
    CadSource source;
    std::string problem;
    std::string text;
    std::size_t vertices = 0;
};

class OutlineReader {
public:
    OutlineReader(const std::string& label, const DxfReadOptions& options) : label_(label), options_(options) {}

    CadOutlines read(const std::string& text) {
        if (text.empty()) throw DxfError(label_ + ": the file is empty, not a DXF drawing");
        if (text.rfind("AutoCAD Binary DXF", 0) == 0)
            throw DxfError(label_ + ": a binary DXF; save the drawing as an ASCII DXF");
        GroupReader groups(text, label_);
        Group group;
        bool first = true;
        bool saw_eof = false;
        while (groups.next(group)) {
            if (first && group.code != 999) {
                if (group.code != 0 || trimmed(group.value) != "SECTION")
                    throw DxfError(label_ + ": not a DXF drawing: it does not begin with a SECTION");
                first = false;
            }
            if (take(group)) {
                saw_eof = true;
                break;
            }
        }
        if (first) throw DxfError(label_ + ": not a DXF drawing: it holds no SECTION");
        if (!saw_eof) throw DxfError(label_ + ": ends before its EOF group: the file is cut short");
        if (skipped_outlines_ > 0) {
            const std::string rest =
                skipped_outlines_ == 1 ? "" : ", nor the " + std::to_string(skipped_outlines_ - 1) + " after it";
            result_.problems.push_back({first_skipped_, "not read" + rest + ": at most " +
                                                            std::to_string(kMaxDxfOutlines) +
                                                            " outlines are read from a drawing"});
        }
        ignored_.move_into(result_);
        return std::move(result_);
    }

private:
    // One group; true at the drawing's EOF.
    bool take(const Group& group) {
        const std::string_view value = trimmed(group.value);
        if (group.code == 0) {
            if (entity_) finish_entity();
            if (value == "EOF") {
                close_polyline("ends without its SEQEND");
                return true;
            }
            if (value == "SECTION") {
                section_.clear();
                expect_section_name_ = true;
            } else if (value == "ENDSEC") {
                close_polyline("ends without its SEQEND");
                section_.clear();
            } else if (section_ == "ENTITIES") {
                entity_.emplace();
                entity_->type = std::string(value);
                entity_->source.entity = ++entity_count_;
                entity_->source.entity_type = entity_->type;
                entity_->source.layer = "0";  // DXF's default layer
            }
            return false;
        }
        if (expect_section_name_ && group.code == 2) {
            section_ = std::string(value);
            expect_section_name_ = false;
            return false;
        }
        if (section_ == "HEADER") {
            if (group.code == 9) variable_ = std::string(value);
            if (group.code == 70 && variable_ == "$INSUNITS") check_units(value);
            return false;
        }
        if (entity_) collect(*entity_, group.code, value);
        return false;
    }

    // The drawing's unit: its lengths are read as metres times its worth, and
    // the import says so. No unit said (or "unitless", 0) is read as metres.
    void check_units(std::string_view value) {
        const std::optional<long> code = parse_whole(value);
        if (!code || *code == 0 || *code == 6) return;
        const DrawingUnit* unit = drawing_unit(*code);
        if (!unit)
            throw DxfError(label_ + ": the drawing's units are unit code " + std::to_string(*code) + " ($INSUNITS " +
                           std::to_string(*code) +
                           "), not a length a site plan is drawn in; save it in metres, millimetres or feet");
        // Entities read before it would have been read as metres.
        if (entity_count_ > 0)
            throw DxfError(label_ + ": the drawing states its units ($INSUNITS) after its entities, not in its header "
                                    "before them");
        metres_per_unit_ = unit->metres;
        result_.units = std::string("drawn in ") + unit->name + " ($INSUNITS " + std::to_string(*code) +
                        "), read as metres: each length times " + number_text(unit->metres);
    }

    void collect(Entity& entity, int code, std::string_view value) {
        if (code == 5) {
            if (entity.source.handle.empty()) entity.source.handle = std::string(value.substr(0, 16));
            return;
        }
        if (code == 8) {
            entity.source.layer = std::string(value.substr(0, 255));
            return;
        }
        if (code == 67) {
            entity.paper_space = parse_whole(value).value_or(0) == 1;
            return;
        }
        if (!forwarded(code)) return;
        if (code == 10) ++entity.x_count;
        if (code == 20) ++entity.y_count;
        if ((code == 20 || code == 30 || code == 42) && entity.x_count == 0) entity.data_before_first_x = true;
        // Enough for an outline at the limit; beyond it the entity is refused anyway.
        if (entity.groups.size() >= 4 * (kMostVertices + 1) + 16) {
            entity.overflow = true;
            return;
        }
        std::string text;
        if (whole_number_code(code)) {
            const std::optional<long> number = parse_whole(value);
            if (!number || *number < 0 || *number > 1'000'000'000) {
                if (entity.problem.empty())
                    entity.problem = "group " + std::to_string(code) + " is not a whole number: " + quoted(value);
                return;
            }
            if (code == 90 && !entity.declared_vertices) entity.declared_vertices = *number;
            text = std::to_string(*number);
        } else {
            const std::optional<double> number = parse_number(value);
            if (!number) {
                if (entity.problem.empty())
                    entity.problem = std::string(code == 42 ? "a bulge" : code == 40 ? "a radius" : "a coordinate") +
                                     " that is not a finite number (group " + std::to_string(code) + ": " +
                                     quoted(value) + ")";
                return;
            }
            // Lengths (coordinates and radii) in metres; a bulge has no unit.
            const double in_metres = code == 42 ? *number : *number * metres_per_unit_;
            if (!std::isfinite(in_metres)) {
                if (entity.problem.empty())
                    entity.problem = std::string(code == 40 ? "a radius" : "a coordinate") + " too large in metres (group " +
                                     std::to_string(code) + ": " + quoted(value) + ")";
                return;
            }
            text = number_text(in_metres);
        }
        entity.groups.emplace_back(code, std::move(text));
    }

    bool wanted(const Entity& entity) const {
        if (entity.paper_space) return false;  // the sheet's layout, not the site
        if (options_.layers.empty()) return true;
        return std::any_of(options_.layers.begin(), options_.layers.end(),
                           [&](const std::string& layer) { return same_layer(layer, entity.source.layer); });
    }

    void finish_entity() {
        Entity entity = std::move(*entity_);
        entity_.reset();
        const std::string& type = entity.type;
        if (type == "VERTEX") {
            add_vertex(entity);
        } else if (type == "SEQEND") {
            if (polyline_) {
                polyline_->text += "0\nSEQEND\n";
                run_outline(polyline_->source, polyline_->problem, polyline_->text);
                polyline_.reset();
            }
        } else if (type == "LWPOLYLINE" || type == "CIRCLE" || type == "POLYLINE") {
            close_polyline("ends without its SEQEND");
            if (!wanted(entity)) return;
            if (type == "POLYLINE") {
                polyline_.emplace();
                polyline_->source = entity.source;
                polyline_->problem = entity.problem;
                polyline_->text = "0\nPOLYLINE\n" + groups_text(entity, {70, 210, 220, 230});
                return;
            }
            std::string problem = entity.problem;
            if (problem.empty()) problem = type == "CIRCLE" ? circle_problem(entity) : lwpolyline_problem(entity);
            run_outline(entity.source, problem, "0\n" + type + "\n" + groups_text(entity, {}));
        } else {
            // Another entity in the middle of a POLYLINE's vertices ends it.
            close_polyline("ends without its SEQEND");
            // Told of, not dropped unsaid: a barrier drawn as lines or as a
            // block would otherwise be missing from the import without a word.
            if (!dxf::is_sub_entity(type) && wanted(entity)) ignored_.add(entity.source);
        }
    }

    void add_vertex(const Entity& vertex) {
        if (!polyline_) return;  // a vertex of a polyline not read, or of none
        Polyline& polyline = *polyline_;
        if (!polyline.problem.empty()) return;
        // A spline's control point (vertex flag 16) is not on the curve; the
        // fitted vertices are.
        for (const auto& [code, value] : vertex.groups)
            if (code == 70 && (std::stol(value) & 16)) return;
        if (!vertex.problem.empty()) {
            polyline.problem = "vertex " + std::to_string(polyline.vertices + 1) + ": " + vertex.problem;
            return;
        }
        if (vertex.x_count != 1 || vertex.y_count != 1) {
            polyline.problem = "vertex " + std::to_string(polyline.vertices + 1) + " lacks its x or y coordinate";
            return;
        }
        if (++polyline.vertices > kMostVertices) {
            polyline.problem = more_than_vertices(false);
            return;
        }
        polyline.text += "0\nVERTEX\n" + groups_text(vertex, {10, 20, 42, 70});
    }

    void close_polyline(const std::string& problem) {
        if (!polyline_) return;
        result_.problems.push_back({polyline_->source, polyline_->problem.empty() ? problem : polyline_->problem});
        polyline_.reset();
    }

    static std::string lwpolyline_problem(const Entity& entity) {
        if (entity.x_count > kMostVertices || entity.overflow) return more_than_vertices(false);
        if (!entity.declared_vertices) return "no vertex count (group 90)";
        if (entity.data_before_first_x) return "a bulge or coordinate before its first vertex";
        if (entity.x_count != entity.y_count) return "a vertex lacks its x or y coordinate";
        if (*entity.declared_vertices != static_cast<long>(entity.x_count))
            return "says it has " + std::to_string(*entity.declared_vertices) + " vertices (group 90) but has " +
                   std::to_string(entity.x_count);
        return "";
    }

    static std::string circle_problem(const Entity& entity) {
        const auto has = [&](int code) {
            return std::any_of(entity.groups.begin(), entity.groups.end(), [&](const auto& g) { return g.first == code; });
        };
        if (!has(10) || !has(20) || !has(40)) return "a circle without its centre or radius";
        return "";
    }

    // The groups of `entity` with these codes (all forwarded ones when empty).
    static std::string groups_text(const Entity& entity, std::initializer_list<int> codes) {
        std::string text;
        for (const auto& [code, value] : entity.groups) {
            if (codes.size() > 0 && std::find(codes.begin(), codes.end(), code) == codes.end()) continue;
            text += std::to_string(code) + "\n" + value + "\n";
        }
        return text;
    }

    // Hands one outline's groups to dxflib and checks what it makes of them.
    void run_outline(const CadSource& source, const std::string& problem, const std::string& groups) {
        if (result_.outlines.size() + result_.problems.size() >= kMaxDxfOutlines) {
            if (skipped_outlines_++ == 0) first_skipped_ = source;
            return;
        }
        if (!problem.empty()) {
            result_.problems.push_back({source, problem});
            return;
        }
        ShapeAdapter adapter;
        DL_Dxf dxf;
        // The EOF group makes dxflib finish the entity before it.
        std::istringstream stream(groups + "0\nEOF\n");
        try {
            dxf.in(stream, &adapter);
        } catch (const std::exception& error) {
            result_.problems.push_back({source, std::string("cannot be read: ") + error.what()});
            return;
        }
        const DxfShape& shape = adapter.shape;
        const std::variant<Polygon, std::string> made = outline_of(shape);
        if (const std::string* why = std::get_if<std::string>(&made)) {
            result_.problems.push_back({source, *why});
            return;
        }
        const Polygon& polygon = std::get<Polygon>(made);
        if (const std::optional<std::string> why = outline_problem(polygon)) {
            result_.problems.push_back({source, *why});
            return;
        }
        result_.outlines.push_back({source, polygon});
    }

    static std::variant<Polygon, std::string> outline_of(const DxfShape& shape) {
        if (!shape.polyline && !shape.circle) return std::string("cannot be read");
        // Polyline flags: 1 closed, 8 a 3D polyline (world coordinates), 16 a
        // polygon mesh, 64 a polyface mesh.
        if (shape.polyline && (shape.flags & (16 | 64))) return std::string("a mesh, not an outline");
        const bool world = shape.polyline && (shape.flags & 8);
        // Entities are drawn in their own plane; one seen from below (extrusion
        // 0, 0, -1, as a mirrored entity is stored) has x the other way.
        const double* normal = shape.extrusion;
        const bool flat = std::fabs(normal[0]) < 1e-9 && std::fabs(normal[1]) < 1e-9 && std::fabs(normal[2]) > 0.5;
        if (!world && !flat)
            return "not drawn in plan (extrusion " + number_text(normal[0]) + ", " + number_text(normal[1]) + ", " +
                   number_text(normal[2]) + ")";
        const double x_sign = !world && normal[2] < 0.0 ? -1.0 : 1.0;
        std::variant<Polygon, std::string> made;
        if (shape.circle) {
            made = circle_outline({shape.centre_x_m, shape.centre_y_m}, shape.radius_m);
        } else {
            std::vector<Vertex> vertices;
            // A 3D polyline has no arcs.
            for (const DxfShape::Vertex& v : shape.vertices) vertices.push_back({{v.x_m, v.y_m}, world ? 0.0 : v.bulge});
            made = polyline_outline(std::move(vertices), shape.flags & 1);
        }
        if (Polygon* polygon = std::get_if<Polygon>(&made)) {
            for (Vec2& p : *polygon) p.x_m *= x_sign;
        }
        return made;
    }

    const std::string& label_;
    const DxfReadOptions& options_;
    CadOutlines result_;
    double metres_per_unit_ = 1.0;
    std::string section_;
    bool expect_section_name_ = false;
    std::string variable_;
    std::optional<Entity> entity_;
    std::size_t entity_count_ = 0;
    std::optional<Polyline> polyline_;
    std::size_t skipped_outlines_ = 0;
    CadSource first_skipped_;
    dxf::IgnoredTally ignored_;
};

}  // namespace

std::size_t arc_chord_count(double radius_m, double sweep_rad, std::size_t most) {
    most = std::max<std::size_t>(most, 1);
    if (!(radius_m > 0.0) || !(sweep_rad > 0.0) || !std::isfinite(radius_m) || !std::isfinite(sweep_rad)) return 1;
    // A chord spanning an angle a lies r (1 - cos(a/2)) = 2 r sin^2(a/4) from
    // its arc at the most; written with the sine, which keeps its precision
    // when the radius is huge and the angle tiny.
    const double ratio = kArcSagittaM / (2.0 * radius_m);
    if (ratio >= 1.0) return 1;
    const double widest_rad = 4.0 * std::asin(std::sqrt(ratio));
    const double needed = std::ceil(sweep_rad / widest_rad);
    if (!(needed < static_cast<double>(most))) return most;
    std::size_t chords = std::max<std::size_t>(1, static_cast<std::size_t>(needed));
    // The ceiling can land a hair short of the bound in floating point.
    const auto sagitta_m = [&](std::size_t n) {
        const double s = std::sin(sweep_rad / (4.0 * static_cast<double>(n)));
        return 2.0 * radius_m * s * s;
    };
    while (chords < most && sagitta_m(chords) > kArcSagittaM) ++chords;
    return chords;
}

CadOutlines parse_dxf_outlines(const std::string& text, const std::string& file_label, const DxfReadOptions& options) {
    if (text.size() > kMaxDxfFileBytes) throw DxfError(too_large_message(file_label, kMaxDxfFileBytes, "a drawing"));
    return OutlineReader(file_label, options).read(text);
}

CadOutlines read_dxf_outlines(const std::string& path, const DxfReadOptions& options) {
    std::string error;
    const std::optional<std::string> text = read_bounded_file(path, kMaxDxfFileBytes, "a drawing", error);
    if (!text) throw DxfError(error);
    return parse_dxf_outlines(*text, path, options);
}

}  // namespace haulpath
