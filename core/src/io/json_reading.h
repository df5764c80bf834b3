#pragma once
// The machinery that reads a project's JSON: parsing with errors that say
// where, JSON pointers for messages, and readers that hand out an object's
// fields by name, check each value's type and range, and keep the fields
// nobody asked for. The project's schema (project_reader.cpp) is written with
// these; errors read "FILE: /json/pointer: problem".
#include <cstddef>
#include <set>
#include <string>
#include <utility>

#include "haulpath/io/project_file.h"
#include "project_format.h"

namespace haulpath::json_reading {

using project_format::Json;
using project_format::NumberField;

// JSON pointer tokens escape "~" and "/" (RFC 6901).
std::string pointer_token(const std::string& key);
std::string child_pointer(const std::string& parent, const std::string& key);
std::string child_pointer(const std::string& parent, std::size_t index);
// The root's pointer is "", which would vanish from a message.
std::string shown_pointer(const std::string& pointer);
// A value as JSON text, cut short so that a wrong 5000-element array cannot
// flood a message.
std::string shown_value(const Json& value);
std::string json_quoted(const std::string& text);

// Parses `text`, refusing nesting past kMaxJsonDepth; a syntax error says the
// line and column, a number too large for a double its pointer.
Json parse_json(const std::string& text, const std::string& file_label);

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

    // The site's origin in its grid: the file's positions are read less it.
    Vec2 origin;

private:
    std::string message(const std::string& pointer, const std::string& problem) const {
        return file_label_ + ": " + shown_pointer(pointer) + ": " + problem;
    }

    std::string file_label_;
    LoadedProject& project_;
};


double read_number(const LoadContext& context, const Json& value, const std::string& pointer, const ValueRange& range);
// Names and other text: at most `max_bytes` of UTF-8.
std::string read_string(const LoadContext& context, const Json& value, const std::string& pointer,
                        std::size_t max_bytes);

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

}  // namespace haulpath::json_reading
