#include "haulpath/scene/layout_layers.h"

#include <cctype>

#include "haulpath/scene/barrier_import.h"

namespace haulpath {

namespace {

std::string upper_ascii(const std::string& s) {
    std::string out;
    for (unsigned char c : s) {
        if ((c & 0xC0) == 0x80) continue;  // UTF-8 continuation byte
        out += c < 0x80 && std::isalnum(c) ? static_cast<char>(std::toupper(c)) : '_';
    }
    return out;
}

bool ends_with(const std::string& text, const std::string& end) {
    return text.size() > end.size() && same_layer(text.substr(text.size() - end.size()), end);
}

}  // namespace

std::string layout_route_layer(const std::string& pair, const std::string& dump, const std::string& variant) {
    return upper_ascii(pair) + "-" + upper_ascii(dump) + "-" + upper_ascii(variant);
}

std::string layout_envelope_layer(const std::string& pair, const std::string& dump, const std::string& variant) {
    return layout_route_layer(pair, dump, variant) + "-ENVELOPE";
}

bool is_layout_output_layer(const std::string& layer) {
    for (const char* ours : {kLayoutPointsLayer, kLayoutCrossingsLayer, kLayoutGroundTurntableLayer, kLayoutGroundReverseLayer})
        if (same_layer(layer, ours)) return true;
    std::string route = layer;
    if (ends_with(route, "-ENVELOPE")) route.resize(route.size() - 9);
    // PAIR-DUMP-VARIANT: the variant's word after two names, neither empty.
    for (const char* variant : {"-TURNTABLE", "-REVERSE"}) {
        if (!ends_with(route, variant)) continue;
        const std::string names = route.substr(0, route.size() - std::string(variant).size());
        const std::size_t dash = names.find('-');
        return dash != std::string::npos && dash > 0 && dash + 1 < names.size();
    }
    return false;
}

}  // namespace haulpath
