#include "brace/structure/material.hpp"

#include <optional>

#include <algorithm>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

#include "brace/core/error.hpp"
#include "brace/core/text.hpp"

namespace brace::structure {

namespace {
std::string num(double v) { return format_g(v, 10); }
template <class M>
bool positive_definite(const M& a) {
  if (!a.allFinite()) return false;
  if ((a - a.transpose()).norm() > 1e-12 * a.norm()) return false;
  Eigen::SelfAdjointEigenSolver<M> es(a, Eigen::EigenvaluesOnly);
  return es.eigenvalues().minCoeff() > 1e-14 * std::max(es.eigenvalues().maxCoeff(), 0.0);
}
// Engineering-strain transformation: eps_material = T eps_xy for material axis 1 at `angle`.
Eigen::Matrix3d strain_rotation(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix3d t;
  t << c * c, s * s, c * s, s * s, c * c, -c * s, -2 * c * s, 2 * c * s, c * c - s * s;
  return t;
}
Eigen::Matrix2d shear_rotation(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix2d r;
  r << c, s, -s, c;
  return r;
}
}  // namespace

void PlaneStressMaterial::validate(const std::string& name) const {
  const std::string pre = name.empty() ? std::string() : name + ": ";
  if (!positive_definite(q)) throw ArgumentError(pre + "the plane-stress matrix Q is not symmetric positive definite");
  if (!positive_definite(shear))
    throw ArgumentError(pre + "the transverse shear matrix is not symmetric positive definite");
  if (!(density >= 0.0)) throw ArgumentError(pre + "density " + num(density) + " must be >= 0");
}

PlaneStressMaterial plane_stress(const IsotropicMaterial& m) {
  double e = m.youngs_modulus, g = m.shear_modulus, nu = m.poisson_ratio;
  if (e == 0.0 && g == 0.0) throw ArgumentError("MAT1: E and G are both zero; give at least one");
  if (e == 0.0) e = 2.0 * g * (1.0 + nu);
  if (g == 0.0) g = e / (2.0 * (1.0 + nu));
  if (!(e > 0.0)) throw ArgumentError("MAT1: E = " + num(e) + " must be > 0");
  if (!(g > 0.0)) throw ArgumentError("MAT1: G = " + num(g) + " must be > 0");
  if (!(nu > -1.0 && nu < 0.5)) throw ArgumentError("MAT1: nu = " + num(nu) + " must be in (-1, 0.5)");
  if (!(m.density >= 0.0)) throw ArgumentError("MAT1: density = " + num(m.density) + " must be >= 0");
  PlaneStressMaterial p;
  const double f = e / (1.0 - nu * nu);
  // In-plane shear term from G (NASTRAN MAT1 with all three given uses G for shear).
  p.q << f, f * nu, 0, f * nu, f, 0, 0, 0, g;
  p.shear = g * Eigen::Matrix2d::Identity();
  p.density = m.density;
  return p;
}

PlaneStressMaterial plane_stress(const OrthotropicMaterial& m) {
  if (!(m.e1 > 0.0)) throw ArgumentError("MAT8: E1 = " + num(m.e1) + " must be > 0");
  if (!(m.e2 > 0.0)) throw ArgumentError("MAT8: E2 = " + num(m.e2) + " must be > 0");
  if (!(m.g12 > 0.0)) throw ArgumentError("MAT8: G12 = " + num(m.g12) + " must be > 0");
  const double nu21 = m.nu12 * m.e2 / m.e1;
  const double den = 1.0 - m.nu12 * nu21;
  if (!(den > 0.0))
    throw ArgumentError("MAT8: nu12 = " + num(m.nu12) + " gives 1 - nu12 nu21 = " + num(den) +
                        " <= 0 (not positive definite)");
  const double g1 = m.g1z > 0.0 ? m.g1z : m.g12, g2 = m.g2z > 0.0 ? m.g2z : m.g12;
  if (m.g1z < 0.0 || m.g2z < 0.0) throw ArgumentError("MAT8: G1Z and G2Z must be >= 0 (0 = G12)");
  if (!(m.density >= 0.0)) throw ArgumentError("MAT8: density = " + num(m.density) + " must be >= 0");
  PlaneStressMaterial p;
  p.q << m.e1 / den, m.nu12 * m.e2 / den, 0, m.nu12 * m.e2 / den, m.e2 / den, 0, 0, 0, m.g12;
  p.shear << g1, 0, 0, g2;
  p.density = m.density;
  return p;
}

PlaneStressMaterial plane_stress(const AnisotropicMaterial& m) {
  PlaneStressMaterial p{m.q, m.shear, m.density};
  p.validate("MAT2");
  return p;
}

PlaneStressMaterial rotate(const PlaneStressMaterial& m, double angle) {
  const Eigen::Matrix3d t = strain_rotation(angle);
  const Eigen::Matrix2d r = shear_rotation(angle);
  PlaneStressMaterial p = m;
  p.q = t.transpose() * m.q * t;
  p.shear = r.transpose() * m.shear * r;
  return p;
}

void ShellSection::validate(const std::string& name) const {
  const std::string pre = name.empty() ? std::string() : name + ": ";
  if (!(thickness > 0.0)) throw ArgumentError(pre + "thickness " + num(thickness) + " must be > 0");
  if (!positive_definite(a)) throw ArgumentError(pre + "the membrane stiffness A is not symmetric positive definite");
  if (!positive_definite(d)) throw ArgumentError(pre + "the bending stiffness D is not symmetric positive definite");
  Eigen::Matrix<double, 6, 6> abd;
  abd << a, b, b.transpose(), d;
  // A and D differ by t^2: scale before the definiteness test.
  const double sa = 1.0 / std::sqrt(a.trace()), sd = 1.0 / std::sqrt(d.trace());
  Eigen::Matrix<double, 6, 1> s;
  s << sa, sa, sa, sd, sd, sd;
  if (!positive_definite(Eigen::Matrix<double, 6, 6>(s.asDiagonal() * abd * s.asDiagonal())))
    throw ArgumentError(pre + "the section law [[A, B], [B, D]] is not symmetric positive definite");
  if (!positive_definite(shear)) throw ArgumentError(pre + "the transverse shear stiffness is not positive definite");
  if (!(mass_per_area >= 0.0)) throw ArgumentError(pre + "mass per area " + num(mass_per_area) + " must be >= 0");
  if (!(mass_inertia >= 0.0)) throw ArgumentError(pre + "rotary inertia " + num(mass_inertia) + " must be >= 0");
}

ShellSection rotate(const ShellSection& s, double angle) {
  const Eigen::Matrix3d t = strain_rotation(angle);
  const Eigen::Matrix2d r = shear_rotation(angle);
  ShellSection o = s;
  o.a = t.transpose() * s.a * t;
  o.b = t.transpose() * s.b * t;
  o.d = t.transpose() * s.d * t;
  o.shear = r.transpose() * s.shear * r;
  return o;
}

ShellSection homogeneous_section(const PlaneStressMaterial& m, double t, const HomogeneousShellOptions& o) {
  m.validate("PSHELL material");
  if (!(t > 0.0)) throw ArgumentError("PSHELL: thickness T = " + num(t) + " must be > 0");
  if (!(o.bending_ratio > 0.0)) throw ArgumentError("PSHELL: 12I/T**3 = " + num(o.bending_ratio) + " must be > 0");
  if (!(o.shear_ratio > 0.0)) throw ArgumentError("PSHELL: TS/T = " + num(o.shear_ratio) + " must be > 0");
  if (!(o.non_structural_mass >= 0.0))
    throw ArgumentError("PSHELL: NSM = " + num(o.non_structural_mass) + " must be >= 0");
  ShellSection s;
  s.a = m.q * t;
  s.d = m.q * (o.bending_ratio * t * t * t / 12.0);
  s.shear = m.shear * (o.shear_ratio * t);
  s.thickness = t;
  s.mass_per_area = m.density * t + o.non_structural_mass;
  s.mass_inertia = m.density * t * t * t / 12.0;
  return s;
}

ShellSection laminate_section(const Laminate& lam) {
  if (lam.plies.empty()) throw ArgumentError("PCOMP: no plies");
  if (!(lam.shear_ratio > 0.0)) throw ArgumentError("PCOMP: shear ratio " + num(lam.shear_ratio) + " must be > 0");
  if (!(lam.non_structural_mass >= 0.0))
    throw ArgumentError("PCOMP: NSM = " + num(lam.non_structural_mass) + " must be >= 0");
  double total = 0.0;
  for (std::size_t k = 0; k < lam.plies.size(); ++k) {
    if (!(lam.plies[k].thickness > 0.0))
      throw ArgumentError("PCOMP ply " + std::to_string(k + 1) + ": thickness " + num(lam.plies[k].thickness) +
                          " must be > 0");
    lam.plies[k].material.validate("PCOMP ply " + std::to_string(k + 1));
    total += lam.plies[k].thickness;
  }
  ShellSection s;
  s.thickness = total;
  double z = lam.z0_given ? lam.z0 : -0.5 * total;
  for (const Ply& p : lam.plies) {
    const PlaneStressMaterial q = rotate(p.material, p.angle);
    const double z1 = z + p.thickness;
    s.a += q.q * (z1 - z);
    s.b += q.q * ((z1 * z1 - z * z) / 2.0);
    s.d += q.q * ((z1 * z1 * z1 - z * z * z) / 3.0);
    s.shear += q.shear * (lam.shear_ratio * (z1 - z));
    s.mass_per_area += q.density * (z1 - z);
    s.mass_moment += q.density * (z1 * z1 - z * z) / 2.0;
    s.mass_inertia += q.density * (z1 * z1 * z1 - z * z * z) / 3.0;
    z = z1;
  }
  s.mass_per_area += lam.non_structural_mass;
  return s;
}

std::optional<HomogeneousShellFields> recover_homogeneous_section(const ShellSection& s, double tol) {
  const double t = s.thickness;
  if (!(t > 0.0) || !(s.a(0, 0) > 0.0) || !(s.shear(0, 0) > 0.0) || !(s.d(0, 0) > 0.0)) return std::nullopt;
  HomogeneousShellFields f;
  f.thickness = t;
  const double q11 = s.a(0, 0) / t;
  const double nu = s.a(0, 1) / s.a(0, 0);
  f.material.poisson_ratio = nu;
  f.material.youngs_modulus = q11 * (1.0 - nu * nu);
  f.material.shear_modulus = s.a(2, 2) / t;
  f.material.density = 12.0 * s.mass_inertia / (t * t * t);
  f.options.bending_ratio = s.d(0, 0) / (q11 * t * t * t / 12.0);
  f.options.shear_ratio = s.shear(0, 0) / (f.material.shear_modulus * t);
  f.options.non_structural_mass = s.mass_per_area - f.material.density * t;
  if (std::abs(f.options.non_structural_mass) <= tol * std::abs(s.mass_per_area)) f.options.non_structural_mass = 0.0;
  ShellSection r;
  try {
    r = homogeneous_section(plane_stress(f.material), t, f.options);
  } catch (const ArgumentError&) {
    return std::nullopt;
  }
  auto close = [&](const auto& a, const auto& b, double scale) { return (a - b).cwiseAbs().maxCoeff() <= tol * scale; };
  const double sa = s.a.cwiseAbs().maxCoeff(), sd = s.d.cwiseAbs().maxCoeff();
  const double sm =
      std::max({std::abs(s.mass_per_area), std::abs(s.mass_moment) / t, std::abs(s.mass_inertia) / (t * t), 1e-300});
  const bool same = close(r.a, s.a, sa) && close(r.d, s.d, sd) &&
                    close(r.shear, s.shear, s.shear.cwiseAbs().maxCoeff()) &&
                    s.b.cwiseAbs().maxCoeff() <= tol * sa * t && std::abs(s.mass_moment) <= tol * sm * t &&
                    std::abs(r.mass_per_area - s.mass_per_area) <= tol * sm &&
                    std::abs(r.mass_inertia - s.mass_inertia) <= tol * sm * t * t;
  if (!same) return std::nullopt;
  return f;
}

}  // namespace brace::structure
