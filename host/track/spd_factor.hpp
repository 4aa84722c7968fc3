#pragma once
// Small symmetric positive definite matrices (the 2x2 and 4x4 covariances of
// tracking and fusion): a fixed-size Cholesky factor, the inverse from it,
// and the exact 1-norm reciprocal condition number.
//
// Why not only Eigen's LLT: for a fixed 4x4, LLT's factorisation runs its
// general unblocked loop (~80 ns) and LLT::rcond, Hager's 1-norm estimator
// with several solves (Higham 1988, "FORTRAN codes for estimating the
// one-norm of a real or complex matrix", ACM TOMS 14(4)), ~300 ns; the
// multistatic pass judged and fused ~8 such matrices per time step. The
// explicit inverse of a 4x4 from its factor costs ~20 ns and gives the exact
// reciprocal condition 1 / (||A||_1 ||A^-1||_1).
//
// The estimator returns ||A^-1 v||_1 for a vector with ||v||_1 = 1, a lower
// bound on ||A^-1||_1, so its reciprocal condition is never below the exact
// one: where the exact value passes a threshold, the estimate passes it too.
// exact_rcond_passes uses that to skip the estimate without changing any
// decision (up to the rounding of the two computations).
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "track/state.hpp"

namespace semta::track {

// ||A||_1 of a symmetric matrix read from its lower triangle, as Eigen's LLT
// reads it (column j: A(j.., j) and A(j, ..j)).
template <int N>
double symmetric_l1_norm(const MatrixN<N>& a) {
  double norm = 0;
  for (int j = 0; j < N; ++j) {
    double column = 0;
    for (int i = j; i < N; ++i) column += std::abs(a(i, j));
    for (int k = 0; k < j; ++k) column += std::abs(a(j, k));
    norm = std::max(norm, column);
  }
  return norm;
}

// A = L L^T from the lower triangle of A (Cholesky-Banachiewicz). False when a
// pivot is not > 0 (A not positive definite to rounding, or not finite);
// then `lower` is not a factor.
template <int N>
bool cholesky_lower(const MatrixN<N>& a, MatrixN<N>& lower) {
  lower.setZero();
  for (int j = 0; j < N; ++j) {
    double pivot = a(j, j);
    for (int k = 0; k < j; ++k) pivot -= lower(j, k) * lower(j, k);
    if (!(pivot > 0)) return false;
    lower(j, j) = std::sqrt(pivot);
    for (int i = j + 1; i < N; ++i) {
      double s = a(i, j);
      for (int k = 0; k < j; ++k) s -= lower(i, k) * lower(j, k);
      lower(i, j) = s / lower(j, j);
    }
  }
  return true;
}

// (L L^T)^-1 = L^-T L^-1, L^-1 by forward substitution; exactly symmetric
// (each entry and its mirror are the same sum).
template <int N>
MatrixN<N> inverse_from_cholesky(const MatrixN<N>& lower) {
  MatrixN<N> li = MatrixN<N>::Zero();
  for (int j = 0; j < N; ++j) {
    li(j, j) = 1.0 / lower(j, j);
    for (int i = j + 1; i < N; ++i) {
      double s = 0;
      for (int k = j; k < i; ++k) s += lower(i, k) * li(k, j);
      li(i, j) = -s / lower(i, i);
    }
  }
  MatrixN<N> inverse;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j <= i; ++j) {
      double s = 0;
      for (int k = i; k < N; ++k) s += li(k, i) * li(k, j);
      inverse(i, j) = inverse(j, i) = s;
    }
  return inverse;
}

// X = (L L^T)^-1 B by forward and back substitution (the solve, not the
// inverse, as docs/ARCHITECTURE.md asks of a gain).
template <int N, int M>
Eigen::Matrix<double, N, M> cholesky_solve(const MatrixN<N>& lower, const Eigen::Matrix<double, N, M>& b) {
  Eigen::Matrix<double, N, M> x = b;
  for (int c = 0; c < M; ++c) {
    for (int i = 0; i < N; ++i) {  // L y = b
      double s = x(i, c);
      for (int k = 0; k < i; ++k) s -= lower(i, k) * x(k, c);
      x(i, c) = s / lower(i, i);
    }
    for (int i = N - 1; i >= 0; --i) {  // L^T x = y
      double s = x(i, c);
      for (int k = i + 1; k < N; ++k) s -= lower(k, i) * x(k, c);
      x(i, c) = s / lower(i, i);
    }
  }
  return x;
}

// 1 / (||A||_1 ||A^-1||_1) with A^-1 from the factor; 0 where that overflows
// or is not a number (never a false pass).
template <int N>
double exact_rcond(const MatrixN<N>& a, const MatrixN<N>& inverse) {
  const double r = 1.0 / (symmetric_l1_norm(a) * symmetric_l1_norm(inverse));
  return std::isfinite(r) ? r : 0.0;
}

// True when the exact reciprocal condition of the factored matrix is at
// least `min_rcond`, so that LLT::rcond (never below it) would pass too.
// False says nothing: the caller asks the estimate, as before.
template <int N>
bool exact_rcond_passes(const MatrixN<N>& a, const Eigen::LLT<MatrixN<N>>& factor, double min_rcond) {
  const MatrixN<N> lower = factor.matrixL();
  return exact_rcond(a, inverse_from_cholesky(lower)) >= min_rcond;
}

}  // namespace semta::track
