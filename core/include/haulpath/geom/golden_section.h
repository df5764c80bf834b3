#pragma once
// Golden-section search for a minimum on [lo, hi] (Kiefer 1953): each step
// keeps the bracket's better part and reuses one of its two probes.

namespace haulpath {

// `at(x)` returns a point with a `value`; the best point seen is returned, and
// it is never worse than `best`. On a function that jumps the search still
// closes on a point from below the jump.
// Each step shrinks the bracket by 0.618, so the step count is bounded as well:
// a tolerance below the doubles' spacing cannot keep it going.
constexpr int kMaxGoldenSteps = 200;

template <class Point, class At>
Point golden_section(At&& at, double lo, double hi, double tol, Point best) {
    constexpr double kInvPhi = 0.6180339887498949;  // (sqrt(5) - 1) / 2
    double x1 = hi - kInvPhi * (hi - lo), x2 = lo + kInvPhi * (hi - lo);
    Point f1 = at(x1), f2 = at(x2);
    for (int step = 0; step < kMaxGoldenSteps && hi - lo > tol; ++step) {
        if (f1.value < f2.value) {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - kInvPhi * (hi - lo);
            f1 = at(x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + kInvPhi * (hi - lo);
            f2 = at(x2);
        }
        for (const Point* f : {&f1, &f2})
            if (f->value < best.value) best = *f;
    }
    return best;
}

}  // namespace haulpath
