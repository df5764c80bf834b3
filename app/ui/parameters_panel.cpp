#include "parameters_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <string>

#include "number_field.h"
#include "haulpath/trip/operations.h"
#include "solver_panel.h"

namespace haulpath::ui {

namespace {

template <class Params>
bool resetButton(const char* id, Params& params) {
    ImGui::PushID(id);
    const bool pressed = ImGui::SmallButton("Reset to defaults");
    if (pressed) params = Params{};
    ImGui::PopID();
    return pressed;
}

// Each group edits a copy of its parameters; a changed copy goes to the document.
template <class Params>
void applyIfChanged(Document& doc, PartMask part, Params Scene::*member, const Params& edited) {
    if (doc.scene().*member == edited) return;
    doc.edit(part, [&](Scene& s) { s.*member = edited; });
}

}  // namespace

void drawParametersPanel(AppState& state) {
    const Scene& scene = state.doc.scene();
    UiState& ui = state.ui;
    TruckParams t = scene.truck;
    // The rules first: comparing them is what a meeting does most.
    drawSolverSettings(state);
    if (ImGui::CollapsingHeader("Truck", ImGuiTreeNodeFlags_DefaultOpen)) {
        resetButton("truck", t);
        const Field fields[] = {
            {"max forward speed", "km/h", &t.max_forward_speed_kmh, Bound::Positive, "%.2f"},
            {"max reverse speed", "km/h", &t.max_reverse_speed_kmh, Bound::Positive, "%.2f"},
            {"acceleration", "m/s\xc2\xb2", &t.acceleration_mps2, Bound::Positive, "%.3f"},
            {"deceleration", "m/s\xc2\xb2", &t.deceleration_mps2, Bound::Positive, "%.3f"},
            {"turning radius", "m", &t.turning_radius_m, Bound::Positive, "%.2f"},
            {"tipping duration", "s", &t.tipping_duration_s, Bound::NonNegative, "%.1f"},
            {"gear change at the reverse point", "s", &t.gear_change_s, Bound::NonNegative, "%.1f"},
            {"fuel, forward", "L/h", &t.fuel_forward_lph, Bound::NonNegative, "%.1f"},
            {"fuel, reverse", "L/h", &t.fuel_reverse_lph, Bound::NonNegative, "%.1f"},
            {"fuel, accelerating empty", "L/h", &t.fuel_accelerating_forward_empty_lph, Bound::NonNegative, "%.1f"},
            {"fuel, accel. reverse loaded", "L/h", &t.fuel_accelerating_reverse_loaded_lph, Bound::NonNegative, "%.1f"},
            {"fuel, decelerating/idling", "L/h", &t.fuel_decelerating_idling_lph, Bound::NonNegative, "%.1f"},
            {"fuel, tipping", "L/h", &t.fuel_tipping_lph, Bound::NonNegative, "%.1f"},
            {"tyre wear, loaded", "mm/h", &t.tyre_wear_loaded_mmph, Bound::NonNegative, "%.4f"},
            {"tyre wear, empty", "mm/h", &t.tyre_wear_empty_mmph, Bound::NonNegative, "%.4f"},
        };
        for (const Field& f : fields) numberField(ui, f);
    }
    applyIfChanged(state.doc, kTruckPart, &Scene::truck, t);
    TurntableParams tt = scene.turntable;
    if (ImGui::CollapsingHeader("Turntable", ImGuiTreeNodeFlags_DefaultOpen)) {
        resetButton("turntable", tt);
        const Field fields[] = {
            {"max angular speed", "\xc2\xb0/s", &tt.max_angular_speed_degps, Bound::Positive, "%.2f"},
            {"angular acceleration", "\xc2\xb0/s\xc2\xb2", &tt.angular_acceleration_degps2, Bound::Positive, "%.2f"},
            {"diameter", "m", &tt.diameter_m, Bound::Positive, "%.1f"},
        };
        for (const Field& f : fields) numberField(ui, f);
    }
    applyIfChanged(state.doc, kTurntablePart, &Scene::turntable, tt);
    OperationsParams ops = scene.operations;
    if (ImGui::CollapsingHeader("Operations", ImGuiTreeNodeFlags_DefaultOpen)) {
        resetButton("operations", ops);
        const Field fields[] = {
            {"trips per shift", "trips", &ops.trips_per_shift, Bound::NonNegative, "%.0f"},
            {"shifts per day", "shifts", &ops.shifts_per_day, Bound::NonNegative, "%.0f"},
            {"days per year", "days", &ops.days_per_year, Bound::NonNegative, "%.0f"},
        };
        for (const Field& f : fields) numberField(ui, f);
        ImGui::TextDisabled("%.0f trips a year", trips_per_year(ops));
    }
    applyIfChanged(state.doc, kOperationsPart, &Scene::operations, ops);
    CostRates costs = scene.costs;
    if (ImGui::CollapsingHeader("Costs", ImGuiTreeNodeFlags_DefaultOpen)) {
        resetButton("costs", costs);
        const std::string per_hour = costs.currency + "/h";
        const std::string per_litre = costs.currency + "/L";
        const std::string per_mm = costs.currency + "/mm";
        const Field fields[] = {
            {"per truck-hour", per_hour.c_str(), &costs.per_truck_hour, Bound::NonNegative, "%.2f"},
            {"per litre of fuel", per_litre.c_str(), &costs.per_litre_fuel, Bound::NonNegative, "%.3f"},
            {"per mm of tyre", per_mm.c_str(), &costs.per_mm_tyre, Bound::NonNegative, "%.1f"},
        };
        for (const Field& f : fields) numberField(ui, f);
        ImGui::SetNextItemWidth(120.0f);
        ImGui::InputText("currency", &costs.currency);
    }
    applyIfChanged(state.doc, kCostsPart, &Scene::costs, costs);
}

}  // namespace haulpath::ui
