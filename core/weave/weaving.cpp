#include "core/weave/weaving.hpp"

#include <algorithm>
#include <cassert>
#include <set>

namespace knot::core {

const char* weaveEndName(WeaveEnd e) { return e == WeaveEnd::Left ? "left" : "right"; }

const char* lemma16Name(Lemma16 l) {
  switch (l) {
    case Lemma16::NotApplicable: return "n/a";
    case Lemma16::Holds: return "holds";
    case Lemma16::Fails: return "fails";
  }
  return "";
}

// Lemma 20 (paper §5.5): i⁻ before i⁺ for every label, reading from the laying end.
WarpCheck checkWarp(const std::vector<Pass>& subCode, bool fromStart) {
  WarpCheck out;
  out.code = subCode;
  out.fromStart = fromStart;
  std::vector<Pass> read = subCode;
  if (!fromStart) std::reverse(read.begin(), read.end());

  std::set<int> seen;
  std::set<int> violations;
  for (const Pass& p : read) {
    if (seen.insert(p.label).second && p.over) violations.insert(p.label);
  }
  // Reidemeister I reduction: deleting adjacent passes of one label, repeatedly, is the
  // stack reduction below; the labels it deletes are the (possibly nested) kinks.
  std::set<int> kinks;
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
  std::set<int> met;
  for (const Pass& p : read) {
    if (!met.insert(p.label).second) {
      out.twist = p.label;
      break;
    }
  }
  return out;
}

bool WarpCheck::layable() const {
  for (int v : violations)
    if (v != twist && std::find(kinks.begin(), kinks.end(), v) == kinks.end()) return false;
  return true;
}

bool stretchIsSimple(const GaussCode& code, const std::vector<int>& labels, WeaveEnd end) {
  if (labels.empty()) return true;
  std::size_t lo = code.size(), hi = 0;
  for (int l : labels) {
    const auto pos = code.positionsOf(l);
    const std::size_t p = end == WeaveEnd::Right ? pos[1] : pos[0];
    lo = std::min(lo, p);
    hi = std::max(hi, p);
  }
  std::set<int> seen;
  for (std::size_t i = lo; i <= hi; ++i)
    if (!seen.insert(code[i].label).second) return false;
  return true;
}

namespace {

// The pass Algorithm 4 removes next from `end` of `code`, skipping passes of `skip`:
// index into `code`, or npos if every pass has label `skip`.
std::size_t endPass(const std::vector<Pass>& code, WeaveEnd end, int skip) {
  for (std::size_t n = 0; n < code.size(); ++n) {
    const std::size_t i = end == WeaveEnd::Right ? code.size() - 1 - n : n;
    if (code[i].label != skip) return i;
  }
  return std::string::npos;
}

}  // namespace

// Algorithm 4 (paper §5.3): WEAVE. Crossings are deleted one by one from the chosen end
// (step 2). The crossing to be removed is weft, and joins the on-going weaving sequence
// (a new one is registered if none is on-going), when its sign differs from the sign of
// the next crossing to be removed; when the two passes at the end share a label, the next
// crossing is the first pass of a different label (step 3, the same-label case). Equal
// signs terminate the on-going sequence and make the crossing warp. The lone crossing left
// at the end (step 4) is attached to the pattern as a warp crossing: the paper forms it
// with a Reidemeister I move and never counts it in a weaving sequence (docs/weaving.md).
WeaveResult weave(const GaussCode& input, WeaveEnd end) {
  WeaveResult out;
  out.code = input.normalized();
  out.end = end;
  const int k = out.code.crossingCount();
  out.roles.assign(static_cast<std::size_t>(k), CrossingRole::Warp);

  std::vector<Pass> remaining = out.code.passes();
  bool ongoing = false;  // a weaving sequence is on-going
  while (!remaining.empty()) {
    const std::size_t cur = endPass(remaining, end, 0);
    WeaveStep step;
    step.label = remaining[cur].label;
    step.over = remaining[cur].over;
    const std::size_t next = endPass(remaining, end, step.label);
    if (next == std::string::npos) {
      step.last = true;  // step 4: only one crossing is left
    } else if (remaining[next].over != step.over) {
      if (!ongoing) out.sequences.emplace_back();
      ongoing = true;
      step.role = CrossingRole::Weft;
      step.sequence = static_cast<int>(out.sequences.size()) - 1;
      out.sequences.back().push_back(step.label);
    } else {
      ongoing = false;
    }
    out.roles[static_cast<std::size_t>(step.label - 1)] = step.role;
    (step.role == CrossingRole::Weft ? out.weft : out.warp).push_back(step.label);
    out.steps.push_back(step);
    const int label = step.label;
    remaining.erase(std::remove_if(remaining.begin(), remaining.end(),
                                   [label](const Pass& p) { return p.label == label; }),
                    remaining.end());
  }
  assert(out.steps.size() == static_cast<std::size_t>(k));
  for (const auto& seq : out.sequences) out.straight.push_back(stretchIsSimple(out.code, seq, end));

  // The warp is laid first, starting from the end that the weaving does not use.
  std::vector<Pass> warpCode;
  for (const Pass& p : out.code.passes())
    if (out.roles[static_cast<std::size_t>(p.label - 1)] == CrossingRole::Warp) warpCode.push_back(p);
  out.warpCheck = checkWarp(warpCode, end == WeaveEnd::Right);

  // Lemma 16: with a single weaving sequence, removing its weft crossings unties the knot.
  // Verified as: the warp left is layable (Lemma 20) read from one end or the other, which
  // makes it a monotone diagram up to twists, hence unknotted.
  if (out.regrasps() == 1) {
    const bool untied = out.warpCheck.layable() || checkWarp(warpCode, end != WeaveEnd::Right).layable();
    out.lemma16 = untied ? Lemma16::Holds : Lemma16::Fails;
  }
  return out;
}

bool betterWeave(const WeaveResult& a, const WeaveResult& b) {
  if (a.regrasps() != b.regrasps()) return a.regrasps() < b.regrasps();
  const bool wa = a.warpCheck.layable(), wb = b.warpCheck.layable();
  if (wa != wb) return wa;
  auto allStraight = [](const WeaveResult& r) {
    return std::all_of(r.straight.begin(), r.straight.end(), [](bool s) { return s; });
  };
  return allStraight(a) && !allStraight(b);
}

WeaveResult weaveBest(const GaussCode& code) {
  WeaveResult right = weave(code, WeaveEnd::Right);
  WeaveResult left = weave(code, WeaveEnd::Left);
  return betterWeave(left, right) ? left : right;
}

CutWeave weaveBestCut(const ClosedGaussCode& closed) {
  CutWeave best;
  best.cut = 0;
  best.result = weaveBest(closed.cut(0));
  for (std::size_t c = 1; c < closed.size(); ++c) {
    WeaveResult r = weaveBest(closed.cut(c));
    if (betterWeave(r, best.result)) {
      best.cut = c;
      best.result = std::move(r);
    }
  }
  return best;
}

}  // namespace knot::core
