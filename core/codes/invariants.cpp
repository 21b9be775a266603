#include "core/codes/invariants.hpp"

#include <cmath>
#include <cstdio>

#include "core/codes/signature.hpp"

namespace knot::core {

namespace {

std::string scientific(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1e", x);
  return buf;
}

// "" if an invariant of the cost `cost()` estimates is to be computed, else why it is
// skipped. The cost is estimated only for InvariantMode::Auto.
template <class Cost>
std::string skipReason(InvariantMode mode, Cost cost, double budget, const char* option) {
  if (mode == InvariantMode::Skip) return std::string("skipped (") + option + "=skip)";
  if (mode == InvariantMode::Force) return "";
  const double work = cost();
  if (work <= budget) return "";
  return "skipped: its estimated work (" + scientific(work) + " operations) exceeds the budget (" +
         scientific(budget) + "); " + option + "=force computes it";
}

}  // namespace

const char* invariantModeName(InvariantMode m) {
  switch (m) {
    case InvariantMode::Auto:
      return "auto";
    case InvariantMode::Force:
      return "force";
    case InvariantMode::Skip:
      return "skip";
  }
  return "";
}

std::optional<InvariantMode> invariantModeFromName(const std::string& name) {
  for (InvariantMode m : {InvariantMode::Auto, InvariantMode::Force, InvariantMode::Skip})
    if (name == invariantModeName(m)) return m;
  return std::nullopt;
}

KnotInvariants computeInvariants(const SignedCode& code, const InvariantOptions& options) {
  KnotInvariants out;
  if (code.empty()) {
    out.jones = LaurentPolynomial::constant(1);
    out.alexander = BigLaurent{0, {BigInt(1)}};
    out.determinant = BigInt(1);
    out.signature = 0;
    return out;
  }
  const PlanarDiagram pd = planarDiagramOf(code);
  // Estimated when forced too: a long computation shows progress.
  const JonesCost jc = options.jones == InvariantMode::Skip ? JonesCost{} : estimateJonesCost(pd);
  out.jonesNote = skipReason(options.jones, [&] { return jc.work; }, options.jonesBudget, "--jones");
  if (out.jonesNote.empty()) {
    // Progress only for a computation long enough to watch (about a tenth of a second).
    auto v = jonesPolynomial(pd, jc.work > 3e7 ? options.jonesProgress : BracketProgress());
    if (v)
      out.jones = v.value();
    else
      out.jonesNote = "none: " + v.error().message;
  } else if (options.jones != InvariantMode::Skip) {
    out.jonesNote += " (contraction width " + std::to_string(jc.width) + ")";
  }
  out.alexanderNote = skipReason(
      options.exact, [&] { return alexanderCost(code); }, options.exactBudget, "--invariants");
  if (out.alexanderNote.empty()) {
    auto a = alexanderPolynomial(code);
    if (a) {
      out.alexander = a.value();
      out.determinant = boost::multiprecision::abs(a->valueAt(-1));
    } else {
      out.alexanderNote = a.error().message;
    }
  }
  out.signatureNote = skipReason(
      options.exact, [&] { return signatureCost(code); }, options.exactBudget, "--invariants");
  if (out.signatureNote.empty()) {
    auto s = knotSignature(code);
    if (s)
      out.signature = s.value();
    else
      out.signatureNote = "none: " + s.error().message;
  }
  return out;
}

KnotInvariants connectedSumInvariants(const std::vector<KnotInvariants>& summands, const InvariantOptions& options) {
  KnotInvariants sum = computeInvariants(SignedCode{});
  // The coefficient operations of multiplying the summands' polynomials out one after
  // another, each weighted by the words of the coefficients (which grow by the bits of
  // each summand's coefficient sum).
  auto productCost = [&](bool jones) {
    double terms = 1, bits = 0, work = 0;
    for (const KnotInvariants& f : summands) {
      double t = 1, b = 1;
      if (jones && f.jones) {
        t = static_cast<double>(f.jones->terms().size());
      } else if (!jones && f.alexander) {
        t = static_cast<double>(f.alexander->coefficients.size());
        BigInt norm = 0;
        for (const BigInt& c : f.alexander->coefficients) norm += boost::multiprecision::abs(c);
        b = norm == 0 ? 1.0 : static_cast<double>(boost::multiprecision::msb(norm) + 1);
      }
      bits += b;
      work += terms * t * (jones ? 1.0 : 1.0 + bits / 64);
      terms += t - 1;
    }
    return work;
  };
  // Forced or skipped invariants were decided for the summands already.
  const std::string jonesSkip =
      options.jones != InvariantMode::Auto
          ? ""
          : skipReason(options.jones, [&] { return productCost(true); }, options.jonesBudget, "--jones");
  const std::string alexanderSkip =
      options.exact != InvariantMode::Auto
          ? ""
          : skipReason(options.exact, [&] { return productCost(false); }, options.exactBudget, "--invariants");
  if (!jonesSkip.empty()) {
    sum.jones.reset();
    sum.jonesNote = jonesSkip + " (the product of the factors' polynomials)";
  }
  if (!alexanderSkip.empty()) {
    sum.alexander.reset();
    sum.determinant.reset();
    sum.alexanderNote = alexanderSkip + " (the product of the factors' polynomials)";
  }
  for (std::size_t i = 0; i < summands.size(); ++i) {
    const KnotInvariants& f = summands[i];
    const std::string which = "not computed for factor " + std::to_string(i + 1);
    if (sum.jones && f.jones) {
      LaurentPolynomial product;
      bool overflow = false;
      for (const auto& [ea, ca] : sum.jones->terms())
        for (const auto& [eb, cb] : f.jones->terms()) {
          long long c = 0;
          overflow = overflow || __builtin_mul_overflow(ca, cb, &c) ||
                     __builtin_add_overflow(product.coefficient(ea + eb), c, &c);
          if (!overflow) product += LaurentPolynomial::monomial(c - product.coefficient(ea + eb), ea + eb);
        }
      if (overflow) sum.jonesNote = "a coefficient of the product overflows 64 bits";
      if (overflow)
        sum.jones.reset();
      else
        sum.jones = product;
    } else if (sum.jones) {
      sum.jones.reset();
      sum.jonesNote = which + ": " + f.jonesNote;
    }
    if (sum.alexander && f.alexander) {
      BigLaurent product;
      product.minDegree = sum.alexander->minDegree + f.alexander->minDegree;
      product.coefficients.assign(sum.alexander->coefficients.size() + f.alexander->coefficients.size() - 1,
                                  0);
      for (std::size_t a = 0; a < sum.alexander->coefficients.size(); ++a)
        for (std::size_t b = 0; b < f.alexander->coefficients.size(); ++b)
          product.coefficients[a + b] += sum.alexander->coefficients[a] * f.alexander->coefficients[b];
      sum.alexander = product;
      sum.determinant = *sum.determinant * *f.determinant;
    } else if (sum.alexander) {
      sum.alexander.reset();
      sum.determinant.reset();
      sum.alexanderNote = which + ": " + f.alexanderNote;
    }
    if (sum.signature && f.signature) {
      sum.signature = *sum.signature + *f.signature;
    } else if (sum.signature) {
      sum.signature.reset();
      sum.signatureNote = which + ": " + f.signatureNote;
    }
  }
  return sum;
}

}  // namespace knot::core
