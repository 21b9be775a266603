// A spatial index of segments (a point is a segment of length zero) whose cells adapt to
// the local density: a PMR quadtree. A leaf that holds more than a few segments splits
// into four, so crowded parts of a drawing get small cells and sparse parts big ones; a
// segment is filed in every leaf whose square it passes through, so a long diagonal edge
// is near few others' cells, unlike its bounding box. The balanced layout asks it for the
// edges at a moving vertex's step and for the vertices in the triangles its edges sweep.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

namespace knot::core {

class SegmentTree {
 public:
  using Vec = Eigen::Vector2d;

  // A leaf holding more than leafSize segments splits (once per insertion).
  explicit SegmentTree(std::size_t leafSize = 8) : leafSize_(leafSize) {}

  // Empties the index; its root square is the smallest square centred on [lo, hi] that
  // holds it, grown by a quarter of its side on every side. Segments that leave the root
  // square wait in an overflow list, visited always.
  void reset(const Vec& lo, const Vec& hi);

  // Files the segment [p, q] under id (a small non-negative number, not filed).
  void insert(int id, const Vec& p, const Vec& q);
  // Removes id (which must be filed).
  void erase(int id);
  // Moves id (filed) to the segment [p, q]. Where the segment meets the same leaves as
  // before (a short move inside a leaf, say) its filings stay as they are.
  void update(int id, const Vec& p, const Vec& q);
  bool filed(int id) const {
    return id >= 0 && static_cast<std::size_t>(id) < state_.size() && state_[static_cast<std::size_t>(id)] != kNone;
  }

  // Calls f(id) once for every filed segment that has a point z in the closed box
  // [lo, hi] with near(z, z) true, and perhaps for other filed segments, until f returns
  // false. near(a, b) says whether anything in the box [a, b] may matter; it must be
  // monotone (true for a box, true for every box holding it). The order of the calls is
  // unspecified. Not re-entrant: f must not visit this index.
  template <class Near, class F>
  void visit(const Vec& lo, const Vec& hi, Near&& near, F&& f) const {
    ++now_;
    for (int id : overflow_)
      if (!f(id)) return;
    if (nodes_.empty()) return;
    std::array<int, 3 * kMaxDepth + 4> stack;  // depth-first: at most 3 pending per level
    std::size_t top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[static_cast<std::size_t>(stack[--top])];
      const double r = n.half + eta_;
      if (n.cx + r < lo.x() || n.cy + r < lo.y() || n.cx - r > hi.x() || n.cy - r > hi.y()) continue;
      if (!near(Vec(n.cx - r, n.cy - r), Vec(n.cx + r, n.cy + r))) continue;
      if (n.child[0] < 0) {
        for (const Entry& e : n.items) {
          const int id = e.id;
          unsigned& s = stamp_[static_cast<std::size_t>(id)];
          if (s == now_) continue;
          s = now_;
          if (!f(id)) return;
        }
        continue;
      }
      for (int c : n.child) stack[top++] = c;
    }
  }
  template <class F>
  void visit(const Vec& lo, const Vec& hi, F&& f) const {
    visit(lo, hi, [](const Vec&, const Vec&) { return true; }, f);
  }

  // Nodes in the tree and leaves that id is filed in (for tests).
  std::size_t nodeCount() const { return nodes_.size(); }
  std::size_t leavesOf(int id) const { return leaves_[static_cast<std::size_t>(id)].size(); }

 private:
  static constexpr int kMaxDepth = 40;
  static constexpr char kNone = 0, kTree = 1, kOverflow = 2;

  struct Seg {
    Vec p, q;
  };
  struct Entry {  // id in a leaf's list, and the index of that leaf in leaves_[id]
    int id, k;
  };
  struct Filing {  // a leaf holding id, and id's index in that leaf's list
    int leaf, slot;
  };
  struct Node {
    double cx = 0, cy = 0, half = 1;  // the node's closed square: centre and half side
    int parent = -1, depth = 0;
    std::array<int, 4> child{-1, -1, -1, -1};  // none: a leaf
    std::vector<Entry> items;                   // at a leaf
  };

  // Whether segment s may meet node n's square grown by eta_: never false when it does.
  bool meets(const Seg& s, const Node& n) const;
  void file(int id, int at);    // files id at leaf `at`
  void unfileLast(int id);      // takes id out of the last leaf it was filed in
  void split(int at);           // turns leaf `at` into four leaves
  void descend(int id, int at);  // files id in the leaves under `at` that it meets
  void collect(const Seg& s, int at);  // appends to met_ the leaves under `at` that s meets

  std::size_t leafSize_;
  std::vector<Node> nodes_;
  std::vector<int> overflow_;
  double eta_ = 0;             // slack of the square tests, far above rounding errors
  std::vector<Seg> seg_;       // by id
  std::vector<char> state_;    // kNone, kTree or kOverflow, by id
  std::vector<std::vector<Filing>> leaves_;  // leaves holding id
  mutable std::vector<unsigned> stamp_;   // last visit that met id
  std::vector<int> met_;                  // scratch of update: the leaves a segment meets
  std::vector<unsigned> mark_;            // scratch of update: by node, marked_ if id is filed there
  unsigned marked_ = 0;
  mutable unsigned now_ = 0;
};

}  // namespace knot::core
