#pragma once
// Simplifying a knot diagram by Reidemeister moves on its signed closed code: removing
// kinks (I) and bigons whose one strand passes over both crossings (II), and moving a
// strand across a crossing (III) where that leads to more of them. For naming a knot
// only: the code a user gives is still the one laid out and tied.

#include <string>
#include <vector>

#include "core/codes/signed_code.hpp"

namespace knot::core {

// Limits of the simplification.
struct SimplifyOptions {
  bool moveIII = true;  // search Reidemeister III moves that enable a I or II move
  // Work (passes visited) after which the simplification stops; the moves made up to
  // then are kept. Small codes never reach it; it keeps a large one's naming polite.
  double budget = 4e7;
};

// A simplified code and the moves that made it.
struct Simplification {
  SignedCode code;             // relabelled 1..n by first appearance
  int moveI = 0;               // kinks removed
  int moveII = 0;              // bigons removed
  int moveIII = 0;             // strands moved across a crossing
  bool budgetReached = false;  // the simplification stopped at SimplifyOptions::budget

  int moves() const { return moveI + moveII + moveIII; }
};

// Simplifies greedily: every kink, then every bigon, and when there is neither a III move
// after which there is one (then two III moves in a row, for codes of at most 40
// crossings), until none helps. The knot is unchanged. Requires a planar signed code.
Simplification simplify(const SignedCode& code, const SimplifyOptions& options = {});

// One kink: the index i of two consecutive passes i, i+1 (mod 2n) of one crossing, or -1.
int findKink(const SignedCode& code);

// Every kink removed, and those the removals make, in one sweep; `removed` counts them.
// The same code as removing them one by one: the crossings that go are the same whatever
// the order. Relabelled 1..n by first appearance.
SignedCode removeKinks(const SignedCode& code, int& removed);

// One bigon of a Reidemeister II move: the two edges bounding it (edge e runs from pass e
// to pass e+1), the first edge passing over both crossings; empty if there is none.
std::vector<int> findBigon(const SignedCode& code, const DiagramFaces& faces);

// The passes at the given indices removed, relabelled 1..n by first appearance.
SignedCode removePasses(const SignedCode& code, const std::vector<int>& indices);

}  // namespace knot::core
