#include "haulpath/approach/approach_rules.h"

namespace haulpath {

bool operator==(const ApproachRules& a, const ApproachRules& b) {
    return a.dubins_words == b.dubins_words && a.turntable_entry == b.turntable_entry &&
           a.reverse_point == b.reverse_point && a.min_reverse_straight_m == b.min_reverse_straight_m &&
           a.max_reverse_length_m == b.max_reverse_length_m;
}

}  // namespace haulpath
