// Platform-independent trigonometry for the generators: cos and sin of a fraction of a turn,
// computed with + and * only (no libm), so circles and tori come out bit-identical everywhere.
#pragma once
#include <utility>

namespace nhmd::gen {

/// {cos(2*pi*t), sin(2*pi*t)} with an error of a few ulps; exact at multiples of 1/8 turn
/// for cos/sin of 0, 1/4, 1/2, 3/4 turns (values 0 and +-1 exactly).
[[nodiscard]] std::pair<double, double> cos_sin_turns(double t);

}  // namespace nhmd::gen
