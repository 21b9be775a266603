#pragma once
// Seeded random Reidemeister moves that make a knot diagram bigger without changing the
// knot, for the tests of simplification and identification: kinks (I), pokes of one edge
// over or under another across a face (II), and III moves on triangular faces.

#include <cstdint>
#include <string>

#include "core/codes/signed_code.hpp"
#include "support/random_knots.hpp"

namespace knot::test {

// The signed code of a PD code's text, for tests (std::logic_error if it does not parse).
core::SignedCode signedCodeOfPD(const std::string& text);

// A kink on a random edge: two passes of a new crossing, over first or under first, of
// either sign (both are planar: the loop lies on one side of the edge or the other).
core::SignedCode addRandomKink(const core::SignedCode& code, SplitMix64& rng);

// A bigon: in a random face of at least two corners, one of its edges pushed over (or
// under) another of its edges, making two crossings of opposite signs. The code needs a
// crossing. The result is checked to be planar (std::logic_error if not: a bug here).
core::SignedCode addRandomPoke(const core::SignedCode& code, SplitMix64& rng);

// A Reidemeister III move on a random triangular face whose strands allow one (one
// strand over both others); the code unchanged if there is none.
core::SignedCode addRandomMoveIII(const core::SignedCode& code, SplitMix64& rng);

// `kinks` kinks and `pokes` pokes in a random order (a kink first if there is no
// crossing), then `moveIII` III moves, all from `seed`.
core::SignedCode addRandomMoves(const core::SignedCode& code, int kinks, int pokes, std::uint64_t seed,
                                int moveIII = 0);

}  // namespace knot::test
