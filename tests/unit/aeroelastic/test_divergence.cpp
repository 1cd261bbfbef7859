// Static divergence (aeroelastic/divergence.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "brace/aeroelastic/divergence.hpp"
#include "brace/core/error.hpp"
#include "support/typical_section.hpp"

using namespace brace;

TEST(Divergence, TypicalSectionClosedForm) {
  // q_D = K_alpha / (2 pi c e), c = 2b, e = b (a + 1/2) (Bisplinghoff, Ashley & Halfman Sec. 8-1):
  // U_D / (b w_a) = sqrt(mu r^2 / (1 + 2 a)).
  test_support::TypicalSection ts;
  const auto r = aeroelastic::solve_divergence(ts.structure(), ts.table({0.0, 0.1}));
  ASSERT_EQ(r.status, Status::kSuccess) << r.message;
  const double ud = std::sqrt(ts.mu * ts.r2 / (1.0 + 2.0 * ts.a)) * ts.b * ts.omega_alpha;
  std::printf("U_D = %.15f, closed form %.15f\n", r.speed(ts.rho), ud);
  EXPECT_NEAR(r.speed(ts.rho), ud, 1e-12 * ud);
  ASSERT_EQ(r.dynamic_pressures.size(), 1u);  // plunge carries no steady stiffness loss
}

TEST(Divergence, ElasticAxisAheadOfTheAerodynamicCentreNeverDiverges) {
  test_support::TypicalSection ts;
  ts.a = -0.7;  // elastic axis ahead of the quarter chord
  const auto r = aeroelastic::solve_divergence(ts.structure(), ts.table({0.0, 0.1}));
  EXPECT_EQ(r.status, Status::kNoSolution);
  EXPECT_EQ(r.speed(1.0), 0.0);
}

TEST(Divergence, SizeMismatchIsAnError) {
  EXPECT_THROW((void)aeroelastic::solve_divergence(Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(3, 3)),
               ArgumentError);
}

TEST(Divergence, AQZeroToRoundingHasNoDivergence) {
  // Boxes that do not move (a spline on a clamped node) give Q(0) = 0 or rounding noise: no
  // dynamic pressure makes K - q Q(0) singular. It reported "q_D = 1 Pa, success" (issue 19
  // item 2); a root is now kept only where (K - q Q0) v = 0 holds to rounding.
  const Eigen::MatrixXd k = Eigen::Vector3d(1.0e3, 4.0e3, 9.0e3).asDiagonal();
  for (double scale : {0.0, 1e-300, 1e-30}) {
    const Eigen::MatrixXd q0 = scale * Eigen::MatrixXd::Random(3, 3);
    const auto r = aeroelastic::solve_divergence(k, q0);
    std::printf("Q0 scale %g: %s, %zu roots\n", scale, r.message.c_str(), r.dynamic_pressures.size());
    if (scale == 0.0) {
      EXPECT_EQ(r.status, Status::kNoSolution);
      EXPECT_TRUE(r.dynamic_pressures.empty());
    }
    for (double q : r.dynamic_pressures) EXPECT_GT(q, 1e20) << "a divergence pressure from rounding";
  }
  // and a real root survives: Q0 = diag(1, 0, 0) diverges at q = K_11 exactly
  Eigen::MatrixXd q0 = Eigen::MatrixXd::Zero(3, 3);
  q0(0, 0) = 1.0;
  const auto r = aeroelastic::solve_divergence(k, q0);
  ASSERT_EQ(r.dynamic_pressures.size(), 1u);
  EXPECT_NEAR(r.dynamic_pressures.front(), 1.0e3, 1e-9);
}
