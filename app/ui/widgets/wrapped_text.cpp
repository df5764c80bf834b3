#include "widgets/wrapped_text.h"

#include <algorithm>

namespace haulpath::ui {

std::vector<std::string> wrapAtSpaces(std::string_view text, float width_px,
                                      const std::function<float(std::string_view)>& width_of) {
    std::vector<std::string> lines;
    std::size_t from = 0;
    for (;;) {
        const std::size_t newline = text.find('\n', from);
        const std::string_view paragraph =
            text.substr(from, newline == std::string_view::npos ? std::string_view::npos : newline - from);
        std::size_t start = 0;
        if (paragraph.empty()) lines.emplace_back();
        while (start < paragraph.size()) {
            // The first word is taken whatever its width (with the spaces
            // before it, at a paragraph's start); then each next word while
            // the line still fits.
            std::size_t end = paragraph.find_first_not_of(' ', start);
            end = end == std::string_view::npos ? paragraph.size() : paragraph.find(' ', end);
            if (end == std::string_view::npos) end = paragraph.size();
            while (end < paragraph.size()) {
                const std::size_t word = paragraph.find_first_not_of(' ', end);
                if (word == std::string_view::npos) break;
                std::size_t next = paragraph.find(' ', word);
                if (next == std::string_view::npos) next = paragraph.size();
                if (width_of(paragraph.substr(start, next - start)) > width_px) break;
                end = next;
            }
            lines.emplace_back(paragraph.substr(start, end - start));
            start = paragraph.find_first_not_of(' ', end);
            if (start == std::string_view::npos) break;
        }
        if (newline == std::string_view::npos) break;
        from = newline + 1;
    }
    return lines;
}

void textWrapped(const std::string& text, ImU32 colour, float wrap_pos_x) {
    const float right_x = wrap_pos_x > 0.0f ? wrap_pos_x : ImGui::GetContentRegionMax().x;
    const float width_px = std::max(1.0f, right_x - ImGui::GetCursorPosX());
    const auto width_of = [](std::string_view s) { return ImGui::CalcTextSize(s.data(), s.data() + s.size()).x; };
    if (colour != 0) ImGui::PushStyleColor(ImGuiCol_Text, colour);
    for (const std::string& line : wrapAtSpaces(text, width_px, width_of)) ImGui::TextUnformatted(line.c_str());
    if (colour != 0) ImGui::PopStyleColor();
}

}  // namespace haulpath::ui
