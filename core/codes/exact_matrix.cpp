#include "core/codes/exact_matrix.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <stdexcept>

namespace knot::core {

namespace {

using u64 = std::uint64_t;
using Row = std::vector<u64>;
using ModMatrix = std::vector<Row>;

u64 powMod(u64 b, u64 e, u64 m) {
  u64 r = 1 % m;
  b %= m;
  for (; e; e >>= 1, b = b * b % m)
    if (e & 1) r = r * b % m;
  return r;
}

// Deterministic Miller–Rabin for n < 3 215 031 751 (bases 2, 3, 5, 7).
bool isPrime(u64 n) {
  if (n < 2) return false;
  for (u64 p : {2u, 3u, 5u, 7u})
    if (n % p == 0) return n == p;
  u64 d = n - 1;
  int r = 0;
  while (d % 2 == 0) d /= 2, ++r;
  for (u64 a : {2u, 3u, 5u, 7u}) {
    u64 x = powMod(a, d, n);
    if (x == 1 || x == n - 1) continue;
    bool composite = true;
    for (int i = 1; i < r && composite; ++i) {
      x = x * x % n;
      if (x == n - 1) composite = false;
    }
    if (composite) return false;
  }
  return true;
}

// The k-th prime below 2^31, descending from the largest; products of two residues fit
// in 64 bits.
u64 prime(int k) {
  static std::mutex mutex;
  static std::vector<u64> primes;
  std::lock_guard<std::mutex> lock(mutex);
  u64 next = primes.empty() ? (1ull << 31) - 1 : primes.back() - 2;
  while (static_cast<int>(primes.size()) <= k) {
    while (!isPrime(next)) next -= 2;
    primes.push_back(next);
    next -= 2;
  }
  return primes[k];
}

u64 inverseMod(u64 a, u64 p) { return powMod(a, p - 2, p); }

u64 reduce(long long v, u64 p) {
  const long long r = v % static_cast<long long>(p);
  return static_cast<u64>(r < 0 ? r + static_cast<long long>(p) : r);
}

// Solves A·X = B modulo p in place (B becomes X); false if A is singular modulo p.
// Returns det(A) mod p through `det`.
bool solveMod(ModMatrix a, ModMatrix& b, u64 p, u64& det) {
  const std::size_t n = a.size();
  det = 1;
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t piv = k;
    while (piv < n && a[piv][k] == 0) ++piv;
    if (piv == n) return false;
    if (piv != k) {
      std::swap(a[piv], a[k]);
      std::swap(b[piv], b[k]);
      det = (p - det) % p;
    }
    det = det * a[k][k] % p;
    const u64 inv = inverseMod(a[k][k], p);
    for (std::size_t j = k; j < n; ++j) a[k][j] = a[k][j] * inv % p;
    for (std::size_t j = 0; j < n; ++j) b[k][j] = b[k][j] * inv % p;
    for (std::size_t i = 0; i < n; ++i) {
      if (i == k || a[i][k] == 0) continue;
      const u64 f = a[i][k];
      for (std::size_t j = k; j < n; ++j) a[i][j] = (a[i][j] + (p - f) * a[k][j]) % p;
      for (std::size_t j = 0; j < n; ++j) b[i][j] = (b[i][j] + (p - f) * b[k][j]) % p;
    }
  }
  return true;
}

// det(x·I − H) modulo p: H is reduced to upper Hessenberg form by similarity, then the
// characteristic polynomial follows from the recurrence on its leading blocks.
std::vector<u64> charpolyMod(ModMatrix h, u64 p) {
  const std::size_t n = h.size();
  for (std::size_t k = 0; k + 2 < n; ++k) {
    std::size_t piv = k + 1;
    while (piv < n && h[piv][k] == 0) ++piv;
    if (piv == n) continue;
    if (piv != k + 1) {
      std::swap(h[piv], h[k + 1]);
      for (std::size_t i = 0; i < n; ++i) std::swap(h[i][piv], h[i][k + 1]);
    }
    const u64 inv = inverseMod(h[k + 1][k], p);
    for (std::size_t i = k + 2; i < n; ++i) {
      if (h[i][k] == 0) continue;
      const u64 f = h[i][k] * inv % p;
      // Row i −= f · row k+1, then column k+1 += f · column i (the inverse similarity).
      for (std::size_t j = 0; j < n; ++j) h[i][j] = (h[i][j] + (p - f) * h[k + 1][j]) % p;
      for (std::size_t j = 0; j < n; ++j) h[j][k + 1] = (h[j][k + 1] + f * h[j][i]) % p;
    }
  }
  // P_m(x) = (x − h[m−1][m−1]) P_{m−1}(x) − Σ_i (Π_j h[j][j−1]) h[i][m−1] P_i(x).
  std::vector<std::vector<u64>> poly(n + 1);
  poly[0] = {1};
  for (std::size_t m = 1; m <= n; ++m) {
    std::vector<u64> q(m + 1, 0);
    const std::vector<u64>& prev = poly[m - 1];
    for (std::size_t k = 0; k < prev.size(); ++k) {
      q[k + 1] = (q[k + 1] + prev[k]) % p;
      q[k] = (q[k] + (p - h[m - 1][m - 1]) * prev[k]) % p;
    }
    u64 t = 1;
    for (std::size_t i = 1; i < m; ++i) {
      t = t * h[m - i][m - i - 1] % p;
      const u64 f = t * h[m - i - 1][m - 1] % p;
      if (f == 0) continue;
      const std::vector<u64>& lower = poly[m - i - 1];
      for (std::size_t k = 0; k < lower.size(); ++k) q[k] = (q[k] + (p - f) * lower[k]) % p;
    }
    poly[m] = std::move(q);
  }
  return poly[n];
}

// det(A0 + t·A1) modulo p as coefficients of t^0..t^n.
std::vector<u64> pencilDeterminantMod(const IntMatrix& a0, const IntMatrix& a1, u64 p) {
  const std::size_t n = a0.size();
  // A point t0 where A = A0 + t0·A1 is invertible: det(A0 + t·A1) = det(A)·det(I + s·X)
  // with s = t − t0 and X = A⁻¹·A1. The determinant is a polynomial of degree ≤ n, so
  // one of n + 1 points works unless it vanishes modulo p.
  for (u64 t0 = 0; t0 <= n + 1; ++t0) {
    ModMatrix a(n, Row(n)), x(n, Row(n));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        x[i][j] = reduce(a1[i][j], p);
        a[i][j] = (reduce(a0[i][j], p) + t0 * x[i][j]) % p;
      }
    u64 det = 0;
    if (!solveMod(a, x, p, det)) continue;
    // det(I + s·X) = Σ_k c_k (−1)^(n−k) s^(n−k), c the characteristic polynomial of X.
    const std::vector<u64> c = charpolyMod(x, p);
    std::vector<u64> inS(n + 1, 0);
    for (std::size_t k = 0; k <= n; ++k) {
      const u64 v = c[k] * det % p;
      inS[n - k] = ((n - k) % 2 == 0) ? v : (p - v) % p;
    }
    // Back to t: Horner's rule in (t − t0).
    std::vector<u64> inT(n + 1, 0);
    for (std::size_t j = n + 1; j-- > 0;) {
      // inT ← inT · (t − t0) + inS[j]
      for (std::size_t k = n; k > 0; --k) inT[k] = (inT[k - 1] + (p - t0 % p) * inT[k]) % p;
      inT[0] = ((p - t0 % p) * inT[0] + inS[j]) % p;
    }
    return inT;
  }
  return std::vector<u64>(n + 1, 0);
}

// Reconstructs integers of absolute value ≤ bound from residues modulo the first primes:
// `residues(p)` gives the vector of residues modulo p.
template <class Residues>
std::vector<BigInt> reconstruct(std::size_t size, const BigInt& bound, Residues residues) {
  const int count = primesNeeded(bound);
  std::vector<BigInt> value(size, 0);
  BigInt modulus = 1;
  for (int k = 0; k < count; ++k) {
    const u64 p = prime(k);
    const std::vector<u64> r = residues(p);
    const u64 mInv = inverseMod(static_cast<u64>(modulus % p), p);
    for (std::size_t i = 0; i < size; ++i) {
      const u64 cur = static_cast<u64>(value[i] % p);
      const u64 step = (r[i] + p - cur) % p * mInv % p;
      value[i] += modulus * step;
    }
    modulus *= p;
  }
  const BigInt half = modulus / 2;
  for (BigInt& v : value)
    if (v > half) v -= modulus;
  return value;
}

}  // namespace

int primesNeeded(const BigInt& bound) {
  BigInt product = 1;
  int k = 0;
  while (product <= 2 * bound) product *= prime(k++);
  return k;
}

int primesNeededForBits(double log2Bound) {
  double bits = 0;
  int k = 0;
  while (bits <= log2Bound + 1) bits += std::log2(static_cast<double>(prime(k++)));
  return k;
}

double exactMatrixCost(int n, int primes) {
  const double d = n;
  return 6.0 * d * d * d * primes + 1;
}

BigInt pencilDeterminantBound(const IntMatrix& a0, const IntMatrix& a1) {
  BigInt squared = 1;
  for (std::size_t i = 0; i < a0.size(); ++i) {
    BigInt row = 0;
    for (std::size_t j = 0; j < a0[i].size(); ++j) {
      const BigInt e = std::llabs(a0[i][j]) + std::llabs(a1[i][j]);
      row += e * e;
    }
    squared *= row;
  }
  BigInt root = boost::multiprecision::sqrt(squared);
  if (root * root < squared) root += 1;
  return root;
}

std::vector<BigInt> pencilDeterminant(const IntMatrix& a0, const IntMatrix& a1, const BigInt& bound) {
  if (a0.empty()) return {BigInt(1)};
  return reconstruct(a0.size() + 1, bound, [&](u64 p) { return pencilDeterminantMod(a0, a1, p); });
}

BigInt characteristicPolynomialBound(const IntMatrix& a) {
  long long r = 0;
  for (const auto& row : a) {
    long long s = 0;
    for (long long x : row) s += std::llabs(x);
    r = std::max(r, s);
  }
  return boost::multiprecision::pow(BigInt(1 + r), static_cast<unsigned>(a.size()));
}

std::vector<BigInt> characteristicPolynomial(const IntMatrix& a, const BigInt& bound) {
  if (a.empty()) return {BigInt(1)};
  return reconstruct(a.size() + 1, bound, [&](u64 p) {
    ModMatrix h(a.size(), Row(a.size()));
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t j = 0; j < a.size(); ++j) h[i][j] = reduce(a[i][j], p);
    return charpolyMod(std::move(h), p);
  });
}

}  // namespace knot::core
