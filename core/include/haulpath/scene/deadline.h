#pragma once
// When a caller wants its answer by: an editor spreads a large site's solve
// over its frames, so that the window keeps drawing while routes and their
// crossings are worked out. Work not started by the deadline is left for the
// next call, which goes on where this one stopped; what was done is the same
// as with no deadline, and a call with none always finishes.
#include <chrono>

namespace haulpath {

struct Deadline {
    std::chrono::steady_clock::time_point at;

    static Deadline after_s(double seconds) {
        return {std::chrono::steady_clock::now() +
                std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds))};
    }
    bool passed() const { return std::chrono::steady_clock::now() >= at; }
};

// Whether `deadline`, when there is one, has passed.
inline bool passed(const Deadline* deadline) { return deadline && deadline->passed(); }

}  // namespace haulpath
