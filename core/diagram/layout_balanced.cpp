#include "core/diagram/layout_balanced.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Geometry>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <boost/graph/adjacency_list.hpp>
// Boost's grid drawing trips GCC's -Wmaybe-uninitialized inside its own headers.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/graph/chrobak_payne_drawing.hpp>
#include <boost/graph/planar_canonical_ordering.hpp>
#pragma GCC diagnostic pop
#include <cmath>
#include <cstdint>
#if defined(__SSE2__) && defined(__x86_64__)
#include <emmintrin.h>
#endif
#include <string>
#include <vector>

#include "core/diagram/certificate.hpp"
#include "core/diagram/planar_embedding.hpp"
#include "core/diagram/segment_tree.hpp"

namespace knot::core {
namespace {

using Vec = Eigen::Vector2d;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

constexpr double kPi = 3.14159265358979323846;

// Exact orientation of (a, b, c) for double coordinates: +1 counter-clockwise, 0
// collinear, -1 clockwise. A floating-point determinant whose magnitude exceeds
// Shewchuk's error bound for orient2d has the exact sign; otherwise CGAL decides
// exactly.
[[gnu::noinline]] int orientExact(const Vec& a, const Vec& b, const Vec& c) {
  return static_cast<int>(CGAL::orientation(Kernel::Point_2(a.x(), a.y()), Kernel::Point_2(b.x(), b.y()),
                                            Kernel::Point_2(c.x(), c.y())));
}

inline int orient(const Vec& a, const Vec& b, const Vec& c) {
  const double detLeft = (a.x() - c.x()) * (b.y() - c.y());
  const double detRight = (a.y() - c.y()) * (b.x() - c.x());
  const double det = detLeft - detRight;
  double detSum;
  if (detLeft > 0) {
    if (detRight <= 0) return 1;
    detSum = detLeft + detRight;
  } else if (detLeft < 0) {
    if (detRight >= 0) return -1;
    detSum = -detLeft - detRight;
  } else {
    return detRight > 0 ? -1 : detRight < 0 ? 1 : 0;
  }
  constexpr double kEps = 1.1102230246251565e-16;  // 2^-53
  constexpr double kBound = (3.0 + 16.0 * kEps) * kEps;
  if (det >= kBound * detSum) return 1;
  if (-det >= kBound * detSum) return -1;
  return orientExact(a, b, c);
}

// Whether segment pq meets the closed counter-clockwise triangle t (not degenerate),
// exactly: by the separating axis theorem they are disjoint iff p and q lie strictly
// outside one side of t, or t lies strictly on one side of the line pq.
bool segmentMeetsTriangle(const Vec& p, const Vec& q, const std::array<Vec, 3>& t) {
  for (int i = 0; i < 3; ++i) {
    const Vec& a = t[static_cast<std::size_t>(i)];
    const Vec& b = t[static_cast<std::size_t>((i + 1) % 3)];
    if (orient(a, b, p) < 0 && orient(a, b, q) < 0) return false;
  }
  const int s0 = orient(p, q, t[0]), s1 = orient(p, q, t[1]), s2 = orient(p, q, t[2]);
  return !((s0 > 0 && s1 > 0 && s2 > 0) || (s0 < 0 && s1 < 0 && s2 < 0));
}

// Whether the closed segments ab and cd meet, exactly (segments whose boxes are apart
// do not, which the comparisons of coordinates decide without the orientations).
bool segmentsMeet(const Vec& a, const Vec& b, const Vec& c, const Vec& d) {
  if (std::max(a.x(), b.x()) < std::min(c.x(), d.x()) || std::max(c.x(), d.x()) < std::min(a.x(), b.x()) ||
      std::max(a.y(), b.y()) < std::min(c.y(), d.y()) || std::max(c.y(), d.y()) < std::min(a.y(), b.y()))
    return false;
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  auto within = [](const Vec& p, const Vec& q, const Vec& x) {  // x collinear with pq: on it?
    return std::min(p.x(), q.x()) <= x.x() && x.x() <= std::max(p.x(), q.x()) && std::min(p.y(), q.y()) <= x.y() &&
           x.y() <= std::max(p.y(), q.y());
  };
  return (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) || (o3 == 0 && within(c, d, a)) ||
         (o4 == 0 && within(c, d, b));
}

// Whether p lies in the closed counter-clockwise triangle t.
bool inTriangle(const Vec& p, const std::array<Vec, 3>& t) {
  if ((p.x() < t[0].x() && p.x() < t[1].x() && p.x() < t[2].x()) ||
      (p.x() > t[0].x() && p.x() > t[1].x() && p.x() > t[2].x()) ||
      (p.y() < t[0].y() && p.y() < t[1].y() && p.y() < t[2].y()) ||
      (p.y() > t[0].y() && p.y() > t[1].y() && p.y() > t[2].y()))
    return false;  // outside its box
  return orient(t[0], t[1], p) >= 0 && orient(t[1], t[2], p) >= 0 && orient(t[2], t[0], p) >= 0;
}

// Pin values of relaxDiagram: a fixed vertex, or one that moves along x only.
constexpr char kFixed = 1;
constexpr char kSlide = 2;

// What a vertex of the working graph stands for.
enum class Role : unsigned char {
  Crossing,    // a crossing of the diagram (visited twice by the string)
  End,         // one of the two free ends of the string
  Bend,        // a degree-2 vertex subdividing an arc
  FaceCentre,  // scaffold: the centre of a cell's triangulation
  Ring,        // scaffold: a proxy between a cell's centre and a corner met twice
  Frame,       // scaffold: the fixed convex frame around the diagram
};

// The diagram graph (crossings, ends and bends, joined by the string's edges) inside a
// scaffold triangulation of the disk. While every scaffold triangle is counter-clockwise
// the triangulation is embedded, so the diagram graph is drawn planar with its embedding.
struct Working {
  int k = 0;
  int start = -1, end = -1;  // the string's free ends
  std::vector<Vec> pos;      // every vertex, diagram and scaffold
  std::vector<Role> role;
  std::vector<char> fixed;               // boundary of the disk: never moves
  std::vector<std::vector<int>> arcs;    // arcs[a]: diagram vertices of arc a in string order
  std::vector<std::array<int, 3>> tris;  // scaffold triangles, counter-clockwise
  std::vector<std::vector<int>> trisOf;  // triangles at each vertex
  std::vector<std::vector<int>> nbrs;    // triangulation neighbours
  std::vector<int> boundary;             // the disk's boundary, clockwise

  int add(Role r) {
    pos.emplace_back(0.0, 0.0);
    role.push_back(r);
    fixed.push_back(0);
    return static_cast<int>(pos.size()) - 1;
  }
  bool diagramVertex(int v) const { return role[static_cast<std::size_t>(v)] <= Role::Bend; }
  void addTriangle(int a, int b, int c) { tris.push_back({a, b, c}); }
};

// The diagram vertices met walking a cell's boundary (one per corner, in walk order).
std::vector<int> cellCorners(const Working& w, const std::vector<int>& face) {
  std::vector<int> out;
  for (int h : face) {
    const auto& a = w.arcs[static_cast<std::size_t>(h / 2)];
    if (h % 2 == 0) {
      for (std::size_t i = 0; i + 1 < a.size(); ++i) out.push_back(a[i]);
    } else {
      for (std::size_t i = a.size() - 1; i > 0; --i) out.push_back(a[i]);
    }
  }
  return out;
}

// Triangulates an interior cell: a centre joined to every corner. A corner whose vertex
// the boundary walk meets more than once (a loop hangs inside the cell there) is joined to
// the centre through a proxy vertex of its own, so that the triangulation stays simple.
void scaffoldInteriorCell(Working& w, const std::vector<int>& c) {
  const std::size_t n = c.size();
  const int centre = w.add(Role::FaceCentre);
  std::vector<int> sorted = c;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> attach(n);  // the corner itself, or its proxy
  for (std::size_t i = 0; i < n; ++i) {
    const auto range = std::equal_range(sorted.begin(), sorted.end(), c[i]);
    attach[i] = range.second - range.first > 1 ? w.add(Role::Ring) : c[i];
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (attach[j] != c[j]) w.addTriangle(c[i], c[j], attach[j]);
    if (attach[i] != c[i]) w.addTriangle(c[i], attach[j], attach[i]);
    w.addTriangle(attach[i], attach[j], centre);
  }
}

// Surrounds the exterior cell with a ring of fixed frame vertices on the unit circle.
// The two free ends join the frame (Lemma 6: both ends lie in the exterior cell), so the
// disk's boundary is the frame with the ends inserted where the walk reaches them.
void scaffoldExteriorCell(Working& w, const std::vector<int>& c) {
  const std::size_t n = c.size();
  std::vector<int> ring(n);
  for (auto& r : ring) {
    r = w.add(Role::Frame);
    w.fixed.back() = 1;
  }
  std::vector<int> boundary;  // in walk order, which runs clockwise around the diagram
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (c[i] == w.start || c[i] == w.end) boundary.push_back(c[i]);
    boundary.push_back(ring[i]);
    w.addTriangle(c[i], c[j], ring[i]);
    if (c[j] != w.start && c[j] != w.end) w.addTriangle(ring[i], c[j], ring[j]);
  }
  for (std::size_t i = 0; i < boundary.size(); ++i) {
    const double a = -2.0 * kPi * static_cast<double>(i) / static_cast<double>(boundary.size());
    w.pos[static_cast<std::size_t>(boundary[i])] = Vec(std::cos(a), std::sin(a));
  }
  w.boundary = boundary;
  w.fixed[static_cast<std::size_t>(w.start)] = 1;
  w.fixed[static_cast<std::size_t>(w.end)] = 1;
}

// The diagram graph with every arc subdivided (twice for a kink's loop), so that it is
// simple, and the scaffold triangulation of all its cells.
Working buildWorking(const DiagramEmbedding& e) {
  Working w;
  w.k = e.crossingCount();
  const int passes = 2 * w.k;
  for (int c = 0; c < w.k; ++c) w.add(Role::Crossing);
  w.start = w.add(Role::End);
  w.end = w.add(Role::End);
  auto crossingOfPass = [&](int i) { return e.code[static_cast<std::size_t>(i)].label - 1; };
  w.arcs.resize(static_cast<std::size_t>(passes + 1));
  for (int a = 0; a <= passes; ++a) {
    const int from = a == 0 ? w.start : crossingOfPass(a - 1);
    const int to = a == passes ? w.end : crossingOfPass(a);
    auto& arc = w.arcs[static_cast<std::size_t>(a)];
    arc.push_back(from);
    for (int b = 0; b < (from == to ? 2 : 1); ++b) arc.push_back(w.add(Role::Bend));
    arc.push_back(to);
  }
  for (std::size_t f = 0; f < e.faces.size(); ++f) {
    const auto corners = cellCorners(w, e.faces[f]);
    if (static_cast<int>(f) == e.outerFace) {
      scaffoldExteriorCell(w, corners);
    } else {
      scaffoldInteriorCell(w, corners);
    }
  }
  const std::size_t n = w.pos.size();
  w.trisOf.assign(n, {});
  w.nbrs.assign(n, {});
  for (std::size_t t = 0; t < w.tris.size(); ++t) {
    for (int q = 0; q < 3; ++q) {
      const int a = w.tris[t][static_cast<std::size_t>(q)];
      const int b = w.tris[t][static_cast<std::size_t>((q + 1) % 3)];
      w.trisOf[static_cast<std::size_t>(a)].push_back(static_cast<int>(t));
      w.nbrs[static_cast<std::size_t>(a)].push_back(b);
      w.nbrs[static_cast<std::size_t>(b)].push_back(a);
    }
  }
  for (auto& nb : w.nbrs) {
    std::sort(nb.begin(), nb.end());
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
  }
  return w;
}

// Tutte's barycentric placement: every free vertex at the average of its triangulation
// neighbours, the frame fixed on a circle. One sparse SPD solve (two right-hand sides).
bool placeTutte(Working& w) {
  const std::size_t n = w.pos.size();
  std::vector<int> index(n, -1);
  int m = 0;
  for (std::size_t v = 0; v < n; ++v)
    if (!w.fixed[v]) index[v] = m++;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, 2);
  for (std::size_t v = 0; v < n; ++v) {
    if (index[v] < 0) continue;
    const int i = index[v];
    double diagonal = 0;
    for (int u : w.nbrs[v]) {
      const double weight = 1.0;  // uniform: Tutte's barycentric weights
      diagonal += weight;
      if (index[static_cast<std::size_t>(u)] >= 0) {
        entries.emplace_back(i, index[static_cast<std::size_t>(u)], -weight);
      } else {
        rhs.row(i) += weight * w.pos[static_cast<std::size_t>(u)].transpose();
      }
    }
    entries.emplace_back(i, i, diagonal);
  }
  Eigen::SparseMatrix<double> a(m, m);
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(a);
  if (solver.info() != Eigen::Success) return false;
  const Eigen::MatrixXd x = solver.solve(rhs);
  if (solver.info() != Eigen::Success) return false;
  for (std::size_t v = 0; v < n; ++v)
    if (index[v] >= 0) w.pos[v] = x.row(index[v]).transpose();
  return true;
}

// A placement with guaranteed resolution, for when Tutte's is too fine for doubles
// (deeply nested cells shrink exponentially): the scaffold triangulation, closed into a
// sphere by an apex over the frame, drawn straight-line on an integer grid by
// de Fraysseix–Pach–Pollack's method in Chrobak and Payne's linear-time form (Boost).
// The apex is dropped; coordinates are integers scaled by a power of two, so exact.
bool placeOnGrid(Working& w) {
  const int n = static_cast<int>(w.pos.size());
  const int apex = n;
  std::vector<std::array<int, 3>> tris = w.tris;
  const std::size_t b = w.boundary.size();
  for (std::size_t j = 0; j < b; ++j) tris.push_back({w.boundary[j], w.boundary[(j + 1) % b], apex});
  // Counter-clockwise rotation at each vertex from the triangles around it.
  std::vector<std::vector<std::pair<int, int>>> turn(static_cast<std::size_t>(n) + 1);
  for (const auto& t : tris)
    for (int q = 0; q < 3; ++q)
      turn[static_cast<std::size_t>(t[static_cast<std::size_t>(q)])].push_back(
          {t[static_cast<std::size_t>((q + 1) % 3)], t[static_cast<std::size_t>((q + 2) % 3)]});
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS,
                                      boost::property<boost::vertex_index_t, int>,
                                      boost::property<boost::edge_index_t, int>>;
  using Edge = boost::graph_traits<Graph>::edge_descriptor;
  // Boost vertex 0 is the apex, so that the drawing's outer face is one of its triangles.
  auto id = [&](int v) { return v == apex ? 0 : v + 1; };
  Graph g(static_cast<std::size_t>(n) + 1);
  std::vector<std::vector<int>> ccw(static_cast<std::size_t>(n) + 1);
  for (int v = 0; v <= n; ++v) {
    auto& pairs = turn[static_cast<std::size_t>(v)];
    std::sort(pairs.begin(), pairs.end());
    auto& order = ccw[static_cast<std::size_t>(id(v))];
    int cur = pairs.front().first;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      order.push_back(id(cur));
      auto it = std::lower_bound(pairs.begin(), pairs.end(), std::make_pair(cur, -1));
      if (it == pairs.end() || it->first != cur) return false;
      cur = it->second;
    }
    if (cur != pairs.front().first) return false;
  }
  std::vector<std::vector<Edge>> embedding(static_cast<std::size_t>(n) + 1);
  std::vector<std::vector<std::pair<int, Edge>>> edgeTo(static_cast<std::size_t>(n) + 1);
  for (int v = 0; v <= n; ++v)
    for (int u : ccw[static_cast<std::size_t>(v)])
      if (v < u) {
        const Edge e = boost::add_edge(static_cast<std::size_t>(v), static_cast<std::size_t>(u), g).first;
        edgeTo[static_cast<std::size_t>(v)].push_back({u, e});
        edgeTo[static_cast<std::size_t>(u)].push_back({v, e});
      }
  {
    int idx = 0;
    auto edgeIndex = boost::get(boost::edge_index, g);
    for (auto [it, end] = boost::edges(g); it != end; ++it) boost::put(edgeIndex, *it, idx++);
  }
  for (int v = 0; v <= n; ++v) {
    auto& to = edgeTo[static_cast<std::size_t>(v)];
    std::sort(to.begin(), to.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    const auto& order = ccw[static_cast<std::size_t>(v)];
    for (auto it = order.rbegin(); it != order.rend(); ++it) {  // Boost wants clockwise
      auto e = std::lower_bound(to.begin(), to.end(), *it, [](const auto& x, int u) { return x.first < u; });
      embedding[static_cast<std::size_t>(v)].push_back(e->second);
    }
  }
  auto embeddingMap =
      boost::make_iterator_property_map(embedding.begin(), boost::get(boost::vertex_index, g));
  std::vector<std::size_t> ordering;
  boost::planar_canonical_ordering(g, embeddingMap, std::back_inserter(ordering));
  if (ordering.size() != static_cast<std::size_t>(n) + 1) return false;
  struct Coord {
    std::size_t x = 0, y = 0;
  };
  std::vector<Coord> coords(static_cast<std::size_t>(n) + 1);
  boost::chrobak_payne_straight_line_drawing(
      g, embeddingMap, ordering.begin(), ordering.end(),
      boost::make_iterator_property_map(coords.begin(), boost::get(boost::vertex_index, g)));
  // Centre on an integer and scale by a power of two into the unit disk (both exact).
  std::size_t maxX = 0, maxY = 0;
  for (int v = 0; v < n; ++v) {
    maxX = std::max(maxX, coords[static_cast<std::size_t>(v) + 1].x);
    maxY = std::max(maxY, coords[static_cast<std::size_t>(v) + 1].y);
  }
  const double cx = static_cast<double>(maxX / 2), cy = static_cast<double>(maxY / 2);
  const double scale =
      std::ldexp(1.0, -static_cast<int>(std::ceil(std::log2(static_cast<double>(std::max(maxX, maxY) + 2)))));
  for (int v = 0; v < n; ++v) {
    const Coord& c = coords[static_cast<std::size_t>(v) + 1];
    w.pos[static_cast<std::size_t>(v)] =
        Vec((static_cast<double>(c.x) - cx) * scale, (static_cast<double>(c.y) - cy) * scale);
  }
  // Boost's rotation is clockwise, so the picture may come out mirrored: mirror it back.
  const auto& t0 = w.tris.front();
  if (orient(w.pos[static_cast<std::size_t>(t0[0])], w.pos[static_cast<std::size_t>(t0[1])],
             w.pos[static_cast<std::size_t>(t0[2])]) < 0)
    for (auto& p : w.pos) p.x() = -p.x();
  return true;
}

// Sweeps of validated barycentric smoothing on the scaffold: each free vertex moves
// towards the average of its neighbours (or halfway, or a quarter) only if all its
// triangles stay counter-clockwise, decided exactly. Evens out a grid drawing without
// the exponential shrinking of a full Tutte solve.
void smoothScaffold(Working& w, int sweeps) {
  auto validAt = [&](std::size_t v, const Vec& p) {
    for (int t : w.trisOf[v]) {
      const auto& tri = w.tris[static_cast<std::size_t>(t)];
      std::array<Vec, 3> c;
      for (std::size_t q = 0; q < 3; ++q)
        c[q] = static_cast<std::size_t>(tri[q]) == v ? p : w.pos[static_cast<std::size_t>(tri[q])];
      if (orient(c[0], c[1], c[2]) <= 0) return false;
    }
    return true;
  };
  for (int s = 0; s < sweeps; ++s)
    for (std::size_t v = 0; v < w.pos.size(); ++v) {
      if (w.fixed[v]) continue;
      Vec mean(0, 0);
      for (int u : w.nbrs[v]) mean += w.pos[static_cast<std::size_t>(u)];
      Vec step = mean / static_cast<double>(w.nbrs[v].size()) - w.pos[v];
      for (int attempt = 0; attempt < 3; ++attempt, step *= 0.5)
        if (validAt(v, w.pos[v] + step)) {
          w.pos[v] += step;
          break;
        }
    }
}

// Number of scaffold triangles that are not strictly counter-clockwise (exactly).
std::size_t invertedTriangles(const Working& w) {
  std::size_t bad = 0;
  for (const auto& t : w.tris)
    if (orient(w.pos[static_cast<std::size_t>(t[0])], w.pos[static_cast<std::size_t>(t[1])],
               w.pos[static_cast<std::size_t>(t[2])]) <= 0)
      ++bad;
  return bad;
}

// The diagram graph drawn with straight edges, without the scaffold: what relaxation
// and bend removal work on. Its vertices are Working's diagram vertices renumbered in
// Z-order (extractDrawing); bends added by edge splitting come last.
struct Drawing {
  int k = 0;
  int start = -1, end = -1;
  std::vector<Vec> pos;
  std::vector<Role> role;
  std::vector<std::array<int, 2>> edges;   // string edges; a removed edge is {-1, -1}
  std::vector<int> edgeArc;                // the arc each edge belongs to
  std::vector<std::vector<int>> edgesAt;   // live edges at each vertex
  std::vector<std::vector<int>> arcs;      // arcs[a]: vertices of arc a in string order
  std::vector<int> crossingVertex;         // vertex of crossing c (label c + 1)
  std::vector<int> crossingOf;             // crossing index of a vertex, -1 if none
  std::vector<std::array<int, 4>> around;  // neighbours of each crossing, counter-clockwise
  std::vector<char> pinned;                // 0 free, kFixed or kSlide (empty: all free)

  bool isPinned(int v) const { return !pinned.empty() && pinned[static_cast<std::size_t>(v)]; }

  int other(int edge, int v) const {
    const auto& e = edges[static_cast<std::size_t>(edge)];
    return e[0] == v ? e[1] : e[0];
  }
  int addEdge(int a, int b, int arc) {
    edges.push_back({a, b});
    edgeArc.push_back(arc);
    const int id = static_cast<int>(edges.size()) - 1;
    edgesAt[static_cast<std::size_t>(a)].push_back(id);
    edgesAt[static_cast<std::size_t>(b)].push_back(id);
    return id;
  }
  void removeEdge(int id) {
    for (int v : edges[static_cast<std::size_t>(id)]) {
      auto& at = edgesAt[static_cast<std::size_t>(v)];
      at.erase(std::find(at.begin(), at.end(), id));
    }
    edges[static_cast<std::size_t>(id)] = {-1, -1};
  }
  // Neighbours of each crossing in the rotation's order: the next vertex along each arc.
  void computeAround(const DiagramEmbedding& e) {
    around.resize(static_cast<std::size_t>(k));
    for (int c = 0; c < k; ++c)
      for (int q = 0; q < 4; ++q) {
        const int h = e.rotation[static_cast<std::size_t>(c)][static_cast<std::size_t>(q)];
        const auto& arc = arcs[static_cast<std::size_t>(h / 2)];
        around[static_cast<std::size_t>(c)][static_cast<std::size_t>(q)] =
            h % 2 == 0 ? arc[1] : arc[arc.size() - 2];
      }
  }
};

// Interleaves the bits of x and y (16 bits each): the Z-order (Morton) key.
std::uint32_t mortonKey(std::uint32_t x, std::uint32_t y) {
  auto spread = [](std::uint32_t v) {
    v &= 0xffff;
    v = (v | (v << 8)) & 0x00ff00ff;
    v = (v | (v << 4)) & 0x0f0f0f0f;
    v = (v | (v << 2)) & 0x33333333;
    v = (v | (v << 1)) & 0x55555555;
    return v;
  };
  return spread(x) | (spread(y) << 1);
}

// The diagram part of the working graph, its vertices renumbered in Z-order of their
// Tutte positions so that vertices near in the plane are near in memory.
Drawing extractDrawing(const Working& w, const DiagramEmbedding& e) {
  std::size_t n = 0;
  while (n < w.pos.size() && w.diagramVertex(static_cast<int>(n))) ++n;
  std::vector<std::pair<std::uint32_t, int>> keys(n);
  for (std::size_t v = 0; v < n; ++v) {
    const Vec q = (w.pos[v] + Vec(1, 1)) * 32767.0;  // the unit disk into [0, 65535]
    keys[v] = {mortonKey(static_cast<std::uint32_t>(std::clamp(q.x(), 0.0, 65535.0)),
                         static_cast<std::uint32_t>(std::clamp(q.y(), 0.0, 65535.0))),
               static_cast<int>(v)};
  }
  std::sort(keys.begin(), keys.end());
  std::vector<int> renumber(n);
  for (std::size_t i = 0; i < n; ++i)
    renumber[static_cast<std::size_t>(keys[i].second)] = static_cast<int>(i);

  Drawing d;
  d.k = w.k;
  d.start = renumber[static_cast<std::size_t>(w.start)];
  d.end = renumber[static_cast<std::size_t>(w.end)];
  d.pos.resize(n);
  d.role.resize(n);
  for (std::size_t v = 0; v < n; ++v) {
    d.pos[static_cast<std::size_t>(renumber[v])] = w.pos[v];
    d.role[static_cast<std::size_t>(renumber[v])] = w.role[v];
  }
  d.crossingVertex.resize(static_cast<std::size_t>(w.k));
  d.crossingOf.assign(n, -1);
  for (int c = 0; c < w.k; ++c) {
    d.crossingVertex[static_cast<std::size_t>(c)] = renumber[static_cast<std::size_t>(c)];
    d.crossingOf[static_cast<std::size_t>(renumber[static_cast<std::size_t>(c)])] = c;
  }
  d.arcs = w.arcs;
  std::vector<std::array<int, 3>> edges;  // (lower end, upper end, arc)
  for (std::size_t a = 0; a < d.arcs.size(); ++a) {
    auto& arc = d.arcs[a];
    for (int& v : arc) v = renumber[static_cast<std::size_t>(v)];
    for (std::size_t i = 0; i + 1 < arc.size(); ++i)
      edges.push_back({std::min(arc[i], arc[i + 1]), std::max(arc[i], arc[i + 1]), static_cast<int>(a)});
  }
  std::sort(edges.begin(), edges.end());
  d.edgesAt.assign(n, {});
  for (const auto& ed : edges) d.addEdge(ed[0], ed[1], ed[2]);
  d.computeAround(e);
  return d;
}

// The drawing's live edges in a uniform grid, for local tests: the relaxation's force
// sums and the readability measures follow the grid's order of visits. Edges and vertices
// are also filed in SegmentTrees (cells that adapt to crowding, as in a Tutte drawing)
// for the exact checks of a vertex's step (Guard::stepClear), whose yes/no answers do not
// depend on the order in which things are tried.
class SegmentGrid {
 public:
  SegmentGrid(const Drawing& d, double cell) : d_(d), minCell_(cell) { rebuild(); }

  // Files every live edge afresh over the drawing's current bounding box.
  // Filings a check takes from the grid's cells at most; beyond, it asks the trees.
  static constexpr std::size_t kFewFilings = 48;

  void rebuild() {
    Vec lo(1e300, 1e300), hi(-1e300, -1e300);
    for (const Vec& p : d_.pos) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    // At most a few cells per edge, so memory stays linear.
    const double area = std::max((hi - lo).prod(), 1e-300);
    const double cell =
        std::max(minCell_, std::sqrt(area / (4.0 * static_cast<double>(d_.edges.size()) + 1.0)));
    lo_ = lo;
    cell_ = cell;
    nx_ = static_cast<int>((hi.x() - lo.x()) / cell) + 1;
    ny_ = static_cast<int>((hi.y() - lo.y()) / cell) + 1;
    cells_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), {});
    span_.assign(d_.edges.size(), {-1, -1, -1, -1});
    slots_.resize(d_.edges.size());
    edgeTree_.reset(lo, hi);
    vertexTree_.reset(lo, hi);
    // The trees are kept only for a crowded drawing, where some cell holds more than a
    // check takes from the grid (filedIn); an even drawing never asks them, and keeping
    // them up to date at every move would cost it a third more time.
    trees_ = false;
    for (std::size_t id = 0; id < d_.edges.size(); ++id)
      if (d_.edges[id][0] >= 0) insert(static_cast<int>(id));
    std::size_t most = 0;
    for (const auto& c : cells_) most = std::max(most, c.size());
    if (most > kFewFilings) {
      trees_ = true;
      for (std::size_t id = 0; id < d_.edges.size(); ++id)
        if (d_.edges[id][0] >= 0) fileInTrees(static_cast<int>(id));
    }
  }

  void insert(int id) {
    if (static_cast<std::size_t>(id) >= span_.size()) {
      span_.resize(static_cast<std::size_t>(id) + 1, {-1, -1, -1, -1});
      slots_.resize(static_cast<std::size_t>(id) + 1);
    }
    const auto& e = d_.edges[static_cast<std::size_t>(id)];
    const Vec& a = d_.pos[static_cast<std::size_t>(e[0])];
    const Vec& b = d_.pos[static_cast<std::size_t>(e[1])];
    const auto r = range(a.cwiseMin(b), a.cwiseMax(b));
    span_[static_cast<std::size_t>(id)] = r;
    auto& slots = slots_[static_cast<std::size_t>(id)];
    slots.clear();
    for (int y = r[2]; y <= r[3]; ++y)
      for (int x = r[0]; x <= r[1]; ++x) {
        auto& c = cells_[cellAt(x, y)];
        slots.push_back(static_cast<int>(c.size()));
        c.push_back(entry(id, x == r[0], y == r[2]));
      }
    if (trees_) fileInTrees(id);
  }

  void fileInTrees(int id) {
    const auto& e = d_.edges[static_cast<std::size_t>(id)];
    edgeTree_.insert(id, d_.pos[static_cast<std::size_t>(e[0])], d_.pos[static_cast<std::size_t>(e[1])]);
    // A vertex is filed with its first edge and stays (a removed bend has no edges left,
    // which Guard::stepClear reads off the drawing; a vertex without edges that is not an
    // end of the string blocks nothing, so one never filed is not missed).
    for (int v : e)
      if (!vertexTree_.filed(v)) vertexTree_.insert(v, d_.pos[static_cast<std::size_t>(v)], d_.pos[static_cast<std::size_t>(v)]);
  }

  // Takes id out of its cells, the last edge of each cell filling its place (the order
  // the relaxation's sums follow). Each edge knows its place in each of its cells.
  void erase(int id) {
    auto& r = span_[static_cast<std::size_t>(id)];
    const auto& slots = slots_[static_cast<std::size_t>(id)];
    std::size_t k = 0;
    for (int y = r[2]; y <= r[3]; ++y)
      for (int x = r[0]; x <= r[1]; ++x, ++k) {
        auto& c = cells_[cellAt(x, y)];
        const int s = slots[k];
        const int moved = idOf(c.back());
        c[static_cast<std::size_t>(s)] = c.back();
        c.pop_back();
        if (moved != id) {
          const auto& m = span_[static_cast<std::size_t>(moved)];
          slots_[static_cast<std::size_t>(moved)][static_cast<std::size_t>((y - m[2]) * (m[1] - m[0] + 1) + (x - m[0]))] = s;
        }
      }
    r = {-1, -1, -1, -1};
    if (trees_) edgeTree_.erase(id);
  }

  // Re-files the edges at v after v moved (only those whose cell range changed).
  void refresh(int v) {
    const Vec& p = d_.pos[static_cast<std::size_t>(v)];
    if (trees_ && vertexTree_.filed(v)) vertexTree_.update(v, p, p);
    for (int id : d_.edgesAt[static_cast<std::size_t>(v)]) {
      const auto& e = d_.edges[static_cast<std::size_t>(id)];
      const Vec& a = d_.pos[static_cast<std::size_t>(e[0])];
      const Vec& b = d_.pos[static_cast<std::size_t>(e[1])];
      if (trees_ && edgeTree_.filed(id)) edgeTree_.update(id, a, b);
      if (range(a.cwiseMin(b), a.cwiseMax(b)) == span_[static_cast<std::size_t>(id)]) continue;
      erase(id);
      insert(id);
    }
  }

  // Whether the cells that the box [lo, hi] touches hold at most `few` filings in all.
  bool filedIn(const Vec& lo, const Vec& hi, std::size_t few) const {
    if (!trees_) return true;  // no cell holds more than kFewFilings: the grid answers
    const auto r = range(lo, hi);
    std::size_t total = 0;
    for (int y = r[2]; y <= r[3]; ++y)
      for (int x = r[0]; x <= r[1]; ++x)
        if ((total += cells_[cellAt(x, y)].size()) > few) return false;
    return true;
  }

  // Calls f(id) for every edge with a point z in the box [lo, hi] where near(z, z), and
  // perhaps for other edges, in no particular order, until f returns false
  // (SegmentTree::visit). For tests whose answer does not depend on the order.
  template <class Near, class F>
  void visitEdgesNear(const Vec& lo, const Vec& hi, Near&& near, F&& f) const {
    edgeTree_.visit(lo, hi, near, f);
  }
  // The same for the vertices that have (or had) an edge, as points.
  template <class Near, class F>
  void visitVerticesNear(const Vec& lo, const Vec& hi, Near&& near, F&& f) const {
    vertexTree_.visit(lo, hi, near, f);
  }

  // Calls f(id) once for every edge filed in a cell that the box [lo, hi] touches, in
  // the order of its first filing met walking those cells row by row (the order the
  // relaxation's sums follow), until f returns false. An edge is filed in every cell of
  // a rectangle (its span), so the first of them met is the corner of its span's overlap
  // with the box's cells: the edge is taken in the box's first cell, in the rest of the
  // box's first row where its span's first column is, in the rest of the box's first
  // column where its span's first row is, and elsewhere in its span's first cell. Each
  // filing says whether it is in its span's first column and row, so no edge met again
  // in a later cell is looked up.
  template <class F>
  void visit(const Vec& lo, const Vec& hi, F&& f) const {
    const auto r = range(lo, hi);
    for (int y = r[2]; y <= r[3]; ++y)
      for (int x = r[0]; x <= r[1]; ++x) {
        const unsigned need = (x > r[0] ? kFirstColumn : 0u) | (y > r[2] ? kFirstRow : 0u);
        for (unsigned filing : cells_[cellAt(x, y)])
          if ((filing & need) == need && !f(idOf(filing))) return;
      }
  }

 private:
  // A filing of edge id in a cell: the id and whether the cell is in the first column
  // (kFirstColumn) and the first row (kFirstRow) of the edge's span.
  static constexpr unsigned kFirstColumn = 1, kFirstRow = 2;
  static unsigned entry(int id, bool firstColumn, bool firstRow) {
    return static_cast<unsigned>(id) << 2 | (firstColumn ? kFirstColumn : 0u) | (firstRow ? kFirstRow : 0u);
  }
  static int idOf(unsigned filing) { return static_cast<int>(filing >> 2); }

  std::size_t cellAt(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x);
  }
  // Cell ranges are clamped to the grid, which keeps overlap tests conservative for
  // points that wandered outside it.
  std::array<int, 4> range(const Vec& lo, const Vec& hi) const {
    auto cx = [&](double x) {
      return std::clamp(static_cast<int>(std::floor((x - lo_.x()) / cell_)), 0, nx_ - 1);
    };
    auto cy = [&](double y) {
      return std::clamp(static_cast<int>(std::floor((y - lo_.y()) / cell_)), 0, ny_ - 1);
    };
    return {cx(lo.x()), cx(hi.x()), cy(lo.y()), cy(hi.y())};
  }

  const Drawing& d_;
  double minCell_;
  Vec lo_{0, 0};
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<unsigned>> cells_;  // filings (entry), by cell
  std::vector<std::array<int, 4>> span_;
  std::vector<std::vector<int>> slots_;  // by edge: its index in each cell of its span, row by row
  SegmentTree edgeTree_{160}, vertexTree_{8};
  bool trees_ = false;  // the trees are filed and kept (rebuild)
};

// Exact local tests that keep the drawing a plane drawing of the same embedding.
class Guard {
 public:
  Guard(Drawing& d, SegmentGrid& grid) : d_(d), grid_(grid) {}

  // Whether the closed triangle (a, b, c), not degenerate, meets the drawing only in
  // edges at vertex `skip` and at the apex vertices (ids apexA at corner a, apexC at
  // corner c, -1 for none), where an edge at an apex may touch the triangle only at the
  // apex. Decided exactly.
  bool triangleClear(const Vec& a, const Vec& b, const Vec& c, int apexA, int apexC, int skip) {
    const Region r = region(a, b, c, apexA, apexC);
    return regionsClear(&r, 1, skip);
  }

  // Whether moving vertex v in a straight line to p keeps the drawing planar with the
  // same embedding: the region each edge at v sweeps (the triangle neighbour, old, new)
  // meets nothing but edges at v and edges leaving the neighbour outside that triangle.
  bool moveClear(int v, const Vec& p) {
    const Vec& old = d_.pos[static_cast<std::size_t>(v)];
    if (p == old) return false;
    const auto& at = d_.edgesAt[static_cast<std::size_t>(v)];
    std::array<Region, 4> swept;
    if (at.size() > swept.size()) return false;
    std::size_t m = 0;
    for (std::size_t i = 0; i < at.size(); ++i) {
      const int u = d_.other(at[i], v);
      const Vec& q = d_.pos[static_cast<std::size_t>(u)];
      if (orient(q, old, p) == 0) {
        // A move along the edge's own line: it only shortens or lengthens it. Allowed if v
        // stays on its side of u and the added piece [old, p] meets nothing else.
        if ((old - q).dot(p - q) <= 0) return false;
        if ((p - q).squaredNorm() > (old - q).squaredNorm() && !segmentClear(old, p, v)) return false;
        continue;
      }
      swept[m++] = region(q, old, p, u, -1);
    }
    if (m == 0) return true;
    Vec lo = swept[0].lo, hi = swept[0].hi;
    for (std::size_t i = 1; i < m; ++i) {
      lo = lo.cwiseMin(swept[i].lo);
      hi = hi.cwiseMax(swept[i].hi);
    }
    // The same answer either way: the direct test where the grid's cells hold few edges,
    // else the step test on the segment trees.
    return grid_.filedIn(lo, hi, kFewCandidates) ? regionsClear(swept.data(), m, v)
                                                 : stepClear(swept.data(), m, v, old, p);
  }

  // Whether the closed segment ab meets no edge except those at vertex `skip`, and holds
  // no free end of the string.
  bool segmentClear(const Vec& a, const Vec& b, int skip) {
    for (int endVertex : {d_.start, d_.end})
      if (endVertex != skip && segmentsMeet(a, b, d_.pos[static_cast<std::size_t>(endVertex)],
                                            d_.pos[static_cast<std::size_t>(endVertex)]))
        return false;
    bool clear = true;
    grid_.visit(a.cwiseMin(b), a.cwiseMax(b), [&](int id) {
      const auto& e = d_.edges[static_cast<std::size_t>(id)];
      if (e[0] == skip || e[1] == skip) return true;
      if (segmentsMeet(a, b, d_.pos[static_cast<std::size_t>(e[0])], d_.pos[static_cast<std::size_t>(e[1])]))
        clear = false;
      return clear;
    });
    return clear;
  }

 private:
  // A closed triangle, counter-clockwise, with the vertex ids at its corners that edges
  // may touch (-1: none), and its bounding box.
  struct Region {
    std::array<Vec, 3> t;
    std::array<int, 3> apex;
    Vec lo, hi;
  };

  static Region region(const Vec& a, const Vec& b, const Vec& c, int apexA, int apexC) {
    Region r{{a, b, c}, {apexA, -1, apexC}, a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c)};
    if (orient(a, b, c) < 0) {
      std::swap(r.t[1], r.t[2]);
      std::swap(r.apex[1], r.apex[2]);
    }
    return r;
  }

  // Whether regions r[0..n), the triangles (u_i, old, p) that the edges (u_i, v) sweep
  // when v steps from old to p, meet nothing but edges at v and edges at u_i touching
  // r[i] only at u_i: the same answer as regionsClear(r, n, v), found from fewer
  // candidates. The drawing is a plane drawing (edges meet only at common ends, and no
  // vertex lies on an edge not at it), so an edge e not at v that meets r[i] where it may
  // not either has an end inside r[i], or meets the step [old, p]: it cannot meet the
  // side [u_i, old], an edge of the drawing, so it enters and leaves r[i] (or, at u_i,
  // leaves it) through the other two sides, and it cannot run along [u_i, p] alone
  // without holding u_i or p. Conversely, an edge meeting [old, p] meets every r[i]
  // beyond u_i, and a vertex inside r[i] other than v and u_i is a free end of the
  // string or has an edge not at v that meets r[i] there. A long edge beside a long
  // narrow sweep is never looked at.
  bool stepClear(const Region* r, std::size_t n, int v, const Vec& old, const Vec& p) {
    bool clear = true;
    const auto anywhere = [](const Vec&, const Vec&) { return true; };
    grid_.visitEdgesNear(old.cwiseMin(p), old.cwiseMax(p), anywhere, [&](int id) {
      const auto& e = d_.edges[static_cast<std::size_t>(id)];
      if (e[0] < 0 || e[0] == v || e[1] == v) return true;
      if (segmentsMeet(old, p, d_.pos[static_cast<std::size_t>(e[0])], d_.pos[static_cast<std::size_t>(e[1])]))
        clear = false;
      return clear;
    });
    if (!clear) return false;
    // The vertices in the regions, found in one walk of the tree for all of them.
    Vec lo = r[0].lo, hi = r[0].hi;
    for (std::size_t i = 1; i < n; ++i) {
      lo = lo.cwiseMin(r[i].lo);
      hi = hi.cwiseMax(r[i].hi);
    }
    auto near = [&](const Vec& blo, const Vec& bhi) {
      for (std::size_t i = 0; i < n; ++i)
        if (mayMeet(r[i], blo, bhi)) return true;
      return false;
    };
    grid_.visitVerticesNear(lo, hi, near, [&](int y) {
      if (y == v) return true;
      const Vec& q = d_.pos[static_cast<std::size_t>(y)];
      bool inside = false;
      for (std::size_t i = 0; i < n && !inside; ++i) {
        const Region& t = r[i];
        inside = y != t.apex[0] && y != t.apex[1] && y != t.apex[2] && inTriangle(q, t.t);
      }
      if (!inside) return true;
      bool blocks = y == d_.start || y == d_.end;
      for (int id : d_.edgesAt[static_cast<std::size_t>(y)])
        blocks = blocks || d_.other(id, y) != v;
      if (blocks) clear = false;
      return clear;
    });
    return clear;
  }

  // Whether region r may meet the box [lo, hi]: false only if the box lies strictly
  // outside one of its sides (or apart from its bounding box). orient(a, b, x) is linear
  // in x, so the box is outside side ab iff its corner furthest to the left of ab is
  // (decided exactly; the signs of the coordinate differences that pick it are exact).
  static bool mayMeet(const Region& r, const Vec& lo, const Vec& hi) {
    if (hi.x() < r.lo.x() || hi.y() < r.lo.y() || lo.x() > r.hi.x() || lo.y() > r.hi.y()) return false;
    auto outside = [&](const Vec& a, const Vec& b) {
      const Vec corner(b.y() < a.y() ? hi.x() : lo.x(), b.x() > a.x() ? hi.y() : lo.y());
      return orient(a, b, corner) < 0;
    };
    return !outside(r.t[0], r.t[1]) && !outside(r.t[1], r.t[2]) && !outside(r.t[2], r.t[0]);
  }

  // Whether edge `id` meets region r anywhere it may not.
  bool blocks(int id, const Region& r) const {
    const auto& e = d_.edges[static_cast<std::size_t>(id)];
    for (std::size_t i = 0; i < 3; ++i) {
      if (r.apex[i] < 0) continue;
      const int at = e[0] == r.apex[i] ? 0 : e[1] == r.apex[i] ? 1 : -1;
      if (at < 0) continue;
      // The edge meets the convex triangle beyond the apex iff it leaves into the
      // triangle's closed cone there.
      const Vec& x = d_.pos[static_cast<std::size_t>(e[static_cast<std::size_t>(1 - at)])];
      return orient(r.t[i], r.t[(i + 1) % 3], x) >= 0 && orient(r.t[i], r.t[(i + 2) % 3], x) <= 0;
    }
    const Vec& p = d_.pos[static_cast<std::size_t>(e[0])];
    const Vec& q = d_.pos[static_cast<std::size_t>(e[1])];
    const Vec lo = p.cwiseMin(q), hi = p.cwiseMax(q);
    if (hi.x() < r.lo.x() || hi.y() < r.lo.y() || lo.x() > r.hi.x() || lo.y() > r.hi.y()) return false;
    return segmentMeetsTriangle(p, q, r.t);
  }

  // Whether regions r[0..n) meet nothing but edges at `skip` and apex-touching edges.
  bool regionsClear(const Region* r, std::size_t n, int skip) {
    Vec lo = r[0].lo, hi = r[0].hi;
    for (std::size_t i = 1; i < n; ++i) {
      lo = lo.cwiseMin(r[i].lo);
      hi = hi.cwiseMax(r[i].hi);
    }
    // The free ends are the only vertices without an edge to find them by.
    for (int endVertex : {d_.start, d_.end}) {
      if (endVertex == skip) continue;
      for (std::size_t i = 0; i < n; ++i)
        if (endVertex != r[i].apex[0] && endVertex != r[i].apex[1] && endVertex != r[i].apex[2] &&
            inTriangle(d_.pos[static_cast<std::size_t>(endVertex)], r[i].t))
          return false;
    }
    // Every edge that blocks has a point in some region, so the edges near the regions
    // (SegmentTree::visit) are all that need the exact test.
    auto near = [&](const Vec& blo, const Vec& bhi) {
      for (std::size_t i = 0; i < n; ++i)
        if (mayMeet(r[i], blo, bhi)) return true;
      return false;
    };
    bool clear = true;
    auto test = [&](int id) {
      const auto& e = d_.edges[static_cast<std::size_t>(id)];
      if (e[0] == skip || e[1] == skip) return true;
      for (std::size_t i = 0; i < n; ++i)
        if (blocks(id, r[i])) {
          clear = false;
          return false;
        }
      return true;
    };
    // Where the uniform grid's cells over the box hold few edges (an even part of the
    // drawing) they are the cheaper candidates; either source gives the same answer.
    if (grid_.filedIn(lo, hi, kFewCandidates))
      grid_.visit(lo, hi, test);
    else
      grid_.visitEdgesNear(lo, hi, near, test);
    return clear;
  }

  // Candidate edges in the grid's cells below which the grid is used.
  static constexpr std::size_t kFewCandidates = SegmentGrid::kFewFilings;

 public:
  // Moves v to p if that is clear, updating the grid.
  bool tryMove(int v, const Vec& p) {
    if (!moveClear(v, p)) return false;
    d_.pos[static_cast<std::size_t>(v)] = p;
    grid_.refresh(v);
    return true;
  }

 private:
  Drawing& d_;
  SegmentGrid& grid_;
};

// Forces for readability, the negative gradient of an energy in units of the target
// edge length L: edges near length L, vertices clear of edges (within R), a right-angled
// cross at each crossing (both strands straight through it), and straight bends.
class Relaxer {
 public:
  Relaxer(Drawing& d, SegmentGrid& grid, Guard& guard, double len)
      : d_(d), grid_(grid), guard_(guard), len_(len) {}

  void run(int iterations, double tailLength) {
    tail_ = tailLength;
    const std::size_t n = d_.pos.size();
    std::vector<Vec> force(n);
    for (int it = 0; it < iterations; ++it) {
      if (it % 10 == 0) grid_.rebuild();  // the drawing may have grown or shrunk
      const double temperature = 1.0 - 0.85 * static_cast<double>(it) / std::max(1, iterations);
      const double maxStep = 0.3 * len_ * temperature;
      std::fill(force.begin(), force.end(), Vec(0, 0));
      nearest_.assign(n, kRadius * len_);
      accumulate(force);
      for (std::size_t v = 0; v < n; ++v) {
        if (d_.isPinned(static_cast<int>(v)) && d_.pinned[v] != kSlide) continue;
        Vec step = 0.1 * len_ * len_ * force[v];
        if (d_.isPinned(static_cast<int>(v))) step.y() = 0;  // slides along its horizontal line
        const double norm = step.norm();
        if (!(norm > 0)) continue;
        // In a tight spot, a step of half the clearance is likelier to be allowed.
        const double cap = std::min(maxStep, 0.5 * nearest_[v]);
        if (norm > cap) step *= cap / norm;
        for (int attempt = 0; attempt < 3; ++attempt, step *= 0.5)
          if (guard_.tryMove(static_cast<int>(v), d_.pos[v] + step)) break;
      }
    }
  }

 private:
  // Force on the end b of unit vector u = (b - a)/|b - a| from dE/du = g: -P g / |b - a|,
  // and its opposite on a.
  void unitForce(int a, int b, const Vec& g, double w, std::vector<Vec>& force) const {
    const Vec d = d_.pos[static_cast<std::size_t>(b)] - d_.pos[static_cast<std::size_t>(a)];
    const double l = d.norm();
    if (!(l > 0)) return;
    const Vec u = d / l;
    const Vec f = -w * (g - u * u.dot(g)) / l;
    force[static_cast<std::size_t>(b)] += f;
    force[static_cast<std::size_t>(a)] -= f;
  }

  Vec unit(int a, int b) const {
    const Vec d = d_.pos[static_cast<std::size_t>(b)] - d_.pos[static_cast<std::size_t>(a)];
    const double l = d.norm();
    return l > 0 ? Vec(d / l) : Vec(0, 0);
  }

  // An edge near a vertex, and its clearance term: the parameter t of the nearest point,
  // the distance, and the force on the vertex.
  struct NearEdge {
    int id;
    Vec a, b;
  };
  struct Term {
    double t, dist, fx, fy;
  };

  // The clearance terms of vertex p and edges e[0..n): t = clamp(((p - a) . ab) / |ab|^2,
  // 0, 1) (0 for a point), off = p - (a + t ab), dist = |off|, and the force
  // kRepel 2 (R/dist - 1) R / dist^2 off / dist, each operation rounded as in scalar
  // code (SSE2 lanes are IEEE operations; no fused multiply-add), two edges at a time.
  // Outside x86-64 (where SSE2 lanes and scalar code round alike) every term takes the
  // scalar loop at the end.
  void repulsion(const Vec& p, double radius, const NearEdge* e, Term* out, std::size_t n) const {
    std::size_t k = 0;
#if defined(__SSE2__) && defined(__x86_64__)
    const __m128d px = _mm_set1_pd(p.x()), py = _mm_set1_pd(p.y()), zero = _mm_setzero_pd(),
                  one = _mm_set1_pd(1.0), rad = _mm_set1_pd(radius), weight = _mm_set1_pd(kRepel * 2.0);
    auto select = [](__m128d mask, __m128d yes, __m128d no) {
      return _mm_or_pd(_mm_and_pd(mask, yes), _mm_andnot_pd(mask, no));
    };
    for (; k + 1 < n; k += 2) {
      const NearEdge &e0 = e[k], &e1 = e[k + 1];
      const __m128d ax = _mm_set_pd(e1.a.x(), e0.a.x()), ay = _mm_set_pd(e1.a.y(), e0.a.y());
      const __m128d abx = _mm_sub_pd(_mm_set_pd(e1.b.x(), e0.b.x()), ax);
      const __m128d aby = _mm_sub_pd(_mm_set_pd(e1.b.y(), e0.b.y()), ay);
      const __m128d len2 = _mm_add_pd(_mm_mul_pd(abx, abx), _mm_mul_pd(aby, aby));
      const __m128d dot = _mm_add_pd(_mm_mul_pd(_mm_sub_pd(px, ax), abx), _mm_mul_pd(_mm_sub_pd(py, ay), aby));
      // std::clamp(q, 0, 1): q < 0 gives 0, 1 < q gives 1, else q (a negative zero stays).
      const __m128d q = _mm_div_pd(dot, len2);
      __m128d t = select(_mm_cmplt_pd(q, zero), zero, select(_mm_cmplt_pd(one, q), one, q));
      t = select(_mm_cmpgt_pd(len2, zero), t, zero);
      const __m128d offx = _mm_sub_pd(px, _mm_add_pd(ax, _mm_mul_pd(t, abx)));
      const __m128d offy = _mm_sub_pd(py, _mm_add_pd(ay, _mm_mul_pd(t, aby)));
      const __m128d dist = _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(offx, offx), _mm_mul_pd(offy, offy)));
      __m128d w = _mm_mul_pd(weight, _mm_sub_pd(_mm_div_pd(rad, dist), one));
      w = _mm_div_pd(_mm_mul_pd(w, rad), _mm_mul_pd(dist, dist));
      const __m128d fx = _mm_div_pd(_mm_mul_pd(w, offx), dist), fy = _mm_div_pd(_mm_mul_pd(w, offy), dist);
      alignas(16) double lanes[4][2];
      _mm_store_pd(lanes[0], t);
      _mm_store_pd(lanes[1], dist);
      _mm_store_pd(lanes[2], fx);
      _mm_store_pd(lanes[3], fy);
      for (int l = 0; l < 2; ++l) out[k + static_cast<std::size_t>(l)] = {lanes[0][l], lanes[1][l], lanes[2][l], lanes[3][l]};
    }
#endif
    for (; k < n; ++k) {
      const Vec& a = e[k].a;
      const Vec ab = e[k].b - a;
      const double len2 = ab.squaredNorm();
      const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
      const Vec off = p - (a + t * ab);
      const double dist = off.norm();
      const Vec f = kRepel * 2.0 * (radius / dist - 1.0) * radius / (dist * dist) * off / dist;
      out[k] = {t, dist, f.x(), f.y()};
    }
  }

  void accumulate(std::vector<Vec>& force) {
    const auto& pos = d_.pos;
    // Springs: (|e|/L - 1)^2; the free ends' edges aim at tail × L.
    for (const auto& e : d_.edges) {
      if (e[0] < 0) continue;
      const bool tail = e[0] == d_.start || e[0] == d_.end || e[1] == d_.start || e[1] == d_.end;
      const double rest = tail ? tail_ * len_ : len_;
      const Vec d = pos[static_cast<std::size_t>(e[1])] - pos[static_cast<std::size_t>(e[0])];
      const double l = d.norm();
      if (!(l > 0)) continue;
      const Vec f = kSpring * 2.0 * (l / rest - 1.0) / rest * d / l;
      force[static_cast<std::size_t>(e[0])] += f;
      force[static_cast<std::size_t>(e[1])] -= f;
    }
    // Crossings: sum over the rotation of |u_{q+1} - J u_q|^2, J the quarter turn.
    for (int ci = 0; ci < d_.k; ++ci) {
      const int c = d_.crossingVertex[static_cast<std::size_t>(ci)];
      const auto& nb = d_.around[static_cast<std::size_t>(ci)];
      std::array<Vec, 4> u;
      for (int q = 0; q < 4; ++q) u[static_cast<std::size_t>(q)] = unit(c, nb[static_cast<std::size_t>(q)]);
      auto J = [](const Vec& x) { return Vec(-x.y(), x.x()); };
      auto Jt = [](const Vec& x) { return Vec(x.y(), -x.x()); };
      for (int q = 0; q < 4; ++q) {
        const Vec& uq = u[static_cast<std::size_t>(q)];
        const Vec& prev = u[static_cast<std::size_t>((q + 3) % 4)];
        const Vec& next = u[static_cast<std::size_t>((q + 1) % 4)];
        const Vec g = 2.0 * (uq - J(prev)) - 2.0 * Jt(next - J(uq));
        unitForce(c, nb[static_cast<std::size_t>(q)], g, kCross, force);
      }
    }
    // Strands through crossings: 1 + cos(angle between the strand's two edges), zero when
    // the strand runs straight through.
    for (int ci = 0; ci < d_.k && kStraight > 0; ++ci) {
      const int c = d_.crossingVertex[static_cast<std::size_t>(ci)];
      const auto& nb = d_.around[static_cast<std::size_t>(ci)];
      for (int q = 0; q < 2; ++q) {
        const int a = nb[static_cast<std::size_t>(q)], b = nb[static_cast<std::size_t>(q + 2)];
        const Vec ua = unit(c, a), ub = unit(c, b);
        unitForce(c, a, ub, kStraight, force);
        unitForce(c, b, ua, kStraight, force);
      }
    }
    // Bends: 1 + cos(angle at the bend), zero when straight.
    for (std::size_t m = 0; m < pos.size(); ++m) {
      if (d_.role[m] != Role::Bend || d_.edgesAt[m].size() != 2) continue;
      const int a = d_.other(d_.edgesAt[m][0], static_cast<int>(m));
      const int b = d_.other(d_.edgesAt[m][1], static_cast<int>(m));
      const Vec ua = unit(static_cast<int>(m), a), ub = unit(static_cast<int>(m), b);
      unitForce(static_cast<int>(m), a, ub, kBend, force);
      unitForce(static_cast<int>(m), b, ua, kBend, force);
    }
    // Clearance: (R/dist - 1)^2 between a vertex and each nearby edge not at it (a barrier).
    const double radius = kRadius * len_;
    // An edge whose box or line is further than `far` from the vertex is further than R
    // from it, and so is its computed distance: rounding moves the computed distance by
    // less than 1e-14 of the coordinates' magnitude, far below the slack. Such an edge
    // adds nothing to the sums (not even a zero), so it is passed over without the
    // division and the root; the edges that add keep their order.
    double magnitude = 0;
    for (const Vec& p : pos) magnitude = std::max(magnitude, p.cwiseAbs().maxCoeff());
    const double far = radius + 1e-9 * (magnitude + radius);
    const double far2 = far * far;
    for (std::size_t x = 0; x < pos.size(); ++x) {
      const Vec& p = pos[x];
      const Vec r(radius, radius);
      // The edges that may be within R, in the grid's order; their terms are computed
      // two at a time (the same operations on each, in SIMD lanes) and added in that order.
      near_.clear();
      grid_.visit(p - r, p + r, [&](int id) {
        const auto& e = d_.edges[static_cast<std::size_t>(id)];
        if (e[0] == static_cast<int>(x) || e[1] == static_cast<int>(x)) return true;
        const Vec& a = pos[static_cast<std::size_t>(e[0])];
        const Vec& b = pos[static_cast<std::size_t>(e[1])];
        if (std::min(a.x(), b.x()) - p.x() > far || p.x() - std::max(a.x(), b.x()) > far ||
            std::min(a.y(), b.y()) - p.y() > far || p.y() - std::max(a.y(), b.y()) > far)
          return true;
        const Vec ab = b - a;
        const Vec pa = p - a;
        const double cross = ab.x() * pa.y() - ab.y() * pa.x();
        if (cross * cross > far2 * ab.squaredNorm()) return true;  // the line is further than `far`
        near_.push_back({id, a, b});
        return true;
      });
      terms_.resize(near_.size());
      repulsion(p, radius, near_.data(), terms_.data(), near_.size());
      // x's own force and clearance are kept here while its edges are added (no edge
      // here is at x, so nothing else changes them): the same sums, in the same order.
      Vec forceX = force[x];
      double nearestX = nearest_[x];
      for (std::size_t k = 0; k < near_.size(); ++k) {
        const Term& term = terms_[k];
        const double dist = term.dist;
        if (dist >= radius || !(dist > 0)) continue;
        const auto& e = d_.edges[static_cast<std::size_t>(near_[k].id)];
        nearestX = std::min(nearestX, dist);
        nearest_[static_cast<std::size_t>(e[0])] = std::min(nearest_[static_cast<std::size_t>(e[0])], dist);
        nearest_[static_cast<std::size_t>(e[1])] = std::min(nearest_[static_cast<std::size_t>(e[1])], dist);
        const Vec f(term.fx, term.fy);
        const double t = term.t;
        forceX += f;
        force[static_cast<std::size_t>(e[0])] -= (1.0 - t) * f;
        force[static_cast<std::size_t>(e[1])] -= t * f;
      }
      force[x] = forceX;
      nearest_[x] = nearestX;
    }
  }

 public:
  double kSpring = 0.5;    // weight of edge lengths
  double kCross = 2.0;     // weight of right-angled crossings
  double kBend = 0.1;      // weight of straight bends
  double kStraight = 3.0;  // weight of strands running straight through crossings
  double kRepel = 0.2;     // weight of vertex–edge clearance
  double kRadius = 1.2;    // clearance radius, in units of L

 private:
  Drawing& d_;
  SegmentGrid& grid_;
  Guard& guard_;
  double len_;
  double tail_ = 1.0;
  std::vector<double>
      nearest_;  // distance of each vertex (or its edges) to the nearest other edge, capped at R
  std::vector<NearEdge> near_;  // scratch of accumulate
  std::vector<Term> terms_;
};

// Smallest angle between consecutive edges at crossing c if its neighbours were `nb`
// (in rotation order); for a crossing this is the angle between the two strands.
double crossingAngleDeg(const Drawing& d, int c, const std::array<int, 4>& nb) {
  const Vec& o = d.pos[static_cast<std::size_t>(c)];
  double best = 180;
  for (int q = 0; q < 4; ++q) {
    const Vec a = d.pos[static_cast<std::size_t>(nb[static_cast<std::size_t>(q)])] - o;
    const Vec b = d.pos[static_cast<std::size_t>(nb[static_cast<std::size_t>((q + 1) % 4)])] - o;
    best = std::min(best, std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b)) * 180.0 / kPi);
  }
  return best;
}

// Turn of the strand through crossing vertex c whose neighbour `from` (in rotation `nb`)
// would be `to`: the angle between the edge arriving from the strand's other neighbour
// and the edge leaving to `to`; 0 when the strand runs straight through.
double strandTurnDeg(const Drawing& d, int c, const std::array<int, 4>& nb, int from, int to) {
  int q = 0;
  while (q < 4 && nb[static_cast<std::size_t>(q)] != from) ++q;
  if (q == 4) return 0;
  const Vec& o = d.pos[static_cast<std::size_t>(c)];
  const Vec in = o - d.pos[static_cast<std::size_t>(nb[static_cast<std::size_t>((q + 2) % 4)])];
  const Vec out = d.pos[static_cast<std::size_t>(to)] - o;
  return std::atan2(std::abs(in.x() * out.y() - in.y() * out.x()), in.dot(out)) * 180.0 / kPi;
}

double pointSegmentDistance(const Vec& p, const Vec& a, const Vec& b) {
  const Vec ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Quality floors for bend removal: a bend stays if removing it would bring a crossing
// angle below min(floor, what it was) or another vertex nearer than the floor to the new
// segment.
struct BendFloors {
  double angleDeg = 50;    // crossing angle at the segment's ends
  double turnDeg = 20;     // turn of the strand through a crossing at the segment's ends
  double clearance = 0.5;  // distance from other vertices to the new segment, in units of L
};

// Removes bend vertices whose two edges can be replaced by one straight segment that
// meets nothing new (decided exactly), so the drawing keeps its embedding; a bend stays
// if removing it would push a crossing angle or the clearance below the floors.
std::size_t removeBends(Drawing& d, SegmentGrid& grid, Guard& guard, double len, const BendFloors& floors) {
  std::size_t removed = 0;
  auto aroundOf = [&](int c) -> std::array<int, 4>& {
    return d.around[static_cast<std::size_t>(d.crossingOf[static_cast<std::size_t>(c)])];
  };
  auto replaced = [&](int c, int from, int to) {
    std::array<int, 4> nb = aroundOf(c);
    for (int& x : nb)
      if (x == from) x = to;
    return nb;
  };
  for (auto& arc : d.arcs) {
    for (std::size_t i = 1; i + 1 < arc.size();) {
      const int m = arc[i], u = arc[i - 1], w = arc[i + 1];
      const Vec &pu = d.pos[static_cast<std::size_t>(u)], &pm = d.pos[static_cast<std::size_t>(m)],
                &pw = d.pos[static_cast<std::size_t>(w)];
      bool keep = d.role[static_cast<std::size_t>(m)] != Role::Bend || u == w;
      // Readability: crossing angles at the ends of the new segment.
      for (const auto& [c, from, to] : {std::array<int, 3>{u, m, w}, std::array<int, 3>{w, m, u}}) {
        if (keep || d.role[static_cast<std::size_t>(c)] != Role::Crossing) continue;
        const double before = crossingAngleDeg(d, c, aroundOf(c));
        const double after = crossingAngleDeg(d, c, replaced(c, from, to));
        keep = after < std::min(before, floors.angleDeg) ||
               strandTurnDeg(d, c, aroundOf(c), from, to) >
                   std::max(strandTurnDeg(d, c, aroundOf(c), from, from), floors.turnDeg);
      }
      // Readability: clearance of the new segment from the vertices around it.
      if (!keep) {
        const double floor = floors.clearance * len;
        const Vec r(floor, floor);
        grid.visit(pu.cwiseMin(pw) - r, pu.cwiseMax(pw) + r, [&](int id) {
          for (int x : d.edges[static_cast<std::size_t>(id)]) {
            if (x == u || x == w || x == m) continue;
            const Vec& p = d.pos[static_cast<std::size_t>(x)];
            if (pointSegmentDistance(p, pu, pw) < floor) keep = true;
          }
          return !keep;
        });
      }
      // Validity, exactly. (A kink's loop keeps both bends: the edge between its other
      // two corners lies in the triangle's cone, so the test refuses.)
      if (keep || !(orient(pu, pm, pw) == 0 || guard.triangleClear(pu, pm, pw, u, w, m))) {
        ++i;
        continue;
      }
      for (const auto& [c, from, to] : {std::array<int, 3>{u, m, w}, std::array<int, 3>{w, m, u}})
        if (d.role[static_cast<std::size_t>(c)] == Role::Crossing) aroundOf(c) = replaced(c, from, to);
      const int arcId = d.edgeArc[static_cast<std::size_t>(d.edgesAt[static_cast<std::size_t>(m)].front())];
      for (int id : std::vector<int>(d.edgesAt[static_cast<std::size_t>(m)])) {
        grid.erase(id);
        d.removeEdge(id);
      }
      grid.insert(d.addEdge(u, w, arcId));
      arc.erase(arc.begin() + static_cast<std::ptrdiff_t>(i));
      ++removed;
    }
  }
  return removed;
}

// Splits each edge longer than `limit` at its midpoint (a new bend), so that the edge can
// bend around what it passes; up to `budget` of them. A split is kept only if the old
// segment and the new two-edge path enclose nothing, decided exactly.
std::size_t splitLongEdges(Drawing& d, SegmentGrid& grid, Guard& guard, const DiagramEmbedding& e,
                           double limit, std::size_t budget) {
  std::size_t split = 0;
  const std::size_t count = d.edges.size();
  for (std::size_t id = 0; id < count && split < budget; ++id) {
    const auto ends = d.edges[id];
    if (ends[0] < 0) continue;
    const int a = ends[0], b = ends[1];
    const Vec pa = d.pos[static_cast<std::size_t>(a)], pb = d.pos[static_cast<std::size_t>(b)];
    if ((pb - pa).norm() <= limit) continue;
    const Vec m = 0.5 * (pa + pb);     // rounded, so possibly just off the segment
    grid.erase(static_cast<int>(id));  // the old edge must not block its own replacement
    // Collinear means on the segment: a rounded midpoint stays within the coordinates' range.
    if (!(orient(pa, m, pb) == 0 || guard.triangleClear(pa, m, pb, a, b, -1))) {
      grid.insert(static_cast<int>(id));
      continue;
    }
    const int arcId = d.edgeArc[id];
    d.removeEdge(static_cast<int>(id));
    const int v = static_cast<int>(d.pos.size());
    d.pos.push_back(m);
    d.role.push_back(Role::Bend);
    d.edgesAt.emplace_back();
    d.crossingOf.push_back(-1);
    auto& arc = d.arcs[static_cast<std::size_t>(arcId)];
    for (std::size_t i = 0; i + 1 < arc.size(); ++i)
      if ((arc[i] == a && arc[i + 1] == b) || (arc[i] == b && arc[i + 1] == a)) {
        arc.insert(arc.begin() + static_cast<std::ptrdiff_t>(i) + 1, v);
        break;
      }
    grid.insert(d.addEdge(a, v, arcId));
    grid.insert(d.addEdge(v, b, arcId));
    ++split;
  }
  if (split > 0) d.computeAround(e);
  return split;
}

// Clearance around vertex v within `radius`: the smallest distance from v to an edge not
// at it and from another vertex to an edge at v (radius if nothing is nearer).
double localClearance(const Drawing& d, SegmentGrid& grid, int v, double radius) {
  const Vec& p = d.pos[static_cast<std::size_t>(v)];
  double best = radius;
  const Vec r(2 * radius, 2 * radius);
  // A distance whose boxes are further apart than the minimum so far plus a slack is
  // further than it, and so is its computed value (rounding moves it by less than 1e-14
  // of the coordinates' magnitude, far below the slack): it cannot lower the minimum, so
  // it is not computed. An edge whose box is that far from the box of v and its
  // neighbours is passed over.
  Vec nlo = p, nhi = p;
  for (int f : d.edgesAt[static_cast<std::size_t>(v)]) {
    const Vec& q = d.pos[static_cast<std::size_t>(d.other(f, v))];
    nlo = nlo.cwiseMin(q);
    nhi = nhi.cwiseMax(q);
  }
  const double magnitude = radius + std::max(nlo.cwiseAbs().maxCoeff(), nhi.cwiseAbs().maxCoeff());
  grid.visit(p - r, p + r, [&](int id) {
    const auto& e = d.edges[static_cast<std::size_t>(id)];
    const Vec& a = d.pos[static_cast<std::size_t>(e[0])];
    const Vec& b = d.pos[static_cast<std::size_t>(e[1])];
    const Vec elo = a.cwiseMin(b), ehi = a.cwiseMax(b);
    const double slack = 1e-9 * (magnitude + std::max(elo.cwiseAbs().maxCoeff(), ehi.cwiseAbs().maxCoeff()));
    auto gap = [](const Vec& lo1, const Vec& hi1, const Vec& lo2, const Vec& hi2) {
      return std::max({lo1.x() - hi2.x(), lo2.x() - hi1.x(), lo1.y() - hi2.y(), lo2.y() - hi1.y()});
    };
    if (gap(elo, ehi, nlo, nhi) > best + slack) return true;
    if (e[0] != v && e[1] != v) {
      if (gap(elo, ehi, p, p) <= best + slack) best = std::min(best, pointSegmentDistance(p, a, b));
      for (int f : d.edgesAt[static_cast<std::size_t>(v)]) {
        const int u = d.other(f, v);
        const Vec& q = d.pos[static_cast<std::size_t>(u)];
        const Vec flo = p.cwiseMin(q), fhi = p.cwiseMax(q);
        for (int x : e) {
          const Vec& px = d.pos[static_cast<std::size_t>(x)];
          if (x != u && gap(px, px, flo, fhi) <= best + slack)
            best = std::min(best, pointSegmentDistance(px, p, q));
        }
      }
    }
    return true;
  });
  return best;
}

// Distance from crossing vertex c to the nearest other crossing within `radius` (radius
// if none is nearer).
double crossingSpacingAt(const Drawing& d, SegmentGrid& grid, int c, double radius) {
  const Vec& p = d.pos[static_cast<std::size_t>(c)];
  double best = radius;
  const Vec r(radius, radius);
  grid.visit(p - r, p + r, [&](int id) {
    for (int x : d.edges[static_cast<std::size_t>(id)])
      if (x != c && d.crossingOf[static_cast<std::size_t>(x)] >= 0)
        best = std::min(best, (d.pos[static_cast<std::size_t>(x)] - p).norm());
    return true;
  });
  return best;
}

// Where the ray from o through c, beyond c, meets the ray from p through y, beyond y
// (false if they do not meet ahead of both).
bool raysMeet(const Vec& o, const Vec& c, const Vec& p, const Vec& y, Vec& at) {
  const Vec u = c - o, w = y - p, cy = y - c;
  const double den = u.x() * w.y() - u.y() * w.x();
  if (std::abs(den) < 1e-9 * u.norm() * w.norm()) return false;
  const double s = (cy.x() * w.y() - cy.y() * w.x()) / den;
  const double t = (cy.x() * u.y() - cy.y() * u.x()) / den;
  if (!(s > 0 && t > 0)) return false;
  at = c + s * u;
  return true;
}

// Moves the bends beside each crossing so that the strand runs straight through it: a
// bend x between crossing c and vertex y goes onto the strand's line beyond c, at its old
// distance if y is not a crossing, else where that line meets the line of y's strand (so
// both crossings are straightened). Kept only where the move is clear and the crossing
// angles and the clearance around x stay readable.
void alignBends(Drawing& d, SegmentGrid& grid, Guard& guard, double len) {
  for (int ci = 0; ci < d.k; ++ci) {
    const int c = d.crossingVertex[static_cast<std::size_t>(ci)];
    for (int q = 0; q < 4; ++q) {
      const auto& nb = d.around[static_cast<std::size_t>(ci)];
      const int x = nb[static_cast<std::size_t>(q)], o = nb[static_cast<std::size_t>((q + 2) % 4)];
      if (d.role[static_cast<std::size_t>(x)] != Role::Bend ||
          d.edgesAt[static_cast<std::size_t>(x)].size() != 2 || d.isPinned(x))
        continue;
      if (strandTurnDeg(d, c, nb, x, x) < 1.0) continue;
      const int e0 = d.edgesAt[static_cast<std::size_t>(x)][0],
                e1 = d.edgesAt[static_cast<std::size_t>(x)][1];
      const int y = d.other(e0, x) == c ? d.other(e1, x) : d.other(e0, x);
      const Vec pc = d.pos[static_cast<std::size_t>(c)], po = d.pos[static_cast<std::size_t>(o)];
      const Vec old = d.pos[static_cast<std::size_t>(x)];
      Vec target = pc + (old - pc).norm() * (pc - po).normalized();
      const int cy = d.crossingOf[static_cast<std::size_t>(y)];
      if (cy >= 0) {
        const auto& nby = d.around[static_cast<std::size_t>(cy)];
        int r = 0;
        while (r < 4 && nby[static_cast<std::size_t>(r)] != x) ++r;
        if (r == 4) continue;
        const Vec py = d.pos[static_cast<std::size_t>(y)];
        const Vec oy = d.pos[static_cast<std::size_t>(nby[static_cast<std::size_t>((r + 2) % 4)])];
        if (!raysMeet(po, pc, oy, py, target)) continue;
        if ((target - pc).norm() > 3 * len || (target - py).norm() > 3 * len) continue;
      }
      std::vector<std::pair<int, double>> angles;  // crossings whose angle x affects
      for (int v : {c, y})
        if (d.crossingOf[static_cast<std::size_t>(v)] >= 0)
          angles.push_back(
              {v, crossingAngleDeg(
                      d, v, d.around[static_cast<std::size_t>(d.crossingOf[static_cast<std::size_t>(v)])])});
      const double clearBefore = localClearance(d, grid, x, len);
      if (!guard.tryMove(x, target)) continue;
      bool ok = localClearance(d, grid, x, len) >= std::min(clearBefore, 0.4 * len);
      for (const auto& [v, before] : angles)
        ok = ok && crossingAngleDeg(
                       d, v, d.around[static_cast<std::size_t>(d.crossingOf[static_cast<std::size_t>(v)])]) >=
                       std::min(before, 45.0);
      if (!ok) {
        d.pos[static_cast<std::size_t>(x)] = old;
        grid.refresh(x);
      }
    }
  }
}

// Moves each crossing towards the point where its two strands would run straight through
// it (where the chords between its opposite neighbours cross), as far as the move is
// clear and keeps the crossing angle and the clearance around it readable.
void straightenCrossings(Drawing& d, SegmentGrid& grid, Guard& guard, double len, int rounds) {
  for (int round = 0; round < rounds; ++round)
    for (int ci = 0; ci < d.k; ++ci) {
      const int c = d.crossingVertex[static_cast<std::size_t>(ci)];
      if (d.isPinned(c)) continue;
      const auto& nb = d.around[static_cast<std::size_t>(ci)];
      const Vec &a = d.pos[static_cast<std::size_t>(nb[0])], &b = d.pos[static_cast<std::size_t>(nb[1])],
                &p = d.pos[static_cast<std::size_t>(nb[2])], &q = d.pos[static_cast<std::size_t>(nb[3])];
      // a + s (p - a) = b + t (q - b)
      const Vec ap = p - a, bq = q - b, ab = b - a;
      const double den = ap.x() * bq.y() - ap.y() * bq.x();
      if (std::abs(den) < 1e-12 * ap.norm() * bq.norm()) continue;
      const double sa = (ab.x() * bq.y() - ab.y() * bq.x()) / den;
      const double tb = (ab.x() * ap.y() - ab.y() * ap.x()) / den;
      if (sa < 0.1 || sa > 0.9 || tb < 0.1 || tb > 0.9) continue;
      const Vec target = a + sa * ap;
      const Vec old = d.pos[static_cast<std::size_t>(c)];
      const double angleBefore = crossingAngleDeg(d, c, nb);
      const double clearBefore = localClearance(d, grid, c, len);
      const double spacingBefore = crossingSpacingAt(d, grid, c, 2 * len);
      for (double f : {1.0, 0.5, 0.25}) {
        if (!guard.tryMove(c, old + f * (target - old))) continue;
        if (crossingAngleDeg(d, c, nb) >= std::min(angleBefore, 45.0) &&
            localClearance(d, grid, c, len) >= std::min(clearBefore, 0.4 * len) &&
            crossingSpacingAt(d, grid, c, 2 * len) >= std::min(spacingBefore, len))
          break;
        d.pos[static_cast<std::size_t>(c)] = old;
        grid.refresh(c);
      }
    }
}

// Shortens the string's free ends to `length` along their last segment (a sub-segment of
// a segment of the drawing, so nothing new is met).
void shortenTails(Drawing& d, SegmentGrid& grid, double length) {
  for (int endVertex : {d.start, d.end}) {
    const int id = d.edgesAt[static_cast<std::size_t>(endVertex)].front();
    const Vec& anchor = d.pos[static_cast<std::size_t>(d.other(id, endVertex))];
    Vec& p = d.pos[static_cast<std::size_t>(endVertex)];
    const double l = (p - anchor).norm();
    if (l <= length) continue;
    p = anchor + (p - anchor) * (length / l);
    grid.refresh(endVertex);
  }
}

// The drawing of a polyline whose every pass is at a vertex (passes[i].t == 0): each
// crossing one vertex, visited twice; neighbours around it ordered by angle.
Drawing drawingOfPolyline(const Diagram& diagram, std::vector<int>& vertexOf) {
  const std::size_t n = diagram.vertices.size(), P = diagram.passes.size();
  Drawing d;
  d.k = diagram.code.crossingCount();
  vertexOf.assign(n, -1);
  d.crossingVertex.assign(static_cast<std::size_t>(d.k), -1);
  // The second visit of each crossing is the same vertex as the first.
  std::vector<int> firstVisit(n, -1);  // polyline index of the first visit, at a second visit
  {
    std::vector<int> seen(static_cast<std::size_t>(d.k), -1);
    for (std::size_t i = 0; i < P; ++i) {
      int& f = seen[static_cast<std::size_t>(diagram.code[i].label - 1)];
      if (f < 0)
        f = static_cast<int>(diagram.passes[i].segment);
      else
        firstVisit[diagram.passes[i].segment] = f;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (firstVisit[i] >= 0) continue;
    vertexOf[i] = static_cast<int>(d.pos.size());
    d.pos.push_back(diagram.vertices[i]);
    d.role.push_back(i == 0 || i + 1 == n ? Role::End : Role::Bend);
  }
  for (std::size_t i = 0; i < n; ++i)
    if (firstVisit[i] >= 0) vertexOf[i] = vertexOf[static_cast<std::size_t>(firstVisit[i])];
  for (std::size_t i = 0; i < P; ++i) {
    const int v = vertexOf[diagram.passes[i].segment];
    d.crossingVertex[static_cast<std::size_t>(diagram.code[i].label - 1)] = v;
    d.role[static_cast<std::size_t>(v)] = Role::Crossing;
  }
  d.start = vertexOf.front();
  d.end = vertexOf.back();
  d.crossingOf.assign(d.pos.size(), -1);
  for (int c = 0; c < d.k; ++c)
    d.crossingOf[static_cast<std::size_t>(d.crossingVertex[static_cast<std::size_t>(c)])] = c;
  d.edgesAt.assign(d.pos.size(), {});
  d.arcs.assign(P + 1, {});
  std::size_t arc = 0;
  for (std::size_t i = 0; i < n; ++i) {
    d.arcs[arc].push_back(vertexOf[i]);
    if (arc < P && diagram.passes[arc].segment == i) d.arcs[++arc].push_back(vertexOf[i]);
    if (i + 1 < n) d.addEdge(vertexOf[i], vertexOf[i + 1], static_cast<int>(arc));
  }
  d.around.resize(static_cast<std::size_t>(d.k));
  for (int c = 0; c < d.k; ++c) {
    const int v = d.crossingVertex[static_cast<std::size_t>(c)];
    std::array<int, 4> nb{};
    std::size_t q = 0;
    for (int id : d.edgesAt[static_cast<std::size_t>(v)])
      if (q < 4) nb[q++] = d.other(id, v);
    const Vec o = d.pos[static_cast<std::size_t>(v)];
    auto angleOf = [&](int x) {
      const Vec a = d.pos[static_cast<std::size_t>(x)] - o;
      return std::atan2(a.y(), a.x());
    };
    for (std::size_t i = 1; i < q; ++i)  // insertion sort by angle: counter-clockwise
      for (std::size_t j = i; j > 0 && angleOf(nb[j]) < angleOf(nb[j - 1]); --j) std::swap(nb[j], nb[j - 1]);
    d.around[static_cast<std::size_t>(c)] = nb;
  }
  return d;
}

}  // namespace

Result<Diagram> relaxDiagram(const Diagram& diagram, const std::vector<char>& pinned, int iterations) {
  if (!diagram.certified) return Error::input("relaxDiagram(): the diagram is not certified");
  if (pinned.size() != diagram.vertices.size())
    return Error::input("relaxDiagram(): one pin flag per vertex is needed");
  for (const PassSite& p : diagram.passes)
    if (!p.atVertex()) return Error::input("relaxDiagram(): every crossing must lie at a vertex");
  std::vector<int> vertexOf;
  Drawing d = drawingOfPolyline(diagram, vertexOf);
  for (int c = 0; c < d.k; ++c)
    if (d.edgesAt[static_cast<std::size_t>(d.crossingVertex[static_cast<std::size_t>(c)])].size() != 4)
      return Error::input("relaxDiagram(): a crossing at an end of the string");
  d.pinned.assign(d.pos.size(), 0);
  for (std::size_t i = 0; i < pinned.size(); ++i)
    if (pinned[i]) d.pinned[static_cast<std::size_t>(vertexOf[i])] = pinned[i] == kSlide ? kSlide : kFixed;
  Eigen::AlignedBox2d box;
  for (const Vec& p : d.pos) box.extend(p);
  // The balanced layout's edge length for a drawing of this size (half of the disk around it).
  const double radius = 0.5 * box.diagonal().norm();
  const double len = std::sqrt(0.5 * kPi * radius * radius / static_cast<double>(d.pos.size()));
  if (!(len > 0)) return Error::input("relaxDiagram(): a degenerate diagram");
  SegmentGrid grid(d, len);
  Guard guard(d, grid);
  Relaxer relax(d, grid, guard, len);
  // As in layoutBalanced: large drawings get proportionally fewer sweeps (at least 20).
  const double scale = std::min(1.0, 1000.0 / static_cast<double>(d.pos.size()));
  relax.run(std::max(std::min(iterations, 20), static_cast<int>(iterations * scale)), 1.0);
  for (int round = 0; round < 3; ++round) alignBends(d, grid, guard, len);
  straightenCrossings(d, grid, guard, len, 3);
  std::vector<Eigen::Vector2d> vertices;
  vertices.reserve(vertexOf.size());
  for (int v : vertexOf) vertices.push_back(d.pos[static_cast<std::size_t>(v)]);
  return certifyDiagram(diagram.code, std::move(vertices), diagram.method);
}

Result<Diagram> layoutBalanced(const GaussCode& input, const BalancedOptions& options) {
  auto embedded = embedDiagram(input);
  if (!embedded) return embedded.error();
  const DiagramEmbedding& e = embedded.value();

  // Tutte placement of the triangulated embedding: a plane drawing by Tutte's theorem,
  // unless deeply nested cells shrink below what doubles resolve. Then a grid drawing,
  // which always has enough room, evened out by validated smoothing.
  Working w = buildWorking(e);
  if (!placeTutte(w) || invertedTriangles(w) > 0) {
    if (!placeOnGrid(w)) return Error::internal("layoutBalanced(): the grid placement failed");
    if (std::size_t bad = invertedTriangles(w))
      return Error::internal("layoutBalanced(): the grid placement has " + std::to_string(bad) +
                             " inverted triangles");
    smoothScaffold(w, 20);
  }

  // From here on only the diagram graph moves, each move checked exactly.
  Drawing d = extractDrawing(w, e);
  // Target edge length: the drawing spreads over about half of the unit disk.
  const double len = std::sqrt(0.5 * kPi / static_cast<double>(d.pos.size()));
  SegmentGrid grid(d, len);
  Guard guard(d, grid);
  shortenTails(d, grid, options.tailLength * len);
  Relaxer relax(d, grid, guard, len);
  // Large drawings get fewer sweeps (at least 20) so that the work stays near-linear.
  const double scale = std::min(1.0, 1000.0 / static_cast<double>(d.pos.size()));
  const int sweeps =
      std::max(std::min(options.relaxIterations, 20), static_cast<int>(options.relaxIterations * scale));
  // Long edges get a midpoint bend between rounds, so that arcs which must go far (round
  // nested loops, say) can bend instead of crowding.
  for (int round = 0; round < 3; ++round) {
    relax.run(sweeps / 3, options.tailLength);
    if (round < 2 && options.relaxIterations > 0)
      splitLongEdges(d, grid, guard, e, 2.5 * len, d.pos.size() / 2);
  }
  if (options.removeBends) {
    // Remove what is not needed, let the rest settle, and look again.
    removeBends(d, grid, guard, len, {});
    relax.run(sweeps / 3, options.tailLength);
    removeBends(d, grid, guard, len, {});
    relax.run(sweeps / 4, options.tailLength);
  }
  if (options.relaxIterations > 0) {
    // Strands straight through their crossings: bends first, then the crossings that
    // have no bend to move.
    for (int round = 0; round < 3; ++round) alignBends(d, grid, guard, len);
    straightenCrossings(d, grid, guard, len, 3);
  }
  shortenTails(d, grid, options.tailLength * len);

  std::vector<Eigen::Vector2d> vertices;
  for (const auto& arc : d.arcs)
    for (std::size_t i = 0; i + 1 < arc.size(); ++i)
      vertices.push_back(d.pos[static_cast<std::size_t>(arc[i])]);
  vertices.push_back(d.pos[static_cast<std::size_t>(d.end)]);
  // The certificate decides; failing it is a bug (Error::internal).
  return certifyDiagram(e.code, std::move(vertices), "balanced");
}

}  // namespace knot::core
