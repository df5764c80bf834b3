#pragma once
// The entities of a DXF drawing that are not outlines nor lines to join
// (fills, text, dimensions, construction lines...), tallied by layer and type as
// the reader meets them, each type with what to draw instead. The tally holds
// a bounded number of layer and type pairs, so its memory stays small
// whatever the drawing.
#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "haulpath/scene/barrier_import.h"

namespace haulpath::dxf {

// Past so many layer and type pairs, entities are counted without their layer.
inline constexpr std::size_t kMostIgnoredGroups = 1000;

// Why an entity of `type` is not an outline, and what to draw instead.
std::string why_not_outline(std::string_view type);

// Entity types that are parts of another entity (a POLYLINE's VERTEX, an
// INSERT's ATTRIB, the SEQEND after either), told of with that entity.
bool is_sub_entity(std::string_view type);

class IgnoredTally {
public:
    // `source.entity_type` is the type as the drawing spells it.
    void add(const CadSource& source);
    void move_into(CadOutlines& outlines);

private:
    std::vector<CadIgnored> groups_;
    std::map<std::pair<std::string, std::string>, std::size_t> index_;  // (lower-case layer, type) -> groups_
    std::size_t unsorted_ = 0;
};

}  // namespace haulpath::dxf
