#include "brace/aeroelastic/divergence.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "brace/core/error.hpp"

namespace brace::aeroelastic {

double DivergenceResult::speed(double density) const {
  if (dynamic_pressures.empty() || !(density > 0.0)) return 0.0;
  return std::sqrt(2.0 * dynamic_pressures.front() / density);
}

DivergenceResult solve_divergence(const Eigen::MatrixXd& K, const Eigen::MatrixXd& Q0) {
  if (K.rows() != K.cols() || Q0.rows() != K.rows() || Q0.cols() != K.cols())
    throw ArgumentError("divergence: stiffness " + std::to_string(K.rows()) + " x " + std::to_string(K.cols()) +
                        " and aerodynamic matrix " + std::to_string(Q0.rows()) + " x " + std::to_string(Q0.cols()) +
                        " must be square and of one size");
  DivergenceResult r;
  // 1/q are the eigenvalues of the pencil (Q0, K): mu Q0... solve Q0 u = mu K u as a general
  // (non-symmetric) generalized problem; q = 1/mu for real mu > 0.
  Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> ges(Q0, K, true);
  const Eigen::VectorXcd alpha = ges.alphas();
  const Eigen::VectorXd beta = ges.betas();
  struct Root {
    double q;
    Eigen::VectorXd shape;
  };
  std::vector<Root> roots;
  for (Eigen::Index j = 0; j < alpha.size(); ++j) {
    // mu = alpha / beta = 1/q: q = beta / alpha
    if (std::abs(alpha[j]) == 0.0) continue;  // q infinite
    const std::complex<double> q = beta[j] / alpha[j];
    if (!(q.real() > 0.0) || std::abs(q.imag()) > 1e-8 * std::abs(q)) continue;
    Eigen::VectorXd v = ges.eigenvectors().col(j).real();
    if (!(v.norm() > 0.0) || !std::isfinite(q.real())) continue;
    v /= v.norm();
    // A root only where the aerodynamic stiffness can balance the structure's: q Q0 v of the size
    // of K v (equal at an exact root). A Q(0) that is zero to rounding (boxes that do not move)
    // fails this (it gave "q_D = 1 Pa, success"); the test does not depend on the accuracy of v.
    if (!(q.real() * (Q0 * v).norm() > 1e-6 * (K * v).norm())) continue;
    roots.push_back({q.real(), v});
  }
  std::sort(roots.begin(), roots.end(), [](const Root& a, const Root& b) { return a.q < b.q; });
  for (const Root& x : roots) {
    r.dynamic_pressures.push_back(x.q);
    r.shapes.push_back(x.shape);
  }
  if (roots.empty()) {
    r.status = Status::kNoSolution;
    r.message = "no divergence: K - q Q(0) has no positive real singular point";
  } else {
    r.message = "lowest divergence dynamic pressure " + std::to_string(roots.front().q) + " Pa";
  }
  return r;
}

DivergenceResult solve_divergence(const ModalStructure& structure, const GafTable& gaf) {
  structure.validate();
  gaf.validate();
  return solve_divergence(structure.stiffness, gaf.at(0.0).real());
}

}  // namespace brace::aeroelastic
