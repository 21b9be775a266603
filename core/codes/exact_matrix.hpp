#pragma once
// Exact integer linear algebra for the knot invariants: determinants of matrix pencils
// and characteristic polynomials of integer matrices, computed modulo word-sized primes
// and reconstructed by the Chinese remainder theorem from an a-priori bound on the
// result, so the answer is exact (no floating point, no probabilistic step).

#include <boost/multiprecision/cpp_int.hpp>
#include <vector>

namespace knot::core {

// Arbitrary-precision integers.
using BigInt = boost::multiprecision::cpp_int;

// A dense square integer matrix, row by row.
using IntMatrix = std::vector<std::vector<long long>>;

// A bound on the absolute value of every coefficient of det(A0 + t·A1): the product over
// the rows of the Euclidean norm of (|a0| + |a1|) entry by entry (Hadamard's inequality on
// the unit circle, where |a0 + t·a1| ≤ |a0| + |a1|, and |c_k| ≤ max over |t| = 1).
BigInt pencilDeterminantBound(const IntMatrix& a0, const IntMatrix& a1);

// det(A0 + t·A1) for square integer matrices of one size N: the coefficients of
// t^0 … t^N, exact, given a bound on their absolute values (pencilDeterminantBound).
// The empty matrix has determinant 1.
std::vector<BigInt> pencilDeterminant(const IntMatrix& a0, const IntMatrix& a1, const BigInt& bound);

// A bound on the absolute value of every coefficient of the characteristic polynomial of
// A: (1 + R)^N with R the largest absolute row sum (which bounds every eigenvalue).
BigInt characteristicPolynomialBound(const IntMatrix& a);

// The characteristic polynomial det(x·I − A) of a square integer matrix: the coefficients
// of x^0 … x^N (the last is 1), exact, given a bound on them.
std::vector<BigInt> characteristicPolynomial(const IntMatrix& a, const BigInt& bound);

// How many of the primes used the reconstruction of integers of absolute value at most
// `bound` takes (their product exceeds twice the bound).
int primesNeeded(const BigInt& bound);

// primesNeeded for a bound given by its base-2 logarithm, for estimates of large
// matrices whose bound is not worth computing exactly (the rounding of the logarithms
// may make it one more or one less).
int primesNeededForBits(double log2Bound);

// The word operations (multiplications modulo a prime) of pencilDeterminant or
// characteristicPolynomial on an N×N matrix with `primes` primes, for budgets.
double exactMatrixCost(int n, int primes);

}  // namespace knot::core
