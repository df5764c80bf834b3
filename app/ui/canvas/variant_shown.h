#pragma once
// Which of a route's two variants the canvas shows: with a turntable,
// reversing in, or both.
namespace haulpath::ui {

enum class VariantShown { Turntable, Reverse, Both };

inline bool showsTurntable(VariantShown shown) { return shown != VariantShown::Reverse; }
inline bool showsReverse(VariantShown shown) { return shown != VariantShown::Turntable; }

}  // namespace haulpath::ui
