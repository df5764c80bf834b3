#include "haulpath/geom/path_crossings.h"

#include <algorithm>
#include <cmath>

namespace haulpath {
namespace {

// Lengths below this are one point; distances below it, a touch.
constexpr double kEpsM = 1e-9;

using Piece = PathPiece;

struct Found {
    double s_a = 0.0, s_b = 0.0;
    bool touching = false;
};

void line_line(const Piece& a, const Piece& b, std::vector<Found>& found, std::vector<PathOverlap>& overlaps) {
    const Vec2 d1 = a.p1 - a.p0, d2 = b.p1 - b.p0, w = b.p0 - a.p0;
    const double den = cross(d1, d2);
    if (std::fabs(den) <= kEpsM * a.length_m * b.length_m * 1e-3) {
        // Parallel: on one line, or apart.
        if (std::fabs(cross(w, d1)) / a.length_m > kEpsM) return;
        const double l2 = dot(d1, d1);
        const double t0 = dot(b.p0 - a.p0, d1) / l2, t1 = dot(b.p1 - a.p0, d1) / l2;
        const double lo = std::max(0.0, std::min(t0, t1)), hi = std::min(1.0, std::max(t0, t1));
        if ((hi - lo) * a.length_m < -kEpsM) return;
        const auto s_b = [&](double s_a) { return std::clamp(dot(a.at(s_a) - b.p0, d2) / dot(d2, d2), 0.0, 1.0); };
        if ((hi - lo) * a.length_m <= kEpsM) {
            found.push_back({std::clamp(lo, 0.0, 1.0), s_b(std::clamp(lo, 0.0, 1.0)), true});
            return;
        }
        overlaps.push_back({a.along_m + lo * a.length_m, a.along_m + hi * a.length_m,
                            b.along_m + s_b(lo) * b.length_m, b.along_m + s_b(hi) * b.length_m});
        return;
    }
    const double s = cross(w, d2) / den, u = cross(w, d1) / den;
    const double ea = kEpsM / a.length_m, eb = kEpsM / b.length_m;
    if (s < -ea || s > 1.0 + ea || u < -eb || u > 1.0 + eb) return;
    found.push_back({std::clamp(s, 0.0, 1.0), std::clamp(u, 0.0, 1.0), false});
}

// `line` a line piece, `arc` an arc; `swap`: the line is the second path's.
void line_arc(const Piece& line, const Piece& arc, bool swap, std::vector<Found>& found) {
    const Vec2 d = line.p1 - line.p0, f = line.p0 - arc.centre;
    const double len = line.length_m;
    // The centre's distance from the line, and the foot of the perpendicular.
    const double h = cross(d, f) / len;
    const double foot = -dot(f, d) / (len * len);
    const double r = arc.radius_m;
    if (std::fabs(h) > r + kEpsM) return;
    std::pair<double, bool> on_line[2];
    int count = 0;
    if (std::fabs(std::fabs(h) - r) <= kEpsM) {
        on_line[count++] = {foot, true};
    } else {
        const double half = std::sqrt(std::max(0.0, r * r - h * h)) / len;
        on_line[count++] = {foot - half, false};
        on_line[count++] = {foot + half, false};
    }
    const double e = kEpsM / len;
    for (int k = 0; k < count; ++k) {
        const auto [s, touching] = on_line[k];
        if (s < -e || s > 1.0 + e) continue;
        const double sc = std::clamp(s, 0.0, 1.0);
        const Vec2 p = line.at(sc);
        const double u = arc.param_of_angle(std::atan2(p.y_m - arc.centre.y_m, p.x_m - arc.centre.x_m));
        if (u < 0.0) continue;
        found.push_back(swap ? Found{u, sc, touching} : Found{sc, u, touching});
    }
}

// Arcs on one circle: the stretch their angle ranges share.
void same_circle(const Piece& a, const Piece& b, std::vector<Found>& found, std::vector<PathOverlap>& overlaps) {
    const auto lo_of = [](const Piece& p) { return p.sweep_rad >= 0.0 ? p.phi0_rad : p.phi0_rad + p.sweep_rad; };
    const double lo_a = lo_of(a), len_a = std::fabs(a.sweep_rad);
    const double lo_b = lo_of(b), len_b = std::fabs(b.sweep_rad);
    // Where an angle (on the same unwrapped turn as the range) falls along an arc.
    const auto param = [](const Piece& p, double lo, double len, double phi) {
        const double t = len > 0.0 ? std::clamp((phi - lo) / len, 0.0, 1.0) : 0.0;
        return p.sweep_rad >= 0.0 ? t : 1.0 - t;
    };
    const double base = lo_b + kTwoPi * std::round((lo_a - lo_b) / kTwoPi);
    for (int k = -1; k <= 1; ++k) {
        const double lo_bk = base + k * kTwoPi;
        const double from = std::max(lo_a, lo_bk), to = std::min(lo_a + len_a, lo_bk + len_b);
        const double span_m = (to - from) * a.radius_m;
        if (span_m < -kEpsM) continue;
        const double sa0 = param(a, lo_a, len_a, from), sa1 = param(a, lo_a, len_a, to);
        const double sb0 = param(b, lo_bk, len_b, from), sb1 = param(b, lo_bk, len_b, to);
        if (span_m <= kEpsM) {
            found.push_back({sa0, sb0, true});
            continue;
        }
        // In the first path's order.
        const bool flip = sa1 < sa0;
        overlaps.push_back({a.along_m + std::min(sa0, sa1) * a.length_m, a.along_m + std::max(sa0, sa1) * a.length_m,
                            b.along_m + (flip ? sb1 : sb0) * b.length_m, b.along_m + (flip ? sb0 : sb1) * b.length_m});
    }
}

void arc_arc(const Piece& a, const Piece& b, std::vector<Found>& found, std::vector<PathOverlap>& overlaps) {
    const Vec2 dv = b.centre - a.centre;
    const double d = norm(dv), r1 = a.radius_m, r2 = b.radius_m;
    if (d <= kEpsM && std::fabs(r1 - r2) <= kEpsM) {
        same_circle(a, b, found, overlaps);
        return;
    }
    if (d > r1 + r2 + kEpsM || d < std::fabs(r1 - r2) - kEpsM || d <= kEpsM) return;
    std::pair<Vec2, bool> points[2];
    int count = 0;
    const Vec2 unit = (1.0 / d) * dv;
    if (std::fabs(d - (r1 + r2)) <= kEpsM) {
        points[count++] = {a.centre + r1 * unit, true};
    } else if (std::fabs(d - std::fabs(r1 - r2)) <= kEpsM) {
        points[count++] = {r1 >= r2 ? a.centre + r1 * unit : a.centre - r1 * unit, true};
    } else {
        const double along = (r1 * r1 - r2 * r2 + d * d) / (2.0 * d);
        const double h = std::sqrt(std::max(0.0, r1 * r1 - along * along));
        const Vec2 base = a.centre + along * unit, side = perp(unit);
        points[count++] = {base + h * side, false};
        points[count++] = {base - h * side, false};
    }
    for (int k = 0; k < count; ++k) {
        const auto& [p, touching] = points[k];
        const double sa = a.param_of_angle(std::atan2(p.y_m - a.centre.y_m, p.x_m - a.centre.x_m));
        const double sb = b.param_of_angle(std::atan2(p.y_m - b.centre.y_m, p.x_m - b.centre.x_m));
        if (sa >= 0.0 && sb >= 0.0) found.push_back({sa, sb, touching});
    }
}

double angle_between_deg(Vec2 u, Vec2 v) {
    return std::atan2(std::fabs(cross(u, v)), std::fabs(dot(u, v))) * 180.0 / kPi;
}

}  // namespace

double PathPiece::param_of_angle(double phi_rad) const {
    const double span = std::fabs(sweep_rad);
    double t = sweep_rad >= 0.0 ? wrap_two_pi(phi_rad - phi0_rad) : wrap_two_pi(phi0_rad - phi_rad);
    const double tol_rad = kEpsM / radius_m;
    if (t > kTwoPi - tol_rad) t = 0.0;
    if (t > span + tol_rad) return -1.0;
    return span > 0.0 ? std::min(t / span, 1.0) : 0.0;
}

// The pieces of a path, by driving it: a straight's trace is a line, an arc's
// a circle's arc about the centre on the side it steers (Path's convention).
std::vector<PathPiece> path_pieces(const Path& path) {
    std::vector<PathPiece> pieces;
    pieces.reserve(path.segments.size());
    Pose at = path.start;
    double along_m = 0.0;
    const double r = path.turning_radius_m;
    for (const Segment& seg : path.segments) {
        const Pose next = advance(at, seg, r);
        if (seg.length_m > 0.0) {
            PathPiece p;
            p.along_m = along_m;
            p.length_m = seg.length_m;
            p.p0 = at.position();
            p.p1 = next.position();
            p.x0_m = std::min(p.p0.x_m, p.p1.x_m);
            p.x1_m = std::max(p.p0.x_m, p.p1.x_m);
            p.y0_m = std::min(p.p0.y_m, p.p1.y_m);
            p.y1_m = std::max(p.p0.y_m, p.p1.y_m);
            if (seg.steer != Steer::Straight) {
                const double k = seg.steer == Steer::Left ? 1.0 : -1.0;
                const double signed_m = seg.gear == Gear::Forward ? seg.length_m : -seg.length_m;
                p.arc = true;
                p.radius_m = r;
                p.centre = {at.x_m - k * r * std::sin(at.heading_rad), at.y_m + k * r * std::cos(at.heading_rad)};
                p.phi0_rad = std::atan2(at.y_m - p.centre.y_m, at.x_m - p.centre.x_m);
                p.sweep_rad = k * signed_m / r;
                // The circle's extremes the arc passes widen its box.
                for (int q = 0; q < 4; ++q) {
                    const double phi = q * kHalfPi;
                    if (p.param_of_angle(phi) < 0.0) continue;
                    const Vec2 e = p.centre + r * direction(phi);
                    p.x0_m = std::min(p.x0_m, e.x_m);
                    p.x1_m = std::max(p.x1_m, e.x_m);
                    p.y0_m = std::min(p.y0_m, e.y_m);
                    p.y1_m = std::max(p.y1_m, e.y_m);
                }
            }
            pieces.push_back(p);
        }
        along_m += seg.length_m;
        at = next;
    }
    return pieces;
}

PathCrossings path_crossings(const Path& a, const Path& b) { return path_crossings(path_pieces(a), path_pieces(b)); }

PathCrossings path_crossings(const std::vector<PathPiece>& pa, const std::vector<PathPiece>& pb) {
    // Pieces whose boxes (padded well past the touching tolerance) are apart
    // cannot meet.
    constexpr double kBoxPadM = 1e-6;
    PathCrossings out;
    std::vector<PathMeeting> meetings;
    std::vector<Found> found;
    for (const Piece& x : pa) {
        for (const Piece& y : pb) {
            if (x.x0_m > y.x1_m + kBoxPadM || y.x0_m > x.x1_m + kBoxPadM || x.y0_m > y.y1_m + kBoxPadM ||
                y.y0_m > x.y1_m + kBoxPadM)
                continue;
            found.clear();
            if (!x.arc && !y.arc) {
                line_line(x, y, found, out.overlaps);
            } else if (!x.arc) {
                line_arc(x, y, false, found);
            } else if (!y.arc) {
                line_arc(y, x, true, found);
            } else {
                arc_arc(x, y, found, out.overlaps);
            }
            for (const Found& f : found) {
                const double angle = f.touching ? 0.0 : angle_between_deg(x.tangent(f.s_a), y.tangent(f.s_b));
                meetings.push_back(
                    {x.at(f.s_a), x.along_m + f.s_a * x.length_m, y.along_m + f.s_b * y.length_m, angle, f.touching});
            }
        }
    }
    std::sort(meetings.begin(), meetings.end(),
              [](const PathMeeting& m, const PathMeeting& n) { return m.along_a_m < n.along_a_m; });
    const auto within_overlap = [&](const PathMeeting& m) {
        for (const PathOverlap& o : out.overlaps)
            if (m.along_a_m >= o.from_a_m - kSameMeetingM && m.along_a_m <= o.to_a_m + kSameMeetingM) return true;
        return false;
    };
    for (const PathMeeting& m : meetings) {
        if (within_overlap(m)) continue;
        // The same point found from both pieces at a joint: one meeting, a
        // crossing unless both found a touch.
        bool merged = false;
        for (PathMeeting& kept : out.meetings) {
            if (std::fabs(kept.along_a_m - m.along_a_m) <= kSameMeetingM &&
                std::fabs(kept.along_b_m - m.along_b_m) <= kSameMeetingM) {
                if (!m.touching && kept.touching) {
                    kept.touching = false;
                    kept.angle_deg = m.angle_deg;
                }
                merged = true;
                break;
            }
        }
        if (!merged) out.meetings.push_back(m);
    }
    std::sort(out.overlaps.begin(), out.overlaps.end(),
              [](const PathOverlap& o, const PathOverlap& p) { return o.from_a_m < p.from_a_m; });
    return out;
}

}  // namespace haulpath
