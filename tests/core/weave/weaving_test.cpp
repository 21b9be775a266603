#include "core/weave/weaving.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <set>

#include "core/codes/catalog.hpp"
#include "core/codes/gauss_parser.hpp"
#include "support/random_knots.hpp"
#include "test_support.hpp"

using namespace knot::core;

namespace {

GaussCode code(const char* s) {
  auto r = parseGaussCode(s);
  EXPECT_TRUE(r.ok()) << s << ": " << (r.ok() ? "" : r.error().message);
  return r.ok() ? r.value() : GaussCode();
}

std::string passesString(const std::vector<Pass>& p) {
  std::string s;
  for (const Pass& x : p) s += (s.empty() ? "" : " ") + formatPass(x, Notation::Paper);
  return s;
}

using Seqs = std::vector<std::vector<int>>;

// A seeded random realizable open code with minCrossings to minCrossings + 15 crossings.
GaussCode randomRealizableCode(std::uint32_t seed, int minCrossings = 1) {
  return knot::test::randomKnot(minCrossings + static_cast<int>(seed % 16), seed).code;
}

// Independent formulation of WEAVE (paper §5.2's characterisation): from the right end,
// crossings leave in decreasing order of their second pass, whose sign is the one compared;
// from the left, in increasing order of their first pass. A crossing is weft iff its sign
// differs from the next one's; runs of weft crossings are the weaving sequences; the last
// crossing is warp.
Seqs referenceSequences(const GaussCode& g, WeaveEnd end) {
  const GaussCode c = g.normalized();
  std::vector<Pass> order;
  std::set<int> seen;
  for (std::size_t n = 0; n < c.size(); ++n) {
    const Pass& p = end == WeaveEnd::Right ? c[c.size() - 1 - n] : c[n];
    if (seen.insert(p.label).second) order.push_back(p);
  }
  Seqs out;
  bool run = false;
  for (std::size_t t = 0; t + 1 < order.size(); ++t) {
    if (order[t].over != order[t + 1].over) {
      if (!run) out.emplace_back();
      out.back().push_back(order[t].label);
      run = true;
    } else {
      run = false;
    }
  }
  return out;
}

}  // namespace

// Paper §5.3, worked example: the double-coin code from the right end.
TEST(Weave, DoubleCoinFromTheRight) {
  const WeaveResult r = weave(code("1+ 2- 3+ 4- 5+ 6- 2+ 7- 4+ 8- 6+ 1- 7+ 3- 8+ 5-"), WeaveEnd::Right);
  EXPECT_EQ(r.sequences, (Seqs{{5, 8, 3, 7, 1}}));
  EXPECT_EQ(r.regrasps(), 1);
  EXPECT_EQ(r.weft, (std::vector<int>{5, 8, 3, 7, 1}));
  EXPECT_EQ(r.warp, (std::vector<int>{6, 4, 2}));
  EXPECT_EQ(passesString(r.warpCheck.code), "2- 4- 6- 2+ 4+ 6+");
  EXPECT_TRUE(r.warpCheck.fromStart);
  EXPECT_TRUE(r.warpCheck.passes());
  EXPECT_EQ(r.lemma16, Lemma16::Holds);
  EXPECT_EQ(r.roles[4], CrossingRole::Weft);
  EXPECT_EQ(r.roles[5], CrossingRole::Warp);
  // Theorem 19 with k = 8, m = 1.
  EXPECT_EQ(r.segmentBound(), 17);
  EXPECT_EQ(r.fingerCount(), 18);
  EXPECT_EQ(r.fingerBound(), 46);
  EXPECT_EQ(r.alignedSegmentBound(), 15);
  ASSERT_EQ(r.steps.size(), 8u);
  EXPECT_TRUE(r.steps.back().last);
  EXPECT_EQ(r.steps.back().label, 2);
}

// Paper §5.3: the overhand knot has one weaving sequence, its last two crossings; the
// first crossing is a Reidemeister I twist.
TEST(Weave, OverhandLastTwoCrossings) {
  const GaussCode g = code("1+ 2- 3+ 1- 2+ 3-");
  const WeaveResult r = weave(g, WeaveEnd::Right);
  EXPECT_EQ(r.sequences, (Seqs{{g[5].label, g[4].label}}));
  EXPECT_EQ(r.sequences, (Seqs{{3, 2}}));
  EXPECT_EQ(r.regrasps(), 1);
  EXPECT_EQ(r.warp, (std::vector<int>{1}));
  // The warp left is the twist 1+ 1-: Lemma 20 fails for label 1, which is a kink.
  EXPECT_EQ(passesString(r.warpCheck.code), "1+ 1-");
  EXPECT_FALSE(r.warpCheck.passes());
  EXPECT_EQ(r.warpCheck.kinks, (std::vector<int>{1}));
  EXPECT_EQ(r.warpCheck.twist, 1);
  EXPECT_TRUE(r.warpCheck.layable());
  EXPECT_EQ(r.lemma16, Lemma16::Holds);
}

// Paper §5.3: the figure-eight code has one weaving sequence of its last three crossings.
TEST(Weave, FigureEightLastThreeCrossings) {
  const GaussCode g = code("1+ 2- 3+ 4- 2+ 1- 4+ 3-");
  const WeaveResult r = weave(g, WeaveEnd::Right);
  EXPECT_EQ(r.sequences, (Seqs{{g[7].label, g[6].label, g[5].label}}));
  EXPECT_EQ(r.sequences, (Seqs{{3, 4, 1}}));
  EXPECT_EQ(r.regrasps(), 1);
  EXPECT_EQ(passesString(r.warpCheck.code), "2- 2+");
  EXPECT_TRUE(r.warpCheck.passes());
  EXPECT_EQ(r.lemma16, Lemma16::Holds);
}

// Paper §5.3: the unknotted 1+ 2- 3+ 4- 4+ 3- 2+ 1- still contains one weaving sequence.
TEST(Weave, UnknotStillHasOneSequence) {
  const WeaveResult r = weave(code("1+ 2- 3+ 4- 4+ 3- 2+ 1-"), WeaveEnd::Right);
  EXPECT_EQ(r.sequences, (Seqs{{1, 2, 3}}));
  EXPECT_EQ(r.regrasps(), 1);
  EXPECT_EQ(r.warp, (std::vector<int>{4}));
  const WeaveResult l = weave(code("1+ 2- 3+ 4- 4+ 3- 2+ 1-"), WeaveEnd::Left);
  EXPECT_EQ(l.sequences, (Seqs{{1, 2, 3}}));
}

// Step 3's same-label case: at the end "3+ 4- 4+" the crossing 4+ is compared with 3+,
// the first pass of a different label, not with its own 4-.
TEST(Weave, SameLabelComparesWithFirstDifferentLabel) {
  const WeaveResult r = weave(code("1- 2+ 3- 1+ 2- 3+ 4- 4+"), WeaveEnd::Right);
  EXPECT_EQ(r.steps[0].label, 4);
  EXPECT_EQ(r.steps[0].role, CrossingRole::Warp);
  EXPECT_EQ(r.sequences, (Seqs{{3, 2}}));
  EXPECT_EQ(r.warp, (std::vector<int>{4, 1}));
  // From the left the kink sits at the far end and the trefoil part weaves.
  const WeaveResult l = weave(code("4- 4+ 1- 2+ 3- 1+ 2- 3+"), WeaveEnd::Left);
  EXPECT_EQ(l.steps[0].role, CrossingRole::Warp);
  EXPECT_EQ(l.sequences, (Seqs{{2, 3}}));
}

// Lemma 17 holds for labels, but the stretch of string through a sequence may still cross
// itself: 6_1's right-end sequence 5 6 3 4 1 runs 1+ 5- 6+ 4- 3+ 6- 5+.
TEST(Weave, StretchOfASequenceMayCrossItself) {
  const GaussCode g = code("1- 2+ 3- 4+ 2- 1+ 5- 6+ 4- 3+ 6- 5+");
  const WeaveResult r = weave(g, WeaveEnd::Right);
  EXPECT_EQ(r.sequences, (Seqs{{5, 6, 3, 4, 1}}));
  EXPECT_EQ(r.straight, (std::vector<bool>{false}));
  EXPECT_TRUE(stretchIsSimple(g, {5, 6, 3, 4}, WeaveEnd::Right));
  EXPECT_FALSE(stretchIsSimple(g, {5, 6, 3, 4, 1}, WeaveEnd::Right));
  const WeaveResult dc = weave(code("1+ 2- 3+ 4- 5+ 6- 2+ 7- 4+ 8- 6+ 1- 7+ 3- 8+ 5-"), WeaveEnd::Right);
  EXPECT_EQ(dc.straight, (std::vector<bool>{true}));
}

// Paper §2.2's three overhand knots in a row: one weaving sequence per knot unit.
TEST(Weave, ThreeOverhandsNeedThreeRegrasps) {
  const WeaveResult r =
      weave(code("1+ 2- 3+ 1- 2+ 3- 4+ 5- 6+ 4- 5+ 6- 7+ 8- 9+ 7- 8+ 9-"), WeaveEnd::Right);
  EXPECT_EQ(r.sequences, (Seqs{{9, 8}, {6, 5}, {3, 2}}));
  EXPECT_EQ(r.regrasps(), 3);
  EXPECT_EQ(r.warp, (std::vector<int>{7, 4, 1}));
  EXPECT_EQ(r.lemma16, Lemma16::NotApplicable);
  EXPECT_EQ(r.segmentBound(), 2 * 9 - 1 + 2 * 3);
}

TEST(Weave, LabelsAreInTheNormalisedNumbering) {
  const WeaveResult r = weave(code("7+ 3- 9+ 7- 3+ 9-"), WeaveEnd::Right);
  EXPECT_EQ(r.code.toString(), "1+ 2- 3+ 1- 2+ 3-");
  EXPECT_EQ(r.sequences, (Seqs{{3, 2}}));
}

TEST(Weave, SingleCrossingAndDescendingCodesHaveNoSequence) {
  const WeaveResult one = weave(code("1- 1+"), WeaveEnd::Right);
  EXPECT_EQ(one.regrasps(), 0);
  EXPECT_EQ(one.warp, (std::vector<int>{1}));
  EXPECT_TRUE(one.warpCheck.passes());
  // Every crossing first met under: an ascending diagram, all warp.
  const WeaveResult asc = weave(code("1- 2- 3- 1+ 2+ 3+"), WeaveEnd::Right);
  EXPECT_EQ(asc.regrasps(), 0);
  EXPECT_TRUE(asc.warpCheck.passes());
  EXPECT_EQ(asc.lemma16, Lemma16::NotApplicable);
}

TEST(WarpCheck, ReadsFromTheLayingEnd) {
  const std::vector<Pass> p = code("2- 4- 6- 2+ 4+ 6+").passes();
  EXPECT_TRUE(checkWarp(p, true).passes());
  const WarpCheck back = checkWarp(p, false);
  EXPECT_EQ(back.violations, (std::vector<int>{2, 4, 6}));
  EXPECT_TRUE(back.kinks.empty());
  EXPECT_EQ(back.twist, 6);  // 6+ ... 6- closes first read from the end
  EXPECT_FALSE(back.layable());
  // Nested twists 1+ 2+ 2- 1- reduce away by Reidemeister I moves.
  const WarpCheck nested = checkWarp(code("1+ 2+ 2- 1-").passes(), true);
  EXPECT_EQ(nested.violations, (std::vector<int>{1, 2}));
  EXPECT_EQ(nested.kinks, (std::vector<int>{1, 2}));
  EXPECT_TRUE(nested.layable());
  // Only the first twist is exempt: in 1+ 2+ 3- 1- 2- 3+ label 2 is neither.
  const WarpCheck twist = checkWarp(code("1+ 2+ 3- 1- 2- 3+").passes(), true);
  EXPECT_EQ(twist.violations, (std::vector<int>{1, 2}));
  EXPECT_EQ(twist.twist, 1);
  EXPECT_FALSE(twist.layable());
  EXPECT_TRUE(checkWarp({}, true).passes());
  EXPECT_EQ(checkWarp({}, true).twist, 0);
}

// The better end: the double coin's left end also gives one sequence, but its warp
// 6- 7- 8- 6+ 7+ 8+, laid from the right end, meets the over passes first. It is still
// monotone (ascending from the left), so Lemma 16 holds: removing the weft unties it.
TEST(Weave, BestEndPrefersALayableWarp) {
  const GaussCode g = code("1+ 2- 3+ 4- 5+ 6- 2+ 7- 4+ 8- 6+ 1- 7+ 3- 8+ 5-");
  const WeaveResult l = weave(g, WeaveEnd::Left);
  EXPECT_EQ(l.sequences, (Seqs{{1, 2, 3, 4, 5}}));
  EXPECT_EQ(passesString(l.warpCheck.code), "6- 7- 8- 6+ 7+ 8+");
  EXPECT_FALSE(l.warpCheck.fromStart);
  EXPECT_FALSE(l.warpCheck.layable());
  EXPECT_EQ(l.lemma16, Lemma16::Holds);
  EXPECT_EQ(weaveBest(g).end, WeaveEnd::Right);
  // Three overhands: m = 3 from either end, the right end wins the tie.
  EXPECT_EQ(weaveBest(code("1+ 2- 3+ 1- 2+ 3- 4+ 5- 6+ 4- 5+ 6- 7+ 8- 9+ 7- 8+ 9-")).end, WeaveEnd::Right);
  // A kink at the right end costs nothing from the left.
  const WeaveResult b = weaveBest(code("1+ 2- 3+ 1- 2+ 3- 4+ 5- 6+ 4- 5+ 6-"));
  EXPECT_EQ(b.regrasps(), 2);
}

TEST(Weave, BestCutOfClosedCodes) {
  for (const CatalogEntry& e : builtinCatalog()) {
    auto parsed = parseKnotCode(e.code);
    ASSERT_TRUE(parsed.ok()) << e.name;
    const ClosedGaussCode closed = parsed->closed ? *parsed->closed : parsed->open.closure();
    const CutWeave best = weaveBestCut(closed);
    ASSERT_LT(best.cut, closed.size()) << e.name;
    EXPECT_EQ(best.result.code, closed.cut(best.cut)) << e.name;
    const WeaveResult at = weaveBest(closed.cut(best.cut));
    EXPECT_EQ(at.sequences, best.result.sequences) << e.name;
    for (std::size_t c = 0; c < closed.size(); ++c)
      EXPECT_FALSE(betterWeave(weaveBest(closed.cut(c)), best.result)) << e.name << " cut " << c;
    EXPECT_GE(best.result.regrasps(), 1) << e.name;  // every catalog knot is knotted
  }
}

// Paper §5.7: "Applying Algorithm 4, all the listed knots can be tied with one re-grasp."
TEST(Weave, PaperListedKnotsNeedOneRegrasp) {
  const auto table = knot::test::sharedKnotTable();
  if (table.empty()) GTEST_SKIP() << "shared knot table absent";
  const std::set<std::string> listed = {"4_1", "7_1", "8_2", "8_5", "8_10", "9_31", "9_32"};
  int found = 0;
  for (const auto& row : table) {
    if (!listed.count(row.at("name"))) continue;
    ++found;
    auto g = parseGaussCode(row.at("open_string_gauss"));
    ASSERT_TRUE(g.ok()) << row.at("name");
    const CutWeave best = weaveBestCut(g->closure());
    EXPECT_EQ(best.result.regrasps(), 1) << row.at("name");
  }
  EXPECT_EQ(found, static_cast<int>(listed.size()));
}

// Property tests on random realizable codes.
TEST(WeaveProperty, MatchesTheIndependentFormulation) {
  for (std::uint32_t seed = 1; seed <= 400; ++seed) {
    const GaussCode g = randomRealizableCode(seed);
    for (WeaveEnd end : {WeaveEnd::Left, WeaveEnd::Right})
      EXPECT_EQ(weave(g, end).sequences, referenceSequences(g, end)) << g.toString();
  }
}

TEST(WeaveProperty, SequencesPartitionTheWeftCrossings) {
  for (std::uint32_t seed = 1; seed <= 400; ++seed) {
    const GaussCode g = randomRealizableCode(seed);
    for (WeaveEnd end : {WeaveEnd::Left, WeaveEnd::Right}) {
      const WeaveResult r = weave(g, end);
      const int k = g.crossingCount();
      std::vector<int> fromSeqs;
      for (const auto& s : r.sequences) {
        EXPECT_FALSE(s.empty());
        // Lemma 17: each label at most once in a sequence.
        EXPECT_EQ(std::set<int>(s.begin(), s.end()).size(), s.size()) << g.toString();
        fromSeqs.insert(fromSeqs.end(), s.begin(), s.end());
      }
      EXPECT_EQ(fromSeqs, r.weft) << g.toString();
      EXPECT_EQ(r.straight.size(), r.sequences.size());
      std::set<int> all(r.weft.begin(), r.weft.end());
      for (int w : r.warp) EXPECT_TRUE(all.insert(w).second) << "label " << w << " both warp and weft";
      EXPECT_EQ(static_cast<int>(all.size()), k);
      EXPECT_EQ(*all.begin(), 1);
      EXPECT_EQ(*all.rbegin(), k);
      for (const WeaveStep& s : r.steps) {
        EXPECT_EQ(r.roles[static_cast<std::size_t>(s.label - 1)], s.role);
        EXPECT_EQ(s.role == CrossingRole::Weft, s.sequence >= 0);
      }
      // Along a sequence the removed passes alternate over and under (the weaving).
      for (std::size_t t = 1; t < r.steps.size(); ++t)
        if (r.steps[t].sequence >= 0 && r.steps[t].sequence == r.steps[t - 1].sequence) {
          EXPECT_NE(r.steps[t].over, r.steps[t - 1].over);
        }
      // The warp sub-code is the code less the weft labels.
      EXPECT_EQ(r.warpCheck.code.size(), 2 * r.warp.size());
      EXPECT_EQ(r.lemma16 == Lemma16::NotApplicable, r.regrasps() != 1);
    }
  }
}

// Reading the string from the other end swaps the two ends of WEAVE; mirroring changes
// no sequence (every sign flips, so every comparison is unchanged).
TEST(WeaveProperty, ReversalAndMirrorSymmetry) {
  for (std::uint32_t seed = 1; seed <= 200; ++seed) {
    const GaussCode g = randomRealizableCode(seed);
    const GaussCode rev = g.reversed();
    // Label of g's pass i is rev's label at pass 2k-1-i.
    std::map<int, int> toRev;
    for (std::size_t i = 0; i < g.size(); ++i) toRev[g[i].label] = rev[g.size() - 1 - i].label;
    for (WeaveEnd end : {WeaveEnd::Left, WeaveEnd::Right}) {
      const WeaveEnd other = end == WeaveEnd::Left ? WeaveEnd::Right : WeaveEnd::Left;
      Seqs mapped = weave(g, end).sequences;
      for (auto& s : mapped)
        for (int& l : s) l = toRev[l];
      EXPECT_EQ(mapped, weave(rev, other).sequences) << g.toString();
      EXPECT_EQ(weave(g.mirrored(), end).sequences, weave(g, end).sequences) << g.toString();
    }
  }
}

// Lemma 16 verified where its proof applies. When every warp crossing leaves with one
// sign s (the proof's "same sign as the next"), every warp label's other pass has sign -s:
// the warp is monotone and passes Lemma 20 read from one end. That is always so when the
// sequence starts at the first removal: the run after it keeps one sign, and the lone
// last crossing either shares it or is alone in the warp.
TEST(WeaveProperty, Lemma16OnSingleSequences) {
  int single = 0, holds = 0;
  for (std::uint32_t seed = 1; seed <= 2000; ++seed) {
    const GaussCode g = randomRealizableCode(seed, 3);
    for (WeaveEnd end : {WeaveEnd::Left, WeaveEnd::Right}) {
      const WeaveResult r = weave(g, end);
      if (r.regrasps() != 1) continue;
      ++single;
      holds += r.lemma16 == Lemma16::Holds;
      std::set<bool> warpSigns;
      for (const WeaveStep& s : r.steps)
        if (s.role == CrossingRole::Warp) warpSigns.insert(s.over);
      if (warpSigns.size() == 1) {
        EXPECT_EQ(r.lemma16, Lemma16::Holds) << g.toString();
        const bool strict = r.warpCheck.passes() || checkWarp(r.warpCheck.code, !r.warpCheck.fromStart).passes();
        EXPECT_TRUE(strict) << g.toString();
        // Every later pass over: laid from the laying end with no exemption at all.
        if (*warpSigns.begin()) {
          EXPECT_TRUE(r.warpCheck.passes()) << g.toString();
        }
      }
      if (r.steps.front().role == CrossingRole::Weft) {
        EXPECT_EQ(r.lemma16, Lemma16::Holds) << g.toString();
      }
    }
  }
  EXPECT_GT(single, 100);
  EXPECT_GT(holds, 0);
  EXPECT_LT(holds, single);  // the check is not vacuous: some single sequences fail it
}

namespace {

// The best cut by brute force: weaveBest at every cut, the first strictly better kept.
CutWeave referenceBestCut(const ClosedGaussCode& closed) {
  CutWeave best{0, weaveBest(closed.cut(0))};
  for (std::size_t c = 1; c < closed.size(); ++c) {
    WeaveResult r = weaveBest(closed.cut(c));
    if (betterWeave(r, best.result)) best = {c, std::move(r)};
  }
  return best;
}

// Lemma 20's check read directly off its definition, with sets.
WarpCheck referenceWarpCheck(const std::vector<Pass>& sub, bool fromStart) {
  WarpCheck out;
  std::vector<Pass> read = sub;
  if (!fromStart) std::reverse(read.begin(), read.end());
  std::set<int> seen, violations, kinks, met;
  for (const Pass& p : read)
    if (seen.insert(p.label).second && p.over) violations.insert(p.label);
  std::vector<int> stack;
  for (const Pass& p : read) {
    if (!stack.empty() && stack.back() == p.label) {
      kinks.insert(p.label);
      stack.pop_back();
    } else {
      stack.push_back(p.label);
    }
  }
  out.violations.assign(violations.begin(), violations.end());
  for (int v : out.violations)
    if (kinks.count(v)) out.kinks.push_back(v);
  for (const Pass& p : read) {
    if (!met.insert(p.label).second) {
      out.twist = p.label;
      break;
    }
  }
  return out;
}

}  // namespace

// The best-cut search decides on WEAVE's counts without building every cut's result; it
// must pick the very cut (and end) the brute force over all cuts picks, ties included.
TEST(WeaveProperty, BestCutIsTheBruteForceOne) {
  for (std::uint32_t seed = 1; seed <= 120; ++seed) {
    const GaussCode g = knot::test::randomKnot(1 + static_cast<int>(seed % 24), seed).code;
    const ClosedGaussCode closed = g.closure();
    const CutWeave fast = weaveBestCut(closed), slow = referenceBestCut(closed);
    EXPECT_EQ(fast.cut, slow.cut) << g.toString();
    EXPECT_EQ(fast.result.code, slow.result.code) << g.toString();
    EXPECT_EQ(fast.result.end, slow.result.end) << g.toString();
    EXPECT_EQ(fast.result.sequences, slow.result.sequences) << g.toString();
  }
  // Kinks only: m = 0 at some cut stops the search there.
  const CutWeave kinks = weaveBestCut(code("1+ 1- 2- 2+ 3+ 3-").closure());
  EXPECT_EQ(kinks.result.regrasps(), 0);
  EXPECT_EQ(kinks.cut, referenceBestCut(code("1+ 1- 2- 2+ 3+ 3-").closure()).cut);
}

// The least rotation that maps a closed code onto itself, by its definition: the least
// cut whose open code, relabelled, is cut 0's.
std::size_t referencePeriod(const ClosedGaussCode& closed) {
  for (std::size_t s = 1; s < closed.size(); ++s)
    if (closed.cut(s) == closed.cut(0)) return s;
  return closed.size();
}

ClosedGaussCode closedCode(const std::vector<Pass>& passes) {
  auto c = ClosedGaussCode::fromPasses(passes);
  EXPECT_TRUE(c.ok());
  return *c;
}

// T(2,k), k odd: 1+ 2- 3+ … k+ 1- 2+ … k-.
ClosedGaussCode torus2(int k) {
  std::vector<Pass> passes;
  for (int i = 0; i < 2 * k; ++i) passes.push_back({i % k + 1, i % 2 == 0});
  return closedCode(passes);
}

// `copies` copies of `open`, one after the other along the string, closed.
ClosedGaussCode chainOf(const char* open, int copies) {
  const GaussCode one = code(open);
  std::vector<Pass> passes;
  for (int c = 0; c < copies; ++c)
    for (const Pass& p : one.passes()) passes.push_back({p.label + c * one.crossingCount(), p.over});
  return closedCode(passes);
}

// A closed code that a rotation maps onto itself has the keys of one period's cuts only
// (rotationPeriod): the best cut found from them is the brute force's over all 2k cuts,
// and the period is the definition's.
TEST(WeaveProperty, ARotationOntoItselfLeavesOnePeriodOfCutsToCompare) {
  std::vector<std::pair<std::string, ClosedGaussCode>> cases;
  for (int k = 3; k <= 21; k += 2) cases.push_back({"T(2," + std::to_string(k) + ")", torus2(k)});
  for (int n : {2, 3, 5, 8}) cases.push_back({std::to_string(n) + " kinks", chainOf("1+ 1-", n)});
  for (int n : {2, 3, 4}) cases.push_back({std::to_string(n) + " trefoils", chainOf("1+ 2- 3+ 1- 2+ 3-", n)});
  for (int n : {2, 3}) cases.push_back({std::to_string(n) + " figure-eights", chainOf("1+ 2- 3+ 1- 4+ 3- 2+ 4-", n)});
  for (int n : {2, 3}) cases.push_back({std::to_string(n) + " 5_2s", chainOf("1+ 2- 3+ 1- 4+ 5- 2+ 3- 5+ 4-", n)});
  for (const auto& [name, closed] : cases) {
    SCOPED_TRACE(name);
    EXPECT_EQ(rotationPeriod(closed), referencePeriod(closed));
    EXPECT_LT(rotationPeriod(closed), closed.size());
    const CutWeave fast = weaveBestCut(closed), slow = referenceBestCut(closed);
    EXPECT_EQ(fast.cut, slow.cut);
    EXPECT_EQ(fast.result.code, slow.result.code);
    EXPECT_EQ(fast.result.end, slow.result.end);
    EXPECT_EQ(fast.result.sequences, slow.result.sequences);
  }
  EXPECT_EQ(rotationPeriod(torus2(10001)), 2u);
  // Codes with no such rotation: the period is all 2k passes.
  for (std::uint32_t seed = 1; seed <= 60; ++seed) {
    const ClosedGaussCode closed = knot::test::randomKnot(1 + static_cast<int>(seed % 24), seed).code.closure();
    EXPECT_EQ(rotationPeriod(closed), referencePeriod(closed)) << closed.toString();
  }
}

TEST(WeaveProperty, WarpCheckMatchesItsDefinition) {
  for (std::uint32_t seed = 1; seed <= 200; ++seed) {
    const GaussCode g = randomRealizableCode(seed);
    for (WeaveEnd end : {WeaveEnd::Left, WeaveEnd::Right}) {
      const WeaveResult r = weave(g, end);
      std::vector<Pass> all = r.code.passes();
      for (const std::vector<Pass>& sub : {r.warpCheck.code, all}) {
        for (bool fromStart : {true, false}) {
          const WarpCheck a = checkWarp(sub, fromStart), b = referenceWarpCheck(sub, fromStart);
          EXPECT_EQ(a.violations, b.violations) << g.toString();
          EXPECT_EQ(a.kinks, b.kinks) << g.toString();
          EXPECT_EQ(a.twist, b.twist) << g.toString();
        }
      }
    }
  }
}

TEST(WeaveProperty, SpanTestMatchesCountingLabels) {
  for (std::uint32_t seed = 1; seed <= 60; ++seed) {
    const GaussCode g = randomRealizableCode(seed);
    const PassIndex index(g.passes());
    for (std::size_t lo = 0; lo < g.size(); ++lo) {
      std::set<int> seen;
      bool simple = true;
      for (std::size_t hi = lo; hi < g.size(); ++hi) {
        simple = simple && seen.insert(g[hi].label).second;
        EXPECT_EQ(index.simple(lo, hi), simple) << g.toString() << " " << lo << ".." << hi;
      }
    }
    for (int label = 1; label <= g.crossingCount(); ++label) EXPECT_EQ(index.positions(label), g.positionsOf(label));
  }
}
