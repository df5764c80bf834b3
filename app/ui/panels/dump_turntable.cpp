#include "panels/dump_turntable.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>

#include "widgets/number_field.h"
#include "widgets/wrapped_text.h"
#include "haulpath/trip/capital.h"

namespace haulpath::ui {

void drawDumpTurntable(AppState& state, int dump) {
    const Scene& scene = state.doc.scene();
    if (dump < 0 || dump >= static_cast<int>(scene.dumps.size())) return;
    const std::string& name = scene.dumps[static_cast<std::size_t>(dump)].name;
    if (!ImGui::CollapsingHeader("Turntable here", ImGuiTreeNodeFlags_DefaultOpen)) return;
    CapitalParams capital = scene.capital;
    const OwnTurntable* own = own_turntable(capital, name);
    bool has_own = own != nullptr;
    if (ImGui::Checkbox("its own figures", &has_own)) {
        if (has_own) {
            // Starts from the project's, every figure given.
            OwnTurntable made;
            made.dump = name;
            made.turntable_price = capital.turntable_price;
            made.installation_civil = capital.installation_civil;
            made.life_years = capital.life_years;
            made.maintenance_per_year = capital.maintenance_per_year;
            made.motor_power_kw = capital.motor_power_kw;
            capital.own.push_back(made);
        } else {
            capital.own.erase(std::remove_if(capital.own.begin(), capital.own.end(),
                                             [&](const OwnTurntable& o) { return o.dump == name; }),
                              capital.own.end());
        }
    }
    recordWidget(state.ui, "dump.own_turntable");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("A turntable that differs from the project's (Parameters > Capital case): a larger disc, "
                          "a quote of its own. The discount rate stays the project's.");
    const CapitalParams at = capital_at(capital, name);
    OwnTurntable* edited = nullptr;
    for (OwnTurntable& o : capital.own)
        if (o.dump == name) edited = &o;
    if (!edited) {
        char said[160];
        std::snprintf(said, sizeof said, "The project's: %.0f %s installed, %g years (Parameters > Capital case).",
                      turntable_capital(at), scene.costs.currency.c_str(), at.life_years);
        textWrapped(said, ImGui::GetColorU32(ImGuiCol_TextDisabled));
    } else {
        const std::string& currency = scene.costs.currency;
        const std::string per_year = currency + "/year";
        // Each figure shown as it stands (its own, or the project's where
        // the file gave none); typing one makes it the dump's own.
        double price = at.turntable_price, works = at.installation_civil, life = at.life_years,
               maintenance = at.maintenance_per_year, motor = at.motor_power_kw;
        const CapitalParams project;
        const Field fields[] = {
            {"price here", currency.c_str(), &price, limits::kCapitalMoney, "%.0f", project.turntable_price, nullptr},
            {"works here", currency.c_str(), &works, limits::kCapitalMoney, "%.0f", project.installation_civil, nullptr},
            {"life here", "years", &life, limits::kLifeYears, "%.1f", project.life_years, nullptr},
            {"maintenance here", per_year.c_str(), &maintenance, limits::kMaintenancePerYear, "%.0f",
             project.maintenance_per_year, nullptr},
            {"motor here", "kW", &motor, limits::kMotorPowerKw, "%.1f", project.motor_power_kw, nullptr},
        };
        std::optional<double>* slots[] = {&edited->turntable_price, &edited->installation_civil, &edited->life_years,
                                          &edited->maintenance_per_year, &edited->motor_power_kw};
        for (std::size_t i = 0; i < 5; ++i)
            if (numberField(state.ui, fields[i], fields[i].label)) *slots[i] = *fields[i].value;
    }
    if (capital != scene.capital) state.doc.edit(kCapitalPart, [&](Scene& s) { s.capital = capital; });
}

}  // namespace haulpath::ui
