#pragma once
// Grasp and fold figures of the paper (Theorems 10–15, Corollary 1): the bounds for k
// crossings, and what a given diagram actually uses.

#include <cstdint>

#include "core/diagram/diagram.hpp"

namespace knot::core {

// The paper's bounds for a knot with k crossings, in exact integers.
struct GraspBounds {
  int crossings = 0;       // k
  int segmentsLower = 0;   // Lemma 4 / Theorem 10: ⌈(3 + √(8k+1)) / 2⌉
  int segmentsUpper = 0;   // Lemma 9 / Theorem 10: 2k − 1
  int fingersLower = 0;    // Corollary 1: segmentsLower + 1
  int fingersUpper = 0;    // Corollary 1: 2k
  int foldLinks = 0;       // Theorem 12: folding from a straight arc of 6k − 3 links
  int foldFingers = 0;     // Theorem 12: with 6k − 2 fixed fingers (one per link end)
  int slidingFingers = 0;  // Theorem 15: 2k fingers if contacts may slide
};

// What a diagram uses, beside the bounds.
struct GraspUse {
  int segments = 0;                   // straight segments of the diagram
  int fingers = 0;                    // segments + 1: a finger at every vertex immobilises it
  bool segmentsWithinBounds = false;  // segmentsLower ≤ segments ≤ segmentsUpper
  bool fingersWithinBounds = false;   // fingersLower ≤ fingers ≤ fingersUpper
};

// ⌈(3 + √(8k+1)) / 2⌉ computed with integers only (Lemma 4).
int segmentsLowerBound(int k);

// Every bound for k crossings.
GraspBounds graspBounds(int k);

// The figures a diagram uses, compared with graspBounds(its crossing count).
GraspUse graspUse(const Diagram& diagram);

}  // namespace knot::core
