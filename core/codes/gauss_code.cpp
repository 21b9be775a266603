#include "core/codes/gauss_code.hpp"

#include <algorithm>
#include <cassert>
#include <map>
#include <sstream>

namespace knot::core {

std::string formatPass(const Pass& p, Notation n) {
  switch (n) {
    case Notation::Paper: return std::to_string(p.label) + (p.over ? "+" : "-");
    case Notation::OverUnder: return (p.over ? "O" : "U") + std::to_string(p.label);
    case Notation::Signed: return (p.over ? "" : "-") + std::to_string(p.label);
  }
  return {};
}

namespace {

// Checks that every label appears twice, once over and once under.
std::optional<Error> validatePasses(const std::vector<Pass>& passes) {
  if (passes.empty()) return Error::input("empty code: a knot needs at least one crossing");
  struct Seen { int count = 0; int overs = 0; std::size_t first = 0; };
  std::map<int, Seen> seen;
  for (std::size_t i = 0; i < passes.size(); ++i) {
    const Pass& p = passes[i];
    if (p.label <= 0) return Error::input("pass " + std::to_string(i + 1) + ": label must be positive");
    Seen& s = seen[p.label];
    if (s.count == 0) s.first = i;
    if (++s.count > 2)
      return Error::input("pass " + std::to_string(i + 1) + ": crossing " + std::to_string(p.label) +
                          " appears three or more times");
    s.overs += p.over ? 1 : 0;
    if (s.count == 2 && s.overs != 1)
      return Error::input("pass " + std::to_string(i + 1) + ": crossing " + std::to_string(p.label) +
                          " is passed " + (p.over ? "over" : "under") + " twice");
  }
  for (const auto& [label, s] : seen)
    if (s.count == 1)
      return Error::input("pass " + std::to_string(s.first + 1) + ": crossing " + std::to_string(label) +
                          " appears only once");
  return std::nullopt;
}

std::vector<Pass> relabelByFirstAppearance(const std::vector<Pass>& passes) {
  std::map<int, int> relabel;
  std::vector<Pass> out;
  out.reserve(passes.size());
  for (const Pass& p : passes) {
    auto it = relabel.find(p.label);
    if (it == relabel.end()) it = relabel.emplace(p.label, static_cast<int>(relabel.size()) + 1).first;
    out.push_back({it->second, p.over});
  }
  return out;
}

std::string joinPasses(const std::vector<Pass>& passes, Notation n) {
  std::string s;
  for (std::size_t i = 0; i < passes.size(); ++i) {
    if (i) s += ' ';
    s += formatPass(passes[i], n);
  }
  return s;
}

}  // namespace

Result<GaussCode> GaussCode::fromPasses(std::vector<Pass> passes) {
  if (auto err = validatePasses(passes)) return *err;
  return GaussCode(std::move(passes));
}

GaussCode GaussCode::normalized() const { return GaussCode(relabelByFirstAppearance(passes_)); }

bool GaussCode::isNormalized() const { return relabelByFirstAppearance(passes_) == passes_; }

GaussCode GaussCode::mirrored() const {
  std::vector<Pass> p = passes_;
  for (Pass& x : p) x.over = !x.over;
  return GaussCode(std::move(p));
}

GaussCode GaussCode::reversed() const {
  std::vector<Pass> p(passes_.rbegin(), passes_.rend());
  return GaussCode(relabelByFirstAppearance(p));
}

std::array<std::size_t, 2> GaussCode::positionsOf(int label) const {
  std::array<std::size_t, 2> pos{passes_.size(), passes_.size()};
  int n = 0;
  for (std::size_t i = 0; i < passes_.size() && n < 2; ++i)
    if (passes_[i].label == label) pos[n++] = i;
  assert(n == 2 && "GaussCode::positionsOf(): label not present");
  return pos;
}

std::size_t GaussCode::overPosition(int label) const {
  auto pos = positionsOf(label);
  return passes_[pos[0]].over ? pos[0] : pos[1];
}

std::size_t GaussCode::underPosition(int label) const {
  auto pos = positionsOf(label);
  return passes_[pos[0]].over ? pos[1] : pos[0];
}

std::vector<KnotUnit> GaussCode::knotUnits() const {
  // A stretch [b, e) is closed when no label inside it occurs outside it. The finest
  // split cuts at every prefix that is closed.
  std::vector<KnotUnit> units;
  std::map<int, int> open;  // label -> passes seen so far in the current unit
  std::size_t begin = 0;
  int unmatched = 0;
  for (std::size_t i = 0; i < passes_.size(); ++i) {
    int& c = open[passes_[i].label];
    ++c;
    unmatched += (c == 1) ? 1 : -1;
    if (unmatched == 0) {
      units.push_back({begin, i + 1});
      begin = i + 1;
      open.clear();
    }
  }
  return units;
}

ClosedGaussCode GaussCode::closure() const {
  auto r = ClosedGaussCode::fromPasses(passes_);
  assert(r.ok());
  return r.value();
}

std::string GaussCode::toString(Notation n) const { return joinPasses(passes_, n); }

Result<ClosedGaussCode> ClosedGaussCode::fromPasses(std::vector<Pass> passes) {
  if (auto err = validatePasses(passes)) return *err;
  ClosedGaussCode c;
  c.passes_ = std::move(passes);
  return c;
}

GaussCode ClosedGaussCode::cut(std::size_t at) const {
  assert(at < passes_.size() || passes_.empty());
  std::vector<Pass> p;
  p.reserve(passes_.size());
  for (std::size_t i = 0; i < passes_.size(); ++i) p.push_back(passes_[(at + i) % passes_.size()]);
  return GaussCode(relabelByFirstAppearance(p));
}

std::string ClosedGaussCode::toString(Notation n) const { return joinPasses(passes_, n); }

}  // namespace knot::core
