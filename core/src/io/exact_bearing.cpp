#include "exact_bearing.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <system_error>

#include "haulpath/geom/geometry.h"

namespace haulpath {

namespace {

// Bearings that read back exactly
//
// A loaded heading is heading_from_bearing_rad(b) for the bearing b in the file,
// and a save must write a bearing that gives that same double again. The
// nearest bearing, bearing_deg_from_heading(h), can miss it by an ulp; worse,
// near bearing 0 a heading's ulp spans a thousand ulps of the bearing, so no
// small step search finds the ones that hit. Instead: on a window of bearings
// where the conversion removes a fixed number of turns it decreases steadily,
// so bisection finds every bearing that gives the heading exactly, and we write
// the plainest of them (45, not 45.00000000000001).

// Doubles as integers in the same order, so that a bisection takes <= 64 steps.
std::int64_t ordered_bits(double value) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    constexpr std::uint64_t kSign = std::uint64_t{1} << 63;
    return (bits & kSign) != 0 ? -static_cast<std::int64_t>(bits & ~kSign) : static_cast<std::int64_t>(bits);
}

double from_ordered_bits(std::int64_t ordered) {
    constexpr std::uint64_t kSign = std::uint64_t{1} << 63;
    const std::uint64_t bits =
        ordered >= 0 ? static_cast<std::uint64_t>(ordered) : static_cast<std::uint64_t>(-ordered) | kSign;
    double value = 0.0;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

// The first double of [lo, hi] (as ordered bits) where `holds` is true, or hi + 1
// when there is none; `holds` must be false, then true, along the range.
template <class Predicate>
std::int64_t first_where(std::int64_t lo, std::int64_t hi, Predicate holds) {
    std::int64_t end = hi + 1;
    while (lo < end) {
        const std::int64_t mid = lo + (end - lo) / 2;
        if (holds(from_ordered_bits(mid))) {
            end = mid;
        } else {
            lo = mid + 1;
        }
    }
    return lo;
}

// The double of [lo, hi] with (about) the fewest decimals: the midpoint rounded
// to 0, 1, 2, ... decimal places until it falls inside; else the midpoint itself.
double plainest_between(double lo, double hi) {
    constexpr int kMaxDecimals = 20;
    const double mid = lo + (hi - lo) / 2.0;
    for (int decimals = 0; decimals <= kMaxDecimals; ++decimals) {
        char text[64];
        const auto written = std::to_chars(text, text + sizeof text, mid, std::chars_format::fixed, decimals);
        double candidate = mid;
        if (written.ec == std::errc()) std::from_chars(text, written.ptr, candidate);
        if (candidate >= lo && candidate <= hi) return candidate;
    }
    return mid;
}

struct BearingWindow {
    double lo_deg;
    double hi_deg;
};

// The plainest bearing in `window` that gives exactly `target_rad`, if any.
// heading_from_bearing_rad must decrease steadily over the window.
std::optional<double> exact_bearing_in(const BearingWindow& window, double target_rad) {
    const auto heading = [](double bearing_deg) { return heading_from_bearing_rad(bearing_deg); };
    if (!(heading(window.lo_deg) >= target_rad && target_rad >= heading(window.hi_deg))) return std::nullopt;
    const std::int64_t lo = ordered_bits(window.lo_deg);
    const std::int64_t hi = ordered_bits(window.hi_deg);
    const std::int64_t first = first_where(lo, hi, [&](double b) { return heading(b) <= target_rad; });
    const std::int64_t after = first_where(lo, hi, [&](double b) { return heading(b) < target_rad; });
    if (first >= after) return std::nullopt;  // the heading falls between two bearings
    return plainest_between(from_ordered_bits(first), from_ordered_bits(after - 1));
}

// Turns of bearings tried, [0, 360) first; other turns matter only for headings
// read from bearings such as -30 or 400, whose rounding differs.
constexpr int kBearingTurns[] = {0, -1, 1, -2, 2};

// Bearing turn `turn` as the two windows on which the conversion removes a fixed
// number of turns. Bearings b = 90 (mod 360) have headings at 0 or 2*pi, where
// wrapping may round either way; the margin keeps clear of them, except at
// bearing 90 itself, which is exact.
std::array<BearingWindow, 2> bearing_windows(int turn) {
    constexpr double kMarginDeg = 1e-11;
    const double start_deg = 360.0 * turn;
    const double east_deg = start_deg + 90.0;
    return {{{start_deg, turn == 0 ? east_deg : east_deg - kMarginDeg},
             {east_deg + kMarginDeg, start_deg + 360.0}}};
}

// Near `bearing_deg`, a bearing that gives exactly `target_rad`: covers the margins.
std::optional<double> exact_bearing_near(double bearing_deg, double target_rad) {
    constexpr int kMaxUlpSteps = 16;
    double below_deg = bearing_deg;
    double above_deg = bearing_deg;
    for (int step = 0; step <= kMaxUlpSteps; ++step) {
        if (heading_from_bearing_rad(below_deg) == target_rad) return below_deg;
        if (heading_from_bearing_rad(above_deg) == target_rad) return above_deg;
        below_deg = std::nextafter(below_deg, -std::numeric_limits<double>::infinity());
        above_deg = std::nextafter(above_deg, std::numeric_limits<double>::infinity());
    }
    return std::nullopt;
}

// The plainest bearing that gives exactly `target_rad`, if any does.
std::optional<double> exact_bearing(double target_rad) {
    for (int turn : kBearingTurns) {
        for (const BearingWindow& window : bearing_windows(turn)) {
            const std::optional<double> bearing_deg = exact_bearing_in(window, target_rad);
            if (bearing_deg && heading_from_bearing_rad(*bearing_deg) == target_rad) return bearing_deg;
        }
    }
    const double nearest_deg = bearing_deg_from_heading(target_rad);
    for (int turn : kBearingTurns) {
        const std::optional<double> bearing_deg = exact_bearing_near(nearest_deg + 360.0 * turn, target_rad);
        if (bearing_deg) return bearing_deg;
    }
    return std::nullopt;
}

}  // namespace

// The bearing to write for `heading_rad` (wrapped into [0, 2*pi) as a load would).
double bearing_for_file(double heading_rad) {
    const double target_rad = wrap_two_pi(heading_rad);
    if (const std::optional<double> bearing_deg = exact_bearing(target_rad)) return *bearing_deg;
    // Not every double is some bearing's heading (a pose worked out from a
    // dump's, say). The nearest bearing reads back within an ulp or two, as
    // a heading that is one; its own plainest bearing is what that heading
    // saves as, so the file saves the same once read back.
    const double nearest_deg = bearing_deg_from_heading(target_rad);
    return exact_bearing(heading_from_bearing_rad(nearest_deg)).value_or(nearest_deg);
}

}  // namespace haulpath
