#include "brace/aeroelastic/trim.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "brace/core/error.hpp"

namespace brace::aeroelastic {

namespace {
using Eigen::MatrixXd;
using Eigen::VectorXd;
using structure::Matrix12;

// The axial part of a local element stiffness (local DOFs 0 and 6).
Matrix12 axial_part(const Matrix12& k) {
  Matrix12 a = Matrix12::Zero();
  for (int i : {0, 6})
    for (int j : {0, 6}) a(i, j) = k(i, j);
  return a;
}

// The coordinates of the slack state. Without its axial stiffness a straight strut no longer
// resists the translation of its inner nodes along its axis (bending does not see it): those
// directions are the null space of the slack stiffness on the DOFs that only strut elements
// touch. Keeping a residual axial stiffness eps EA/L leaves them as near-mechanisms (the
// system's condition grows like 1 / eps, and the strut's weight along its axis slides the
// inner nodes by O(1 / eps)). Instead they are eliminated: they follow the strut's ends as its
// axial bar would (the static condensation u_N = -Ka_NN^-1 Ka_No u_o of the removed axial
// stiffness Ka), and the system is regular. This is the eps -> 0 limit of the residual model:
// the strut transmits nothing between its ends (its elongation costs no force), and the loads
// on the eliminated directions (its own weight along its axis) are carried by the axial
// forces eps Ka u_N -> Ka gn Ka_NN^-1 gn^T r of the limit (r the residual on them), which reach
// its ends; those forces are the slack strut's axial forces (about its own weight, zero mean).
// Reduced DOFs = t * slack coordinates.
struct SlackBasis {
  MatrixXd t;            // n_free x (n_free - n_eliminated); empty when nothing is eliminated
  MatrixXd bn;           // n_free x n_eliminated: the eliminated directions in reduced DOFs
  MatrixXd gn;           // n_full x n_eliminated: the same in full DOFs (g bn)
  MatrixXd ka_nn_inv;    // (gn^T Ka gn)^-1
  int n_eliminated = 0;  // directions of strut-only DOFs the slack strut leaves unconnected
};

SlackBasis slack_basis(const structure::AssembledModel& am, const MatrixXd& g, const MatrixXd& k, const MatrixXd& k_ax,
                       const std::vector<bool>& is_strut) {
  SlackBasis out;
  const int n_full = am.n_full();
  const Eigen::Index nf = g.cols();
  const MatrixXd k_strut = MatrixXd(am.assemble_each(
      [&](std::size_t e) -> Matrix12 { return is_strut[e] ? am.elements()[e].k_local : Matrix12::Zero(); }));
  // nodes whose stiffness comes from strut elements only (not supports: those are in g)
  const MatrixXd k_other = k - k_strut;
  std::vector<bool> strut_only_row(static_cast<std::size_t>(n_full), false);
  for (int i = 0; i < n_full / 6; ++i) {
    const double own = k_strut.middleRows(6 * i, 6).cwiseAbs().maxCoeff();
    const double other = k_other.middleRows(6 * i, 6).cwiseAbs().maxCoeff();
    if (own > 0.0 && other <= 1e-12 * own)
      for (int c = 0; c < 6; ++c) strut_only_row[static_cast<std::size_t>(6 * i + c)] = true;
  }
  std::vector<Eigen::Index> in_s, not_s;
  for (Eigen::Index j = 0; j < nf; ++j) {
    bool touched = false, only = true;
    for (int i = 0; i < n_full; ++i)
      if (g(i, j) != 0.0) {
        touched = true;
        only = only && strut_only_row[static_cast<std::size_t>(i)];
      }
    (touched && only ? in_s : not_s).push_back(j);
  }
  if (in_s.empty()) return out;
  const Eigen::Index ns = static_cast<Eigen::Index>(in_s.size());
  MatrixXd gs(n_full, ns);
  for (Eigen::Index a = 0; a < ns; ++a) gs.col(a) = g.col(in_s[static_cast<std::size_t>(a)]);
  const MatrixXd b_full = gs.transpose() * k * gs;
  MatrixXd b_slack = gs.transpose() * (k - k_ax) * gs;
  b_slack = 0.5 * (b_slack + b_slack.transpose()).eval();
  const Eigen::SelfAdjointEigenSolver<MatrixXd> es(b_slack);
  const double scale = b_full.diagonal().cwiseAbs().maxCoeff();
  std::vector<Eigen::Index> null_cols, range_cols;
  for (Eigen::Index a = 0; a < ns; ++a) {
    const Eigen::VectorXd v = es.eigenvectors().col(a);
    // unconnected once slack, connected by the axial stiffness (a mechanism of the full model
    // is left alone: the solve reports it)
    const bool unconnected = std::abs(es.eigenvalues()[a]) <= 1e-12 * scale && v.dot(b_full * v) > 1e-9 * scale;
    (unconnected ? null_cols : range_cols).push_back(a);
  }
  const Eigen::Index m = static_cast<Eigen::Index>(null_cols.size());
  if (m == 0) return out;
  // basis of the kept coordinates (the other reduced DOFs and the connected strut directions)
  // and the eliminated directions, both in reduced DOFs
  MatrixXd bo = MatrixXd::Zero(nf, nf - m), bn = MatrixXd::Zero(nf, m);
  Eigen::Index col = 0;
  for (const Eigen::Index j : not_s) bo(j, col++) = 1.0;
  for (const Eigen::Index a : range_cols) {
    for (Eigen::Index r = 0; r < ns; ++r) bo(in_s[static_cast<std::size_t>(r)], col) = es.eigenvectors()(r, a);
    ++col;
  }
  for (Eigen::Index c = 0; c < m; ++c)
    for (Eigen::Index r = 0; r < ns; ++r)
      bn(in_s[static_cast<std::size_t>(r)], c) = es.eigenvectors()(r, null_cols[static_cast<std::size_t>(c)]);
  out.bn = bn;
  out.gn = g * bn;
  const MatrixXd ka_n = out.gn.transpose() * k_ax * g;  // m x nf
  const MatrixXd ka_nn = ka_n * bn;
  out.ka_nn_inv = Eigen::LDLT<MatrixXd>(0.5 * (ka_nn + ka_nn.transpose())).solve(MatrixXd::Identity(m, m));
  out.t = bo - bn * (out.ka_nn_inv * (ka_n * bo));
  out.n_eliminated = static_cast<int>(m);
  return out;
}

std::string format_number(double v) {
  std::ostringstream os;
  os.precision(3);
  os << v;
  return os.str();
}

struct State {
  bool ok = false;
  std::string message;
  double alpha = 0.0, lift = 0.0;
  VectorXd x_full, axial, f_panel;
  std::vector<double> history;
  int iterations = 0;
  bool converged = false;
};
}  // namespace

void TrimOptions::validate() const {
  if (!std::isfinite(load_factor)) throw ArgumentError("TrimOptions.load_factor must be finite");
  if (!(weight > 0.0)) throw ArgumentError("TrimOptions.weight must be > 0 [N]");
  if (!(density > 0.0)) throw ArgumentError("TrimOptions.density must be > 0");
  if (!(velocity > 0.0)) throw ArgumentError("TrimOptions.velocity must be > 0");
  if (!(gravity > 0.0)) throw ArgumentError("TrimOptions.gravity must be > 0");
  if (max_iterations < 1) throw ArgumentError("TrimOptions.max_iterations must be >= 1");
  if (!(tolerance > 0.0)) throw ArgumentError("TrimOptions.tolerance must be > 0");
  if (!std::isfinite(slack_load_factor)) throw ArgumentError("TrimOptions.slack_load_factor must be finite");
  if (strut_force_target && !(*strut_force_target > 0.0 && std::isfinite(*strut_force_target)))
    throw ArgumentError("TrimOptions.strut_force_target must be > 0 [N] (a tension)");
  if (strut_force_target && strut_elements.empty())
    throw ArgumentError("TrimOptions.strut_force_target needs a strut (strut_elements is empty)");
  if (strut_force_target && !(load_factor > 0.0))
    throw ArgumentError("TrimOptions.strut_force_target needs load_factor > 0");
}

std::string TrimResult::report() const {
  std::ostringstream os;
  os << "trim: alpha = " << alpha * 180.0 / 3.14159265358979323846 << " deg, lift " << lift << " N, strut "
     << (strut_engaged ? "engaged" : "slack") << " (force " << strut_force << " N), " << iterations << " iterations ["
     << to_string(status) << (status == Status::kSuccess || message.empty() ? "" : ": " + message) << "]";
  return os.str();
}

TrimResult solve_trim(const structure::AssembledModel& am, const aero::VortexLattice& vlm, const SplineTransfer& tr,
                      const TrimOptions& o) {
  o.validate();
  const geometry::Mesh& mesh = vlm.mesh();
  const int n_full = am.n_full(), n_panel = mesh.n_panel();
  if (tr.w_force.rows() != n_panel || tr.w_force.cols() != n_full || tr.slope_control.cols() != n_full)
    throw ArgumentError("trim: the spline transfer is " + std::to_string(tr.w_force.rows()) + " x " +
                        std::to_string(tr.w_force.cols()) + ", the model has " + std::to_string(n_full) +
                        " DOFs and the lattice " + std::to_string(n_panel) + " panels");
  if (tr.status != Status::kSuccess) {  // its matrices are not usable (zero rows)
    TrimResult r;
    r.status = tr.status;
    r.message = "the spline transfer is not usable: " + tr.message;
    return r;
  }
  const structure::Model& model = am.model();
  std::vector<bool> is_strut(am.elements().size(), false);
  for (const structure::ElementId id : o.strut_elements)
    is_strut[static_cast<std::size_t>(model.beam_index(id, "TrimOptions.strut_elements"))] = true;
  const bool has_strut = !o.strut_elements.empty();
  const double U = o.velocity, rho = o.density;

  // --- aerodynamics through the spline (dense: n_panel x n_full)
  aero::FlightCondition fc;
  fc.alpha = 0.0;
  fc.velocity = U;
  fc.density = rho;
  const VectorXd rhs0 = vlm.rhs(fc);
  VectorXd r_alpha(n_panel);
  for (int i = 0; i < n_panel; ++i) r_alpha[i] = -U * mesh.panels[i].normal.z();  // d(-n.V)/d alpha at 0
  const Eigen::Matrix3Xd fpc = vlm.force_per_circulation();
  VectorXd c(n_panel), l(n_panel);  // normal force and lift per unit circulation
  for (int j = 0; j < n_panel; ++j) {
    c[j] = rho * U * fpc.col(j).dot(tr.normal.col(j));
    l[j] = rho * U * fpc(2, j);
  }
  MatrixXd rhs(n_panel, 2);
  rhs.col(0) = rhs0;
  rhs.col(1) = r_alpha;
  const MatrixXd g01 = vlm.solve_gamma(rhs);
  const MatrixXd Y = vlm.solve_gamma(U * tr.slope_control);  // circulation per full DOF
  const MatrixXd St = tr.w_force.transpose();
  const MatrixXd Qs = St * c.asDiagonal() * Y;  // aerodynamic load per full DOF
  const VectorXd f_a0 = St * c.cwiseProduct(g01.col(0)), f_aa = St * c.cwiseProduct(g01.col(1));
  const Eigen::RowVectorXd lY = l.transpose() * Y;
  const double l0 = l.dot(g01.col(0)), la = l.dot(g01.col(1));

  // --- structure
  const MatrixXd G = MatrixXd(am.reduction());
  const MatrixXd K = MatrixXd(am.stiffness());
  const MatrixXd Kax = MatrixXd(am.assemble_each([&](std::size_t e) -> Matrix12 {
    return is_strut[e] ? axial_part(am.elements()[e].k_local) : Matrix12::Zero();
  }));
  VectorXd ez = VectorXd::Zero(n_full);  // global unit z on the translations, node frames
  for (std::size_t i = 0; i < model.nodes.size(); ++i)
    ez.segment<3>(6 * static_cast<Eigen::Index>(i)) = model.nodes[i].frame.transpose() * Eigen::Vector3d::UnitZ();
  const VectorXd m_ez = am.mass() * ez;
  double compliance = 0.0;
  for (std::size_t e = 0; e < am.elements().size(); ++e)
    if (is_strut[e]) compliance += 1.0 / am.elements()[e].k_local(0, 0);
  auto strut_elongation = [&](const VectorXd& x) {
    double d = 0.0;
    for (std::size_t e = 0; e < am.elements().size(); ++e) {
      if (!is_strut[e]) continue;
      const auto& el = am.elements()[e];
      Eigen::Matrix<double, 12, 1> ue;
      ue << x.segment<6>(6 * el.node_a), x.segment<6>(6 * el.node_b);
      const Eigen::Matrix<double, 12, 1> ul = el.to_local * ue;
      d += ul[6] - ul[0];
    }
    return d;
  };
  // local initial displacement of strut element e for a gap delta0
  auto gap_local = [&](std::size_t e, double delta0) {
    Eigen::Matrix<double, 12, 1> u0 = Eigen::Matrix<double, 12, 1>::Zero();
    const double share = delta0 * (1.0 / am.elements()[e].k_local(0, 0)) / compliance;
    u0[0] = -0.5 * share;
    u0[6] = 0.5 * share;
    return u0;
  };

  // The slack state's coordinates (computed on first use): the strut's axial stiffness removed
  // and the directions it leaves unconnected eliminated (slack_basis).
  bool have_slack = false;
  SlackBasis slack_b;
  MatrixXd g_slack;
  auto slack_coordinates = [&]() {
    if (!have_slack) {
      slack_b = slack_basis(am, G, K, Kax, is_strut);
      g_slack = slack_b.n_eliminated > 0 ? MatrixXd(G * slack_b.t) : G;
      have_slack = true;
    }
  };

  // The name of the near-null vector of a singular trim system: its largest components.
  auto describe_null = [&](const Eigen::PartialPivLU<MatrixXd>& lu, const VectorXd& d,
                           const MatrixXd& gx) -> std::string {
    const Eigen::Index nz = d.size();
    VectorXd w = VectorXd::Ones(nz);
    for (int k = 0; k < 3; ++k) {  // inverse iteration: the direction A^-1 amplifies most
      w = lu.solve(w);
      const double nw = w.norm();
      if (!(nw > 0.0) || !std::isfinite(nw)) break;
      w /= nw;
    }
    if (!w.allFinite()) return std::string();
    const VectorXd v = d.cwiseProduct(w);  // unscaled
    const VectorXd x = gx * v.head(nz - 1);
    std::vector<int> order(static_cast<std::size_t>(x.size()));
    for (int i = 0; i < x.size(); ++i) order[static_cast<std::size_t>(i)] = i;
    std::sort(order.begin(), order.end(), [&](int i, int j) { return std::abs(x[i]) > std::abs(x[j]); });
    std::string out;
    const double top = x.size() ? std::abs(x[order[0]]) : 0.0;
    for (std::size_t k = 0; k < std::min<std::size_t>(4, order.size()); ++k) {
      if (!(std::abs(x[order[k]]) > 0.3 * top)) break;
      out += (out.empty() ? "" : ", ") + am.dof(order[k]).to_string();
    }
    if (out.empty()) return "; its near-null vector is alpha alone";
    return "; its near-null vector is largest on " + out + " (with alpha " + format_number(v[nz - 1] / x[order[0]]) +
           " rad per unit of the first)";
  };

  auto solve_state = [&](double n, bool engaged, double delta0) {
    State s;
    const bool slack = has_strut && !engaged;
    if (slack) slack_coordinates();
    const MatrixXd& gx = slack ? g_slack : G;  // full DOFs per coordinate of this state
    MatrixXd Kbase = K;
    if (slack) Kbase -= Kax;
    VectorXd f_gap = VectorXd::Zero(n_full);
    if (engaged && delta0 != 0.0)
      for (std::size_t e = 0; e < am.elements().size(); ++e) {
        if (!is_strut[e]) continue;
        const auto& el = am.elements()[e];
        const Eigen::Matrix<double, 12, 1> fe =
            el.to_local.transpose() * (axial_part(el.k_local) * gap_local(e, delta0));
        f_gap.segment<6>(6 * el.node_a) += fe.head<6>();
        f_gap.segment<6>(6 * el.node_b) += fe.tail<6>();
      }
    const VectorXd f_g = -n * o.gravity * m_ez;
    const double lift_target = (o.half_model ? 0.5 : 1.0) * n * o.weight;
    VectorXd axial = VectorXd::Zero(static_cast<Eigen::Index>(am.elements().size()));
    double alpha_prev = 0.0;
    VectorXd x_prev = VectorXd::Zero(n_full);
    const Eigen::Index nf = gx.cols();
    // gx^T (K - Qs) gx once per state (two dense n^3 products); each iteration adds only the
    // reduced geometric stiffness of the current internal forces (a sparse product).
    const MatrixXd A0 = gx.transpose() * (Kbase - Qs) * gx;
    const bool eliminated = slack && slack_b.n_eliminated > 0;
    for (int it = 1; it <= o.max_iterations; ++it) {
      MatrixXd A(nf + 1, nf + 1);
      A.topLeftCorner(nf, nf) = A0;
      MatrixXd kg;  // reduced DOFs
      if (o.geometric_stiffness && it > 1) {
        kg = MatrixXd(am.reduce(am.geometric_stiffness(axial)));
        A.topLeftCorner(nf, nf) += eliminated ? MatrixXd(slack_b.t.transpose() * kg * slack_b.t) : kg;
      }
      A.topRightCorner(nf, 1) = -gx.transpose() * f_aa;
      A.bottomLeftCorner(1, nf) = lY * gx;
      A(nf, nf) = la;
      VectorXd b(nf + 1);
      b.head(nf) = gx.transpose() * (f_g + f_a0 + f_gap);
      b[nf] = lift_target - l0;
      // Equilibrated (D A D, D = |diag A|^-1/2): the coordinates mix metres, radians and the
      // angle of attack, and the condition test should not see the units.
      VectorXd d(nf + 1);
      for (Eigen::Index i = 0; i <= nf; ++i) d[i] = std::abs(A(i, i)) > 0.0 ? 1.0 / std::sqrt(std::abs(A(i, i))) : 1.0;
      const Eigen::PartialPivLU<MatrixXd> lu(d.asDiagonal() * A * d.asDiagonal());
      if (!(lu.rcond() > 1e-14)) {
        s.message = "the trim system is singular (reciprocal condition " + format_number(lu.rcond()) +
                    " after equilibration): a mechanism, or an aerodynamic divergence at this dynamic pressure" +
                    describe_null(lu, d, gx);
        return s;
      }
      const VectorXd z = d.cwiseProduct(lu.solve(d.cwiseProduct(b)));
      s.x_full = gx * z.head(nf);
      s.alpha = z[nf];
      // the slack strut's axial displacement of the limit (slack_basis): the residual on the
      // eliminated directions, carried by its axial stiffness
      VectorXd u_bar;
      if (eliminated) {
        VectorXd res = f_g + f_a0 + s.alpha * f_aa - (Kbase - Qs) * s.x_full;
        VectorXd r_n = slack_b.gn.transpose() * res;
        if (kg.size()) r_n -= slack_b.bn.transpose() * (kg * (slack_b.t * z.head(nf)));
        u_bar = slack_b.gn * (slack_b.ka_nn_inv * r_n);
      }
      // element axial forces of this solution (strut: minus its initial gap; none when slack)
      for (std::size_t e = 0; e < am.elements().size(); ++e) {
        const auto& el = am.elements()[e];
        Eigen::Matrix<double, 12, 1> ue;
        ue << s.x_full.segment<6>(6 * el.node_a), s.x_full.segment<6>(6 * el.node_b);
        Eigen::Matrix<double, 12, 1> ul = el.to_local * ue;
        Eigen::Matrix<double, 12, 1> fl = el.k_local * ul;
        if (is_strut[e]) {
          if (slack) {
            fl -= axial_part(el.k_local) * ul;
            if (eliminated) {
              Eigen::Matrix<double, 12, 1> ub;
              ub << u_bar.segment<6>(6 * el.node_a), u_bar.segment<6>(6 * el.node_b);
              fl += axial_part(el.k_local) * (el.to_local * ub);
            }
          } else if (delta0 != 0.0) {
            fl -= axial_part(el.k_local) * gap_local(e, delta0);
          }
        }
        axial[static_cast<Eigen::Index>(e)] = 0.5 * (fl[6] - fl[0]);
      }
      const double dx = (s.x_full - x_prev).norm() / std::max(s.x_full.norm(), 1e-300);
      const double da = std::abs(s.alpha - alpha_prev) / std::max(std::abs(s.alpha), 1e-12);
      const double change = std::max(dx, da);
      s.history.push_back(change);
      s.iterations = it;
      x_prev = s.x_full;
      alpha_prev = s.alpha;
      if (!o.geometric_stiffness || (it > 1 && change <= o.tolerance)) {
        s.converged = true;
        break;
      }
    }
    if (!s.converged)
      s.message = "the P Kg iteration did not converge in " + std::to_string(o.max_iterations) +
                  " iterations (last relative change " + format_number(s.history.back()) + ", tolerance " +
                  format_number(o.tolerance) + ")";
    s.axial = axial;
    const VectorXd gamma = g01.col(0) + s.alpha * g01.col(1) + Y * s.x_full;
    s.f_panel = c.cwiseProduct(gamma);
    s.lift = l.dot(gamma);
    s.ok = true;
    return s;
  };

  auto strut_force = [&](const State& st) {
    double sum = 0.0;
    int count = 0;
    for (std::size_t e = 0; e < is_strut.size(); ++e)
      if (is_strut[e]) {
        sum += st.axial[static_cast<Eigen::Index>(e)];
        ++count;
      }
    return count ? sum / count : 0.0;
  };
  TrimResult r;
  double delta0 = 0.0;
  bool engaged = has_strut && o.load_factor > o.slack_load_factor && o.load_factor > 0.0;
  State s;
  std::string slf_note;  // why the gap is not converged, if it is not
  r.implied_slack_load_factor = o.slack_load_factor;
  if (has_strut && o.strut_force_target) {
    // the gap that gives the target force: secant on F(delta0), from the gaps of SLF 0 and 0.5 n
    const State s0 = solve_state(0.0, false, 0.0), sn = solve_state(o.load_factor, false, 0.0);
    if (!s0.ok || !sn.ok) {
      r.status = Status::kSingular;
      r.message = "the strutless states of the strut-force target: " + (s0.ok ? sn.message : s0.message);
      return r;
    }
    const double d0 = strut_elongation(s0.x_full), dn = strut_elongation(sn.x_full);
    const double target = *o.strut_force_target;
    double a = d0, b = 0.5 * (d0 + dn);
    State sa = solve_state(o.load_factor, true, a), sb = solve_state(o.load_factor, true, b);
    int trims = 4;
    for (; sa.ok && sb.ok && trims < 24; ++trims) {
      const double fa = strut_force(sa) - target, fb = strut_force(sb) - target;
      if (std::abs(fb) <= 1e-6 * target || fa == fb) break;
      const double c = b - fb * (b - a) / (fb - fa);
      a = b;
      sa = std::move(sb);
      b = c;
      sb = solve_state(o.load_factor, true, b);
    }
    if (!sa.ok || !sb.ok) {
      r.status = Status::kSingular;
      r.message = "strut-force target: " + (sa.ok ? sb.message : sa.message);
      return r;
    }
    delta0 = b;
    s = std::move(sb);
    engaged = true;
    r.target_iterations = trims;
    r.implied_slack_load_factor = dn != d0 ? o.load_factor * (delta0 - d0) / (dn - d0) : 0.0;
    if (std::abs(strut_force(s) - target) > 1e-6 * target)
      slf_note = "strut-force target not met to 1e-6 after " + std::to_string(trims) + " trims (force " +
                 std::to_string(strut_force(s)) + " N)";
  } else if (engaged) {
    const State at_slf = solve_state(o.slack_load_factor, false, 0.0);
    if (!at_slf.ok) {
      r.status = Status::kSingular;
      r.message = "at the slack load factor: " + at_slf.message;
      return r;
    }
    delta0 = strut_elongation(at_slf.x_full);
    if (!at_slf.converged) slf_note = "at the slack load factor (the strut's gap): " + at_slf.message;
    s = solve_state(o.load_factor, true, delta0);
    if (s.ok && strut_force(s) < 0.0) {
      engaged = false;  // the strut would push: slack
      s = solve_state(o.load_factor, false, 0.0);
    }
  } else {
    s = solve_state(o.load_factor, false, 0.0);
  }
  if (!s.ok) {
    r.status = Status::kSingular;
    r.message = s.message;
    return r;
  }
  r.alpha = s.alpha;
  r.lift = s.lift;
  r.displacement = s.x_full;
  r.axial_force = s.axial;
  r.panel_normal_force = s.f_panel;
  r.residual_history = s.history;
  r.iterations = s.iterations;
  r.strut_engaged = engaged;
  r.strut_gap = delta0;
  r.strut_force = strut_force(s);
  r.status = s.converged && slf_note.empty() ? Status::kSuccess : Status::kNotConverged;
  r.message =
      s.converged ? (slf_note.empty() ? "converged" : slf_note) : s.message + (slf_note.empty() ? "" : "; " + slf_note);
  return r;
}

}  // namespace brace::aeroelastic
