#pragma once
// Shortest curvature-constrained paths between directed points (Dubins 1957):
// one of LSL, LSR, RSL, RSR, LRL, RLR, or a degenerate form of one of them.
#include <optional>

#include "haulpath/geom/path.h"

namespace haulpath {

enum class DubinsWord { LSL, LSR, RSL, RSR, LRL, RLR };
// `Paper`: the four CSC words TPOT uses; `All`: adds LRL and RLR.
enum class WordSet { Paper, All };

const char* word_name(DubinsWord word);

struct DubinsSolution {
    DubinsWord word = DubinsWord::LSL;
    // Lengths of the three segments in metres (arc lengths for arcs).
    double first_m = 0.0;
    double middle_m = 0.0;
    double last_m = 0.0;

    double length_m() const { return first_m + middle_m + last_m; }
};

// The path of one word from `from` to `to`, if that word exists between them.
// CCC words give the branch whose middle arc exceeds a half turn (the only one
// that can be shortest).
std::optional<DubinsSolution> dubins_word(const Pose& from, const Pose& to, double turning_radius_m,
                                          DubinsWord word);

// The shortest path under `words`. Always exists: LSL and RSR are defined for
// every pair of poses.
DubinsSolution dubins_shortest(const Pose& from, const Pose& to, double turning_radius_m,
                               WordSet words);

double dubins_shortest_length_m(const Pose& from, const Pose& to, double turning_radius_m,
                                WordSet words);

Path dubins_path(const Pose& from, const DubinsSolution& solution, double turning_radius_m);

inline Path dubins_shortest_path(const Pose& from, const Pose& to, double turning_radius_m,
                                 WordSet words) {
    return dubins_path(from, dubins_shortest(from, to, turning_radius_m, words), turning_radius_m);
}

}  // namespace haulpath
