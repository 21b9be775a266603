// Tests of the density-adaptive segment index that the balanced layout's step checks use:
// against brute force over random crowded drawings, moves and removals, it visits every
// segment with a point in the query (a missed edge would let a step cross it), each once.
#include "core/diagram/segment_tree.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

namespace knot::core {
namespace {

using Vec = Eigen::Vector2d;

struct Seg {
  Vec p, q;
  bool live = false;
};

// Points of s (both ends and evenly spaced ones between) that lie in [lo, hi]: where a
// visit must find s.
bool sampledIn(const Seg& s, const Vec& lo, const Vec& hi) {
  for (int i = 0; i <= 64; ++i) {
    const double t = i / 64.0;
    const Vec z = (1 - t) * s.p + t * s.q;
    if (z.x() >= lo.x() && z.x() <= hi.x() && z.y() >= lo.y() && z.y() <= hi.y()) return true;
  }
  return false;
}

// A crowded drawing: clusters shrinking geometrically (as a Tutte drawing nests its
// cells), and a bundle of long, nearly parallel diagonal segments, as in the drawing of
// a long chain of kinks.
std::vector<Seg> crowdedSegments(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Seg> s;
  for (int i = 0; i < count; ++i) {
    Seg g;
    g.live = true;
    if (i % 3 == 0) {  // the bundle: spacing 1e-4, length about 0.3, diagonal
      const double off = 1e-4 * (i / 3);
      g.p = Vec(-0.2 + off, -0.2 - off);
      g.q = g.p + Vec(0.21, 0.2) + 1e-6 * Vec(u(rng), u(rng));
    } else if (i % 3 == 1) {  // nested clusters around (0.5, 0.5)
      const double scale = std::pow(0.5, static_cast<int>(std::abs(u(rng)) * 20));
      g.p = Vec(0.5, 0.5) + scale * Vec(u(rng), u(rng));
      g.q = g.p + 0.3 * scale * Vec(u(rng), u(rng));
    } else {  // anywhere, any length, some of them points
      g.p = Vec(u(rng), u(rng));
      g.q = (i % 7 == 0) ? g.p : Vec(g.p + 0.2 * Vec(u(rng), u(rng)));
    }
    s.push_back(g);
  }
  return s;
}

// The segments filed under their indices, over the square [-1, 1]^2.
SegmentTree treeOf(const std::vector<Seg>& segs) {
  SegmentTree tree;
  tree.reset(Vec(-1, -1), Vec(1, 1));
  for (std::size_t id = 0; id < segs.size(); ++id) tree.insert(static_cast<int>(id), segs[id].p, segs[id].q);
  return tree;
}

// Every visit of the index finds at least the segments brute force finds, and each once.
void expectVisitsCover(const SegmentTree& tree, const std::vector<Seg>& segs, const Vec& lo, const Vec& hi,
                       const char* what) {
  std::vector<int> seen;
  tree.visit(lo, hi, [&](int id) {
    seen.push_back(id);
    return true;
  });
  std::vector<int> sorted = seen;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_TRUE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end()) << what << ": an id visited twice";
  for (int id : sorted) EXPECT_TRUE(segs[static_cast<std::size_t>(id)].live) << what << ": visited removed " << id;
  for (std::size_t id = 0; id < segs.size(); ++id)
    if (segs[id].live && sampledIn(segs[id], lo, hi)) {
      EXPECT_TRUE(std::binary_search(sorted.begin(), sorted.end(), static_cast<int>(id)))
          << what << ": missed segment " << id;
    }
}

TEST(SegmentTree, VisitsEverySegmentInTheBoxThroughMovesAndRemovals) {
  std::mt19937 rng(20);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Seg> segs = crowdedSegments(rng, 3000);
  SegmentTree tree = treeOf(segs);
  for (int round = 0; round < 40; ++round) {
    // Small and large moves (some far out of the root square: the overflow list), and
    // removals and re-insertions.
    for (int k = 0; k < 200; ++k) {
      const std::size_t id = static_cast<std::size_t>(rng() % segs.size());
      Seg& g = segs[id];
      if (!g.live) {
        g.live = true;
        tree.insert(static_cast<int>(id), g.p, g.q);
      } else if (k % 10 == 0) {
        g.live = false;
        tree.erase(static_cast<int>(id));
      } else {
        const double step = (k % 17 == 0) ? 3.0 : (k % 2 == 0 ? 1e-3 : 1e-6);
        g.p += step * Vec(u(rng), u(rng));
        if (k % 3 != 0) g.q += step * Vec(u(rng), u(rng));
        tree.update(static_cast<int>(id), g.p, g.q);
      }
    }
    for (std::size_t id = 0; id < segs.size(); ++id) EXPECT_EQ(tree.filed(static_cast<int>(id)), segs[id].live);
    for (int k = 0; k < 20; ++k) {
      // Query boxes from a point to the whole plane, in the bundle, the clusters and anywhere.
      const Vec centre = k % 3 == 0 ? Vec(-0.1, -0.1) + 0.05 * Vec(u(rng), u(rng))
                         : k % 3 == 1 ? Vec(0.5, 0.5) + 1e-3 * Vec(u(rng), u(rng))
                                      : Vec(u(rng), u(rng));
      const double r = std::pow(10.0, -1 - 5 * std::abs(u(rng)));
      const Vec half(r * std::abs(u(rng)), r * std::abs(u(rng)));
      expectVisitsCover(tree, segs, centre - half, centre + half, "box");
      expectVisitsCover(tree, segs, centre, centre, "point");
    }
  }
  expectVisitsCover(tree, segs, Vec(-10, -10), Vec(10, 10), "everything");
}

TEST(SegmentTree, NearSkipsOnlyWhatIsFarAndStopsWhenAsked) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Seg> segs = crowdedSegments(rng, 2000);
  SegmentTree tree = treeOf(segs);
  // near: the half-plane x + y <= c (monotone: a box is near iff its lowest corner is in it).
  for (int k = 0; k < 50; ++k) {
    const double c = u(rng);
    auto near = [&](const Vec& lo, const Vec&) { return lo.x() + lo.y() <= c; };
    const Vec lo(-1, -1), hi(1, 1);
    std::set<int> seen;
    tree.visit(lo, hi, near, [&](int id) {
      EXPECT_TRUE(seen.insert(id).second);
      return true;
    });
    for (std::size_t id = 0; id < segs.size(); ++id) {
      bool must = false;
      for (int i = 0; i <= 64 && !must; ++i) {
        const Vec z = (1 - i / 64.0) * segs[id].p + (i / 64.0) * segs[id].q;
        must = z.x() >= lo.x() && z.x() <= hi.x() && z.y() >= lo.y() && z.y() <= hi.y() && z.x() + z.y() <= c;
      }
      if (must) {
        EXPECT_TRUE(seen.count(static_cast<int>(id))) << "missed " << id << " for c=" << c;
      }
    }
  }
  int calls = 0;
  tree.visit(Vec(-1, -1), Vec(1, 1), [&](int) { return ++calls < 5; });
  EXPECT_EQ(calls, 5);
}

TEST(SegmentTree, APointInABundleOfLongDiagonalsMeetsFewOfThem) {
  // 1000 parallel diagonals 1e-4 apart: every bounding box holds the middle of the bundle,
  // but a point there lies near a handful of the segments themselves. The index must
  // look at few of them (a bounding-box index would look at all).
  SegmentTree tree(64);
  tree.reset(Vec(-1, -1), Vec(1, 1));
  for (int i = 0; i < 1000; ++i) {
    const Vec p(-0.5 + 1e-4 * i, -0.5 - 1e-4 * i);
    tree.insert(i, p, p + Vec(1, 1));
  }
  int visited = 0;
  const Vec mid(0.0, -0.05);
  tree.visit(mid, mid, [&](int) { return ++visited, true; });
  EXPECT_GT(visited, 0);
  EXPECT_LE(visited, 4 * 64);
  // And the segment through the point is among them.
  std::set<int> seen;
  tree.visit(mid, mid, [&](int id) { return seen.insert(id), true; });
  EXPECT_TRUE(seen.count(250)) << "the diagonal through (0, -0.05) was missed";
}

TEST(SegmentTree, SmallMovesKeepTheirFilingsUntilTheyLeaveTheirLeaves) {
  // Crowded enough for small leaves; one point and one short segment creep across the
  // square in steps far smaller than a leaf. A move inside the same leaves keeps the
  // filings (update does not re-file), so the filings must follow once the steps add up
  // to a crossing into other leaves: the visits at each position find them.
  std::mt19937 rng(3);
  std::vector<Seg> segs = crowdedSegments(rng, 2000);
  SegmentTree tree = treeOf(segs);
  const int point = 2000, shortSeg = 2001;
  Vec p(-0.9, -0.85);
  const Vec along(0.003, 0.0027), piece(2e-4, -1e-4);
  tree.insert(point, p, p);
  tree.insert(shortSeg, p, p + piece);
  std::size_t kept = 0;
  for (int k = 0; k < 600; ++k) {
    const std::size_t before = tree.leavesOf(shortSeg);
    p += along;
    tree.update(point, p, p);
    tree.update(shortSeg, p, p + piece);
    kept += tree.leavesOf(shortSeg) == before;
    for (int id : {point, shortSeg}) {
      bool found = false;
      tree.visit(p, p, [&](int seen) { return !(found = seen == id); });
      ASSERT_TRUE(found) << "id " << id << " lost at step " << k << " (" << p.transpose() << ")";
    }
  }
  EXPECT_GT(kept, 300u) << "most steps stay inside the same leaves";
  // And everything else is still found where it is.
  segs.push_back({p, p, true});
  segs.push_back({p, p + piece, true});
  expectVisitsCover(tree, segs, Vec(-1, -1), Vec(1, 1), "after the creep");
}

}  // namespace
}  // namespace knot::core
