#pragma once
// Where routes cross (the paper's second planned enhancement: crossings make
// trucks give way, so they should be few, and square). For one variant of the
// solution (with a turntable, or reversing), every place where the paths of
// two different routes cross, with the angle between their tangents, which
// sections, and whether either truck is reversing there; and every stretch
// their paths share: on one line or circle, or side by side, nearer than the
// truck's width (truck.body_width_m) so that the bodies would overlap. A
// side-by-side run that holds a crossing is that crossing.
//
// Near a point two routes both pass (the entry and the exit of one pair, or
// one dump) their trucks are in one queue for that point, not crossing: a
// meeting within one truck length of it (truck.body_length_m) is left out,
// as is a stretch both drive the same way from or to such a point (one lane),
// and a meeting where two paths join or leave a stretch they share.
#include <cstddef>
#include <memory>

#include "haulpath/scene/deadline.h"
#include "haulpath/scene/scene.h"
#include "haulpath/scene/solution.h"

namespace haulpath {

// The work grows with the square of the routes: a site with more routes
// than this gets no crossings, and says why. An editor's memo (below) keeps
// a drag's work to the routes it moves.
constexpr std::size_t kCrossingsMaxRoutes = 2000;

// What one solve's crossings leave for the next solve of the same site: each
// route's trip and the findings of every pair of routes. A route whose paths
// (and the points it passes) are unchanged keeps its trip, and a pair of
// such routes, still in the same order, keeps its findings; only pairs with
// a route an edit moved are looked at again. The result is the same as with
// no memo.
class CrossingMemo {
public:
    CrossingMemo();
    ~CrossingMemo();
    CrossingMemo(CrossingMemo&&) noexcept;
    CrossingMemo& operator=(CrossingMemo&&) noexcept;

    void clear();
    // Route pairs the last call looked at afresh (the rest came from the memo).
    std::size_t last_pairs_looked_at() const;
    // Route pairs the last call left for the next to look at (its deadline
    // passed); 0 once the lists are whole.
    std::size_t pairs_pending() const;
    // The crossings a solution is about to replace: their memory is used for
    // the next ones.
    void recycle(RouteCrossings&& old);

    struct State;
    State& state() { return *state_; }

private:
    std::unique_ptr<State> state_;
};

// With a memo and a deadline, the pairs not looked at by the deadline are
// left pending (RouteCrossings::pairs_pending) and the next call with the
// same memo looks at them first; without a deadline the answer is whole.
RouteCrossings route_crossings(const Scene& scene, const Solution& solution, CrossingVariant variant,
                               CrossingMemo* memo = nullptr, const Deadline* deadline = nullptr);

}  // namespace haulpath
