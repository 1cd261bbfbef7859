#pragma once
/// \file
/// Dense LU factorisation with partial pivoting and its reciprocal condition number. The
/// factorisation is Eigen's PartialPivLU (LAPACK zgetrf / dgetrf through LAPACKE in this build);
/// the condition estimate is LAPACK's zgecon / dgecon on the factors (the 1-norm estimator of
/// Hager and Higham, N. J. Higham, ACM TOMS 14(4), 1988: a few triangular solves, O(n^2)).
/// Eigen's own PartialPivLU::rcond() gives the same estimate but measured 0.14 s against the
/// factorisation's 0.06 s for a 1,000 x 1,000 complex matrix on 2 cores (bench/RESULTS.md).

#include <Eigen/LU>

namespace brace {

template <class Matrix>
struct DenseLu {
  Eigen::PartialPivLU<Matrix> lu;
  double rcond = 0.0;  ///< reciprocal condition number in the 1-norm (estimate); 0 when singular
};

/// Factorises the square matrix A and estimates 1 / (||A||_1 ||A^-1||_1). A non-finite or empty
/// A is not factorised and gives rcond = 0: callers test rcond > tolerance before solving.
[[nodiscard]] DenseLu<Eigen::MatrixXcd> factorise(const Eigen::MatrixXcd& A);
[[nodiscard]] DenseLu<Eigen::MatrixXd> factorise(const Eigen::MatrixXd& A);

}  // namespace brace
