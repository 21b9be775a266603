#include "core/codes/signed_code.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>

#include "core/diagram/planar_embedding.hpp"

namespace knot::core {

std::string SignedCode::toString(Notation n) const {
  std::string s;
  for (std::size_t i = 0; i < passes.size(); ++i) s += (i ? " " : "") + formatPass(passes[i], n);
  return s;
}

SignedCode normalizedSignedCode(const std::vector<Pass>& passes, const std::vector<int>& signByLabel) {
  SignedCode out;
  std::vector<int> relabel(signByLabel.size(), 0);
  out.passes.reserve(passes.size());
  for (const Pass& p : passes) {
    int& l = relabel.at(static_cast<std::size_t>(p.label));
    if (l == 0) {
      l = out.crossingCount() + 1;
      out.signs.push_back(signByLabel[p.label] >= 0 ? 1 : -1);
    }
    out.passes.push_back({l, p.over});
  }
  return out;
}

Result<SignedCode> signedCodeOfPD(const PlanarDiagram& pd) {
  auto g = gaussCodeFromPD(pd);
  if (!g) return g.error();
  return SignedCode{g->code.passes(), g->signs};
}

Result<SignedCode> signedCodeOfOpen(const GaussCode& open) {
  if (open.empty()) return SignedCode{};
  const GaussCode code = open.normalized();
  auto embedding = embedDiagram(code);
  if (!embedding) return embedding.error();
  return SignedCode{code.passes(), embedding->sign};
}

PlanarDiagram planarDiagramOf(const SignedCode& code) {
  return planarDiagramFromPasses(code.passes, code.signs);
}

SignedCode mirrored(const SignedCode& code) {
  SignedCode m = code;
  for (int& s : m.signs) s = -s;
  return m;
}

SignedCode connectedSum(const SignedCode& a, const SignedCode& b) {
  SignedCode out = a;
  const int shift = a.crossingCount();
  for (const Pass& p : b.passes) out.passes.push_back({p.label + shift, p.over});
  out.signs.insert(out.signs.end(), b.signs.begin(), b.signs.end());
  return out;
}

SignedCode subCode(const SignedCode& code, std::size_t begin, std::size_t end) {
  const std::size_t m = code.passes.size();
  std::vector<Pass> passes;
  for (std::size_t i = begin; i < end; ++i) passes.push_back(code.passes[i % m]);
  std::vector<int> signByLabel(code.signs.size() + 1, 1);
  for (std::size_t l = 0; l < code.signs.size(); ++l) signByLabel[l + 1] = code.signs[l];
  return normalizedSignedCode(passes, signByLabel);
}

Result<DiagramFaces> diagramFaces(const SignedCode& code) {
  DiagramFaces out;
  const int n = code.crossingCount();
  const int m = 2 * n;
  if (n == 0) return out;
  std::vector<int> overAt(n, -1), underAt(n, -1);
  for (int i = 0; i < m; ++i) (code.passes[i].over ? overAt : underAt)[code.passes[i].label - 1] = i;
  out.slotDart.resize(n);
  std::vector<int> cornerOfDart(2 * m, -1);
  for (int c = 0; c < n; ++c) {
    const int u = underAt[c], o = overAt[c];
    const int underIn = 2 * ((u + m - 1) % m) + 1, underOut = 2 * u;
    const int overIn = 2 * ((o + m - 1) % m) + 1, overOut = 2 * o;
    // Counter-clockwise from the incoming under-strand: a positive crossing's over-strand
    // runs d → b (b is where it leaves), a negative one's b → d.
    out.slotDart[c] = code.signs[c] > 0 ? std::array<int, 4>{underIn, overOut, underOut, overIn}
                                        : std::array<int, 4>{underIn, overIn, underOut, overOut};
    for (int s = 0; s < 4; ++s) cornerOfDart[out.slotDart[c][s]] = 4 * c + s;
  }
  out.faceOfCorner.assign(4 * n, -1);
  for (int start = 0; start < 4 * n; ++start) {
    if (out.faceOfCorner[start] >= 0) continue;
    const int f = static_cast<int>(out.faces.size());
    out.faces.emplace_back();
    for (int corner = start; out.faceOfCorner[corner] < 0;) {
      out.faceOfCorner[corner] = f;
      out.faces.back().push_back(corner);
      const int c = corner / 4, s = corner % 4;
      corner = cornerOfDart[out.slotDart[c][(s + 1) % 4] ^ 1];
    }
  }
  if (static_cast<int>(out.faces.size()) != n + 2)
    return Error::input("the crossing signs give no planar diagram: " + std::to_string(out.faces.size()) +
                        " faces where a diagram on the sphere with " + std::to_string(n) + " crossings has " +
                        std::to_string(n + 2));
  // Checkerboard colouring: the two faces at either side of an edge differ.
  out.colour.assign(out.faces.size(), -1);
  std::vector<std::vector<int>> neighbours(out.faces.size());
  for (int c = 0; c < n; ++c)
    for (int s = 0; s < 4; ++s) {
      const int f = out.face(c, s), g = out.face(c, s + 1);
      neighbours[f].push_back(g);
      neighbours[g].push_back(f);
    }
  std::vector<int> queue = {out.face(0, 0)};
  out.colour[queue[0]] = 0;
  for (std::size_t q = 0; q < queue.size(); ++q)
    for (int g : neighbours[queue[q]]) {
      if (out.colour[g] < 0) {
        out.colour[g] = 1 - out.colour[queue[q]];
        queue.push_back(g);
      } else if (out.colour[g] == out.colour[queue[q]]) {
        return Error::internal(
            "diagramFaces(): the faces of a planar diagram have no checkerboard colouring");
      }
    }
  return out;
}

std::string canonicalKey(const SignedCode& code, bool signs) {
  const std::size_t m = code.passes.size();
  std::vector<int> best, key;
  std::vector<int> relabel(code.signs.size() + 1);
  for (int swap = 0; swap < 2; ++swap)
    for (int reverse = 0; reverse < 2; ++reverse)
      for (std::size_t r = 0; r < m; ++r) {
        key.clear();
        std::fill(relabel.begin(), relabel.end(), 0);
        int next = 0;
        for (std::size_t i = 0; i < m; ++i) {
          const Pass& p = code.passes[reverse ? (r + m - i) % m : (r + i) % m];
          int& l = relabel[p.label];
          const bool first = l == 0;
          if (first) l = ++next;
          const bool over = p.over != (swap == 1);
          // Label, over/under and, at the first pass of a crossing, its sign.
          key.push_back(l * 4 + (over ? 2 : 0) + (signs && first && code.signs[p.label - 1] > 0 ? 1 : 0));
        }
        if (best.empty() || key < best) best = key;
      }
  std::string s;
  for (int x : best) s += std::to_string(x) + ",";
  return (signs ? "s:" : "c:") + s;
}

namespace {

// The cut points of a closed code are the places before each pass (cut point i before
// pass i). Two are equivalent when the stretch between them holds both passes of each of
// its labels (a closed stretch; its complement is closed too). The classes are a
// non-crossing partition of the circle: stretches of two classes never interleave, or
// both would be one class.

// Class ids of the cut points, hashed: X(i), the XOR of a hash of the label of each pass
// before i, is equal at equivalent points, and almost surely only there (diagramRegions
// checks its answer).
std::vector<int> hashedCutClasses(const SignedCode& code, std::uint64_t seed) {
  const std::size_t m = code.passes.size();
  auto hash = [seed](std::uint64_t x) {  // SplitMix64's finaliser
    x += seed + 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
  };
  std::vector<std::pair<std::uint64_t, std::size_t>> x(m);
  std::uint64_t prefix = 0;
  for (std::size_t i = 0; i < m; ++i) {
    x[i] = {prefix, i};
    prefix ^= hash(static_cast<std::uint64_t>(code.passes[i].label));
  }
  std::sort(x.begin(), x.end());
  std::vector<int> out(m);
  int id = -1;
  for (std::size_t k = 0; k < m; ++k) {
    if (k == 0 || x[k].first != x[k - 1].first) ++id;
    out[x[k].second] = id;
  }
  return out;
}

// The same, exactly, in O(m²): from each point, the points a closed stretch reaches.
std::vector<int> exactCutClasses(const SignedCode& code) {
  const std::size_t m = code.passes.size();
  std::vector<int> out(m, -1);
  std::vector<char> open(code.signs.size() + 1, 0);
  int id = 0;
  for (std::size_t b = 0; b < m; ++b) {
    if (out[b] >= 0) continue;
    out[b] = id;
    std::fill(open.begin(), open.end(), 0);
    int unmatched = 0;
    for (std::size_t len = 1; b + len < m; ++len) {
      const int l = code.passes[b + len - 1].label;
      open[l] ^= 1;
      unmatched += open[l] ? 1 : -1;
      if (unmatched == 0) out[b + len] = id;
    }
    ++id;
  }
  return out;
}

// The region of each pass: the passes no closed stretch separates, found by sweeping the
// cut points with a stack of the classes whose stretches enclose the sweep. Empty if the
// classes are not those of the code (they cross, or a region is not closed).
std::vector<int> diagramRegions(const SignedCode& code, const std::vector<int>& cls) {
  const std::size_t m = code.passes.size();
  std::vector<int> size(m, 0), seen(m, 0);
  for (int c : cls) ++size[c];
  std::vector<std::pair<int, int>> stack = {{-1, 0}};  // (class, region); the outer region
  std::vector<int> region(m);
  int regions = 1;
  for (std::size_t k = 0; k < m; ++k) {
    const int c = cls[k];
    if (size[c] >= 2) {
      const int n = ++seen[c];
      if (n > 1 && stack.back().first != c) return {};  // crossing classes
      if (n == 1)
        stack.push_back({c, regions++});  // the first of its stretches
      else if (n < size[c])
        stack.back().second = regions++;  // the next one
      else
        stack.pop_back();  // the last one ends here
    }
    region[k] = stack.back().second;
  }
  // Each region holds both passes of each of its labels.
  std::vector<int> regionOfLabel(code.signs.size() + 1, -1);
  for (std::size_t k = 0; k < m; ++k) {
    int& r = regionOfLabel[code.passes[k].label];
    if (r < 0)
      r = region[k];
    else if (r != region[k])
      return {};
  }
  return region;
}

}  // namespace

std::vector<SignedCode> diagramFactors(const SignedCode& code) {
  const std::size_t m = code.passes.size();
  if (m == 0) return {};
  std::vector<int> region;
  for (std::uint64_t seed = 0; seed < 3 && region.empty(); ++seed)
    region = diagramRegions(code, hashedCutClasses(code, seed));
  if (region.empty()) region = diagramRegions(code, exactCutClasses(code));
  if (region.empty()) return {code};  // not a closed code's classes: cannot happen
  // The factors in the order of their first passes, each read from there.
  std::vector<int> order(m, -1);
  int factors = 0;
  for (int r : region)
    if (order[r] < 0) order[r] = factors++;
  if (factors == 1) return {code};
  std::vector<std::vector<Pass>> passes(factors);
  for (std::size_t k = 0; k < m; ++k) passes[order[region[k]]].push_back(code.passes[k]);
  std::vector<int> signByLabel(code.signs.size() + 1, 1);
  for (std::size_t l = 0; l < code.signs.size(); ++l) signByLabel[l + 1] = code.signs[l];
  std::vector<SignedCode> out;
  for (const std::vector<Pass>& p : passes) out.push_back(normalizedSignedCode(p, signByLabel));
  return out;
}

}  // namespace knot::core
