#include "core/diagram/segment_tree.hpp"

#include <algorithm>
#include <cmath>

namespace knot::core {

void SegmentTree::reset(const Vec& lo, const Vec& hi) {
  nodes_.clear();
  overflow_.clear();
  mark_.clear();
  std::fill(state_.begin(), state_.end(), kNone);
  for (auto& l : leaves_) l.clear();
  std::fill(stamp_.begin(), stamp_.end(), 0u);
  now_ = 0;
  Node root;
  root.cx = 0.5 * (lo.x() + hi.x());
  root.cy = 0.5 * (lo.y() + hi.y());
  root.half = 0.75 * std::max({hi.x() - lo.x(), hi.y() - lo.y(), 1e-300});
  // Rounding errors of the corner tests are below 1e-15 of the coordinates' magnitude.
  eta_ = 1e-9 * (root.half + std::abs(root.cx) + std::abs(root.cy));
  nodes_.push_back(std::move(root));
}

bool SegmentTree::meets(const Seg& s, const Node& n) const {
  const double r = n.half + eta_;
  const double x0 = n.cx - r, x1 = n.cx + r, y0 = n.cy - r, y1 = n.cy + r;
  if (std::max(s.p.x(), s.q.x()) < x0 || std::min(s.p.x(), s.q.x()) > x1 || std::max(s.p.y(), s.q.y()) < y0 ||
      std::min(s.p.y(), s.q.y()) > y1)
    return false;
  const double dx = s.q.x() - s.p.x(), dy = s.q.y() - s.p.y();
  if (dx == 0 && dy == 0) return true;
  // The square's corners strictly on one side of the segment's line: apart. If the
  // segment has a point in the square without the slack, the corners reach eta_ times its
  // length to both sides, far beyond the rounding of these products.
  auto side = [&](double x, double y) { return dx * (y - s.p.y()) - dy * (x - s.p.x()); };
  const double a = side(x0, y0), b = side(x1, y0), c = side(x1, y1), d = side(x0, y1);
  return !((a > 0 && b > 0 && c > 0 && d > 0) || (a < 0 && b < 0 && c < 0 && d < 0));
}

void SegmentTree::file(int id, int at) {
  auto& items = nodes_[static_cast<std::size_t>(at)].items;
  auto& filings = leaves_[static_cast<std::size_t>(id)];
  items.push_back({id, static_cast<int>(filings.size())});
  filings.push_back({at, static_cast<int>(items.size()) - 1});
}

void SegmentTree::unfileLast(int id) {
  auto& filings = leaves_[static_cast<std::size_t>(id)];
  const Filing f = filings.back();
  filings.pop_back();
  auto& items = nodes_[static_cast<std::size_t>(f.leaf)].items;
  if (static_cast<std::size_t>(f.slot) + 1 != items.size()) {  // another id fills the gap
    const Entry moved = items.back();
    items[static_cast<std::size_t>(f.slot)] = moved;
    leaves_[static_cast<std::size_t>(moved.id)][static_cast<std::size_t>(moved.k)].slot = f.slot;
  }
  items.pop_back();
}

void SegmentTree::split(int at) {
  // Take every entry out (its filing moved to the back of its id's list first), then file
  // the ids in the children they meet.
  std::vector<int> ids;
  auto& items = nodes_[static_cast<std::size_t>(at)].items;
  ids.reserve(items.size());
  while (!items.empty()) {
    const Entry e = items.back();
    ids.push_back(e.id);
    auto& filings = leaves_[static_cast<std::size_t>(e.id)];
    // Move this filing to the back of the id's list, then drop it.
    const int last = static_cast<int>(filings.size()) - 1;
    if (e.k != last) {
      const Filing other = filings[static_cast<std::size_t>(last)];
      std::swap(filings[static_cast<std::size_t>(e.k)], filings[static_cast<std::size_t>(last)]);
      nodes_[static_cast<std::size_t>(other.leaf)].items[static_cast<std::size_t>(other.slot)].k = e.k;
      items.back().k = last;
    }
    unfileLast(e.id);
  }
  for (int q = 0; q < 4; ++q) {
    const Node& parent = nodes_[static_cast<std::size_t>(at)];
    Node c;
    c.half = 0.5 * parent.half;
    c.cx = parent.cx + ((q & 1) ? c.half : -c.half);
    c.cy = parent.cy + ((q & 2) ? c.half : -c.half);
    c.parent = at;
    c.depth = parent.depth + 1;
    nodes_[static_cast<std::size_t>(at)].child[static_cast<std::size_t>(q)] = static_cast<int>(nodes_.size());
    nodes_.push_back(std::move(c));
  }
  for (int id : ids)
    for (int c : nodes_[static_cast<std::size_t>(at)].child)
      if (meets(seg_[static_cast<std::size_t>(id)], nodes_[static_cast<std::size_t>(c)])) file(id, c);
}

void SegmentTree::descend(int id, int at) {
  const Seg& s = seg_[static_cast<std::size_t>(id)];
  if (!meets(s, nodes_[static_cast<std::size_t>(at)])) return;
  if (nodes_[static_cast<std::size_t>(at)].child[0] >= 0) {
    const std::array<int, 4> child = nodes_[static_cast<std::size_t>(at)].child;
    for (int c : child) descend(id, c);
    return;
  }
  file(id, at);
  const Node& n = nodes_[static_cast<std::size_t>(at)];
  if (n.items.size() > leafSize_ && n.depth < kMaxDepth) split(at);
}

void SegmentTree::collect(const Seg& s, int at) {
  const Node& n = nodes_[static_cast<std::size_t>(at)];
  if (!meets(s, n)) return;
  if (n.child[0] < 0) {
    met_.push_back(at);
    return;
  }
  for (int c : n.child) collect(s, c);
}

void SegmentTree::update(int id, const Vec& p, const Vec& q) {
  const std::size_t i = static_cast<std::size_t>(id);
  const Node& root = nodes_.front();
  const Vec lo = p.cwiseMin(q), hi = p.cwiseMax(q);
  if (state_[i] != kTree || lo.x() < root.cx - root.half || hi.x() > root.cx + root.half ||
      lo.y() < root.cy - root.half || hi.y() > root.cy + root.half) {
    erase(id);
    insert(id, p, q);
    return;
  }
  const auto& filings = leaves_[i];
  const Seg s{p, q};
  // Inside a node's square narrowed by twice the slack, the segment meets no leaf's grown
  // square outside that node: the leaves it meets are found from there.
  auto holds = [&](const Node& n) {
    const double r = n.half - 2 * eta_;
    return lo.x() > n.cx - r && hi.x() < n.cx + r && lo.y() > n.cy - r && hi.y() < n.cy + r;
  };
  int from = 0;
  if (!filings.empty()) {
    from = filings.front().leaf;
    if (filings.size() == 1 && holds(nodes_[static_cast<std::size_t>(from)])) {
      seg_[i] = s;  // still inside its one leaf: its filing is unchanged
      return;
    }
    while (from != 0 && !holds(nodes_[static_cast<std::size_t>(from)])) from = nodes_[static_cast<std::size_t>(from)].parent;
  }
  met_.clear();
  collect(s, from);
  bool same = met_.size() == filings.size();
  if (same) {
    mark_.resize(nodes_.size(), 0u);
    if (++marked_ == 0) {  // the counter wrapped: clear the marks
      std::fill(mark_.begin(), mark_.end(), 0u);
      marked_ = 1;
    }
    for (const Filing& f : filings) mark_[static_cast<std::size_t>(f.leaf)] = marked_;
    for (int leaf : met_) same = same && mark_[static_cast<std::size_t>(leaf)] == marked_;
  }
  if (same) {
    seg_[i] = s;
    return;
  }
  erase(id);
  insert(id, p, q);
}

void SegmentTree::insert(int id, const Vec& p, const Vec& q) {
  const std::size_t i = static_cast<std::size_t>(id);
  if (i >= state_.size()) {
    state_.resize(i + 1, kNone);
    seg_.resize(i + 1);
    leaves_.resize(i + 1);
    stamp_.resize(i + 1, 0u);
  }
  seg_[i] = {p, q};
  const Node& root = nodes_.front();
  const Vec lo = p.cwiseMin(q), hi = p.cwiseMax(q);
  if (lo.x() < root.cx - root.half || hi.x() > root.cx + root.half || lo.y() < root.cy - root.half ||
      hi.y() > root.cy + root.half) {
    state_[i] = kOverflow;
    overflow_.push_back(id);
    return;
  }
  state_[i] = kTree;
  descend(id, 0);
}

void SegmentTree::erase(int id) {
  const std::size_t i = static_cast<std::size_t>(id);
  if (state_[i] == kOverflow) {
    overflow_.erase(std::find(overflow_.begin(), overflow_.end(), id));
  } else {
    while (!leaves_[i].empty()) unfileLast(id);
  }
  state_[i] = kNone;
}

}  // namespace knot::core
