#pragma once
// Random realizable Gauss codes for tests and benchmarks: seeded random 3D polygons
// projected to the plane, with the code read off the projection (over/under from z).

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/diagram/diagram.hpp"
#include "core/codes/gauss_code.hpp"

namespace knot::test {

// splitmix64: a small generator whose output is the same on every platform.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform in 0 .. n-1 (n > 0).
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }

 private:
  std::uint64_t s_;
};

// A random polygonal knot: a 3D polygon whose projection to z = 0 is a regular diagram
// (transversal crossings of two strands, none at a vertex) with both ends of the string
// on the convex hull, hence in the outer face, and the code that projection shows.
struct RandomKnot {
  core::GaussCode code;                  // normalised
  std::vector<Eigen::Vector3d> polygon;  // the 3D chain, start of the string first
  std::vector<core::PassSite> passes;    // where each pass of `code` lies on the polygon
  // The projection to z = 0, the diagram the code is read from.
  std::vector<Eigen::Vector2d> projection() const;
  // The projection with every crossing point (rounded once) inserted as a vertex of both
  // strands, as the paper's construction places crossings: 2k more vertices, and every
  // crossing at a shared vertex. Shows the same code unless some other strand passes
  // within rounding distance of a crossing.
  std::vector<Eigen::Vector2d> crossingsAtVertices() const;
};

// The kinds of random polygons.
enum class RandomFamily {
  Walk,          // a random walk of short steps (at most `step`) inside the unit disk
  LongSegments,  // every vertex uniform in the unit disk: long segments across the knot
  Box,           // a random 3D chain: every vertex uniform in the cube [-1, 1]³
};

// "walk", "long" or "box".
const char* randomFamilyName(RandomFamily f);

// Every family, in the order above.
const std::vector<RandomFamily>& randomFamilies();

// Parameters of the random polygon.
struct RandomKnotOptions {
  RandomFamily family = RandomFamily::Walk;
  double step = 0.5;  // Walk: largest step of the walk, inside the unit disk
};

// A random knot with exactly `crossings` crossings, determined by `seed` alone. The walk
// starts at (-3, 0), wanders in the unit disk (the box family: the cube [-1, 1]³) with
// heights in [-1, 1], and leaves to a point at radius 3; both ends are carried into the
// exterior cell that way (they lie on the convex hull). Crossings are decided with exact
// predicates.
RandomKnot randomKnot(int crossings, std::uint64_t seed, const RandomKnotOptions& options = {});

// One code of a sweep over random realizable codes: its family, size and seed.
struct SweepCase {
  RandomFamily family = RandomFamily::Walk;
  int crossings = 0;
  std::uint64_t seed = 0;
  std::string label() const;  // "walk k=12 seed 3"
};

// The sweep's cases: for every size, `perFamily` seeds of each family (seeds 1, 2, …),
// families in the order walk, long, box.
std::vector<SweepCase> sweepCases(const std::vector<int>& sizes, int perFamily);

// The sweep case's code.
RandomKnot randomKnot(const SweepCase& c);

}  // namespace knot::test
