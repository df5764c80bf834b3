#pragma once
// The #include lines of a source file, for the tests that check the layers of
// the core and of the app.
#include <filesystem>
#include <fstream>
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

}  // namespace haulpath::test
