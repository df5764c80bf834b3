#include "haulpath/geom/fast_math.h"

namespace haulpath::fast_math_detail {

namespace {
std::array<double, 17> make_table() {
    std::array<double, 17> t{};
    for (int k = 0; k <= 16; ++k) t[k] = std::atan(k / 16.0);
    return t;
}
}  // namespace

const std::array<double, 17> kAtanTable = make_table();

}  // namespace haulpath::fast_math_detail
