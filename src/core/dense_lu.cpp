#include "brace/core/dense_lu.hpp"

#include <cmath>
#include <complex>

#include "brace/core/error.hpp"

namespace brace {

namespace {
template <class Matrix, class Gecon>
DenseLu<Matrix> factorise_with(const Matrix& A, Gecon gecon) {
  if (A.rows() != A.cols()) throw ArgumentError("factorise: the matrix is not square");
  DenseLu<Matrix> out;
  if (A.size() == 0 || !A.allFinite()) return out;  // (getrf's pivot search is undefined on NaN)
  out.lu.compute(A);
  const double anorm = A.cwiseAbs().colwise().sum().maxCoeff();
  if (!(anorm > 0.0)) return out;
  double rcond = 0.0;
  const int info = gecon(static_cast<int>(A.rows()), out.lu.matrixLU().data(), anorm, &rcond);
  out.rcond = info == 0 && std::isfinite(rcond) ? rcond : 0.0;
  return out;
}
}  // namespace

DenseLu<Eigen::MatrixXcd> factorise(const Eigen::MatrixXcd& A) {
  return factorise_with(A, [](int n, const std::complex<double>* lu, double anorm, double* rcond) {
    return static_cast<int>(LAPACKE_zgecon(LAPACK_COL_MAJOR, '1', n, reinterpret_cast<const lapack_complex_double*>(lu),
                                           n, anorm, rcond));
  });
}

DenseLu<Eigen::MatrixXd> factorise(const Eigen::MatrixXd& A) {
  return factorise_with(A, [](int n, const double* lu, double anorm, double* rcond) {
    return static_cast<int>(LAPACKE_dgecon(LAPACK_COL_MAJOR, '1', n, lu, n, anorm, rcond));
  });
}

}  // namespace brace
