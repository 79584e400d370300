// Dynamic time warping between two sequences of points: how far one
// visiting order is from another (HPHS Eq. 3, TDLE's order score).
#pragma once

#include <vector>

#include "sim/core/geometry.h"

namespace hphs {

// Classic unnormalised DTW with Euclidean cost. DTW of a sequence with
// itself is 0; either sequence empty gives 0 (nothing to compare with).
double dtw(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

}  // namespace hphs
