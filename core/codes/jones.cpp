#include "core/codes/jones.hpp"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <set>
#include <unordered_map>
#include <vector>

#include "core/diagram/planar_embedding.hpp"

namespace knot::core {

// ---------------------------------------------------------------------------
// LaurentPolynomial

LaurentPolynomial LaurentPolynomial::monomial(long long c, int e) {
  LaurentPolynomial p;
  p.add(e, c);
  return p;
}

void LaurentPolynomial::add(int e, long long c) {
  if (c == 0) return;
  auto it = terms_.find(e);
  if (it == terms_.end()) {
    terms_.emplace(e, c);
    return;
  }
  it->second += c;
  if (it->second == 0) terms_.erase(it);
}

long long LaurentPolynomial::coefficient(int e) const {
  auto it = terms_.find(e);
  return it == terms_.end() ? 0 : it->second;
}

LaurentPolynomial LaurentPolynomial::operator-() const {
  LaurentPolynomial p;
  for (const auto& [e, c] : terms_) p.terms_.emplace(e, -c);
  return p;
}

LaurentPolynomial& LaurentPolynomial::operator+=(const LaurentPolynomial& o) {
  for (const auto& [e, c] : o.terms_) add(e, c);
  return *this;
}

LaurentPolynomial& LaurentPolynomial::operator-=(const LaurentPolynomial& o) {
  for (const auto& [e, c] : o.terms_) add(e, -c);
  return *this;
}

LaurentPolynomial operator*(const LaurentPolynomial& a, const LaurentPolynomial& b) {
  LaurentPolynomial p;
  for (const auto& [ea, ca] : a.terms_)
    for (const auto& [eb, cb] : b.terms_) p.add(ea + eb, ca * cb);
  return p;
}

LaurentPolynomial LaurentPolynomial::mirrored() const { return substitutePower(-1); }

LaurentPolynomial LaurentPolynomial::substitutePower(int k) const {
  LaurentPolynomial p;
  for (const auto& [e, c] : terms_) p.terms_.emplace(e * k, c);
  return p;
}

std::string formatLaurentTerms(const std::vector<std::pair<int, std::string>>& terms, char var) {
  if (terms.empty()) return "0";
  std::string s;
  bool first = true;
  for (const auto& [e, c] : terms) {
    const bool negative = !c.empty() && c[0] == '-';
    const std::string mag = negative ? c.substr(1) : c;
    if (negative) s += '-';
    else if (!first) s += "+ ";
    first = false;
    if (e == 0) {
      s += mag;
      continue;
    }
    if (mag != "1") s += mag + "*";
    s += var;
    if (e > 0 && e != 1) s += "^" + std::to_string(e);
    if (e < 0) s += "^(" + std::to_string(e) + ")";
  }
  return s;
}

std::string LaurentPolynomial::toString(char var) const {
  std::vector<std::pair<int, std::string>> terms;
  for (const auto& [e, c] : terms_) terms.emplace_back(e, std::to_string(c));
  return formatLaurentTerms(terms, var);
}

Result<LaurentPolynomial> parseLaurentPolynomial(std::string_view text, char var) {
  LaurentPolynomial p;
  std::size_t i = 0;
  auto skip = [&] {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  };
  auto digits = [&](long long& out) {
    std::size_t b = i;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
    if (i == b) return false;
    if (i - b > 17) return false;
    out = std::stoll(std::string(text.substr(b, i - b)));
    return true;
  };
  const std::string what = std::string("a term such as 2*") + var + "^3, " + var + "^(-1) or 1";
  skip();
  if (i == text.size()) return Error::at(0, 0, "empty polynomial");
  bool first = true;
  while (true) {
    skip();
    if (i == text.size()) break;
    const std::size_t start = i;
    long long sign = 1;
    if (text[i] == '+' || text[i] == '-') {
      sign = text[i] == '-' ? -1 : 1;
      ++i;
      skip();
    } else if (!first) {
      return Error::at(i, 1, "expected '+' or '-' before " + what);
    }
    first = false;
    long long coef = 1;
    const bool hasCoef = i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]));
    if (hasCoef && !digits(coef)) return Error::at(start, i - start, "coefficient too large");
    skip();
    bool hasVar = false;
    if (i < text.size() && text[i] == '*') {
      if (!hasCoef) return Error::at(i, 1, "'*' without a coefficient before it");
      ++i;
      skip();
      if (i >= text.size() || text[i] != var)
        return Error::at(i, 1, std::string("expected '") + var + "' after '*'");
    }
    int exponent = 0;
    if (i < text.size() && text[i] == var) {
      hasVar = true;
      exponent = 1;
      ++i;
      skip();
      if (i < text.size() && text[i] == '^') {
        ++i;
        skip();
        char close = 0;
        if (i < text.size() && (text[i] == '(' || text[i] == '{')) {
          close = text[i] == '(' ? ')' : '}';
          ++i;
          skip();
        }
        long long esign = 1, e = 0;
        if (i < text.size() && (text[i] == '-' || text[i] == '+')) {
          esign = text[i] == '-' ? -1 : 1;
          ++i;
        }
        if (!digits(e) || e > 1000000)
          return Error::at(start, std::max<std::size_t>(1, i - start), "bad exponent: expected " + what);
        skip();
        if (close) {
          if (i >= text.size() || text[i] != close)
            return Error::at(start, i - start, std::string("expected '") + close + "' after the exponent");
          ++i;
        }
        exponent = static_cast<int>(esign * e);
      }
    }
    if (!hasCoef && !hasVar)
      return Error::at(start, std::max<std::size_t>(1, i - start + 1), "expected " + what);
    p += LaurentPolynomial::monomial(sign * coef, exponent);
  }
  return p;
}

bool jonesUpToMirror(const LaurentPolynomial& a, const LaurentPolynomial& b) {
  return a == b || a == b.mirrored();
}

// ---------------------------------------------------------------------------
// Kauffman bracket by planar-diagram contraction.
//
// The crossings are added one at a time, each next crossing being the one that shares
// the most edges with those added so far. After m crossings the added part of the
// diagram meets the rest in its "boundary" edges (edges with one end added); every
// Kauffman state of the added crossings leaves arcs joining boundary edges in pairs plus
// closed loops. States that pair the boundary the same way are merged, keeping the sum
// of A^(#A − #B) d^(#loops) with d = −A² − A⁻². The number of such pairings, not 2^m,
// bounds the work, and it stays small while the boundary does.

namespace {

// Coefficients of A^lo, A^(lo+1), ... with checked arithmetic.
struct DensePoly {
  int lo = 0;
  std::vector<long long> c;
};

bool checkedAdd(long long a, long long b, long long& out) { return !__builtin_add_overflow(a, b, &out); }

// dst += src · A^shift · d^loops; false on overflow.
bool accumulate(DensePoly& dst, const DensePoly& src, int shift, int loops) {
  DensePoly t{src.lo + shift, src.c};
  for (int l = 0; l < loops; ++l) {
    DensePoly u{t.lo - 2, std::vector<long long>(t.c.size() + 4, 0)};
    for (std::size_t i = 0; i < t.c.size(); ++i) {
      // d · A^j = −A^(j+2) − A^(j−2): index i of t is index i+4 and i of u.
      if (t.c[i] == LLONG_MIN) return false;
      if (!checkedAdd(u.c[i + 4], -t.c[i], u.c[i + 4])) return false;
      if (!checkedAdd(u.c[i], -t.c[i], u.c[i])) return false;
    }
    t = std::move(u);
  }
  if (dst.c.empty()) {
    dst = std::move(t);
    return true;
  }
  const int lo = std::min(dst.lo, t.lo);
  const int hi = std::max(dst.lo + static_cast<int>(dst.c.size()), t.lo + static_cast<int>(t.c.size()));
  if (lo < dst.lo || hi > dst.lo + static_cast<int>(dst.c.size())) {
    std::vector<long long> grown(hi - lo, 0);
    std::copy(dst.c.begin(), dst.c.end(), grown.begin() + (dst.lo - lo));
    dst.c = std::move(grown);
    dst.lo = lo;
  }
  for (std::size_t i = 0; i < t.c.size(); ++i) {
    long long& x = dst.c[t.lo - dst.lo + i];
    if (!checkedAdd(x, t.c[i], x)) return false;
  }
  return true;
}

// Pairs of boundary edges (e < f), sorted by e, packed as 16-bit characters.
using StateKey = std::u16string;

// A diagram's crossings as dense edge indices.
struct DenseDiagram {
  std::vector<std::array<int, 4>> x;
  int edges = 0;
};

Result<DenseDiagram> denseDiagram(const PlanarDiagram& pd) {
  std::vector<int> labels;
  for (const PDCrossing& c : pd.crossings) labels.insert(labels.end(), c.edges.begin(), c.edges.end());
  std::sort(labels.begin(), labels.end());
  labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
  if (labels.size() > 60000) return Error::runtime("kauffmanBracket(): diagram too large");
  DenseDiagram d;
  d.x.resize(pd.crossings.size());
  for (std::size_t i = 0; i < pd.crossings.size(); ++i)
    for (int s = 0; s < 4; ++s)
      d.x[i][s] = static_cast<int>(std::lower_bound(labels.begin(), labels.end(), pd.crossings[i].edges[s]) -
                                   labels.begin());
  d.edges = static_cast<int>(labels.size());
  return d;
}

// The order in which the crossings are added: each next the one with most edges on the
// boundary, then the smallest index; with the boundary's size after each step.
void contractionOrder(const DenseDiagram& d, std::vector<int>& order, std::vector<int>& width) {
  const int n = static_cast<int>(d.x.size());
  std::vector<int> count(d.edges, 0);
  std::vector<bool> added(n, false);
  int boundary = 0;
  order.clear();
  width.clear();
  for (int step = 0; step < n; ++step) {
    int best = -1, bestShared = -1;
    for (int i = 0; i < n; ++i) {
      if (added[i]) continue;
      int shared = 0;
      for (int s = 0; s < 4; ++s) shared += count[d.x[i][s]] == 1 ? 1 : 0;
      if (shared > bestShared) best = i, bestShared = shared;
    }
    added[best] = true;
    for (int s = 0; s < 4; ++s) {
      const int c = ++count[d.x[best][s]];
      boundary += c == 1 ? 1 : -1;
    }
    order.push_back(best);
    width.push_back(boundary);
  }
}

}  // namespace

JonesCost estimateJonesCost(const PlanarDiagram& pd) {
  JonesCost cost;
  auto d = denseDiagram(pd);
  if (!d) return cost;
  std::vector<int> order, width;
  contractionOrder(d.value(), order, width);
  // The states after a step pair the boundary's edges without crossing (at most the
  // Catalan number of half the boundary) and number at most 2^step; each carries a
  // polynomial of about 4·step + 4 terms.
  for (std::size_t step = 0; step < width.size(); ++step) {
    cost.width = std::max(cost.width, width[step]);
    const int half = width[step] / 2;
    double catalan = 1;
    for (int k = 0; k < half && catalan < 1e30; ++k) catalan = catalan * 2 * (2 * k + 1) / (k + 2);
    const double states = std::min(catalan, std::pow(2.0, std::min<double>(static_cast<double>(step) + 1, 100)));
    cost.work += states * (4.0 * static_cast<double>(step) + 8 + width[step]);
  }
  return cost;
}

Result<LaurentPolynomial> kauffmanBracket(const PlanarDiagram& pd, const BracketProgress& progress) {
  const int n = static_cast<int>(pd.crossings.size());
  if (n == 0) return LaurentPolynomial::constant(1);
  auto dense = denseDiagram(pd);
  if (!dense) return dense.error();
  const std::vector<std::array<int, 4>>& x = dense->x;
  const int edges = dense->edges;
  std::vector<int> order, width;
  contractionOrder(dense.value(), order, width);

  std::vector<int> count(edges, 0);      // ends of each edge among the added crossings
  std::vector<int> partner(edges, -1);   // scratch: the pairing of one state
  std::set<int> boundary;
  std::unordered_map<StateKey, DensePoly> states, next;
  states.emplace(StateKey(), DensePoly{0, {1}});

  for (int step = 0; step < n; ++step) {
    if (progress) progress(step, n);
    const std::array<int, 4>& e = x[order[step]];
    for (int s = 0; s < 4; ++s) ++count[e[s]];
    for (int s = 0; s < 4; ++s) {
      if (count[e[s]] == 1) boundary.insert(e[s]);
      else boundary.erase(e[s]);
    }
    // The A-smoothing joins a–b and c–d, the B-smoothing a–d and b–c (a is the
    // incoming under-strand, counter-clockwise order).
    static constexpr int kPairs[2][2][2] = {{{0, 1}, {2, 3}}, {{0, 3}, {1, 2}}};
    static constexpr int kShift[2] = {+1, -1};
    next.clear();
    next.reserve(states.size() * 2);
    for (const auto& [key, poly] : states) {
      for (int sm = 0; sm < 2; ++sm) {
        for (std::size_t k = 0; k + 1 < key.size(); k += 2) {
          partner[key[k]] = key[k + 1];
          partner[key[k + 1]] = key[k];
        }
        int loops = 0;
        for (const auto& pr : kPairs[sm]) {
          const int p = e[pr[0]], q = e[pr[1]];
          if (p == q) { ++loops; continue; }  // an edge from this crossing back to itself
          const int pp = partner[p], qq = partner[q];
          partner[p] = partner[q] = -1;
          if (pp >= 0 && qq >= 0) {
            if (pp == q) { ++loops; continue; }
            partner[pp] = qq;
            partner[qq] = pp;
          } else if (pp >= 0) {
            partner[pp] = q;
            partner[q] = pp;
          } else if (qq >= 0) {
            partner[qq] = p;
            partner[p] = qq;
          } else {
            partner[p] = q;
            partner[q] = p;
          }
        }
        StateKey nk;
        nk.reserve(boundary.size());
        for (int b : boundary)
          if (b < partner[b]) {
            nk.push_back(static_cast<char16_t>(b));
            nk.push_back(static_cast<char16_t>(partner[b]));
          }
        for (int b : boundary) partner[b] = -1;
        for (char16_t k : key) partner[k] = -1;
        for (int s = 0; s < 4; ++s) partner[e[s]] = -1;
        if (!accumulate(next[nk], poly, kShift[sm], loops))
          return Error::runtime("kauffmanBracket(): a coefficient overflows 64 bits; the diagram is too large");
      }
    }
    std::swap(states, next);
  }
  if (states.size() != 1 || !states.begin()->first.empty())
    return Error::internal("kauffmanBracket(): edges left open after the last crossing");
  // Every state has at least one loop: divide the sum by d to normalise the one-loop
  // diagram to 1. With P = d·Q: Q[m+2] = −P[m] − Q[m−2].
  const DensePoly& p = states.begin()->second;
  const int size = static_cast<int>(p.c.size());
  std::vector<long long> q(size + 4, 0);  // q[i] is the coefficient of A^(p.lo + i)
  auto qAt = [&](int i) { return i >= 0 && i < size + 4 ? q[i] : 0LL; };
  for (int m = 0; m + 2 < size; ++m) {
    long long v = 0;
    if (!checkedAdd(-p.c[m], -qAt(m - 2), v)) return Error::runtime("kauffmanBracket(): coefficient overflow");
    q[m + 2] = v;
  }
  for (int m = 0; m < size; ++m)
    if (-static_cast<__int128>(qAt(m + 2)) - qAt(m - 2) != p.c[m])
      return Error::internal("kauffmanBracket(): the state sum is not divisible by the loop value");
  LaurentPolynomial out;
  for (int i = 0; i < size + 4; ++i)
    if (q[i]) out += LaurentPolynomial::monomial(q[i], p.lo + i);
  return out;
}

Result<LaurentPolynomial> jonesPolynomial(const PlanarDiagram& pd, const BracketProgress& progress) {
  auto bracket = kauffmanBracket(pd, progress);
  if (!bracket) return bracket.error();
  // V(t) = (−A³)^(−w) ⟨D⟩, then A = t^(−1/4): A^m becomes t^(−m/4).
  const int w = pd.writhe();
  const bool negate = w % 2 != 0;
  LaurentPolynomial v;
  for (const auto& [m, c] : bracket->terms()) {
    const int e = m - 3 * w;
    if (e % 4 != 0)
      return Error::internal("jonesPolynomial(): exponent of A not a multiple of 4; the diagram is not a knot");
    if (negate && c == LLONG_MIN) return Error::runtime("jonesPolynomial(): a coefficient overflows 64 bits");
    v += LaurentPolynomial::monomial(negate ? -c : c, -e / 4);
  }
  return v;
}

Result<LaurentPolynomial> jonesPolynomial(const GaussCode& code) {
  auto embedding = embedDiagram(code.normalized());
  if (!embedding) return embedding.error();
  return jonesPolynomial(planarDiagramFromPasses(embedding->code.passes(), embedding->sign));
}

}  // namespace knot::core
