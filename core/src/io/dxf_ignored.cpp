#include "dxf_ignored.h"

#include <cctype>

namespace haulpath::dxf {

namespace {

// A type as shown in a message: cut short, and any byte that is not printable
// ASCII (a binary file's) shown as '?'.
std::string shown_type(std::string_view type) {
    constexpr std::size_t kMostBytes = 32;
    std::string shown(type.substr(0, kMostBytes));
    for (char& c : shown)
        if (c < ' ' || c > '~') c = '?';
    return shown;
}

std::string lower(std::string text) {
    for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

bool one_of(std::string_view type, std::initializer_list<std::string_view> types) {
    for (const std::string_view t : types)
        if (type == t) return true;
    return false;
}

}  // namespace

std::string why_not_outline(std::string_view type) {
    const std::string instead = "draw barriers as closed polylines, or as lines and arcs that meet end to end";
    if (one_of(type, {"RAY", "XLINE"})) return "an endless construction line, not an outline";
    if (type == "MLINE") return "a multiline, not read; explode it in CAD, or " + instead;
    if (one_of(type, {"HATCH", "SOLID", "TRACE", "3DFACE", "REGION", "WIPEOUT"}))
        return "a fill, not read; " + instead;
    return "not an outline, not read";
}

bool is_sub_entity(std::string_view type) { return one_of(type, {"VERTEX", "ATTRIB", "SEQEND"}); }

void IgnoredTally::add(const CadSource& source) {
    const std::string type = shown_type(source.entity_type);
    auto key = std::make_pair(lower(source.layer), type);
    auto found = index_.find(key);
    if (found == index_.end()) {
        if (groups_.size() >= kMostIgnoredGroups) {
            ++unsorted_;
            return;
        }
        found = index_.emplace(std::move(key), groups_.size()).first;
        groups_.push_back({source.layer, type, why_not_outline(type), 0, {}});
    }
    CadIgnored& group = groups_[found->second];
    ++group.count;
    if (group.first.size() < kCadIgnoredListed) {
        group.first.push_back(source);
        group.first.back().entity_type = type;
    }
}

void IgnoredTally::move_into(CadOutlines& outlines) {
    outlines.ignored = std::move(groups_);
    outlines.ignored_unsorted = unsorted_;
    groups_.clear();
    index_.clear();
    unsorted_ = 0;
}

}  // namespace haulpath::dxf
