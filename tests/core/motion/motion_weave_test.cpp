#include "core/motion/motion_weave.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "core/codes/catalog.hpp"
#include "core/diagram/certificate.hpp"
#include "core/codes/gauss_parser.hpp"
#include "core/diagram/layout_balanced.hpp"
#include "core/diagram/layout_paper.hpp"
#include "core/diagram/polyline_geometry.hpp"

using namespace knot::core;

namespace {

// The overhand drawn with four segments (crossings inside segments), certified.
Diagram overhandDiagram() {
  auto g = parseGaussCode("1+ 2- 3+ 1- 2+ 3-").value();
  auto d = certifyDiagram(g, {{-2, 2}, {5, 3}, {1, 0}, {2, 4}, {2, 0}}, "hand");
  EXPECT_TRUE(d.ok()) << (d.ok() ? "" : d.error().message);
  return d.value();
}

struct Prepared {
  WeaveResult weave;
  AlignedDiagram aligned;
};

Prepared prepare() {
  Diagram d = overhandDiagram();
  Prepared p;
  p.weave = weaveBest(d.code);
  auto a = alignDiagram(d, p.weave);
  EXPECT_TRUE(a.ok()) << (a.ok() ? "" : a.error().message);
  p.aligned = a.value();
  return p;
}

// Arc length along `chain` of the point of the chain nearest to `x`.
double arcOfNearest(const std::vector<Eigen::Vector3d>& chain, const Eigen::Vector3d& x) {
  const auto cum = cumulativeLengths(chain);
  double best = std::numeric_limits<double>::infinity(), arc = 0;
  for (std::size_t j = 0; j + 1 < chain.size(); ++j) {
    const Eigen::Vector3d d = chain[j + 1] - chain[j];
    const double u = std::clamp((x - chain[j]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    const double dist = (chain[j] + u * d - x).norm();
    if (dist < best) {
      best = dist;
      arc = cum[j] + u * d.norm();
    }
  }
  return arc;
}

}  // namespace

TEST(MotionWeave, WeavesTheOverhandWithOneRegrasp) {
  Prepared p = prepare();
  auto m = weaveMotion(p.aligned, p.weave);
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->regrasps, 1);
  // Ends exactly at the aligned lift.
  MotionState end = m->at(m->duration());
  ASSERT_EQ(end.chain.size(), p.aligned.lift.vertices.size());
  auto cert = certifyMotion(m.value(), 24);
  ASSERT_TRUE(cert.ok()) << cert.error().message;
  // The captions name the stages.
  EXPECT_NE(m->captionAt(0).find("warp"), std::string::npos);
  EXPECT_NE(m->captionAt(m->duration()).find("weft"), std::string::npos);
}

TEST(MotionWeave, UntanglesTheOverhand) {
  Prepared p = prepare();
  auto m = untangleMotion(p.aligned, p.weave);
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_TRUE(m->finalIsUnknot);
  auto cert = certifyMotion(m.value(), 24);
  ASSERT_TRUE(cert.ok()) << cert.error().message;
  // The rod is there while the end is pulled back through the weft crossings, and gone
  // once the rod is withdrawn (the warp's posts stay).
  auto rods = [](const MotionState& st) {
    return std::count_if(st.fixtures.begin(), st.fixtures.end(),
                         [](const Fixture& f) { return f.kind == Fixture::Kind::Rod; });
  };
  bool pulled = false, withdrawn = false;
  for (const MotionPhase& ph : m->phases) {
    if (ph.caption.rfind("pull the end back", 0) == 0) {
      pulled = true;
      EXPECT_EQ(rods(ph.state(0.5)), 1) << ph.caption;
    }
    if (ph.caption == "withdraw the rod") withdrawn = true;
    if (withdrawn && ph.caption != "withdraw the rod") {
      EXPECT_EQ(rods(ph.state(0.5)), 0) << ph.caption;
    }
  }
  EXPECT_TRUE(pulled);
  EXPECT_TRUE(withdrawn);
  EXPECT_EQ(rods(m->at(m->duration())), 0);
  EXPECT_EQ(m->regrasps, 1);
  // It is the weave played backwards: it ends where the weave starts, a straight string.
  auto woven = weaveMotion(p.aligned, p.weave);
  ASSERT_TRUE(woven.ok());
  const MotionState end = m->at(m->duration()), start = woven->at(0);
  ASSERT_EQ(end.chain.size(), start.chain.size());
  for (std::size_t i = 0; i < end.chain.size(); ++i) EXPECT_LT((end.chain[i] - start.chain[i]).norm(), 1e-12);
}

// The fallback untangle: the string slides out along its own path and the line, the rod
// beside it during the pull and gone after; one grasp; it ends unknotted.
TEST(MotionWeave, PullsTheOverhandThroughItsOwnPath) {
  Prepared p = prepare();
  auto m = untanglePullThrough(p.aligned, p.weave);
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_TRUE(m->finalIsUnknot);
  EXPECT_EQ(m->regrasps, 1);
  auto cert = certifyMotion(m.value(), 24);
  ASSERT_TRUE(cert.ok()) << cert.error().message;
  EXPECT_TRUE(m->at(m->duration()).fixtures.empty());
  EXPECT_EQ(m->at(0.5 * m->duration()).fixtures.size(), 1u);
}

// Paper §6: "with each pull of the string, we remove all consecutive weft crossings that
// extend to the current end of the string": the untangle pulls the weaving sequences out
// in Algorithm 4's order, one pull each, with a re-grasp after each pull, the rod beside
// the first (aligned) one only.
TEST(MotionWeave, UntanglesOnePullPerWeavingSequenceInAlgorithm4sOrder) {
  for (const char* name : {"6_3", "shoelace"}) {
    SCOPED_TRACE(name);
    auto knot = resolveKnot(name);
    ASSERT_TRUE(knot.ok());
    auto d = std::string(name) == "6_3" ? layoutPaper(knot->code.open) : layoutBalanced(knot->code.open);
    ASSERT_TRUE(d.ok()) << d.error().message;
    const WeaveResult w = weaveBest(d->code);
    auto a = alignDiagram(d.value(), w);
    ASSERT_TRUE(a.ok()) << a.error().message;
    auto m = untangleMotion(a.value(), w);
    ASSERT_TRUE(m.ok()) << m.error().message;
    const int k = w.regrasps();
    ASSERT_GT(k, 1);
    EXPECT_EQ(m->regrasps, k);
    auto cert = certifyMotion(m.value(), 24);
    ASSERT_TRUE(cert.ok()) << cert.error().message;
    // The captions in order: the rod, pull 1, the rod out, re-grasp 1, pull 2, re-grasp 2, …
    std::vector<std::string> events;
    for (const MotionPhase& ph : m->phases) {
      std::string e;
      if (ph.caption.rfind("lay the rod", 0) == 0 || ph.caption == "withdraw the rod") e = ph.caption;
      else if (ph.caption.rfind("pull ", 0) == 0) e = ph.caption.substr(0, ph.caption.find(':'));
      else if (ph.caption.rfind("re-grasp ", 0) == 0) e = ph.caption.substr(0, ph.caption.find(':'));
      if (!e.empty() && (events.empty() || events.back() != e)) events.push_back(e);
    }
    std::vector<std::string> expected = {"lay the rod along the weft crossings"};
    for (int q = 0; q < k; ++q) {
      std::string labels;
      for (int label : w.sequences[q]) labels += (labels.empty() ? "" : " ") + std::to_string(label);
      expected.push_back("pull " + std::to_string(q + 1) + " of " + std::to_string(k) + " (" + labels + ")");
      if (q == 0) expected.push_back("withdraw the rod");
      expected.push_back("re-grasp " + std::to_string(q + 1) + " of " + std::to_string(k));
    }
    EXPECT_EQ(events, expected);
  }
}

// Paper §5.5: m weaving sequences need m re-grasps. For codes with m > 1 the weave lets go
// of the end and grasps it again once before each sequence: at the k-th re-grasp the end
// has formed the passes of the k − 1 sequences nearer the string's start and none of the
// others.
TEST(MotionWeave, ReGraspsOnceBeforeEachWeavingSequence) {
  struct Case {
    const char* knot;
    bool paper;
    int m;
  };
  for (const Case& c : {Case{"6_3", true, 2}, Case{"granny", false, 2}, Case{"shoelace", false, 3}}) {
    SCOPED_TRACE(c.knot);
    auto knot = resolveKnot(c.knot);
    ASSERT_TRUE(knot.ok());
    auto d = c.paper ? layoutPaper(knot->code.open) : layoutBalanced(knot->code.open);
    ASSERT_TRUE(d.ok()) << d.error().message;
    const WeaveResult w = weaveBest(d->code);
    ASSERT_EQ(w.regrasps(), c.m);
    auto a = alignDiagram(d.value(), w);
    ASSERT_TRUE(a.ok()) << a.error().message;
    auto m = weaveMotion(a.value(), w);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(m->regrasps, c.m);
    auto cert = certifyMotion(m.value(), 24);
    ASSERT_TRUE(cert.ok()) << cert.error().message;

    // Arc lengths of each sequence's passes (the passes its removals took away), measured
    // from the end the tip starts at, so that the tip forms them in increasing order.
    const Lift& lift = a->lift;
    const auto cum = cumulativeLengths(lift.vertices);
    const bool fromEnd = w.end == WeaveEnd::Left;  // the weaving end is the string's start
    auto passArc = [&](std::size_t i) {
      const PassSite& p = lift.passes[i];
      const double s = cum[p.segment] + (p.atVertex() ? 0.0 : p.t * (cum[p.segment + 1] - cum[p.segment]));
      return fromEnd ? cum.back() - s : s;
    };
    std::vector<std::pair<double, double>> spans;  // (first, last) per sequence
    for (std::size_t q = 0; q < w.sequences.size(); ++q) {
      double lo = 1e300, hi = -1e300;
      for (const WeaveStep& st : w.steps)
        if (st.sequence == static_cast<int>(q))
          for (std::size_t i = 0; i < lift.code.size(); ++i)
            if (lift.code[i].label == st.label && lift.code[i].over == st.over) {
              lo = std::min(lo, passArc(i));
              hi = std::max(hi, passArc(i));
            }
      spans.push_back({lo, hi});
    }
    std::sort(spans.begin(), spans.end());  // the order the tip forms them

    int seen = 0;
    for (const MotionPhase& ph : m->phases) {
      if (ph.caption.rfind("re-grasp", 0) != 0) continue;
      const std::string expected = "re-grasp " + std::to_string(seen + 1) + " of " + std::to_string(c.m);
      EXPECT_EQ(ph.caption.substr(0, expected.size()), expected) << ph.caption;
      // The arm holds the end, lets go of it and holds it again.
      const MotionState start = ph.state(0), away = ph.state(0.4), back = ph.state(1);
      ASSERT_FALSE(start.fingers.empty());
      EXPECT_TRUE(start.fingers[0].holding);
      EXPECT_FALSE(away.fingers[0].holding);
      EXPECT_TRUE(back.fingers[0].holding);
      EXPECT_GT((away.fingers[0].pos - start.fingers[0].pos).norm(), m->ropeRadius);
      EXPECT_LT((back.fingers[0].pos - start.fingers[0].pos).norm(), 1e-9);
      // Where the end is on the finished string when it is let go of.
      double tip = arcOfNearest(lift.vertices, start.fingers[0].pos);
      if (fromEnd) tip = cum.back() - tip;
      for (int q = 0; q < c.m; ++q) {
        if (q < seen) {
          EXPECT_LT(spans[q].second, tip) << "sequence " << q << " not yet formed at re-grasp " << seen + 1;
        } else {
          EXPECT_GT(spans[q].first, tip) << "sequence " << q << " already formed at re-grasp " << seen + 1;
        }
      }
      ++seen;
    }
    EXPECT_EQ(seen, c.m);
  }
}
