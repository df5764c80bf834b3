#include "panels/solver_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "widgets/number_field.h"
#include "widgets/wrapped_text.h"

namespace haulpath::ui {

namespace {

// A limit switched on starts here, or just above the straight if that is longer.
constexpr double kFirstMaxReverseM = 60.0;
constexpr double kFirstMaxAboveStraightM = 20.0;

template <class Value>
struct Choice {
    const char* label;
    const char* widget;
    Value value;
    const char* hint;
};

// One row of radio buttons, and the chosen one's hint below it.
template <class Value, std::size_t N>
void choiceRow(UiState& ui, const char* title, Value& current, const Choice<Value> (&choices)[N]) {
    ImGui::TextUnformatted(title);
    // Rows share labels ("paper"): each row its own ID scope.
    ImGui::PushID(title);
    const char* hint = "";
    for (const Choice<Value>& c : choices) {
        ImGui::SameLine();
        if (ImGui::RadioButton(c.label, current == c.value)) current = c.value;
        recordWidget(ui, c.widget);
        if (current == c.value) hint = c.hint;
    }
    ImGui::PopID();
    ImGui::Indent();
    textWrapped(hint, ImGui::GetColorU32(ImGuiCol_TextDisabled));
    ImGui::Unindent();
}

}  // namespace

void drawSolverSettings(AppState& state) {
    if (!ImGui::CollapsingHeader("Solver", ImGuiTreeNodeFlags_DefaultOpen)) return;
    SolverSettings solver = state.doc.scene().solver;
    UiState& ui = state.ui;

    static const Choice<WordSet> kWords[] = {
        {"all six", "solver.words.all", WordSet::All, "LSL, LSR, RSL, RSR, LRL and RLR"},
        {"paper's four", "solver.words.paper", WordSet::Paper, "the CSC words only, as the paper's tool"},
    };
    choiceRow(ui, "Dubins words   ", solver.dubins_words, kWords);

    static const Choice<TurntableEntryRule> kEntries[] = {
        {"exact", "solver.entry.exact", TurntableEntryRule::Exact,
         "the shortest path arriving anywhere in the turntable's allowed 180\xc2\xb0"},
        {"paper", "solver.entry.paper", TurntableEntryRule::Paper,
         "the paper's rule: an arc and a line when it arrives within range, else a right-angle entry"},
    };
    choiceRow(ui, "Turntable entry", solver.turntable_entry, kEntries);

    static const Choice<ReversePointRule> kReverses[] = {
        {"fastest", "solver.reverse.fastest", ReversePointRule::Fastest,
         "the reverse point that makes the trip quickest: a reverse arc, then the straight"},
        {"cheapest", "solver.reverse.cheapest", ReversePointRule::Cheapest,
         "the reverse point that makes the trip cheapest in time, fuel and tyres"},
        {"paper", "solver.reverse.paper", ReversePointRule::Paper,
         "the paper's rule: the shortest one-cusp path"},
    };
    choiceRow(ui, "Reverse point  ", solver.reverse_point, kReverses);

    // The straight: the rule's default until typed over.
    double straight_m = solver.effective_min_reverse_straight_m();
    const Field straight{"min reverse straight", "m", &straight_m, limits::kReverseStraightM, "%.1f",
                         kDefaultMinReverseStraightM, "ours; 0 under the paper's rule"};
    if (numberField(ui, straight,
                    "solver.min_straight")) {
        solver.min_reverse_straight_m = straight_m;
    }
    ImGui::Indent();
    if (solver.min_reverse_straight_m) {
        SolverSettings by_rule = solver;
        by_rule.min_reverse_straight_m.reset();
        char reset[64];
        std::snprintf(reset, sizeof reset, "use the rule's default, %g m", by_rule.effective_min_reverse_straight_m());
        if (ImGui::SmallButton(reset)) solver.min_reverse_straight_m.reset();
        recordWidget(ui, "solver.min_straight_default");
    } else {
        ImGui::TextDisabled("the rule's default: 0 for paper, %g m for the others", kDefaultMinReverseStraightM);
    }
    ImGui::Unindent();

    bool limited = solver.max_reverse_length_m.has_value();
    if (ImGui::Checkbox("limit the reverse's length", &limited)) {
        if (limited) {
            solver.max_reverse_length_m =
                std::max(kFirstMaxReverseM, solver.effective_min_reverse_straight_m() + kFirstMaxAboveStraightM);
        } else {
            solver.max_reverse_length_m.reset();
        }
    }
    recordWidget(ui, "solver.limit_reverse");
    if (solver.max_reverse_length_m) {
        double max_m = *solver.max_reverse_length_m;
        const Field longest{"max reverse length", "m", &max_m, limits::kReverseLengthM, "%.1f"};
        if (numberField(ui, longest, "solver.max_reverse")) {
            solver.max_reverse_length_m = max_m;
        }
    }
    if (!(solver == state.doc.scene().solver)) state.doc.edit(kSolverPart, [&](Scene& s) { s.solver = solver; });
}

}  // namespace haulpath::ui
