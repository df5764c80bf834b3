#pragma once
// The #include lines of a source file, and the structure they draw, for the
// tests that check the layers of the core and of the app.
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace haulpath::test {

struct Include {
    std::string target;
    bool quoted = false;  // `#include "x"`, not `#include <x>`
    int line = 0;
};

// `#include "x"` or `#include <x>`, spaces allowed.
inline std::vector<Include> includesOf(const std::filesystem::path& file) {
    std::vector<Include> found;
    std::ifstream in(file);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        std::size_t at = line.find_first_not_of(" \t");
        if (at == std::string::npos || line[at] != '#') continue;
        at = line.find_first_not_of(" \t", at + 1);
        if (at == std::string::npos || line.compare(at, 7, "include") != 0) continue;
        at = line.find_first_of("<\"", at + 7);
        if (at == std::string::npos) continue;
        const char close = line[at] == '<' ? '>' : '"';
        const std::size_t end = line.find(close, at + 1);
        if (end == std::string::npos) continue;
        found.push_back({line.substr(at + 1, end - at - 1), close == '"', number});
    }
    return found;
}

// "  layer -> those it includes", a line for each layer, bottom to top.
inline std::string drawnStructure(const std::vector<std::string>& layers,
                                  const std::map<std::string, std::set<std::string>>& uses) {
    std::ostringstream drawn;
    for (const std::string& layer : layers) {
        drawn << "  " << layer << " ->";
        const auto found = uses.find(layer);
        if (found != uses.end())
            for (const std::string& to : found->second)
                if (to != layer) drawn << ' ' << to;
        drawn << '\n';
    }
    return drawn.str();
}

}  // namespace haulpath::test
