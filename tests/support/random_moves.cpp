#include "support/random_moves.hpp"

#include <stdexcept>
#include <vector>

#include "core/codes/pd_code.hpp"

namespace knot::test {

namespace {

using core::Pass;
using core::SignedCode;

// The sign of every label (index = label) of a code, for normalizedSignedCode.
std::vector<int> signsByLabel(const SignedCode& code, int extra) {
  std::vector<int> s(code.signs.size() + 1 + extra, 1);
  for (std::size_t l = 0; l < code.signs.size(); ++l) s[l + 1] = code.signs[l];
  return s;
}

SignedCode checked(const SignedCode& code, const char* what) {
  if (auto faces = core::diagramFaces(code); !faces)
    throw std::logic_error(std::string(what) + " made no planar diagram: " + faces.error().message);
  return code;
}

}  // namespace

SignedCode signedCodeOfPD(const std::string& text) {
  auto pd = core::parsePDCode(text);
  if (!pd) throw std::logic_error("signedCodeOfPD(): " + text + ": " + pd.error().message);
  auto code = core::signedCodeOfPD(pd.value());
  if (!code) throw std::logic_error("signedCodeOfPD(): " + text + ": " + code.error().message);
  return code.value();
}

SignedCode addRandomKink(const SignedCode& code, SplitMix64& rng) {
  const int a = code.crossingCount() + 1;
  const bool overFirst = rng.below(2) == 0;
  std::vector<Pass> passes = code.passes;
  const std::size_t at = rng.below(passes.size() + 1);
  passes.insert(passes.begin() + static_cast<long>(at), {Pass{a, overFirst}, Pass{a, !overFirst}});
  std::vector<int> signs = signsByLabel(code, 1);
  signs[a] = rng.below(2) == 0 ? 1 : -1;
  return checked(core::normalizedSignedCode(passes, signs), "a kink");
}

SignedCode addRandomPoke(const SignedCode& code, SplitMix64& rng) {
  auto faces = core::diagramFaces(code);
  if (!faces || code.empty()) throw std::logic_error("addRandomPoke(): needs a planar code with a crossing");
  std::vector<const std::vector<int>*> wide;
  for (const auto& f : faces->faces)
    if (f.size() >= 2) wide.push_back(&f);
  const std::vector<int>& face = *wide[rng.below(wide.size())];
  const std::size_t i = rng.below(face.size());
  std::size_t j = rng.below(face.size() - 1);
  if (j >= i) ++j;
  // The walk leaves corner (c, s) along the dart at slot s+1, the face on its right: an
  // edge walked from its start (an even dart) has the face on its right (side −1), one
  // walked from its end on its left (side +1).
  auto dartOf = [&](int corner) { return faces->slotDart[corner / 4][(corner % 4 + 1) % 4]; };
  const int d1 = dartOf(face[i]), d2 = dartOf(face[j]);
  const int e1 = d1 >> 1, e2 = d2 >> 1;
  const int side1 = (d1 & 1) ? 1 : -1, side2 = (d2 & 1) ? 1 : -1;
  // Edge 1 pushed across edge 2 inside the face: along edge 1 the new crossings a then b,
  // both over (or both under); along edge 2 in the reverse order when the face lies on
  // the same side of both edges. Crossing a's sign is side2 for an over push, b's the
  // opposite. (Draw edge 2 running east with the face to its north, side2 = +1: the finger
  // from edge 1 comes down through edge 2 at a and goes back up at b; at a the over-strand
  // runs south and the under-strand east, over × under = (0,−1) × (1,0) = +1 > 0, a
  // positive crossing. Reversing edge 2 reverses the sign, reversing edge 1 the order
  // along edge 2, and an under push every sign.)
  const bool over = rng.below(2) == 0;
  const int a = code.crossingCount() + 1, b = a + 1;
  std::vector<int> signs = signsByLabel(code, 2);
  signs[a] = over ? side2 : -side2;
  signs[b] = -signs[a];
  const std::vector<Pass> along1 = {{a, over}, {b, over}};
  const std::vector<Pass> along2 =
      side1 == side2 ? std::vector<Pass>{{b, !over}, {a, !over}} : std::vector<Pass>{{a, !over}, {b, !over}};
  std::vector<Pass> passes = code.passes;
  // Edge e lies between passes e and e+1: insert at e+1, the later edge first.
  const bool firstLater = e1 > e2;
  const int later = firstLater ? e1 : e2, earlier = firstLater ? e2 : e1;
  const std::vector<Pass>& atLater = firstLater ? along1 : along2;
  const std::vector<Pass>& atEarlier = firstLater ? along2 : along1;
  passes.insert(passes.begin() + later + 1, atLater.begin(), atLater.end());
  passes.insert(passes.begin() + earlier + 1, atEarlier.begin(), atEarlier.end());
  return checked(core::normalizedSignedCode(passes, signs), "a poke");
}

SignedCode addRandomMoveIII(const SignedCode& code, SplitMix64& rng) {
  auto faces = core::diagramFaces(code);
  if (!faces) return code;
  const int m = static_cast<int>(code.passes.size());
  std::vector<std::vector<int>> edges;  // of the triangles where a III move applies
  for (const auto& f : faces->faces) {
    if (f.size() != 3 || f[0] / 4 == f[1] / 4 || f[1] / 4 == f[2] / 4 || f[0] / 4 == f[2] / 4) continue;
    std::vector<int> e;
    bool straight = false;
    for (int corner : f) {
      e.push_back(faces->slotDart[corner / 4][(corner % 4 + 1) % 4] >> 1);
      straight = straight || code.passes[e.back()].over == code.passes[(e.back() + 1) % m].over;
    }
    if (straight) edges.push_back(e);
  }
  if (edges.empty()) return code;
  SignedCode out = code;
  for (int e : edges[rng.below(edges.size())]) std::swap(out.passes[e], out.passes[(e + 1) % m]);
  out = core::normalizedSignedCode(out.passes, signsByLabel(out, 0));
  return checked(out, "a III move");
}

SignedCode addRandomMoves(const SignedCode& code, int kinks, int pokes, std::uint64_t seed, int moveIII) {
  SplitMix64 rng(seed);
  SignedCode out = code;
  while (kinks > 0 || pokes > 0) {
    const bool kink =
        pokes == 0 || out.empty() || (kinks > 0 && rng.below(kinks + pokes) < std::size_t(kinks));
    if (kink) {
      out = addRandomKink(out, rng);
      --kinks;
    } else {
      out = addRandomPoke(out, rng);
      --pokes;
    }
  }
  for (int k = 0; k < moveIII; ++k) out = addRandomMoveIII(out, rng);
  return out;
}

}  // namespace knot::test
