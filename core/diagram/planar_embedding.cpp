#include "core/diagram/planar_embedding.hpp"

#include "core/base/plural.hpp"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graph_traits.hpp>
// Boost's planarity test trips GCC's -Wmaybe-uninitialized inside its own headers.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
// Plain std::list storage for the embedding is faster here than Boost's lazy lists.
#define BOOST_GRAPH_PREFER_STD_LIB
#include <boost/graph/boyer_myrvold_planar_test.hpp>
#pragma GCC diagnostic pop
#include <cassert>
#include <iterator>
#include <optional>
#include <set>
#include <string>

namespace knot::core {

int DiagramEmbedding::crossingAt(int h) const {
  const int last = 4 * crossingCount() + 1;
  if (h <= 0 || h >= last) return -1;
  return code[static_cast<std::size_t>((h - 1) / 2)].label - 1;
}

int DiagramEmbedding::nextInFace(int h) const {
  // Walk arc h/2 to its other end t = h^1, then turn to the half-edge just clockwise of t
  // (the cell stays on the left). A free end turns back onto itself.
  const int t = h ^ 1;
  const int c = crossingAt(t);
  if (c < 0) return t;
  const auto& r = rotation[static_cast<std::size_t>(c)];
  for (int q = 0; q < 4; ++q)
    if (r[static_cast<std::size_t>(q)] == t) return r[static_cast<std::size_t>((q + 3) % 4)];
  assert(false && "DiagramEmbedding::nextInFace(): half-edge missing from its rotation");
  return -1;
}

namespace {

using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS,
                                    boost::property<boost::vertex_index_t, int>,
                                    boost::property<boost::edge_index_t, int>>;
using Edge = boost::graph_traits<Graph>::edge_descriptor;

// Gadget vertices of one crossing: a 4-cycle a, b, c, d around a hub. The first pass
// enters at a and leaves at c, the second enters at b and leaves at d; the wheel is
// 3-connected, so its embedding is rigid and the two strands must cross.
enum Gadget { kA = 0, kB = 1, kC = 2, kD = 3, kHub = 4, kGadgetSize = 5 };

// Gauss's parity condition: in a planar closed curve the loop between the two passes of
// a crossing is crossed an even number of times by the rest of the curve. For an open
// string with an odd count, one end is trapped inside that loop.
std::optional<Error> parityViolation(const GaussCode& g) {
  const int k = g.crossingCount();
  std::vector<std::size_t> first(static_cast<std::size_t>(k) + 1, g.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    std::size_t& f = first[static_cast<std::size_t>(g[i].label)];
    if (f == g.size()) {
      f = i;
      continue;
    }
    const std::size_t between = i - f - 1;
    if (between % 2 == 1)
      return Error::input("no planar diagram: the loop closed at crossing " + std::to_string(g[i].label) +
                          " is crossed an odd number of times (" + counted(static_cast<long long>(between), "pass lies", "passes lie") +
                          " between its two passes), so one end of the string would be "
                          "trapped inside it (Gauss's parity condition)");
  }
  return std::nullopt;
}

}  // namespace

Result<DiagramEmbedding> embedDiagram(const GaussCode& input) {
  if (input.empty()) return Error::input("no planar diagram: the code has no crossings");
  DiagramEmbedding e;
  e.code = input.normalized();
  const GaussCode& g = e.code;
  const int k = g.crossingCount();
  const int n = static_cast<int>(g.size());  // 2k passes, arcs 0..2k
  if (auto err = parityViolation(g)) return *err;

  // passAt[c][s]: the s-th pass (s = 0 first, 1 second) through crossing c.
  std::vector<std::array<int, 2>> passAt(static_cast<std::size_t>(k), {-1, -1});
  std::vector<int> slot(static_cast<std::size_t>(n));  // 0: first pass of its crossing, 1: second
  for (int i = 0; i < n; ++i) {
    auto& pa = passAt[static_cast<std::size_t>(g[static_cast<std::size_t>(i)].label - 1)];
    slot[static_cast<std::size_t>(i)] = pa[0] < 0 ? 0 : 1;
    pa[static_cast<std::size_t>(slot[static_cast<std::size_t>(i)])] = i;
  }

  // The crossing graph of the closure: gadgets, the string's arcs between them, and a
  // join vertex J where arc 2k meets arc 0 outside the diagram.
  const int join = kGadgetSize * k;
  Graph graph(static_cast<std::size_t>(join + 1));
  std::vector<int> ownerOf(static_cast<std::size_t>(join + 1), -1);  // crossing of each vertex
  for (int v = 0; v < join; ++v) ownerOf[static_cast<std::size_t>(v)] = v / kGadgetSize;
  auto gadget = [](int c, int part) { return kGadgetSize * c + part; };
  for (int c = 0; c < k; ++c) {
    for (int q = 0; q < 4; ++q) {
      boost::add_edge(gadget(c, q), gadget(c, (q + 1) % 4), graph);
      boost::add_edge(gadget(c, kHub), gadget(c, q), graph);
    }
  }
  auto crossingOf = [&](int pass) { return g[static_cast<std::size_t>(pass)].label - 1; };
  for (int arc = 0; arc <= n; ++arc) {
    const int from =
        arc == 0 ? join : gadget(crossingOf(arc - 1), slot[static_cast<std::size_t>(arc - 1)] == 0 ? kC : kD);
    const int to =
        arc == n ? join : gadget(crossingOf(arc), slot[static_cast<std::size_t>(arc)] == 0 ? kA : kB);
    if (arc > 0 && arc < n && crossingOf(arc - 1) == crossingOf(arc)) {
      // A Reidemeister I kink: subdivide so that the graph stays simple.
      const int mid = static_cast<int>(boost::num_vertices(graph));
      boost::add_vertex(graph);
      ownerOf.push_back(crossingOf(arc));
      boost::add_edge(from, mid, graph);
      boost::add_edge(mid, to, graph);
    } else {
      boost::add_edge(from, to, graph);
    }
  }
  {
    int idx = 0;
    auto edgeIndex = boost::get(boost::edge_index, graph);
    for (auto [it, end] = boost::edges(graph); it != end; ++it) boost::put(edgeIndex, *it, idx++);
  }

  using EmbeddingStorage = std::vector<std::vector<Edge>>;
  EmbeddingStorage storage(boost::num_vertices(graph));
  auto embedding = boost::make_iterator_property_map(storage.begin(), boost::get(boost::vertex_index, graph));
  if (!boost::boyer_myrvold_planarity_test(boost::boyer_myrvold_params::graph = graph,
                                           boost::boyer_myrvold_params::embedding = embedding)) {
    std::vector<Edge> kuratowski;
    boost::boyer_myrvold_planarity_test(
        boost::boyer_myrvold_params::graph = graph,
        boost::boyer_myrvold_params::kuratowski_subgraph = std::back_inserter(kuratowski));
    std::set<int> labels;
    for (const Edge& ed : kuratowski)
      for (auto v : {boost::source(ed, graph), boost::target(ed, graph)})
        if (ownerOf[v] >= 0) labels.insert(ownerOf[v] + 1);
    std::string list;
    int shown = 0;
    for (int l : labels) {
      if (shown == 12) {
        list += ", …";
        break;
      }
      list += (shown++ ? ", " : "") + std::to_string(l);
    }
    return Error::input(
        "no planar diagram: the crossings cannot be arranged in the plane in this order "
        "(Boyer–Myrvold planarity test; obstruction through crossings " +
        list + ")");
  }

  // Rotation at each crossing from the hub's rotation: the wheel's rim a, b, c, d is in
  // the hub's cyclic order, and so are the arcs attached to the rim from outside.
  e.rotation.resize(static_cast<std::size_t>(k));
  e.sign.resize(static_cast<std::size_t>(k));
  for (int c = 0; c < k; ++c) {
    const auto& around = storage[static_cast<std::size_t>(gadget(c, kHub))];
    assert(around.size() == 4);
    std::array<int, 4> rim{};
    for (std::size_t q = 0; q < 4; ++q) {
      const auto v = boost::source(around[q], graph) == static_cast<std::size_t>(gadget(c, kHub))
                         ? boost::target(around[q], graph)
                         : boost::source(around[q], graph);
      rim[q] = static_cast<int>(v) - gadget(c, 0);
    }
    const std::size_t posA = static_cast<std::size_t>(std::find(rim.begin(), rim.end(), kA) - rim.begin());
    const bool forward = rim[(posA + 1) % 4] == kB;
    const int i = passAt[static_cast<std::size_t>(c)][0];
    const int j = passAt[static_cast<std::size_t>(c)][1];
    e.rotation[static_cast<std::size_t>(c)] =
        forward ? std::array<int, 4>{2 * i + 1, 2 * j + 1, 2 * i + 2, 2 * j + 2}
                : std::array<int, 4>{2 * i + 1, 2 * j + 2, 2 * i + 2, 2 * j + 1};
    // Positive (right-handed) iff the leaving under strand follows the leaving over
    // strand counter-clockwise.
    const bool firstOver = g[static_cast<std::size_t>(i)].over;
    const int overOut = 2 * (firstOver ? i : j) + 2;
    const int underOut = 2 * (firstOver ? j : i) + 2;
    const auto& r = e.rotation[static_cast<std::size_t>(c)];
    const std::size_t po = static_cast<std::size_t>(std::find(r.begin(), r.end(), overOut) - r.begin());
    e.sign[static_cast<std::size_t>(c)] = r[(po + 1) % 4] == underOut ? +1 : -1;
  }

  // Cells: orbits of nextInFace over all 4k + 2 half-edges.
  const int halfEdges = 2 * (n + 1);
  e.faceOf.assign(static_cast<std::size_t>(halfEdges), -1);
  for (int h0 = 0; h0 < halfEdges; ++h0) {
    if (e.faceOf[static_cast<std::size_t>(h0)] >= 0) continue;
    const int f = static_cast<int>(e.faces.size());
    e.faces.emplace_back();
    for (int h = h0; e.faceOf[static_cast<std::size_t>(h)] < 0; h = e.nextInFace(h)) {
      e.faceOf[static_cast<std::size_t>(h)] = f;
      e.faces.back().push_back(h);
    }
  }
  // Lemma 2 (paper §3.1): k interior cells plus the exterior one. Any other count means
  // the rotation system is not planar, which would be a bug.
  assert(static_cast<int>(e.faces.size()) == k + 1);
  if (static_cast<int>(e.faces.size()) != k + 1)
    return Error::internal("embedDiagram(): " + std::to_string(e.faces.size()) +
                           " cells instead of k + 1 = " + std::to_string(k + 1) + " (Lemma 2)");
  e.outerFace = e.faceOf[0];
  if (e.faceOf[static_cast<std::size_t>(halfEdges - 1)] != e.outerFace)
    return Error::internal("embedDiagram(): the two ends of the string are in different cells");
  return e;
}

}  // namespace knot::core
