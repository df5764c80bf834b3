// Reading a project: the JSON parsed, every value checked against the format,
// errors as "FILE: /json/pointer: problem", unknown keys kept.
#include "haulpath/io/project_file.h"


#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <system_error>
#include <utility>

#include "haulpath/io/image_size.h"
#include "project_format.h"

namespace haulpath {

namespace {

using namespace project_format;

// ---------------------------------------------------------------------------
// Message parts

// JSON pointer tokens escape "~" and "/" (RFC 6901).
std::string pointer_token(const std::string& key) {
    std::string token;
    for (char c : key) {
        if (c == '~') {
            token += "~0";
        } else if (c == '/') {
            token += "~1";
        } else {
            token += c;
        }
    }
    return token;
}

std::string child_pointer(const std::string& parent, const std::string& key) {
    return parent + "/" + pointer_token(key);
}

std::string child_pointer(const std::string& parent, std::size_t index) {
    return parent + "/" + std::to_string(index);
}

// The root's pointer is "", which would vanish from a message.
std::string shown_pointer(const std::string& pointer) { return pointer.empty() ? "/" : pointer; }

bool is_utf8_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

// A value as JSON text, cut short so a wrong 5000-element array cannot flood
// the message.
std::string shown_value(const Json& value) {
    constexpr std::size_t kMaxChars = 60;
    const std::string text = value.dump();
    if (text.size() <= kMaxChars) return text;
    std::size_t cut = kMaxChars - 3;
    while (cut > 0 && is_utf8_continuation(text[cut])) --cut;  // keep the message valid UTF-8
    return text.substr(0, cut) + "...";
}

std::string json_quoted(const std::string& text) { return Json(text).dump(); }


std::string system_message(int error_number) { return std::generic_category().message(error_number); }

// ---------------------------------------------------------------------------
// JSON syntax errors

// "line L, column C" of the byte at `offset`, both 1-based; columns count UTF-8
// characters, as editors do.
std::string describe_position(const std::string& text, std::size_t offset) {
    offset = std::min(offset, text.size());
    std::size_t line = 1;
    std::size_t column = 1;
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else if (!is_utf8_continuation(text[i])) {
            ++column;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// nlohmann's message, e.g. "[json.exception.parse_error.101] parse error at line
// 1, column 9: syntax error while parsing object key - unexpected '}'; expected
// string literal", shortened to "unexpected '}'; expected string literal": we
// report the position ourselves, and its echo of the last token read can be long
// and span lines.
std::string short_parse_reason(const std::string& what) {
    std::string reason = without_exception_id(what);
    const auto erase_through = [&reason](const std::string& marker) {
        const std::size_t at = reason.find(marker);
        if (at != std::string::npos) reason.erase(0, at + marker.size());
    };
    erase_through(": ");
    if (reason.rfind("syntax error while parsing ", 0) == 0) erase_through(" - ");

    const std::size_t last_read = reason.find("; last read: '");
    if (last_read != std::string::npos) {
        const std::size_t expected = reason.rfind("'; expected ");
        const std::string tail =
            expected != std::string::npos && expected > last_read ? reason.substr(expected + 1) : "";
        reason = reason.substr(0, last_read) + tail;
    }
    return reason.empty() ? "not valid JSON" : reason;
}

// nlohmann rejects a number beyond the range of a double (1e400) while parsing,
// without saying where it was. This walks the text again, tracking the JSON
// pointer of the value being read, and is left there when the parser stops.
class NumberOverflowLocator : public nlohmann::json_sax<Json> {
public:
    std::string pointer() const {
        std::string pointer;
        for (const Frame& frame : frames_) {
            pointer =
                frame.in_array ? child_pointer(pointer, frame.index) : child_pointer(pointer, frame.key);
        }
        return pointer;
    }

    bool null() override { return value_done(); }
    bool boolean(bool) override { return value_done(); }
    bool number_integer(number_integer_t) override { return value_done(); }
    bool number_unsigned(number_unsigned_t) override { return value_done(); }
    bool number_float(number_float_t, const string_t&) override { return value_done(); }
    bool string(string_t&) override { return value_done(); }
    bool binary(binary_t&) override { return value_done(); }
    bool start_object(std::size_t) override {
        frames_.push_back({false, 0, {}});
        return true;
    }
    bool key(string_t& key) override {
        frames_.back().key = key;
        return true;
    }
    bool end_object() override {
        frames_.pop_back();
        return value_done();
    }
    bool start_array(std::size_t) override {
        frames_.push_back({true, 0, {}});
        return true;
    }
    bool end_array() override {
        frames_.pop_back();
        return value_done();
    }
    bool parse_error(std::size_t, const std::string&, const Json::exception&) override { return false; }

private:
    struct Frame {
        bool in_array;
        std::size_t index;  // of the next element, in an array
        std::string key;    // of the current member, in an object
    };

    bool value_done() {
        if (!frames_.empty() && frames_.back().in_array) ++frames_.back().index;
        return true;
    }

    std::vector<Frame> frames_;
};

// Refuses text nested deeper than kMaxJsonDepth before the parser sees it: a
// deep value would otherwise cost a stack frame a level wherever it is
// printed. Counts brackets outside strings.
void check_depth(const std::string& text, const std::string& file_label) {
    int depth = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\') {
                ++i;
            } else if (c == '"') {
                in_string = false;
            }
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxJsonDepth) {
                throw ProjectError(file_label + ": " + describe_position(text, i) + ": nested more than " +
                                   std::to_string(kMaxJsonDepth) + " levels deep");
            }
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
}

Json parse_json(const std::string& text, const std::string& file_label) {
    check_depth(text, file_label);
    try {
        return Json::parse(text);
    } catch (const Json::parse_error& error) {
        // `byte` counts the characters read, so the offending one is just before.
        const std::size_t offset = error.byte == 0 ? 0 : error.byte - 1;
        throw ProjectError(file_label + ": " + describe_position(text, offset) + ": " +
                           short_parse_reason(error.what()));
    } catch (const Json::out_of_range&) {
        // The parser's only out_of_range error: a number too large for a double.
        NumberOverflowLocator locator;
        Json::sax_parse(text, &locator);
        throw ProjectError(file_label + ": " + shown_pointer(locator.pointer()) +
                           ": expected a finite number");
    }
}
// ---------------------------------------------------------------------------
// Reading values

// What a load has found so far: the messages carry the file label, and unknown
// fields go straight into the scene being built.
class LoadContext {
public:
    LoadContext(std::string file_label, LoadedProject& project)
        : file_label_(std::move(file_label)), project_(project) {}

    [[noreturn]] void fail(const std::string& pointer, const std::string& problem) const {
        throw ProjectError(message(pointer, problem));
    }

    void warn(const std::string& pointer, const std::string& problem) {
        project_.warnings.push_back(message(pointer, problem));
    }

    void keep_unknown(const std::string& pointer, const Json& value) {
        project_.scene.unknown_fields[pointer] = value.dump();
        warn(pointer, "unknown field, kept as is");
    }

private:
    std::string message(const std::string& pointer, const std::string& problem) const {
        return file_label_ + ": " + shown_pointer(pointer) + ": " + problem;
    }

    std::string file_label_;
    LoadedProject& project_;
};


double read_number(const LoadContext& context, const Json& value, const std::string& pointer, const ValueRange& range) {
    if (!value.is_number()) context.fail(pointer, "expected a number, got " + shown_value(value));
    const double number = value.get<double>();
    if (!range.contains(number)) context.fail(pointer, range.problem(shown_value(value)));
    return number;
}

// Names and other text: at most `max_bytes` of UTF-8.
std::string read_string(const LoadContext& context, const Json& value, const std::string& pointer,
                        std::size_t max_bytes) {
    if (!value.is_string()) context.fail(pointer, "expected a string, got " + shown_value(value));
    const std::string& text = value.get_ref<const std::string&>();
    if (text.size() > max_bytes) {
        context.fail(pointer, "must be at most " + std::to_string(max_bytes) + " bytes long, got " +
                                  std::to_string(text.size()));
    }
    return text;
}

// One JSON object being read. It hands out fields by name and remembers which
// were asked for, so that the rest can be kept as unknown fields.
class ObjectReader {
public:
    ObjectReader(LoadContext& context, const Json& value, std::string pointer)
        : context_(context), object_(value), pointer_(std::move(pointer)) {
        if (!object_.is_object()) {
            context_.fail(pointer_, "expected an object, got " + shown_value(object_));
        }
    }

    LoadContext& context() const { return context_; }
    const std::string& pointer() const { return pointer_; }
    std::string pointer_to(const std::string& key) const { return child_pointer(pointer_, key); }

    // The field, or nullptr when the object lacks it.
    const Json* optional(const std::string& key) {
        asked_.insert(key);
        const auto found = object_.find(key);
        return found == object_.end() ? nullptr : &*found;
    }

    const Json& required(const std::string& key) {
        if (const Json* value = optional(key)) return *value;
        context_.fail(pointer_, "missing required field " + json_quoted(key));
    }

    // Leaves `number` (the default) as it is when the field is absent.
    void optional_number(const std::string& key, const ValueRange& range, double& number) {
        if (const Json* value = optional(key)) number = read_number(context_, *value, pointer_to(key), range);
    }

    double required_number(const std::string& key, const ValueRange& range) {
        return read_number(context_, required(key), pointer_to(key), range);
    }

    void optional_string(const std::string& key, std::size_t max_bytes, std::string& text) {
        if (const Json* value = optional(key)) text = read_string(context_, *value, pointer_to(key), max_bytes);
    }

    std::string required_string(const std::string& key, std::size_t max_bytes) {
        return read_string(context_, required(key), pointer_to(key), max_bytes);
    }

    // Call once every known field has been read.
    void keep_unknown_fields() {
        for (const auto& item : object_.items()) {
            if (asked_.count(item.key()) == 0) context_.keep_unknown(pointer_to(item.key()), item.value());
        }
    }

private:
    LoadContext& context_;
    const Json& object_;
    std::string pointer_;
    std::set<std::string> asked_;
};

// Every object is read through here, so none can forget its unknown fields.
template <class Read>
void read_object(LoadContext& context, const Json& value, const std::string& pointer, Read&& read) {
    ObjectReader object(context, value, pointer);
    read(object);
    object.keep_unknown_fields();
}

template <class Read>
void read_optional_object(ObjectReader& parent, const std::string& key, Read&& read) {
    if (const Json* value = parent.optional(key)) {
        read_object(parent.context(), *value, parent.pointer_to(key), read);
    }
}

// Reads each element of an array of objects, of which there may be at most
// `max_count` (`what` names them in the message).
template <class Read>
void read_object_array(LoadContext& context, const Json& value, const std::string& pointer, std::size_t max_count,
                       const char* what, Read&& read) {
    if (!value.is_array()) context.fail(pointer, "expected an array, got " + shown_value(value));
    if (value.size() > max_count) {
        context.fail(pointer, "at most " + std::to_string(max_count) + " " + what + ", got " +
                                  std::to_string(value.size()));
    }
    for (std::size_t i = 0; i < value.size(); ++i) {
        read_object(context, value[i], child_pointer(pointer, i), read);
    }
}
template <class Params, std::size_t N>
void read_numbers(ObjectReader& object, const NumberField<Params> (&fields)[N], Params& params) {
    for (const NumberField<Params>& field : fields) {
        object.optional_number(field.key, field.range, params.*field.member);
    }
}

// A section of numbers only, such as "truck".
template <class Params, std::size_t N>
void read_number_section(ObjectReader& root, const std::string& key, const NumberField<Params> (&fields)[N],
                         Params& params) {
    read_optional_object(root, key, [&](ObjectReader& object) { read_numbers(object, fields, params); });
}
// ---------------------------------------------------------------------------
// Reading the project

void check_format_version(ObjectReader& root) {
    const std::string key = "haulpath_project";
    const Json& value = root.required(key);
    const std::string pointer = root.pointer_to(key);
    const LoadContext& context = root.context();
    if (!value.is_number_integer()) {
        context.fail(pointer, "expected a whole number, got " + shown_value(value));
    }
    // nlohmann stores every non-negative integer as unsigned.
    if (!value.is_number_unsigned() || value.get<std::uint64_t>() < 1) {
        context.fail(pointer, "must be at least 1, got " + shown_value(value));
    }
    if (value.get<std::uint64_t>() > static_cast<std::uint64_t>(kProjectFormatVersion)) {
        context.fail(pointer, "format version " + value.dump() +
                                  " is newer than this version of Haulpath reads (" +
                                  std::to_string(kProjectFormatVersion) + ")");
    }
}

void read_pixel(ObjectReader& calibration, const std::string& key, double& x_px, double& y_px) {
    read_optional_object(calibration, key, [&](ObjectReader& point) {
        point.optional_number("x_px", limits::kPixel, x_px);
        point.optional_number("y_px", limits::kPixel, y_px);
    });
}

void read_calibration(ObjectReader& object, Calibration& calibration) {
    read_pixel(object, "point_a", calibration.ax_px, calibration.ay_px);
    read_pixel(object, "point_b", calibration.bx_px, calibration.by_px);
    object.optional_number("distance_m", limits::kCalibrationDistanceM, calibration.distance_m);
    read_pixel(object, "origin", calibration.origin_x_px, calibration.origin_y_px);
    // Coincident points would make the scale a division by zero.
    if (calibration.ax_px == calibration.bx_px && calibration.ay_px == calibration.by_px) {
        object.context().fail(object.pointer_to("point_b"), "must differ from point_a");
    }
}

// A missing or unsound image is only a warning: the paths do not need it.
void warn_if_image_unusable(ObjectReader& site, const std::string& base_dir, const std::string& image) {
    if (image.empty()) return;
    const std::filesystem::path path = std::filesystem::path(base_dir) / image;
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error)) {
        site.context().warn(site.pointer_to("image"), "image file " + json_quoted(image) + " not found");
        return;
    }
    const ImageCheck check = check_image_file(path.string());
    if (!check.ok()) site.context().warn(site.pointer_to("image"), image_problem_message(image, check.problem));
}

// An outline: [{"x_m", "y_m"}, ...], a simple polygon.
Polygon read_outline(LoadContext& context, const Json& value, const std::string& pointer) {
    Polygon outline;
    read_object_array(context, value, pointer, limits::kMaxOutlineVertices, "vertices", [&](ObjectReader& vertex) {
        outline.push_back({vertex.required_number("x_m", limits::kCoordinateM),
                           vertex.required_number("y_m", limits::kCoordinateM)});
    });
    if (const std::optional<std::string> problem = polygon_problem(outline)) context.fail(pointer, *problem);
    return outline;
}

void read_site(ObjectReader& root, const std::string& base_dir, Site& site) {
    read_optional_object(root, "site", [&](ObjectReader& object) {
        object.optional_string("name", limits::kMaxNameBytes, site.name);
        object.optional_string("client", limits::kMaxNameBytes, site.client);
        object.optional_string("author", limits::kMaxNameBytes, site.author);
        object.optional_string("image", limits::kMaxPathBytes, site.image);
        warn_if_image_unusable(object, base_dir, site.image);
        read_optional_object(object, "calibration", [&](ObjectReader& calibration) {
            read_calibration(calibration, site.calibration);
        });
        object.optional_number("north_deg", limits::kNorthDeg, site.north_deg);
        // Absent and null both mean a site with no boundary.
        const Json* boundary = object.optional("boundary");
        if (boundary && !boundary->is_null()) {
            site.boundary = read_outline(object.context(), *boundary, object.pointer_to("boundary"));
        }
    });
}


void read_costs(ObjectReader& root, CostRates& costs) {
    read_optional_object(root, "costs", [&](ObjectReader& object) {
        object.optional_string("currency", limits::kMaxCurrencyBytes, costs.currency);
        read_numbers(object, kCostFields, costs);
    });
}

// A key whose value is one of a few words. `expected` lists them for the message.
template <class Value, std::size_t N>
void read_choice(ObjectReader& object, const std::string& key, const Choice<Value> (&choices)[N],
                 const char* expected, Value& value) {
    const Json* json = object.optional(key);
    if (json == nullptr) return;
    for (const Choice<Value>& choice : choices) {
        if (*json == choice.name) {
            value = choice.value;
            return;
        }
    }
    object.context().fail(object.pointer_to(key), std::string("expected ") + expected + ", got " + shown_value(*json));
}

// A number, or null for "not set" (the rule's default, or no limit).
void read_optional_limit(ObjectReader& object, const std::string& key, const ValueRange& range,
                         std::optional<double>& limit) {
    const Json* value = object.optional(key);
    if (value == nullptr) return;
    if (value->is_null()) {
        limit.reset();
        return;
    }
    if (!value->is_number()) {
        object.context().fail(object.pointer_to(key), "expected a number or null, got " + shown_value(*value));
    }
    limit = read_number(object.context(), *value, object.pointer_to(key), range);
}

void read_solver(ObjectReader& root, SolverSettings& solver) {
    read_optional_object(root, "solver", [&](ObjectReader& object) {
        read_choice(object, "dubins_words", kWordSets, "\"all\" or \"paper\"", solver.dubins_words);
        read_choice(object, "turntable_entry", kTurntableEntryRules, "\"exact\" or \"paper\"",
                    solver.turntable_entry);
        read_choice(object, "reverse_point", kReversePointRules, "\"paper\", \"fastest\" or \"cheapest\"",
                    solver.reverse_point);
        read_optional_limit(object, "min_reverse_straight_m", limits::kReverseStraightM, solver.min_reverse_straight_m);
        read_optional_limit(object, "max_reverse_length_m", limits::kReverseLengthM, solver.max_reverse_length_m);
        // null, like absent: the default (plan round barriers when there are any).
        if (const Json* value = object.optional("avoid_barriers"); value && !value->is_null()) {
            if (!value->is_boolean())
                object.context().fail(object.pointer_to("avoid_barriers"),
                                      "expected true, false or null, got " + shown_value(*value));
            solver.avoid_barriers = value->get<bool>();
        }
        object.optional_number("min_crossing_angle_deg", limits::kCrossingAngleDeg, solver.min_crossing_angle_deg);
    });
}

// The pose fields of `object`, which may hold other fields too (a dump's name).
Pose read_pose_fields(ObjectReader& object) {
    Pose pose;
    pose.x_m = object.required_number("x_m", limits::kCoordinateM);
    pose.y_m = object.required_number("y_m", limits::kCoordinateM);
    pose.heading_rad = heading_from_bearing_rad(object.required_number("bearing_deg", limits::kBearingDeg));
    return pose;
}

Pose read_pose(LoadContext& context, const Json& value, const std::string& pointer) {
    Pose pose;
    read_object(context, value, pointer, [&](ObjectReader& object) { pose = read_pose_fields(object); });
    return pose;
}

Pose read_required_pose(ObjectReader& parent, const std::string& key) {
    return read_pose(parent.context(), parent.required(key), parent.pointer_to(key));
}

std::string read_unique_name(ObjectReader& object, std::set<std::string>& names, const std::string& kind) {
    std::string name = object.required_string("name", limits::kMaxNameBytes);
    if (!names.insert(name).second) {
        object.context().fail(object.pointer_to("name"), "duplicate " + kind + " name " + json_quoted(name));
    }
    return name;
}

std::vector<EntryExitPair> read_pairs(ObjectReader& root) {
    std::vector<EntryExitPair> pairs;
    std::set<std::string> names;
    const auto read_pair = [&](ObjectReader& object) {
        EntryExitPair pair;
        pair.name = read_unique_name(object, names, "pair");
        pair.entry = read_required_pose(object, "entry");
        pair.exit = read_required_pose(object, "exit");
        pairs.push_back(std::move(pair));
    };
    read_object_array(root.context(), root.required("pairs"), root.pointer_to("pairs"), limits::kMaxPairs, "pairs",
                      read_pair);
    return pairs;
}

std::vector<DumpPoint> read_dumps(ObjectReader& root) {
    std::vector<DumpPoint> dumps;
    std::set<std::string> names;
    const auto read_dump = [&](ObjectReader& object) {
        DumpPoint dump;
        dump.name = read_unique_name(object, names, "dump");
        dump.pose = read_pose_fields(object);
        dumps.push_back(std::move(dump));
    };
    read_object_array(root.context(), root.required("dumps"), root.pointer_to("dumps"), limits::kMaxDumps, "dumps",
                      read_dump);
    return dumps;
}

void read_waypoints(ObjectReader& object, RouteWaypoints& waypoints) {
    for (const WaypointListField& list : kWaypointLists) {
        const Json* value = object.optional(list.key);
        if (value == nullptr) continue;
        std::vector<Pose>& poses = waypoints.*list.member;
        read_object_array(object.context(), *value, object.pointer_to(list.key), limits::kMaxWaypointsPerList,
                          "waypoints in a list",
                          [&](ObjectReader& pose) { poses.push_back(read_pose_fields(pose)); });
    }
}

// A pinned reverse point given in its dump's frame (project_writer.cpp) within
// this of the absolute pose beside it is that pose, read exactly as saved.
constexpr double kSameReversePointM = 1e-6;
constexpr double kSameReversePointRad = 1e-9;

// Absent and null both mean "let the solver place it". The form relative to
// the dump wins over the absolute one when they differ: the dump was moved in
// the file, and its reverse points go with it as they do in the app.
std::optional<Pose> read_reverse_point(ObjectReader& route, const Pose& dump) {
    std::optional<Pose> absolute;
    const std::string key = "reverse_point";
    if (const Json* value = route.optional(key); value != nullptr && !value->is_null()) {
        if (!value->is_object()) {
            route.context().fail(route.pointer_to(key), "expected an object or null, got " + shown_value(*value));
        }
        absolute = read_pose(route.context(), *value, route.pointer_to(key));
    }
    const std::string relative_key = "reverse_point_from_dump";
    const Json* value = route.optional(relative_key);
    if (value == nullptr || value->is_null()) return absolute;
    if (!value->is_object()) {
        route.context().fail(route.pointer_to(relative_key), "expected an object or null, got " + shown_value(*value));
    }
    Pose local;
    read_object(route.context(), *value, route.pointer_to(relative_key), [&](ObjectReader& offset) {
        local.x_m = offset.required_number("ahead_m", limits::kOffsetM);
        local.y_m = offset.required_number("left_m", limits::kOffsetM);
        local.heading_rad = -rad_from_deg(offset.required_number("turn_deg", limits::kBearingDeg));
    });
    const Pose relative = pose_from_frame(dump, local);
    if (!limits::kCoordinateM.contains(relative.x_m) || !limits::kCoordinateM.contains(relative.y_m)) {
        route.context().fail(route.pointer_to(relative_key),
                             "puts the reverse point outside the coordinates a project may hold (" +
                                 limits::kCoordinateM.text() + " each way)");
    }
    if (absolute && std::fabs(absolute->x_m - relative.x_m) <= kSameReversePointM &&
        std::fabs(absolute->y_m - relative.y_m) <= kSameReversePointM &&
        std::fabs(wrap_pi(absolute->heading_rad - relative.heading_rad)) <= kSameReversePointRad) {
        return absolute;
    }
    return relative;
}

// A route's pair or dump name, which must name one the project has.
template <class Item>
std::string read_reference(ObjectReader& route, const std::string& key, const std::vector<Item>& items) {
    std::string name = route.required_string(key, limits::kMaxNameBytes);
    const bool found =
        std::any_of(items.begin(), items.end(), [&](const Item& item) { return item.name == name; });
    if (!found) route.context().fail(route.pointer_to(key), "no " + key + " named " + json_quoted(name));
    return name;
}

void read_routes(ObjectReader& root, Scene& scene) {
    const Json* value = root.optional("routes");
    if (value == nullptr) return;
    std::set<std::pair<std::string, std::string>> seen;
    read_object_array(root.context(), *value, root.pointer_to("routes"), limits::kMaxRoutes, "routes",
                      [&](ObjectReader& object) {
        RouteSettings route;
        route.pair = read_reference(object, "pair", scene.pairs);
        route.dump = read_reference(object, "dump", scene.dumps);
        if (!seen.insert({route.pair, route.dump}).second) {
            object.context().fail(object.pointer(), "duplicate route for pair " + json_quoted(route.pair) +
                                                        " and dump " + json_quoted(route.dump));
        }
        object.optional_number("trip_share", limits::kTripShare, route.trip_share);
        read_optional_object(object, "waypoints",
                             [&](ObjectReader& waypoints) { read_waypoints(waypoints, route.waypoints); });
        const auto dump = std::find_if(scene.dumps.begin(), scene.dumps.end(),
                                       [&](const DumpPoint& d) { return d.name == route.dump; });
        route.reverse_point = read_reverse_point(object, dump->pose);
        scene.routes.push_back(std::move(route));
    });
}

std::vector<Barrier> read_barriers(ObjectReader& root) {
    std::vector<Barrier> barriers;
    const Json* value = root.optional("barriers");
    if (value == nullptr) return barriers;
    std::set<std::string> names;
    read_object_array(root.context(), *value, root.pointer_to("barriers"), limits::kMaxBarriers, "barriers",
                      [&](ObjectReader& object) {
                          Barrier barrier;
                          barrier.name = read_unique_name(object, names, "barrier");
                          read_choice(object, "kind", kBarrierKinds,
                                      "\"building\", \"stockpile\", \"berm\" or \"other\"", barrier.kind);
                          barrier.vertices =
                              read_outline(object.context(), object.required("vertices"), object.pointer_to("vertices"));
                          barriers.push_back(std::move(barrier));
                      });
    return barriers;
}

// The body's proportions among themselves and against the turning circle.
void check_body(ObjectReader& root, const TruckParams& truck) {
    const std::string truck_pointer = root.pointer_to("truck");
    const auto metres = [](double value) {
        char text[32];
        std::snprintf(text, sizeof text, "%g m", value);
        return std::string(text);
    };
    if (truck.rear_overhang_m > truck.body_length_m) {
        root.context().fail(truck_pointer + "/rear_overhang_m", "longer than the body (" + metres(truck.body_length_m) + ")");
    }
    // Wider than that, the body's inner side would pass the turning circle's centre.
    if (truck.body_width_m > 2.0 * truck.turning_radius_m) {
        root.context().fail(truck_pointer + "/body_width_m",
                            "a body " + metres(truck.body_width_m) + " wide is wider than twice the turning radius (" +
                                metres(2.0 * truck.turning_radius_m) + ")");
    }
}

void read_scene(ObjectReader& root, const std::string& base_dir, Scene& scene) {
    // First, so that a newer file fails on its version, not on what changed.
    check_format_version(root);
    read_site(root, base_dir, scene.site);
    read_number_section(root, "truck", kTruckFields, scene.truck);
    check_body(root, scene.truck);
    read_number_section(root, "turntable", kTurntableFields, scene.turntable);
    read_number_section(root, "operations", kOperationsFields, scene.operations);
    read_costs(root, scene.costs);
    read_solver(root, scene.solver);
    scene.pairs = read_pairs(root);
    scene.dumps = read_dumps(root);
    // Every pair with every dump is a route to solve.
    const std::size_t routes = scene.pairs.size() * scene.dumps.size();
    if (routes > limits::kMaxRoutes) {
        root.context().fail(root.pointer_to("dumps"),
                            std::to_string(scene.pairs.size()) + " pairs and " + std::to_string(scene.dumps.size()) +
                                " dumps make " + std::to_string(routes) + " routes; at most " +
                                std::to_string(limits::kMaxRoutes));
    }
    read_routes(root, scene);  // after the pairs and dumps it refers to
    scene.barriers = read_barriers(root);
}

struct FileCloser {
    void operator()(std::FILE* file) const { std::fclose(file); }
};

std::string size_text(std::size_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

std::string read_file(const std::string& path) {
    const std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
    if (!file) throw ProjectError(path + ": cannot open file: " + system_message(errno));
    std::string text;
    char buffer[1 << 16];
    std::size_t count = 0;
    while ((count = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
        text.append(buffer, count);
        if (text.size() > kMaxProjectFileBytes) {
            throw ProjectError(path + ": larger than " + size_text(kMaxProjectFileBytes) +
                               ", the most a project file may be");
        }
    }
    if (std::ferror(file.get())) throw ProjectError(path + ": cannot read file: " + system_message(errno));
    return text;
}
}  // namespace

LoadedProject parse_project(const std::string& json_text, const std::string& file_label,
                            const std::string& base_dir) {
    if (json_text.size() > kMaxProjectFileBytes) {
        throw ProjectError(file_label + ": larger than " + size_text(kMaxProjectFileBytes) +
                           ", the most a project file may be");
    }
    const Json root = parse_json(json_text, file_label);
    LoadedProject project;
    LoadContext context(file_label, project);
    read_object(context, root, "",
                [&](ObjectReader& object) { read_scene(object, base_dir, project.scene); });
    return project;
}

LoadedProject load_project(const std::string& path) {
    // The image path is relative to the project file, not the working directory.
    return parse_project(read_file(path), path, std::filesystem::path(path).parent_path().string());
}

}  // namespace haulpath
