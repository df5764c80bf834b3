#pragma once
// atan2, acos and sincos for the geometry's hot paths. libm's atan2 is exact to
// the last bit and costs about 20-30 ns; Dubins queries run millions of times a
// second while a user drags, and 1e-15 rad is far below the 1e-9 rad the paths
// need. Each comes for doubles and for Lanes (two doubles in one SSE2 register,
// see below), with the same results.
//
// Everything here is branch-free: the signs and octants of random queries defeat
// branch prediction, and a mispredicted branch costs as much as a division. The
// selections are written as min/max, copysign, bit masks or table look-ups (a
// `cond ? a : b` on doubles often is not: GCC turns several of them on one
// condition into a branch).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <cstdint>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace haulpath {

namespace fast_math_detail {
// atan(k/16) for k = 0..16.
extern const std::array<double, 32> kAtanTable;

constexpr double kPiD = 3.14159265358979323846;

// Round to nearest by adding and removing 1.5 * 2^52 (no libm call); the sum's
// low mantissa bits hold the integer.
constexpr double kRoundMagic = 6755399441055744.0;

// Folds (y, x) into the first octant: atan2(y, x) = unfold(atan(num / den)),
// with 0 <= num <= den.
struct Octant {
    double num, den;
    double steep;  // 1 when |y| > |x| (the angle is pi/2 minus the folded one), else 0
};

inline Octant fold(double y, double x) {
    const double ax = std::fabs(x), ay = std::fabs(y);
    // The smallest subnormal keeps 0/0 at 0 and changes no other quotient.
    return {std::min(ax, ay), std::max(std::max(ax, ay), 4.9406564584124654e-324), ay > ax ? 1.0 : 0.0};
}

// The octant's angle `a` in [0, pi/4] back to atan2(y, x) in [-pi, pi]: mirrored
// about pi/4 when steep, about pi/2 when x < 0 (as pi - a, through copysign so
// that x's sign needs no branch; x + 0 turns -0 into +0, which counts as ahead),
// then given y's sign.
inline double unfold(double a, double steep, double y, double x) {
    const double x_sign = x + 0.0;
    a = steep * (0.5 * kPiD) + (1.0 - 2.0 * steep) * a;
    a = (0.5 * kPiD - std::copysign(0.5 * kPiD, x_sign)) + std::copysign(a, x_sign);
    return std::copysign(a, y);
}
}  // namespace fast_math_detail

// atan2(y, x) in [-pi, pi], absolute error below 1e-15 rad; atan2(+-0, +0) = +-0.
inline double fast_atan2(double y, double x) {
    using namespace fast_math_detail;
    const Octant o = fold(y, x);
    // atan(z) = atan(c) + atan((z - c) / (1 + z c)) with c the nearest sixteenth,
    // leaving |w| <= 1/32, where five terms of the series are exact to 3e-18.
    const double z = o.num / o.den;
    // The table index from the rounded sum's low bits, as the lanes do: a NaN
    // argument indexes the table harmlessly (and the result stays NaN) where
    // converting it to int would be undefined.
    const double k_magic = z * 16.0 + kRoundMagic;
    std::uint64_t k_bits = 0;
    std::memcpy(&k_bits, &k_magic, sizeof k_bits);
    const std::size_t k = static_cast<std::size_t>(k_bits & 31);
    const double c = (k_magic - kRoundMagic) * (1.0 / 16.0);
    const double w = (z - c) / (1.0 + z * c);
    const double w2 = w * w;
    const double series =
        w * (1.0 + w2 * (-1.0 / 3.0 + w2 * (1.0 / 5.0 + w2 * (-1.0 / 7.0 + w2 * (1.0 / 9.0)))));
    return unfold(kAtanTable[k] + series, o.steep, y, x);
}

// acos(c) for c in [-1, 1] (clamped), through the same atan.
inline double fast_acos(double c) {
    c = std::min(std::max(c, -1.0), 1.0);
    return fast_atan2(std::sqrt((1.0 - c) * (1.0 + c)), c);
}

struct SinCos {
    double sin, cos;
};

namespace fast_math_detail {
// sin and cos on |r| <= pi/4 (r2 = r * r): fdlibm's minimax polynomials
// (__kernel_sin, __kernel_cos; Sun Microsystems 1993), within 2^-58 of the
// functions, so within an ulp once rounded. For doubles and for Lanes.
template <class T>
inline T sin_kernel(T r, T r2) {
    constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                     S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                     S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
    return r + r * r2 * (S1 + r2 * (S2 + r2 * (S3 + r2 * (S4 + r2 * (S5 + r2 * S6)))));
}
template <class T>
inline T cos_kernel(T r2) {
    constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                     C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                     C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
    return 1.0 - 0.5 * r2 + r2 * r2 * (C1 + r2 * (C2 + r2 * (C3 + r2 * (C4 + r2 * (C5 + r2 * C6)))));
}
}  // namespace fast_math_detail

// sin and cos together, absolute error below 1e-15 for |x| < 1e5 (libm beyond):
// Cody-Waite reduction to |r| <= pi/4 with a two-part pi/2, then fdlibm's
// polynomials. libm's sincos costs about 18 ns on headings in
// [0, 2*pi), the Dubins solver's largest fixed cost.
inline SinCos fast_sincos(double x) {
    using namespace fast_math_detail;
    if (!(std::fabs(x) < 1e5)) return {std::sin(x), std::cos(x)};
    // pi/2 = kPio2Hi + kPio2Lo, kPio2Hi with 33 significant bits so that
    // k * kPio2Hi is exact.
    constexpr double kPio2Hi = 1.57079632673412561417e+00;
    constexpr double kPio2Lo = 6.07710050650619224932e-11;
    constexpr double kTwoOverPi = 0.63661977236758134308;
    const double kf = (x * kTwoOverPi + kRoundMagic) - kRoundMagic;
    const double r = (x - kf * kPio2Hi) - kf * kPio2Lo;
    const double r2 = r * r;
    const double s = sin_kernel(r, r2);
    const double c = cos_kernel(r2);
    // Quadrant q = k mod 4 rotates (s, c) by q quarter turns: odd quadrants swap
    // sin and cos (picked by index), quadrants 2 and 3 negate sin, 1 and 2 cos.
    // |x| < 1e5 here, so kf is a whole number well within a long.
    const int q = static_cast<int>(static_cast<long>(kf) & 3);
    const double sc[2] = {s, c};
    return {sc[q & 1] * (1 - (q & 2)), sc[(q & 1) ^ 1] * (1 - ((q + 1) & 2))};
}

// ---- Two lanes at once ----
// The Dubins solver computes every word for a query and for its mirror image in
// the two lanes of one SSE2 register (a GCC/Clang vector type; without SSE2 the
// compiler splits it into scalar operations). Comparisons give a LaneMask: all
// ones or all zeros per lane. Selections use SSE2's min, max and bit operations
// directly where GCC's generic vector code would emulate them.
using Lanes = double __attribute__((vector_size(16)));
using LaneMask = std::int64_t __attribute__((vector_size(16)));
using LaneBits = std::uint64_t __attribute__((vector_size(16)));

inline Lanes splat(double x) { return Lanes{x, x}; }
inline LaneBits bits(Lanes x) { return reinterpret_cast<LaneBits>(x); }
inline Lanes from_bits(LaneBits b) { return reinterpret_cast<Lanes>(b); }

#if defined(__SSE2__)
inline Lanes lane_select(LaneMask m, Lanes if_true, Lanes if_false) {
    const __m128d mask = reinterpret_cast<__m128d>(m);
    return _mm_or_pd(_mm_and_pd(mask, if_true), _mm_andnot_pd(mask, if_false));
}
// m ? x : 0 per lane.
inline Lanes lane_only_if(LaneMask m, Lanes x) { return _mm_and_pd(reinterpret_cast<__m128d>(m), x); }
inline Lanes lane_min(Lanes a, Lanes b) { return _mm_min_pd(a, b); }
inline Lanes lane_max(Lanes a, Lanes b) { return _mm_max_pd(a, b); }
inline Lanes lane_sqrt(Lanes x) { return _mm_sqrt_pd(x); }
#else
inline Lanes lane_select(LaneMask m, Lanes if_true, Lanes if_false) {
    return from_bits((reinterpret_cast<LaneBits>(m) & bits(if_true)) | (~reinterpret_cast<LaneBits>(m) & bits(if_false)));
}
inline Lanes lane_only_if(LaneMask m, Lanes x) { return from_bits(reinterpret_cast<LaneBits>(m) & bits(x)); }
inline Lanes lane_min(Lanes a, Lanes b) { return lane_select(a < b, a, b); }
inline Lanes lane_max(Lanes a, Lanes b) { return lane_select(a > b, a, b); }
inline Lanes lane_sqrt(Lanes x) { return Lanes{std::sqrt(x[0]), std::sqrt(x[1])}; }
#endif

namespace fast_math_detail {
constexpr std::uint64_t kSignBit = std::uint64_t{1} << 63;
inline Lanes lane_abs(Lanes x) { return from_bits(bits(x) & ~kSignBit); }
}  // namespace fast_math_detail

// fast_atan2 in both lanes: the same steps, the same results.
inline Lanes fast_atan2(Lanes y, Lanes x) {
    using namespace fast_math_detail;
    const Lanes ax = lane_abs(x), ay = lane_abs(y);
    const Lanes num = lane_min(ax, ay);
    const Lanes den = lane_max(lane_max(ax, ay), splat(4.9406564584124654e-324));
    const Lanes z = num / den;
    const Lanes k_magic = z * 16.0 + kRoundMagic;  // k in the low bits
    const LaneBits k = bits(k_magic) & 31;
    const Lanes c = (k_magic - kRoundMagic) * (1.0 / 16.0);
    const Lanes w = (z - c) / (1.0 + z * c);
    const Lanes w2 = w * w;
    const Lanes series =
        w * (1.0 + w2 * (-1.0 / 3.0 + w2 * (1.0 / 5.0 + w2 * (-1.0 / 7.0 + w2 * (1.0 / 9.0)))));
    Lanes a = Lanes{kAtanTable[k[0]], kAtanTable[k[1]]} + series;
    // Unfold as the scalar version: pi/2 - a when steep, then pi - a when
    // behind, written pi/2 - (+-pi/2) + (+-a), and y's sign. All three angles
    // are non-negative there, so giving them a sign is one xor.
    a = lane_select(ay > ax, 0.5 * kPiD - a, a);
    const LaneBits x_sign = bits(x + 0.0) & kSignBit, y_sign = bits(y) & kSignBit;
    a = (0.5 * kPiD - from_bits(bits(splat(0.5 * kPiD)) ^ x_sign)) + from_bits(bits(a) ^ x_sign);
    return from_bits(bits(a) ^ y_sign);
}

struct SinCosLanes {
    Lanes sin, cos;
};

// fast_sincos in both lanes.
inline SinCosLanes fast_sincos(Lanes x) {
    using namespace fast_math_detail;
    if (!(std::fabs(x[0]) < 1e5 && std::fabs(x[1]) < 1e5)) {
        const SinCos a = fast_sincos(x[0]), b = fast_sincos(x[1]);
        return {Lanes{a.sin, b.sin}, Lanes{a.cos, b.cos}};
    }
    constexpr double kPio2Hi = 1.57079632673412561417e+00;
    constexpr double kPio2Lo = 6.07710050650619224932e-11;
    constexpr double kTwoOverPi = 0.63661977236758134308;
    const Lanes k_magic = x * kTwoOverPi + kRoundMagic;
    const Lanes kf = k_magic - kRoundMagic;
    const Lanes r = (x - kf * kPio2Hi) - kf * kPio2Lo;
    const Lanes r2 = r * r;
    const Lanes s = sin_kernel(r, r2);
    const Lanes c = cos_kernel(r2);
    // Quadrant q = k mod 4, from the rounded sum's low bits: odd quadrants swap
    // sin and cos, quadrants 2 and 3 negate sin, 1 and 2 cos.
    // (Bit 1 of q, shifted to bit 63, is the sign flip.)
    const LaneBits q = bits(k_magic);
    const LaneMask odd = reinterpret_cast<LaneMask>(0 - (q & 1));
    const Lanes sin_x = lane_select(odd, c, s), cos_x = lane_select(odd, s, c);
    return {from_bits(bits(sin_x) ^ ((q & 2) << 62)), from_bits(bits(cos_x) ^ (((q + 1) & 2) << 62))};
}

}  // namespace haulpath
