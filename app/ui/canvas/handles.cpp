#include "canvas/handles.h"

#include <imgui_internal.h>

#include <cmath>

#include "widgets/screen_vector.h"

namespace haulpath::ui {

namespace {

constexpr ImU32 kOutline = IM_COL32(20, 22, 28, 255);
constexpr ImU32 kSelectedRing = IM_COL32(255, 255, 255, 255);

void drawShape(ImDrawList* draw, ImVec2 centre, const HandleStyle& style, bool hot) {
    const float r = style.radius_px + (hot ? 1.5f : 0.0f);
    switch (style.shape) {
        case HandleShape::Circle:
            draw->AddCircleFilled(centre, r + 1.5f, kOutline, 20);
            if (style.hollow) {
                draw->AddCircle(centre, r, style.fill, 20, 2.5f);
            } else {
                draw->AddCircleFilled(centre, r, style.fill, 20);
            }
            if (style.selected) draw->AddCircle(centre, r + 4.0f, kSelectedRing, 24, 2.0f);
            break;
        case HandleShape::Square: {
            const ImVec2 half(r, r);
            draw->AddRectFilled(add(centre, scale(half, -1.15f)), add(centre, scale(half, 1.15f)), kOutline);
            const ImVec2 lo = add(centre, scale(half, -1.0f)), hi = add(centre, half);
            if (style.hollow) {
                draw->AddRect(lo, hi, style.fill, 0.0f, 0, 2.5f);
            } else {
                draw->AddRectFilled(lo, hi, style.fill);
            }
            if (style.selected) draw->AddRect(add(lo, ImVec2(-4, -4)), add(hi, ImVec2(4, 4)), kSelectedRing, 0.0f, 0, 2.0f);
            break;
        }
        case HandleShape::Diamond: {
            const float d = r * 1.3f;
            const ImVec2 top = add(centre, ImVec2(0, -d)), right = add(centre, ImVec2(d, 0));
            const ImVec2 bottom = add(centre, ImVec2(0, d)), left = add(centre, ImVec2(-d, 0));
            draw->AddQuadFilled(add(top, ImVec2(0, -1.5f)), add(right, ImVec2(1.5f, 0)), add(bottom, ImVec2(0, 1.5f)),
                                add(left, ImVec2(-1.5f, 0)), kOutline);
            if (style.hollow) {
                draw->AddQuad(top, right, bottom, left, style.fill, 2.5f);
            } else {
                draw->AddQuadFilled(top, right, bottom, left, style.fill);
            }
            if (style.selected) {
                const float s = d + 4.5f;
                draw->AddQuad(add(centre, ImVec2(0, -s)), add(centre, ImVec2(s, 0)), add(centre, ImVec2(0, s)),
                              add(centre, ImVec2(-s, 0)), kSelectedRing, 2.0f);
            }
            break;
        }
    }
}

}  // namespace

double snappedHeadingRad(double heading_rad, double step_deg) {
    const double bearing_deg = bearing_deg_from_heading(heading_rad);
    return heading_from_bearing_rad(std::round(bearing_deg / step_deg) * step_deg);
}

// A second click within this of the last one is on the same spot.
constexpr float kSameSpotPx = 3.0f;

void beginKnobCycle(HandleDrag& drag) {
    const ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        const bool same_spot = std::fabs(io.MousePos.x - drag.last_click_px.x) <= kSameSpotPx &&
                               std::fabs(io.MousePos.y - drag.last_click_px.y) <= kSameSpotPx;
        drag.skip = same_spot && drag.under_cursor_last > 1 ? (drag.skip + 1) % drag.under_cursor_last : 0;
        drag.last_click_px = io.MousePos;
    }
    drag.under_cursor = 0;
}

void endKnobCycle(HandleDrag& drag) {
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) drag.under_cursor_last = drag.under_cursor;
}

Vec2 snappedPosition(Vec2 target_m, Vec2 own_m, const View& view, const HandleDrag& drag) {
    const double reach_m = view.metresFromPixels(kSnapPx);
    double nearest_m = reach_m;
    const Vec2* onto = nullptr;
    for (const Vec2& point : drag.snap_points_m) {
        if (point == own_m) continue;  // the dragged point itself, where it was last frame
        const double d_m = norm(point - target_m);
        if (d_m <= nearest_m) {
            nearest_m = d_m;
            onto = &point;
        }
    }
    if (onto) return *onto;
    if (!(drag.grid_step_m > 0.0)) return target_m;
    const double step_m = drag.grid_step_m;
    return {std::round(target_m.x_m / step_m) * step_m, std::round(target_m.y_m / step_m) * step_m};
}

HandleEvents directedPointHandle(const char* id, Pose& pose, const View& view, const HandleStyle& style,
                                 HandleDrag& drag) {
    HandleEvents events;
    ImGuiIO& io = ImGui::GetIO();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    ImGui::PushID(id);

    const ImVec2 centre = view.worldToScreen(pose.position());
    const ImVec2 knob = add(centre, scale(view.screenDirection(pose.heading_rad), style.arm_px));
    const float hit_px = style.radius_px + 4.0f;
    const ImVec2 hit_size(2.0f * hit_px, 2.0f * hit_px);

    // The bearing knob first: where the two overlap (a tiny arm) turning wins,
    // because the position can still be dragged from the rest of its knob.
    ImGui::SetCursorScreenPos(ImVec2(knob.x - hit_px, knob.y - hit_px));
    ImGui::InvisibleButton("bearing", hit_size);
    const bool bearing_hot = ImGui::IsItemHovered() || ImGui::IsItemActive();
    events.activated |= ImGui::IsItemActivated();
    events.hovered |= ImGui::IsItemHovered();
    if (ImGui::IsItemActive()) {
        events.active = true;
        events.turning = true;
        const Vec2 toward_m = view.screenToWorld(io.MousePos) - pose.position();
        if (norm(toward_m) > view.metresFromPixels(1.0)) {
            double heading_rad = std::atan2(toward_m.y_m, toward_m.x_m);
            if (io.KeyShift) heading_rad = snappedHeadingRad(heading_rad, kBearingSnapDeg);
            if (wrap_pi(heading_rad - pose.heading_rad) != 0.0) {
                pose.heading_rad = wrap_two_pi(heading_rad);
                events.changed = true;
            }
        }
    }

    ImGui::SetCursorScreenPos(ImVec2(centre.x - hit_px, centre.y - hit_px));
    // One of several knobs under the cursor, passed over for the next: not
    // submitted at all this frame (a disabled item would still take the
    // hover). A knob held keeps its hold however the stack changes.
    const bool held = ImGui::GetActiveID() == ImGui::GetID("position");
    const bool under = std::fabs(io.MousePos.x - centre.x) <= hit_px && std::fabs(io.MousePos.y - centre.y) <= hit_px;
    const bool passed_over = !held && under && drag.under_cursor++ < drag.skip;
    bool position_hot = false;
    if (!passed_over) {
        ImGui::InvisibleButton("position", hit_size);
        position_hot = ImGui::IsItemHovered() || ImGui::IsItemActive();
        events.hovered |= ImGui::IsItemHovered();
        if (ImGui::IsItemActivated()) {
            events.activated = true;
            drag.grab_offset_m = pose.position() - view.screenToWorld(io.MousePos);
        }
        if (ImGui::IsItemActive()) {
            events.active = true;
            Vec2 target_m = view.screenToWorld(io.MousePos) + drag.grab_offset_m;
            if (io.KeyCtrl) target_m = snappedPosition(target_m, pose.position(), view, drag);
            if (target_m.x_m != pose.x_m || target_m.y_m != pose.y_m) {
                pose.x_m = target_m.x_m;
                pose.y_m = target_m.y_m;
                events.changed = true;
            }
        }
    }
    ImGui::PopID();

    // Drawn from the pose as it is after this frame's edit, so nothing lags;
    // not at all when none of it would show.
    const ScreenPoint at = view.worldToScreenExact(pose.position());
    const double reach_px = style.arm_px + 2.0 * style.radius_px + 16.0;
    if (at.x_px + reach_px < view.origin().x || at.x_px - reach_px > view.origin().x + view.size().x ||
        at.y_px + reach_px < view.origin().y || at.y_px - reach_px > view.origin().y + view.size().y) {
        return events;
    }
    const ImVec2 new_centre(static_cast<float>(at.x_px), static_cast<float>(at.y_px));
    const ImVec2 dir = view.screenDirection(pose.heading_rad);
    const ImVec2 new_knob = add(new_centre, scale(dir, style.arm_px));
    draw->AddLine(new_centre, new_knob, kOutline, 4.0f);
    draw->AddLine(new_centre, new_knob, style.fill, 2.0f);
    const ImVec2 side(-dir.y, dir.x);
    const float tip = 7.0f + (bearing_hot ? 2.0f : 0.0f);
    const ImVec2 a = add(new_knob, scale(dir, tip));
    const ImVec2 b = add(new_knob, scale(side, tip * 0.7f));
    const ImVec2 c = add(new_knob, scale(side, -tip * 0.7f));
    draw->AddTriangleFilled(add(a, scale(dir, 1.5f)), add(b, scale(side, 1.5f)), add(c, scale(side, -1.5f)), kOutline);
    draw->AddTriangleFilled(a, b, c, style.fill);
    drawShape(draw, new_centre, style, position_hot);
    return events;
}

}  // namespace haulpath::ui
