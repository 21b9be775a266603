#include "core/codes/signature.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <utility>

namespace knot::core {

namespace {

// The Goeritz form of the faces of colour `white`, before the first row and column are
// dropped, as its crossings' contributions: each adds η to two diagonal entries and −η to
// the two entries between its white faces (given by their indices among the white faces).
struct GoeritzTerms {
  int size = 0;  // white faces
  std::vector<std::array<int, 3>> terms;  // i, j (i ≠ j), η
  int correction = 0;
};

GoeritzTerms goeritzTerms(const SignedCode& code, const DiagramFaces& faces, int white) {
  std::vector<int> index(faces.faces.size(), -1);
  GoeritzTerms out;
  for (std::size_t f = 0; f < faces.faces.size(); ++f)
    if (faces.colour[f] == white) index[f] = out.size++;
  for (int c = 0; c < code.crossingCount(); ++c) {
    const bool whiteAB = faces.colour[faces.face(c, 0)] == white;  // white corners a–b and c–d
    const int eta = whiteAB ? 1 : -1;
    const int s = whiteAB ? 0 : 1;
    const int i = index[faces.face(c, s)], j = index[faces.face(c, s + 2)];
    // Corner a–b is incoming under, outgoing over for a positive crossing (the over-strand
    // leaves at b) and incoming–incoming for a negative one; b–c the other way round.
    const bool mixed = (code.signs[c] > 0) == whiteAB;
    if (mixed) out.correction += eta;
    if (i != j) out.terms.push_back({i, j, eta});
  }
  return out;
}

}  // namespace

GoeritzForm goeritzForm(const SignedCode& code, const DiagramFaces& faces, int white) {
  const GoeritzTerms t = goeritzTerms(code, faces, white);
  GoeritzForm out;
  out.correction = t.correction;
  // The full form over every white face; the first row and column are dropped below.
  IntMatrix g(t.size, std::vector<long long>(t.size, 0));
  for (const auto& [i, j, eta] : t.terms) {
    g[i][j] -= eta;
    g[j][i] -= eta;
    g[i][i] += eta;
    g[j][j] += eta;
  }
  for (std::size_t r = 1; r < g.size(); ++r) out.matrix.emplace_back(g[r].begin() + 1, g[r].end());
  return out;
}

Result<int> matrixSignature(const IntMatrix& symmetric) {
  const std::vector<BigInt> chi =
      characteristicPolynomial(symmetric, characteristicPolynomialBound(symmetric));
  const int n = static_cast<int>(symmetric.size());
  int zero = 0;
  while (zero < n && chi[zero] == 0) ++zero;
  // Sign changes of χ(x) count the positive eigenvalues, those of χ(−x) the negative ones.
  auto changes = [&](bool negate) {
    int count = 0, last = 0;
    for (int k = zero; k <= n; ++k) {
      const int s = chi[k].sign() * ((negate && k % 2 != 0) ? -1 : 1);
      if (s == 0) continue;
      if (last != 0 && s != last) ++count;
      last = s;
    }
    return count;
  };
  const int positive = changes(false), negative = changes(true);
  if (positive + negative + zero != n)
    return Error::internal(
        "matrixSignature(): the characteristic polynomial of a symmetric matrix has non-real roots");
  return positive - negative;
}

Result<int> knotSignature(const SignedCode& code) {
  if (code.crossingCount() == 0) return 0;
  auto faces = diagramFaces(code);
  if (!faces) return faces.error();
  int values[2] = {0, 0};
  for (int white = 0; white < 2; ++white) {
    const GoeritzForm form = goeritzForm(code, faces.value(), white);
    auto s = matrixSignature(form.matrix);
    if (!s) return s.error();
    values[white] = s.value() - form.correction;
  }
  if (values[0] != values[1])
    return Error::internal("knotSignature(): the two checkerboard colourings give " +
                           std::to_string(values[0]) + " and " + std::to_string(values[1]));
  return values[0];
}

double signatureCost(const SignedCode& code) {
  if (code.crossingCount() == 0) return 1;
  auto faces = diagramFaces(code);
  if (!faces) return 1;
  double cost = 0;
  for (int white = 0; white < 2; ++white) {
    // characteristicPolynomialBound, (1 + R)^N, from the form's terms: no matrix is built,
    // so the estimate of a large code is cheap.
    const GoeritzTerms t = goeritzTerms(code, faces.value(), white);
    std::map<std::pair<int, int>, long long> entries;
    for (const auto& [i, j, eta] : t.terms) {
      entries[{i, j}] -= eta;
      entries[{j, i}] -= eta;
      entries[{i, i}] += eta;
      entries[{j, j}] += eta;
    }
    std::vector<long long> rowSum(t.size, 0);
    for (const auto& [at, value] : entries)
      if (at.first > 0 && at.second > 0) rowSum[at.first] += std::llabs(value);
    const long long r = rowSum.empty() ? 0 : *std::max_element(rowSum.begin(), rowSum.end());
    const int n = std::max(0, t.size - 1);
    cost += exactMatrixCost(n, primesNeededForBits(n * std::log2(1.0 + static_cast<double>(r))));
  }
  return cost;
}

}  // namespace knot::core
