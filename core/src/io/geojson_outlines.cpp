#include "haulpath/io/geojson_outlines.h"

#include <cmath>
#include <optional>

#include "dxf_groups.h"
#include "dxf_ignored.h"
#include "haulpath/io/bounded_file.h"
#include "haulpath/scene/layout_layers.h"
#include "haulpath/scene/limits.h"
#include "json_reading.h"
#include "outline_checks.h"

namespace haulpath {

namespace {

using Json = json_reading::Json;

std::string text_of(const Json& properties, const char* key) {
    if (!properties.is_object()) return "";
    const auto found = properties.find(key);
    if (found == properties.end()) return "";
    if (found->is_string()) return found->get<std::string>().substr(0, 255);
    if (found->is_number()) return found->dump();
    return "";
}

std::optional<BarrierKind> kind_named(const std::string& name) {
    for (const BarrierKind kind : {BarrierKind::Building, BarrierKind::Stockpile, BarrierKind::Berm, BarrierKind::Other})
        if (name == barrier_kind_name(kind)) return kind;
    return std::nullopt;
}

// GeoJSON's own coordinates (RFC 7946) are longitude and latitude: a file
// that names a geographic system, or names none and lies within them, is
// not in a mine's grid.
bool in_degrees(const Json& root) {
    const auto crs = root.find("crs");
    if (crs != root.end()) {
        const std::string name = crs->is_object() && crs->contains("properties") ? text_of((*crs)["properties"], "name") : "";
        return name.find("CRS84") != std::string::npos || name.find("EPSG::4326") != std::string::npos ||
               name.find("EPSG:4326") != std::string::npos || name.find("EPSG::4283") != std::string::npos ||
               name.find("EPSG::7844") != std::string::npos;
    }
    return false;
}

class Reader {
public:
    Reader(const std::string& label, const DxfReadOptions& options) : label_(label), options_(options) {}

    CadOutlines read(const Json& root) {
        if (!root.is_object()) fail("expected a GeoJSON object, got " + json_reading::shown_value(root));
        if (root.contains("haulpath_project")) fail("a Haulpath project, not a drawing (DXF or GeoJSON)");
        if (in_degrees(root))
            fail("its coordinates are longitude and latitude; reproject it to the mine's grid (ogr2ogr -t_srs "
                 "EPSG:...) and import it again");
        const std::string type = text_of(root, "type");
        if (type == "FeatureCollection") {
            const auto features = root.find("features");
            if (features == root.end() || !features->is_array()) fail("/features: expected an array of features");
            for (std::size_t i = 0; i < features->size(); ++i) feature((*features)[i], i);
        } else if (type == "Feature") {
            feature(root, 0);
        } else {
            fail("not GeoJSON: its type is " + json_reading::shown_value(root.value("type", Json())) +
                 ", not a FeatureCollection or a Feature");
        }
        if (skipped_ > 0)
            result_.problems.push_back({first_skipped_, "not read, nor the " + std::to_string(skipped_ - 1) +
                                                            " after it: at most " + std::to_string(kMaxDxfOutlines) +
                                                            " outlines are read from a drawing"});
        if (!any_in_grid_ && all_in_degrees_ && !result_.outlines.empty())
            fail("its coordinates all lie within longitude and latitude (GeoJSON's default when it names no "
                 "coordinate system); reproject it to the mine's grid (ogr2ogr -t_srs EPSG:...)");
        ignored_.move_into(result_);
        result_.snap_m = options_.snap_m;
        return std::move(result_);
    }

private:
    [[noreturn]] void fail(const std::string& problem) const { throw DxfError(label_ + ": " + problem); }

    void feature(const Json& f, std::size_t index) {
        CadSource source;
        source.entity = index + 1;
        if (!f.is_object() || text_of(f, "type") != "Feature") {
            source.layer = "0";
            source.entity_type = "feature";
            add_problem(source, "not a GeoJSON Feature");
            return;
        }
        const Json properties = f.value("properties", Json::object());
        const std::string kind = text_of(properties, "kind");
        source.handle = text_of(f, "id");
        // The layer: Haulpath's own layout's as its DXF names them, else the
        // feature's layer or name.
        if (kind == "boundary") {
            source.layer = kLayoutBoundaryLayer;
        } else if (kind == "envelope") {
            // Haulpath's own worked-out ground, on the layer its DXF layout
            // writes it on: left out unless that layer is asked for.
            source.layer =
                layout_envelope_layer(text_of(properties, "pair"), text_of(properties, "dump"), text_of(properties, "variant"));
        } else if (kind == "ground") {
            // As its DXF layout writes it: the ground with a turntable or reversing.
            source.layer = text_of(properties, "variant") == "turntable" ? kLayoutGroundTurntableLayer
                                                                          : kLayoutGroundReverseLayer;
        } else if (!text_of(properties, "layer").empty()) {
            source.layer = text_of(properties, "layer");
        } else if (!text_of(properties, "name").empty()) {
            source.layer = text_of(properties, "name");
        } else {
            source.layer = "0";
        }
        if (!wanted(source.layer)) return;
        const auto geometry = f.find("geometry");
        if (geometry == f.end() || geometry->is_null()) {
            source.entity_type = "feature";
            ignored_.add(source);
            return;
        }
        const std::string type = geometry->is_object() ? text_of(*geometry, "type") : "";
        source.entity_type = type.empty() ? "geometry" : type;
        const auto coordinates = geometry->is_object() ? geometry->find("coordinates") : geometry->end();
        if (type == "Polygon" || type == "MultiPolygon") {
            if (coordinates == geometry->end() || !coordinates->is_array()) {
                add_problem(source, "a " + type + " without its coordinates");
                return;
            }
            const std::optional<BarrierKind> barrier_kind = kind_named(text_of(properties, "barrier_kind"));
            if (type == "Polygon") {
                polygon(source, *coordinates, barrier_kind);
            } else {
                for (std::size_t k = 0; k < coordinates->size(); ++k) {
                    CadSource part = source;
                    part.handle = (source.handle.empty() ? "" : source.handle + " ") + "part " + std::to_string(k + 1);
                    polygon(part, (*coordinates)[k], barrier_kind);
                }
            }
            return;
        }
        // Points and lines (a path, a dump) are not outlines.
        ignored_.add(source);
    }

    void polygon(const CadSource& source, const Json& rings, std::optional<BarrierKind> kind) {
        if (!rings.is_array() || rings.empty()) return add_problem(source, "a polygon without its ring");
        if (rings.size() > 1)
            return add_problem(source, "has " + std::to_string(rings.size() - 1) +
                                           (rings.size() == 2 ? " hole" : " holes") +
                                           "; a barrier is an outline without holes: draw each part as its own");
        const Json& ring = rings[0];
        if (!ring.is_array()) return add_problem(source, "a ring that is not a list of positions");
        if (ring.size() > limits::kMaxOutlineVertices + 1)
            return add_problem(source, "more than " + std::to_string(limits::kMaxOutlineVertices) +
                                           " vertices, the most an outline may have");
        Polygon outline;
        for (const Json& position : ring) {
            if (!position.is_array() || position.size() < 2 || !position[0].is_number() || !position[1].is_number())
                return add_problem(source, "a position that is not [x, y]: " + json_reading::shown_value(position));
            const Vec2 p{position[0].get<double>(), position[1].get<double>()};
            outline.push_back(p);
            const bool degrees = std::fabs(p.x_m) <= 180.0 && std::fabs(p.y_m) <= 90.0;
            all_in_degrees_ = all_in_degrees_ && degrees;
            any_in_grid_ = any_in_grid_ || !degrees;
        }
        if (outline.size() < 2 || !(outline.front() == outline.back()))
            return add_problem(source, "its ring does not end where it begins, as GeoJSON's must");
        outline.pop_back();
        if (const std::optional<std::string> why = cad_outline_problem(outline)) return add_problem(source, *why);
        if (full()) return skip(source);
        CadOutline out;
        out.source = source;
        out.vertices = std::move(outline);
        out.kind = kind;
        result_.outlines.push_back(std::move(out));
    }

    bool wanted(const std::string& layer) const {
        if (options_.layers.empty()) return true;
        for (const std::string& l : options_.layers)
            if (same_layer(l, layer)) return true;
        return false;
    }

    bool full() const { return result_.outlines.size() + result_.problems.size() >= kMaxDxfOutlines; }
    void skip(const CadSource& source) {
        if (skipped_++ == 0) first_skipped_ = source;
    }
    void add_problem(const CadSource& source, const std::string& problem) {
        if (full()) return skip(source);
        result_.problems.push_back({source, problem});
    }

    const std::string& label_;
    const DxfReadOptions& options_;
    CadOutlines result_;
    dxf::IgnoredTally ignored_;
    std::size_t skipped_ = 0;
    CadSource first_skipped_;
    bool all_in_degrees_ = true, any_in_grid_ = false;
};

}  // namespace

CadOutlines parse_geojson_outlines(const std::string& text, const std::string& file_label, const DxfReadOptions& options) {
    if (text.size() > kMaxDxfFileBytes) throw DxfError(too_large_message(file_label, kMaxDxfFileBytes, "a drawing"));
    Json root;
    try {
        root = json_reading::parse_json(text, file_label);
    } catch (const ProjectError& error) {
        throw DxfError(error.what());
    }
    return Reader(file_label, options).read(root);
}

CadOutlines read_drawing_outlines(const std::string& path, const DxfReadOptions& options) {
    std::string error;
    const std::optional<std::string> text = read_bounded_file(path, kMaxDxfFileBytes, "a drawing", error);
    if (!text) throw DxfError(error);
    const std::size_t first = text->find_first_not_of(" \t\r\n");
    if (first != std::string::npos && (*text)[first] == '{') return parse_geojson_outlines(*text, path, options);
    return parse_dxf_outlines(*text, path, options);
}

}  // namespace haulpath
