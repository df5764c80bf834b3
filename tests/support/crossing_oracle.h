#pragma once
// A brute-force oracle for where paths cross: each path driven densely with
// `advance` alone (Path::sample), the two polylines crossed chord by chord.
// Shares nothing with the closed form it checks (geom/path_crossings).
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "haulpath/geom/path.h"

namespace haulpath::test {

// The angle between two headings' lines, 0 to 90 degrees.
inline double line_angle_deg(double h1_rad, double h2_rad) {
    const double d = std::fabs(std::remainder(h1_rad - h2_rad, kPi));
    return d * 180.0 / kPi;
}

struct Chord {
    Vec2 a, b;
    double along_m;  // where `a` is along its path
};

inline std::vector<Chord> chords(const Path& path, double step_m) {
    const std::vector<Pose> poses = path.sample(step_m);
    std::vector<Chord> out;
    double along_m = 0.0;
    for (std::size_t i = 1; i < poses.size(); ++i) {
        const Vec2 a = poses[i - 1].position(), b = poses[i].position();
        out.push_back({a, b, along_m});
        along_m += std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
    }
    return out;
}

// Proper crossings of the two polylines (each chord pair whose ends lie
// strictly on either side of the other), by the sign of the cross products.
struct BruteCrossing {
    Vec2 at;
    double along_a_m, along_b_m;
};

inline std::vector<BruteCrossing> brute_crossings(const Path& a, const Path& b, double step_m) {
    const std::vector<Chord> ca = chords(a, step_m), cb = chords(b, step_m);
    const auto side = [](Vec2 p, Vec2 q, Vec2 r) { return (q.x_m - p.x_m) * (r.y_m - p.y_m) - (q.y_m - p.y_m) * (r.x_m - p.x_m); };
    // The second path's chords by the 1 m cell of their first end: a chord
    // of the first can only cross those in its cell's neighbourhood.
    const auto cell = [](Vec2 p) { return std::pair{static_cast<long>(std::floor(p.x_m)), static_cast<long>(std::floor(p.y_m))}; };
    std::map<std::pair<long, long>, std::vector<const Chord*>> grid;
    for (const Chord& y : cb) grid[cell(y.a)].push_back(&y);
    std::vector<BruteCrossing> out;
    for (const Chord& x : ca) {
        const auto [cx, cy] = cell(x.a);
        std::vector<const Chord*> near;
        for (long i = cx - 1; i <= cx + 1; ++i)
            for (long j = cy - 1; j <= cy + 1; ++j)
                if (const auto it = grid.find({i, j}); it != grid.end()) near.insert(near.end(), it->second.begin(), it->second.end());
        for (const Chord* yp : near) {
            const Chord& y = *yp;
            if (std::max(x.a.x_m, x.b.x_m) < std::min(y.a.x_m, y.b.x_m) ||
                std::max(y.a.x_m, y.b.x_m) < std::min(x.a.x_m, x.b.x_m) ||
                std::max(x.a.y_m, x.b.y_m) < std::min(y.a.y_m, y.b.y_m) ||
                std::max(y.a.y_m, y.b.y_m) < std::min(x.a.y_m, x.b.y_m))
                continue;
            const double s1 = side(x.a, x.b, y.a), s2 = side(x.a, x.b, y.b);
            const double s3 = side(y.a, y.b, x.a), s4 = side(y.a, y.b, x.b);
            if (!((s1 > 0) != (s2 > 0) && (s3 > 0) != (s4 > 0)) || s1 == 0 || s2 == 0 || s3 == 0 || s4 == 0) continue;
            const double t = s3 / (s3 - s4), u = s1 / (s1 - s2);
            const Vec2 at{x.a.x_m + t * (x.b.x_m - x.a.x_m), x.a.y_m + t * (x.b.y_m - x.a.y_m)};
            out.push_back({at, x.along_m + t * std::hypot(x.b.x_m - x.a.x_m, x.b.y_m - x.a.y_m),
                           y.along_m + u * std::hypot(y.b.x_m - y.a.x_m, y.b.y_m - y.a.y_m)});
        }
    }
    return out;
}

}  // namespace haulpath::test
