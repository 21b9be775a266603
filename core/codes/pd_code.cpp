#include "core/codes/pd_code.hpp"

#include "core/codes/gauss_parser.hpp"

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cstdlib>
#include <map>
#include <optional>
#include <utility>

namespace knot::core {
namespace {

constexpr int kSlotA = 0, kSlotB = 1, kSlotC = 2, kSlotD = 3;

// Where a label occurs: crossing index and slot 0..3 (a, b, c, d).
struct Slot {
  int crossing = -1;
  int slot = -1;
};

std::string crossingText(const std::array<int, 4>& e) {
  return "[" + std::to_string(e[0]) + "," + std::to_string(e[1]) + "," + std::to_string(e[2]) + "," +
         std::to_string(e[3]) + "]";
}

// The slot a strand leaves by when it enters at `in`: a → c, b ↔ d. Entering at c
// (the outgoing under-strand) is an orientation error, reported as -1.
int exitSlot(int in) {
  switch (in) {
    case kSlotA: return kSlotC;
    case kSlotB: return kSlotD;
    case kSlotD: return kSlotB;
    default: return -1;
  }
}

// Occurrences of each label; every label must occur exactly twice.
Result<std::map<int, std::vector<Slot>>> occurrences(const std::vector<std::array<int, 4>>& x,
                                                     int& badCrossing) {
  std::map<int, std::vector<Slot>> occ;
  for (int i = 0; i < static_cast<int>(x.size()); ++i)
    for (int s = 0; s < 4; ++s) {
      if (x[i][s] <= 0) {
        badCrossing = i;
        return Error::input("crossing " + std::to_string(i + 1) + " " + crossingText(x[i]) +
                            ": edge labels must be positive");
      }
      occ[x[i][s]].push_back({i, s});
    }
  for (const auto& [label, where] : occ)
    if (where.size() != 2) {
      badCrossing = where[where.size() > 2 ? 2 : 0].crossing;
      return Error::input("edge " + std::to_string(label) + " appears " + std::to_string(where.size()) +
                          (where.size() == 1 ? " time" : " times") +
                          ": in a PD code every edge joins exactly two crossing slots");
    }
  return occ;
}

// The other end of the edge leaving crossing `c` at slot `s`.
Slot otherEnd(const std::map<int, std::vector<Slot>>& occ, const std::vector<std::array<int, 4>>& x, int c,
              int s) {
  const auto& w = occ.at(x[c][s]);
  return (w[0].crossing == c && w[0].slot == s) ? w[1] : w[0];
}

Result<PlanarDiagram> buildDiagram(const std::vector<std::array<int, 4>>& x, int& badCrossing) {
  badCrossing = -1;
  if (x.empty()) return Error::input("empty PD code: a knot diagram needs at least one crossing");
  auto occ = occurrences(x, badCrossing);
  if (!occ) return occ.error();
  const int n = static_cast<int>(x.size());
  PlanarDiagram pd;
  pd.crossings.resize(n);
  for (int i = 0; i < n; ++i) pd.crossings[i].edges = x[i];
  // Walk the strand from the incoming under-strand of crossing 1; under-strands are
  // oriented a → c, which orients every over-strand met on the way.
  std::vector<std::array<bool, 4>> seen(n, {false, false, false, false});
  Slot at{0, kSlotA};
  for (int steps = 0; steps <= 2 * n; ++steps) {
    int out = exitSlot(at.slot);
    if (out < 0) {
      badCrossing = at.crossing;
      return Error::input("crossing " + std::to_string(at.crossing + 1) + " " + crossingText(x[at.crossing]) +
                          ": the strand along edge " + std::to_string(x[at.crossing][kSlotC]) +
                          " enters at c, but c is the outgoing under-strand (a PD code lists a, the "
                          "incoming under-strand, first)");
    }
    seen[at.crossing][at.slot] = seen[at.crossing][out] = true;
    if (at.slot == kSlotD) pd.crossings[at.crossing].sign = +1;
    if (at.slot == kSlotB) pd.crossings[at.crossing].sign = -1;
    at = otherEnd(occ.value(), x, at.crossing, out);
    if (at.crossing == 0 && at.slot == kSlotA) break;
    if (seen[at.crossing][at.slot]) {
      badCrossing = at.crossing;
      return Error::input("crossing " + std::to_string(at.crossing + 1) + " " + crossingText(x[at.crossing]) +
                          ": the strand runs through it twice the same way; not a knot diagram");
    }
  }
  for (int i = 0; i < n; ++i)
    for (int s = 0; s < 4; ++s)
      if (!seen[i][s]) {
        badCrossing = i;
        return Error::input("crossing " + std::to_string(i + 1) + " " + crossingText(x[i]) + ": edge " +
                            std::to_string(x[i][s]) + " is not on the strand through edge " +
                            std::to_string(x[0][kSlotA]) +
                            ": the PD code has more than one component (a link), and knotbench reads knots");
      }
  return pd;
}

}  // namespace

int PlanarDiagram::writhe() const {
  int w = 0;
  for (const PDCrossing& c : crossings) w += c.sign;
  return w;
}

std::string PlanarDiagram::toString() const {
  std::string s = "[";
  for (std::size_t i = 0; i < crossings.size(); ++i) {
    if (i) s += ',';
    s += crossingText(crossings[i].edges);
  }
  return s + "]";
}

PlanarDiagram PlanarDiagram::mirrored() const {
  // Switching a crossing makes the old over-strand the under-strand: rotate the four
  // labels so the list starts at the new incoming under-strand (b if the old over-strand
  // ran b → d, else d), keeping counter-clockwise order.
  PlanarDiagram m;
  for (const PDCrossing& c : crossings) {
    PDCrossing x;
    const auto& e = c.edges;
    if (c.sign < 0) x.edges = {e[kSlotB], e[kSlotC], e[kSlotD], e[kSlotA]};  // over ran b → d
    else x.edges = {e[kSlotD], e[kSlotA], e[kSlotB], e[kSlotC]};             // over ran d → b
    x.sign = -c.sign;
    m.crossings.push_back(x);
  }
  return m;
}

Result<PlanarDiagram> planarDiagramFromCrossings(const std::vector<std::array<int, 4>>& crossings) {
  int bad = -1;
  return buildDiagram(crossings, bad);
}

Result<PlanarDiagram> parsePDCode(std::string_view text) {
  struct Frame {
    char close = ']';
    std::size_t offset = 0;
    bool hasGroups = false;
    std::vector<int> ints;
  };
  std::vector<Frame> stack;
  std::vector<std::array<int, 4>> crossings;
  std::vector<std::size_t> crossingOffset, crossingLength;
  bool sawGroup = false;
  std::size_t i = 0;
  while (i < text.size()) {
    const char ch = text[i];
    if (std::isspace(static_cast<unsigned char>(ch)) || ch == ',' || ch == ';') { ++i; continue; }
    if (ch == '[' || ch == '{' || ch == '(') {
      if (!stack.empty() && !stack.back().ints.empty())
        return Error::at(i, 1, "a crossing lists four edge labels, not a nested bracket");
      if (!stack.empty()) stack.back().hasGroups = true;
      stack.push_back({ch == '[' ? ']' : ch == '{' ? '}' : ')', i, false, {}});
      sawGroup = true;
      ++i;
      continue;
    }
    if (ch == ']' || ch == '}' || ch == ')') {
      if (stack.empty() || stack.back().close != ch)
        return Error::at(i, 1, std::string("unbalanced '") + ch + "'");
      Frame f = std::move(stack.back());
      stack.pop_back();
      if (!f.ints.empty()) {
        if (f.ints.size() != 4)
          return Error::at(f.offset, i + 1 - f.offset,
                           "a crossing lists 4 edge labels, this one has " + std::to_string(f.ints.size()));
        crossings.push_back({f.ints[0], f.ints[1], f.ints[2], f.ints[3]});
        if (crossings.size() > kMaxCrossings)
          return Error::at(0, 0, "the PD code has more than the limit of " + std::to_string(kMaxCrossings) + " crossings");
        crossingOffset.push_back(f.offset);
        crossingLength.push_back(i + 1 - f.offset);
      }
      ++i;
      continue;
    }
    std::size_t b = i;
    while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])) &&
           std::string_view(",;[]{}()").find(text[i]) == std::string_view::npos)
      ++i;
    std::string_view tok = text.substr(b, i - b);
    if (tok == "PD" || tok == "X" || tok == "pd" || tok == "x") continue;  // KnotTheory's PD[X[...], ...]
    bool digits = !tok.empty() && std::all_of(tok.begin(), tok.end(), [](char c) {
      return std::isdigit(static_cast<unsigned char>(c));
    });
    if (!digits || tok.size() > 6) {
      bool negative = tok.size() > 1 && tok[0] == '-';
      return Error::at(b, tok.size(),
                       negative ? "edge labels must be positive, not '" + shown(tok, 40) + "'"
                                : "unknown token '" + shown(tok, 40) + "' in a PD code such as [[1,5,2,4],...]");
    }
    if (stack.empty() || stack.back().hasGroups)
      return Error::at(b, tok.size(), "edge label outside a crossing: a PD code is a list of crossings [a,b,c,d]");
    stack.back().ints.push_back(std::stoi(std::string(tok)));
  }
  if (!stack.empty()) return Error::at(stack.back().offset, 1, "bracket not closed");
  if (crossings.empty())
    return Error::at(0, 0, sawGroup ? "empty PD code: a knot diagram needs at least one crossing"
                                    : "empty code: a PD code is a list of crossings [a,b,c,d]");
  int bad = -1;
  auto pd = buildDiagram(crossings, bad);
  if (!pd) {
    Error e = pd.error();
    if (bad >= 0) {
      e.offset = crossingOffset[bad];
      e.length = crossingLength[bad];
    }
    return e;
  }
  return pd;
}

PlanarDiagram planarDiagramFromPasses(const std::vector<Pass>& passes, const std::vector<int>& signs) {
  const int m = static_cast<int>(passes.size());
  const int k = m / 2;
  // Pass i is entered by edge i+1 and left by edge i+2 (the last pass by edge 1), so a
  // walk from edge 1 meets the passes in their given order.
  auto inEdge = [](int i) { return i + 1; };
  auto outEdge = [m](int i) { return (i + 1) % m + 1; };
  std::vector<int> overAt(k + 1, -1), underAt(k + 1, -1);
  for (int i = 0; i < m; ++i) {
    assert(passes[i].label >= 1 && passes[i].label <= k && "planarDiagramFromPasses(): labels must be 1..k");
    (passes[i].over ? overAt : underAt)[passes[i].label] = i;
  }
  assert(static_cast<int>(signs.size()) >= k && "planarDiagramFromPasses(): one sign per crossing");
  PlanarDiagram pd;
  for (int label = 1; label <= k; ++label) {
    const int u = underAt[label], o = overAt[label];
    PDCrossing c;
    c.sign = signs[label - 1] >= 0 ? +1 : -1;
    // Counter-clockwise from the incoming under-strand: a positive crossing has the
    // over-strand running d → b, a negative one b → d.
    if (c.sign > 0) c.edges = {inEdge(u), outEdge(o), outEdge(u), inEdge(o)};
    else c.edges = {inEdge(u), inEdge(o), outEdge(u), outEdge(o)};
    pd.crossings.push_back(c);
  }
  return pd;
}

Result<PlanarDiagram> braidClosureDiagram(int strands, const std::vector<int>& word) {
  if (word.empty()) return Error::input("empty braid word: a knot diagram needs at least one crossing");
  if (strands < 2) return Error::input("a braid needs at least 2 strands");
  for (int g : word)
    if (g == 0 || std::abs(g) >= strands)
      return Error::input("braid generator " + std::to_string(g) + " is out of range ±1..±" +
                          std::to_string(strands - 1));
  // Follow the strand that starts at position 1 through the word, again and again
  // through the closure, until it is back at position 1.
  const int len = static_cast<int>(word.size());
  std::vector<Pass> passes;
  int pos = 1;
  do {
    for (int j = 0; j < len; ++j) {
      const int i = std::abs(word[j]);
      const bool positive = word[j] > 0;
      if (pos == i) {
        passes.push_back({j + 1, positive});  // moving right: over iff positive
        pos = i + 1;
      } else if (pos == i + 1) {
        passes.push_back({j + 1, !positive});
        pos = i;
      }
    }
  } while (pos != 1);
  if (static_cast<int>(passes.size()) != 2 * len)
    return Error::input("the closure of this braid is a link of several components, not a knot");
  std::vector<int> signs(len);
  for (int j = 0; j < len; ++j) signs[j] = word[j] > 0 ? 1 : -1;
  return planarDiagramFromPasses(passes, signs);
}

Result<SignedGaussCode> gaussCodeFromPD(const PlanarDiagram& pd) {
  const int n = static_cast<int>(pd.crossings.size());
  if (n == 0) return Error::input("empty PD code: a knot diagram needs at least one crossing");
  std::vector<std::array<int, 4>> x;
  for (const PDCrossing& c : pd.crossings) x.push_back(c.edges);
  int bad = -1;
  auto occ = occurrences(x, bad);
  if (!occ) return occ.error();
  // Start where the smallest edge label enters a crossing: at a, or at the over-strand's
  // incoming slot (d for a positive crossing, b for a negative one).
  const auto& first = occ->begin()->second;
  auto entering = [&](const Slot& s) {
    const int sign = pd.crossings[s.crossing].sign;
    return s.slot == kSlotA || (s.slot == kSlotD && sign > 0) || (s.slot == kSlotB && sign < 0);
  };
  Slot at = entering(first[0]) ? first[0] : first[1];
  const Slot start = at;
  std::vector<int> relabel(n, 0);
  std::vector<int> signs;
  std::vector<Pass> passes;
  int next = 1;
  do {
    if (!relabel[at.crossing]) {
      relabel[at.crossing] = next++;
      signs.push_back(pd.crossings[at.crossing].sign);
    }
    passes.push_back({relabel[at.crossing], at.slot == kSlotB || at.slot == kSlotD});
    const int out = exitSlot(at.slot);
    if (out < 0 || passes.size() > static_cast<std::size_t>(2 * n))
      return Error::internal("gaussCodeFromPD(): the diagram is not consistently oriented");
    at = otherEnd(occ.value(), x, at.crossing, out);
  } while (at.crossing != start.crossing || at.slot != start.slot);
  auto closed = ClosedGaussCode::fromPasses(std::move(passes));
  if (!closed) return Error::internal("gaussCodeFromPD(): " + closed.error().message);
  return SignedGaussCode{closed.value(), signs};
}

Result<ParsedCode> parsedCodeOfPD(const PlanarDiagram& pd, std::size_t cut) {
  auto g = gaussCodeFromPD(pd);
  if (!g) return g.error();
  auto open = cutClosedCode(g->code, cut);
  if (!open) return open.error();
  ParsedCode out;
  out.format = CodeFormat::PD;
  out.closed = g->code;
  out.open = open.value();
  return out;
}

bool looksLikePDCode(std::string_view text) {
  std::string s;
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c))) s += c;
  return s.find("[[") != std::string::npos || s.find("{{") != std::string::npos ||
         s.find("X[") != std::string::npos;
}

}  // namespace knot::core
