#include "core/weave/weaving.hpp"

#include <algorithm>
#include <cassert>
#include <limits>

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

namespace {

constexpr std::size_t kNone = static_cast<std::size_t>(-1);

// Dense indices 0..d-1 for the labels of `passes`, in order of first appearance, and d.
std::vector<std::size_t> denseLabels(const std::vector<Pass>& passes, std::size_t& distinct) {
  std::vector<int> sorted;
  sorted.reserve(passes.size());
  for (const Pass& p : passes) sorted.push_back(p.label);
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  distinct = sorted.size();
  std::vector<std::size_t> idx;
  idx.reserve(passes.size());
  for (const Pass& p : passes)
    idx.push_back(static_cast<std::size_t>(std::lower_bound(sorted.begin(), sorted.end(), p.label) - sorted.begin()));
  return idx;
}

}  // namespace

// Lemma 20 (paper §5.5): i⁻ before i⁺ for every label, reading from the laying end.
WarpCheck checkWarp(const std::vector<Pass>& subCode, bool fromStart) {
  WarpCheck out;
  out.code = subCode;
  out.fromStart = fromStart;
  std::vector<Pass> read = subCode;
  if (!fromStart) std::reverse(read.begin(), read.end());
  std::size_t d = 0;
  const std::vector<std::size_t> id = denseLabels(read, d);

  std::vector<char> seen(d, 0), violation(d, 0), kink(d, 0);
  for (std::size_t i = 0; i < read.size(); ++i) {
    if (seen[id[i]]) {
      if (!out.twist) out.twist = read[i].label;  // the first label met again
      continue;
    }
    seen[id[i]] = 1;
    if (read[i].over) violation[id[i]] = 1;
  }
  // Reidemeister I reduction: deleting adjacent passes of one label, repeatedly, is the
  // stack reduction below; the labels it deletes are the (possibly nested) kinks.
  std::vector<std::size_t> stack;
  for (std::size_t i = 0; i < read.size(); ++i) {
    if (!stack.empty() && stack.back() == id[i]) {
      kink[id[i]] = 1;
      stack.pop_back();
    } else {
      stack.push_back(id[i]);
    }
  }
  std::vector<std::pair<int, bool>> found;  // violating label, and whether it is a kink
  for (std::size_t i = 0; i < read.size(); ++i) {
    if (violation[id[i]] == 1) {
      found.push_back({read[i].label, kink[id[i]] != 0});
      violation[id[i]] = 2;
    }
  }
  std::sort(found.begin(), found.end());
  for (const auto& [label, isKink] : found) {
    out.violations.push_back(label);
    if (isKink) out.kinks.push_back(label);
  }
  return out;
}

bool WarpCheck::layable() const {
  for (int v : violations)
    if (v != twist && !std::binary_search(kinks.begin(), kinks.end(), v)) return false;
  return true;
}

PassIndex::PassIndex(const std::vector<Pass>& passes) {
  std::size_t d = 0;
  const std::vector<std::size_t> id = denseLabels(passes, d);
  std::vector<std::size_t> first(d, kNone);
  std::vector<std::size_t> partner(passes.size(), kNone);
  for (std::size_t i = 0; i < passes.size(); ++i) {
    std::size_t& f = first[id[i]];
    if (f == kNone) {
      f = i;
    } else {
      partner[f] = i;
      partner[i] = f;
    }
  }
  labels_.reserve(d);
  for (std::size_t i = 0; i < passes.size(); ++i)
    if (first[id[i]] == i) labels_.push_back({passes[i].label, {i, partner[i]}});
  std::sort(labels_.begin(), labels_.end());
  // closeAfter_[i]: the smallest second pass of a label whose first pass is at i or later.
  closeAfter_.assign(passes.size() + 1, kNone);
  for (std::size_t i = passes.size(); i-- > 0;) {
    closeAfter_[i] = closeAfter_[i + 1];
    if (partner[i] != kNone && partner[i] > i) closeAfter_[i] = std::min(closeAfter_[i], partner[i]);
  }
}

std::array<std::size_t, 2> PassIndex::positions(int label) const {
  const auto it = std::lower_bound(labels_.begin(), labels_.end(), std::make_pair(label, std::array<std::size_t, 2>{0, 0}));
  assert(it != labels_.end() && it->first == label && "PassIndex::positions(): label not present");
  return it->second;
}

std::size_t PassIndex::removalPass(int label, WeaveEnd end) const {
  const auto pos = positions(label);
  return end == WeaveEnd::Right ? pos[1] : pos[0];
}

bool stretchIsSimple(const GaussCode& code, const std::vector<int>& labels, WeaveEnd end) {
  return stretchIsSimple(PassIndex(code.passes()), labels, end);
}

bool stretchIsSimple(const PassIndex& index, const std::vector<int>& labels, WeaveEnd end) {
  if (labels.empty()) return true;
  std::size_t lo = kNone, hi = 0;
  for (int l : labels) {
    const std::size_t p = index.removalPass(l, end);
    lo = std::min(lo, p);
    hi = std::max(hi, p);
  }
  return index.simple(lo, hi);
}

namespace {

// Algorithm 4's removals on `passes` (labels 1..k, each twice) from `end`, in O(n): the
// string kept as a doubly linked list of passes. Calls visit(label, over, sign of the next
// crossing or -1 if it is the last) for each removal, in order; stops early when visit
// returns false.
class Remover {
 public:
  template <class Visit>
  void run(const std::vector<Pass>& passes, const std::vector<std::array<std::size_t, 2>>& pos, WeaveEnd end,
           Visit&& visit) {
    const std::size_t n = passes.size();
    prev_.resize(n);
    next_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      prev_[i] = i == 0 ? kNone : i - 1;
      next_[i] = i + 1 == n ? kNone : i + 1;
    }
    std::size_t head = n == 0 ? kNone : 0, tail = n == 0 ? kNone : n - 1;
    const bool right = end == WeaveEnd::Right;
    auto unlink = [&](std::size_t i) {
      if (prev_[i] != kNone) next_[prev_[i]] = next_[i];
      else head = next_[i];
      if (next_[i] != kNone) prev_[next_[i]] = prev_[i];
      else tail = prev_[i];
    };
    while (head != kNone) {
      const std::size_t cur = right ? tail : head;
      const int label = passes[cur].label;
      // The next crossing: the first pass from the end of another label (its own other
      // pass may come between, step 3's same-label case).
      std::size_t nx = cur;
      while (nx != kNone && passes[nx].label == label) nx = right ? prev_[nx] : next_[nx];
      const int nextSign = nx == kNone ? -1 : passes[nx].over ? 1 : 0;
      if (!visit(label, passes[cur].over, nextSign)) return;
      const auto& p = pos[static_cast<std::size_t>(label - 1)];
      unlink(p[0]);
      unlink(p[1]);
    }
  }

 private:
  std::vector<std::size_t> prev_, next_;
};

// Positions of the passes of labels 1..k.
std::vector<std::array<std::size_t, 2>> labelPositions(const std::vector<Pass>& passes, int k) {
  std::vector<std::array<std::size_t, 2>> pos(static_cast<std::size_t>(k), {kNone, kNone});
  for (std::size_t i = 0; i < passes.size(); ++i) {
    auto& p = pos[static_cast<std::size_t>(passes[i].label - 1)];
    (p[0] == kNone ? p[0] : p[1]) = i;
  }
  return pos;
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

  const std::vector<Pass>& passes = out.code.passes();
  bool ongoing = false;  // a weaving sequence is on-going
  Remover().run(passes, labelPositions(passes, k), end, [&](int label, bool over, int nextSign) {
    WeaveStep step;
    step.label = label;
    step.over = over;
    if (nextSign < 0) {
      step.last = true;  // step 4: only one crossing is left
    } else if ((nextSign == 1) != step.over) {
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
    return true;
  });
  assert(out.steps.size() == static_cast<std::size_t>(k));
  const PassIndex index(passes);
  for (const auto& seq : out.sequences) out.straight.push_back(stretchIsSimple(index, seq, end));

  // The warp is laid first, starting from the end that the weaving does not use.
  std::vector<Pass> warpCode;
  for (const Pass& p : passes)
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

namespace {

// What betterWeave compares, for one end of one cut.
struct WeaveKey {
  int regrasps = 0;
  bool layable = false;
  bool straight = false;  // every sequence straight
};

bool betterKey(const WeaveKey& a, const WeaveKey& b) {
  if (a.regrasps != b.regrasps) return a.regrasps < b.regrasps;
  if (a.layable != b.layable) return a.layable;
  return a.straight && !b.straight;
}

// betterWeave's key of WEAVE from either end of every cut of a closed code, in O(n) per
// cut with buffers reused across cuts and no result built: the removals (Remover), the
// sequences' stretches (PassIndex's test, on the cut's passes) and Lemma 20's layability of
// the warp, read as checkWarp reads it. A removal that opens more sequences than `bound`
// stops early (the key cannot win then); its key says bound + 1 re-grasps.
class CutKeys {
 public:
  explicit CutKeys(const ClosedGaussCode& closed) {
    // Labels 1..k by first appearance in the closed code; a cut only rotates the passes.
    const GaussCode c0 = closed.cut(0);
    base_ = c0.passes();
    k_ = c0.crossingCount();
  }

  WeaveKey key(std::size_t cut, WeaveEnd end, int bound) {
    const std::size_t n = base_.size();
    passes_.resize(n);
    for (std::size_t i = 0; i < n; ++i) passes_[i] = base_[(cut + i) % n];
    const auto pos = labelPositions(passes_, k_);
    weft_.assign(static_cast<std::size_t>(k_), 0);
    // The sequences' stretches: first and last removal pass of each.
    spans_.clear();
    bool ongoing = false;
    bool stopped = false;
    remover_.run(passes_, pos, end, [&](int label, bool over, int nextSign) {
      if (nextSign < 0 || (nextSign == 1) == over) {
        ongoing = false;
        return true;
      }
      const auto& p = pos[static_cast<std::size_t>(label - 1)];
      const std::size_t at = end == WeaveEnd::Right ? p[1] : p[0];
      if (!ongoing) {
        if (static_cast<int>(spans_.size()) == bound) {
          stopped = true;
          return false;
        }
        spans_.push_back({at, at});
      }
      ongoing = true;
      weft_[static_cast<std::size_t>(label - 1)] = 1;
      spans_.back()[0] = std::min(spans_.back()[0], at);
      spans_.back()[1] = std::max(spans_.back()[1], at);
      return true;
    });
    WeaveKey key;
    key.regrasps = static_cast<int>(spans_.size()) + (stopped ? 1 : 0);
    if (stopped) return key;
    key.layable = warpLayable(pos, end == WeaveEnd::Right);
    key.straight = true;
    if (!spans_.empty()) {
      closeAfter_.assign(n + 1, kNone);
      for (std::size_t i = n; i-- > 0;) {
        closeAfter_[i] = closeAfter_[i + 1];
        const auto& p = pos[static_cast<std::size_t>(passes_[i].label - 1)];
        if (p[0] == i) closeAfter_[i] = std::min(closeAfter_[i], p[1]);
      }
      for (const auto& s : spans_) key.straight = key.straight && closeAfter_[s[0]] > s[1];
    }
    return key;
  }

 private:
  // checkWarp(warp passes, fromStart).layable() without building the check: a label whose
  // first pass met is over must be the twist (the first label met again) or a kink (a
  // label the Reidemeister I stack reduction deletes).
  bool warpLayable(const std::vector<std::array<std::size_t, 2>>& pos, bool fromStart) {
    const std::size_t n = passes_.size();
    seen_.assign(static_cast<std::size_t>(k_), 0);
    kink_.assign(static_cast<std::size_t>(k_), 0);
    stack_.clear();
    int twist = 0;
    for (std::size_t r = 0; r < n; ++r) {
      const Pass& p = passes_[fromStart ? r : n - 1 - r];
      const std::size_t l = static_cast<std::size_t>(p.label - 1);
      if (weft_[l]) continue;
      if (seen_[l] && !twist) twist = p.label;
      seen_[l] = 1;
      if (!stack_.empty() && stack_.back() == p.label) {
        kink_[l] = 1;
        stack_.pop_back();
      } else {
        stack_.push_back(p.label);
      }
    }
    for (int label = 1; label <= k_; ++label) {
      const std::size_t l = static_cast<std::size_t>(label - 1);
      if (weft_[l]) continue;
      const auto& p = pos[l];
      const std::size_t firstMet = fromStart ? p[0] : p[1];
      if (passes_[firstMet].over && label != twist && !kink_[l]) return false;
    }
    return true;
  }

  std::vector<Pass> base_, passes_;
  int k_ = 0;
  Remover remover_;
  std::vector<char> weft_, seen_, kink_;
  std::vector<int> stack_;
  std::vector<std::array<std::size_t, 2>> spans_;
  std::vector<std::size_t> closeAfter_;
};

}  // namespace

std::size_t rotationPeriod(const ClosedGaussCode& closed) {
  const GaussCode c0 = closed.cut(0);  // the same passes, labels 1..k
  const std::vector<Pass>& passes = c0.passes();
  const std::size_t n = passes.size();
  if (n == 0) return 0;
  // Each pass as what a rotation keeps: over or under, and how far on its partner is.
  std::vector<std::size_t> partner(n, 0);
  for (const auto& p : labelPositions(passes, c0.crossingCount())) {
    partner[p[0]] = p[1] - p[0];
    partner[p[1]] = n - (p[1] - p[0]);
  }
  auto same = [&](std::size_t i, std::size_t j) {
    return passes[i].over == passes[j].over && partner[i] == partner[j];
  };
  for (std::size_t p = 1; p < n; ++p) {
    if (n % p != 0) continue;
    bool maps = true;
    for (std::size_t i = 0; maps && i + p < n; ++i) maps = same(i, i + p);
    if (maps) return p;
  }
  return n;
}

// The best cut: betterWeave over the cuts in order, the right end winning a tie within a
// cut (weaveBest) and the earlier cut a tie between cuts. The keys decide; only the
// winner's WEAVE results are built. A rotation that maps the code onto itself
// (rotationPeriod) maps cut c to cut c + p with the same open code up to its labels, so
// the same keys: the cuts of one period are all there is to compare, and the earliest
// best of them is the earliest best of all (T(2,k) and a closed chain of kinks: 2 cuts
// instead of 2k).
CutWeave weaveBestCut(const ClosedGaussCode& closed) {
  CutKeys keys(closed);
  std::size_t bestCut = 0;
  WeaveKey best;
  const std::size_t period = rotationPeriod(closed);
  for (std::size_t c = 0; c < period; ++c) {
    // A key with more re-grasps than the best so far loses, so a removal may stop there.
    const int bound = c == 0 ? std::numeric_limits<int>::max() : best.regrasps;
    const WeaveKey right = keys.key(c, WeaveEnd::Right, bound);
    const WeaveKey left = keys.key(c, WeaveEnd::Left, std::min(bound, right.regrasps));
    const WeaveKey k = betterKey(left, right) ? left : right;
    if (c == 0 || betterKey(k, best)) {
      bestCut = c;
      best = k;
    }
    if (best.regrasps == 0 && best.layable) break;  // nothing is better
  }
  CutWeave out;
  out.cut = bestCut;
  out.result = weaveBest(closed.cut(bestCut));
  return out;
}

}  // namespace knot::core
