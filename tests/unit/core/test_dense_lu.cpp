// factorise (core/dense_lu.hpp): the LU solves, and LAPACK's condition estimate against the exact
// 1-norm condition number (Hager-Higham's estimator bounds ||A^-1||_1 from below, so the estimated
// reciprocal is >= the exact one; Higham 1988 reports it within a factor 3 in practice).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <complex>
#include <cstdio>
#include <limits>

#include "brace/core/dense_lu.hpp"

using cd = std::complex<double>;

namespace {
template <class M>
double exact_rcond(const M& A) {
  const M inv = A.inverse();
  return 1.0 / (A.cwiseAbs().colwise().sum().maxCoeff() * inv.cwiseAbs().colwise().sum().maxCoeff());
}
}  // namespace

TEST(DenseLu, SolvesAndEstimatesTheConditionNumber) {
  std::srand(7);
  for (int n : {1, 5, 40, 200}) {
    Eigen::MatrixXcd A = Eigen::MatrixXcd::Random(n, n);
    A.diagonal().array() += cd(0.5, 0.2);
    const auto f = brace::factorise(A);
    const Eigen::VectorXcd b = Eigen::VectorXcd::Random(n);
    EXPECT_LT((A * f.lu.solve(b) - b).norm(), 1e-12 * b.norm() / f.rcond);
    const double exact = exact_rcond(A);
    std::printf("complex n %3d: rcond estimate %.6e, exact %.6e, Eigen's %.6e\n", n, f.rcond, exact, f.lu.rcond());
    EXPECT_GE(f.rcond, exact * (1.0 - 1e-12));
    EXPECT_LE(f.rcond, 3.0 * exact);
    Eigen::MatrixXd R = Eigen::MatrixXd::Random(n, n);
    R.diagonal().array() += 0.3;
    const auto g = brace::factorise(R);
    const double exact_r = exact_rcond(R);
    std::printf("real    n %3d: rcond estimate %.6e, exact %.6e\n", n, g.rcond, exact_r);
    EXPECT_GE(g.rcond, exact_r * (1.0 - 1e-12));
    EXPECT_LE(g.rcond, 3.0 * exact_r);
  }
}

TEST(DenseLu, SingularAndNonFiniteMatricesHaveNoCondition) {
  Eigen::MatrixXcd S = Eigen::MatrixXcd::Random(6, 6);
  S.col(3) = S.col(1) * cd(2.0, -1.0);
  EXPECT_LT(brace::factorise(S).rcond, 1e-14);
  Eigen::MatrixXd N = Eigen::MatrixXd::Identity(3, 3);
  N(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(brace::factorise(N).rcond, 0.0);
  const Eigen::MatrixXd Z = Eigen::MatrixXd::Zero(4, 4);
  EXPECT_EQ(brace::factorise(Z).rcond, 0.0);
}
