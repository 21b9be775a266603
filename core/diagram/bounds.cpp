// Theorems 10–15 and Corollary 1 (paper §3.3, §4): grasp and fold figures.
#include "core/diagram/bounds.hpp"

#include <cassert>

namespace knot::core {

namespace {

// ⌊√n⌋ for n ≥ 0, exactly.
std::int64_t isqrt(std::int64_t n) {
  std::int64_t r = 0;
  for (std::int64_t bit = std::int64_t(1) << 62; bit != 0; bit >>= 2) {
    if (n >= r + bit) {
      n -= r + bit;
      r = (r >> 1) + bit;
    } else {
      r >>= 1;
    }
  }
  return r;
}

}  // namespace

// Lemma 4: n segments make at most (n−1)(n−2)/2 crossings; the bound is the least n
// with (2n − 3)² ≥ 8k + 1, i.e. n ≥ (3 + √(8k+1)) / 2.
int segmentsLowerBound(int k) {
  assert(k >= 0);
  const std::int64_t d = 8 * static_cast<std::int64_t>(k) + 1;
  std::int64_t n = (3 + isqrt(d)) / 2;
  while (2 * n - 3 < 0 || (2 * n - 3) * (2 * n - 3) < d) ++n;
  return static_cast<int>(n);
}

GraspBounds graspBounds(int k) {
  GraspBounds b;
  b.crossings = k;
  b.segmentsLower = segmentsLowerBound(k);  // Theorem 10, lower
  b.segmentsUpper = 2 * k - 1;              // Theorem 10, upper (Lemma 9)
  b.fingersLower = b.segmentsLower + 1;     // Corollary 1
  b.fingersUpper = 2 * k;                   // Corollary 1
  b.foldLinks = 6 * k - 3;                  // Theorem 12
  b.foldFingers = 6 * k - 2;                // Theorem 12
  b.slidingFingers = 2 * k;                 // Theorem 15
  return b;
}

GraspUse graspUse(const Diagram& diagram) {
  const GraspBounds b = graspBounds(diagram.code.crossingCount());
  GraspUse u;
  u.segments = static_cast<int>(diagram.segmentCount());
  u.fingers = u.segments + 1;
  u.segmentsWithinBounds = b.segmentsLower <= u.segments && u.segments <= b.segmentsUpper;
  u.fingersWithinBounds = b.fingersLower <= u.fingers && u.fingers <= b.fingersUpper;
  return u;
}

}  // namespace knot::core
