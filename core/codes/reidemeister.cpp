#include "core/codes/reidemeister.hpp"

#include <algorithm>
#include <deque>

namespace knot::core {

namespace {

// A triangular face where a Reidemeister III move applies: its three edges, one of
// which passes over (and one under) both of its crossings.
struct Triangle {
  std::array<int, 3> edges;
  std::array<int, 3> crossings;  // labels, sorted
};

int edgeOf(const DiagramFaces& f, int corner) { return f.slotDart[corner / 4][(corner % 4 + 1) % 4] >> 1; }

std::vector<Triangle> triangles(const SignedCode& code, const DiagramFaces& faces) {
  const int m = static_cast<int>(code.passes.size());
  std::vector<Triangle> out;
  for (const std::vector<int>& face : faces.faces) {
    if (face.size() != 3) continue;
    Triangle t;
    bool straight = false;  // some edge over (or under) at both ends
    for (int k = 0; k < 3; ++k) {
      t.crossings[k] = face[k] / 4 + 1;
      t.edges[k] = edgeOf(faces, face[k]);
      const int e = t.edges[k];
      straight = straight || code.passes[e].over == code.passes[(e + 1) % m].over;
    }
    std::sort(t.crossings.begin(), t.crossings.end());
    if (!straight || t.crossings[0] == t.crossings[1] || t.crossings[1] == t.crossings[2]) continue;
    out.push_back(t);
  }
  return out;
}

// Reidemeister III on a triangle: along each of its edges the two passes change places;
// every crossing keeps its strands, its over-strand and its sign. Labels are kept.
SignedCode moveIII(const SignedCode& code, const Triangle& t) {
  SignedCode out = code;
  const int m = static_cast<int>(code.passes.size());
  for (int e : t.edges) std::swap(out.passes[e], out.passes[(e + 1) % m]);
  return out;
}

// True if `code` has a kink or a bigon.
bool reducible(const SignedCode& code, double& work) {
  work += 12.0 * code.passes.size();
  if (findKink(code) >= 0) return true;
  auto faces = diagramFaces(code);
  return faces && !findBigon(code, faces.value()).empty();
}

}  // namespace

int findKink(const SignedCode& code) {
  const int m = static_cast<int>(code.passes.size());
  for (int i = 0; i < m; ++i)
    if (code.passes[i].label == code.passes[(i + 1) % m].label) return i;
  return -1;
}

SignedCode removeKinks(const SignedCode& code, int& removed) {
  // A stack of the passes kept so far: a pass of the label on top cancels it (a kink,
  // perhaps one that earlier removals made); then the two ends, which meet around the
  // circle.
  std::deque<Pass> kept;
  removed = 0;
  for (const Pass& p : code.passes) {
    if (!kept.empty() && kept.back().label == p.label) {
      kept.pop_back();
      ++removed;
    } else {
      kept.push_back(p);
    }
  }
  while (kept.size() >= 2 && kept.front().label == kept.back().label) {
    kept.pop_front();
    kept.pop_back();
    ++removed;
  }
  std::vector<int> signByLabel(code.signs.size() + 1, 1);
  for (std::size_t l = 0; l < code.signs.size(); ++l) signByLabel[l + 1] = code.signs[l];
  return normalizedSignedCode(std::vector<Pass>(kept.begin(), kept.end()), signByLabel);
}

std::vector<int> findBigon(const SignedCode& code, const DiagramFaces& faces) {
  const int m = static_cast<int>(code.passes.size());
  for (const std::vector<int>& face : faces.faces) {
    if (face.size() != 2 || face[0] / 4 == face[1] / 4) continue;
    int e1 = edgeOf(faces, face[0]), e2 = edgeOf(faces, face[1]);
    if (code.passes[e1].over != code.passes[(e1 + 1) % m].over) continue;  // an alternating bigon
    if (!code.passes[e1].over) std::swap(e1, e2);
    return {e1, e2};
  }
  return {};
}

SignedCode removePasses(const SignedCode& code, const std::vector<int>& indices) {
  std::vector<char> drop(code.passes.size(), 0);
  for (int i : indices) drop[i] = 1;
  std::vector<Pass> kept;
  for (std::size_t i = 0; i < code.passes.size(); ++i)
    if (!drop[i]) kept.push_back(code.passes[i]);
  std::vector<int> signByLabel(code.signs.size() + 1, 1);
  for (std::size_t l = 0; l < code.signs.size(); ++l) signByLabel[l + 1] = code.signs[l];
  return normalizedSignedCode(kept, signByLabel);
}

Simplification simplify(const SignedCode& code, const SimplifyOptions& options) {
  Simplification s;
  s.code = code;
  double work = 0;
  while (!s.code.empty()) {
    if (work > options.budget) {
      s.budgetReached = true;
      break;
    }
    const int m = static_cast<int>(s.code.passes.size());
    work += m;
    if (findKink(s.code) >= 0) {
      int removed = 0;
      s.code = removeKinks(s.code, removed);
      s.moveI += removed;
      continue;
    }
    auto faces = diagramFaces(s.code);
    if (!faces) break;  // not a planar diagram: nothing more is safe
    work += 12.0 * m;
    if (const std::vector<int> b = findBigon(s.code, faces.value()); !b.empty()) {
      s.code = removePasses(s.code, {b[0], (b[0] + 1) % m, b[1], (b[1] + 1) % m});
      ++s.moveII;
      continue;
    }
    if (!options.moveIII) break;
    if (work > options.budget) {
      s.budgetReached = true;
      break;
    }
    // One III move after which a I or II move applies; else two in a row.
    bool moved = false;
    const std::vector<Triangle> first = triangles(s.code, faces.value());
    for (const Triangle& t : first) {
      if (work > options.budget) break;
      SignedCode next = moveIII(s.code, t);
      if (reducible(next, work)) {
        s.code = std::move(next);
        ++s.moveIII;
        moved = true;
        break;
      }
    }
    if (!moved && s.code.crossingCount() <= 40) {
      for (std::size_t a = 0; a < first.size() && !moved; ++a) {
        const SignedCode once = moveIII(s.code, first[a]);
        auto onceFaces = diagramFaces(once);
        if (!onceFaces) continue;
        for (const Triangle& t : triangles(once, onceFaces.value())) {
          if (t.crossings == first[a].crossings) continue;  // that would undo the first move
          SignedCode next = moveIII(once, t);
          if (reducible(next, work)) {
            s.code = std::move(next);
            s.moveIII += 2;
            moved = true;
            break;
          }
        }
        if (work > options.budget) break;
      }
    }
    if (!moved) {
      s.budgetReached = work > options.budget;
      break;
    }
  }
  // Relabel by first appearance (III moves keep labels).
  s.code = removePasses(s.code, {});
  return s;
}

}  // namespace knot::core
