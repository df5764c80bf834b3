#include "haulpath/geom/fast_math.h"

#include <limits>

namespace haulpath::fast_math_detail {

namespace {
// atan of the sixteenths 0..16; the indices a 5-bit mask can give beyond them
// hold NaN, reached only by a NaN argument, whose result is NaN anyway.
std::array<double, 32> make_table() {
    std::array<double, 32> t{};
    t.fill(std::numeric_limits<double>::quiet_NaN());
    for (int k = 0; k <= 16; ++k) t[k] = std::atan(k / 16.0);
    return t;
}
}  // namespace

const std::array<double, 32> kAtanTable = make_table();

}  // namespace haulpath::fast_math_detail
