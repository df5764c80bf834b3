#include "haulpath/geom/path.h"

#include <algorithm>
#include <cmath>

namespace haulpath {

char steer_letter(Steer steer) {
    switch (steer) {
        case Steer::Left: return 'L';
        case Steer::Right: return 'R';
        case Steer::Straight: return 'S';
    }
    return '?';
}

Pose advance(const Pose& start, const Segment& segment, double turning_radius_m) {
    // Signed distance along the facing direction: negative when reversing.
    const double s_m = segment.gear == Gear::Forward ? segment.length_m : -segment.length_m;
    const double c = std::cos(start.heading_rad);
    const double s = std::sin(start.heading_rad);
    if (segment.steer == Steer::Straight) {
        return {start.x_m + s_m * c, start.y_m + s_m * s, start.heading_rad};
    }
    // Left arcs turn counter-clockwise when driven forward; the side stays with
    // the facing direction, so reversing on a left arc turns clockwise.
    const double k = segment.steer == Steer::Left ? 1.0 : -1.0;
    const double turn_rad = k * s_m / turning_radius_m;
    const double heading_rad = start.heading_rad + turn_rad;
    const double rk = turning_radius_m * k;
    return {start.x_m + rk * (std::sin(heading_rad) - s), start.y_m - rk * (std::cos(heading_rad) - c),
            wrap_two_pi(heading_rad)};
}

double Path::length_m() const {
    double total_m = 0.0;
    for (const Segment& seg : segments) total_m += seg.length_m;
    return total_m;
}

double Path::length_m(Gear gear) const {
    double total_m = 0.0;
    for (const Segment& seg : segments)
        if (seg.gear == gear) total_m += seg.length_m;
    return total_m;
}

Pose Path::end_pose() const {
    Pose pose = start;
    for (const Segment& seg : segments) pose = advance(pose, seg, turning_radius_m);
    return pose;
}

Pose Path::pose_at(double along_m) const {
    Pose pose = start;
    for (const Segment& seg : segments) {
        if (along_m <= seg.length_m) return advance(pose, {seg.steer, seg.gear, std::max(0.0, along_m)}, turning_radius_m);
        pose = advance(pose, seg, turning_radius_m);
        along_m -= seg.length_m;
    }
    return pose;
}

std::string Path::form() const {
    std::string text;
    const Segment* previous = nullptr;
    for (const Segment& seg : segments) {
        if (seg.length_m <= kLengthEpsM) continue;
        if (previous && previous->gear != seg.gear) text += '|';
        text += steer_letter(seg.steer);
        previous = &seg;
    }
    return text;
}

std::vector<Pose> Path::sample(double step_m) const {
    const auto pieces_of = [step_m](const Segment& seg) {
        return std::max(1, static_cast<int>(std::ceil(seg.length_m / step_m)));
    };
    std::size_t count = 1;
    for (const Segment& seg : segments)
        if (seg.length_m > kLengthEpsM) count += static_cast<std::size_t>(pieces_of(seg));
    std::vector<Pose> points;
    points.reserve(count);
    points.push_back(start);
    Pose pose = start;
    for (const Segment& seg : segments) {
        if (seg.length_m <= kLengthEpsM) continue;
        const int pieces = pieces_of(seg);
        for (int i = 1; i <= pieces; ++i) {
            Segment part = seg;
            part.length_m = seg.length_m * i / pieces;
            points.push_back(advance(pose, part, turning_radius_m));
        }
        pose = points.back();
    }
    return points;
}

void Path::push(Steer steer, Gear gear, double length_m) {
    if (length_m > kLengthEpsM) segments.push_back({steer, gear, length_m});
}

void Path::append(const Path& other) {
    for (const Segment& seg : other.segments) segments.push_back(seg);
}

}  // namespace haulpath
