// Messages wrap at spaces alone: a number ("1,130.6", "(12.50, -3.00)",
// "1e-06") is never cut at its comma or point, as ImGui's own wrapping would.
#include <doctest/doctest.h>

#include <string>
#include <string_view>

#include "widgets/wrapped_text.h"

using haulpath::ui::wrapAtSpaces;

namespace {

// Each character one unit wide: the width is a count of characters.
float chars(std::string_view s) { return static_cast<float>(s.size()); }

std::string joined(const std::vector<std::string>& lines) {
    std::string text;
    for (const std::string& line : lines) text += (text.empty() ? "" : " ") + line;
    return text;
}

}  // namespace

TEST_CASE("messages wrap at spaces, never inside a number, and keep every word") {
    const std::string text = "/site/boundary/0/y_m: must be from -1,000,000.5 to 1,000,000.5 m, at (12.50, -3.00) by 1e-06";
    for (float width = 1.0f; width <= 100.0f; width += 1.0f) {
        CAPTURE(width);
        const std::vector<std::string> lines = wrapAtSpaces(text, width, chars);
        CHECK(joined(lines) == text);
        for (const std::string& line : lines) {
            // A line is wider than the width only when it is one word.
            if (line.size() > width) CHECK(line.find(' ') == std::string::npos);
            CHECK(!line.empty());
            CHECK(line.front() != ' ');
            CHECK(line.back() != ' ');
        }
        // The numbers stand whole on one line.
        for (const char* number : {"-1,000,000.5", "1,000,000.5", "(12.50,", "-3.00)", "1e-06"}) {
            bool whole = false;
            for (const std::string& line : lines) whole = whole || line.find(number) != std::string::npos;
            CHECK(whole);
        }
    }
    // Newlines are kept, spaces at a line's start kept where the text has them.
    const std::vector<std::string> two = wrapAtSpaces("  kept 12.5\nnext line", 100.0f, chars);
    REQUIRE(two.size() == 2);
    CHECK(two[0] == "  kept 12.5");
    CHECK(two[1] == "next line");
    CHECK(wrapAtSpaces("", 10.0f, chars).size() == 1);
}
