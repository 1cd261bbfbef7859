// The Keldysh problem: a uniform straight wing with a pinned strut (see keldysh.hpp).
#include "brace/sbw/keldysh.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "brace/aeroelastic/divergence.hpp"
#include "brace/aeroelastic/flutter_chain.hpp"
#include "brace/aeroelastic/modal_model.hpp"
#include "brace/core/error.hpp"
#include "brace/core/text.hpp"
#include "brace/structure/assembly.hpp"
#include "brace/structure/eigen_analysis.hpp"

namespace brace::sbw {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kFootM = 0.3048;
constexpr double kSlugKg = 14.59390293720636;  // lbf s^2 / ft
constexpr double kLbfN = 4.4482216152605;

std::string num(double v) { return format_g(v, 10); }

void require(bool ok, const std::string& what, double value, const std::string& rule) {
  if (!ok) throw ArgumentError(what + " must be " + rule + ", got " + num(value));
}

std::vector<double> default_ks() {
  std::vector<double> k = {0.0, 0.01, 0.02, 0.04, 0.06, 0.08, 0.1, 0.125, 0.15, 0.175, 0.2, 0.225, 0.25};
  for (double x = 0.275; x <= 0.7 + 1e-12; x += 0.025) k.push_back(x);
  // beyond the flutter range, for the high modes at low speed (no extrapolation of Q)
  for (double x : {0.75, 0.8, 0.9, 1.0, 1.2, 1.5, 2.0, 3.0, 5.0, 10.0, 20.0, 40.0, 80.0}) k.push_back(x);
  return k;
}

// Q(k) of strip theory (incompressible, no 3-D correction) for the modal shapes.
aeroelastic::GafTable strip_table(const geometry::Mesh& mesh, const aeroelastic::ModalShapes& s,
                                  const std::vector<double>& ks, double b, const KeldyshWing& w) {
  aeroelastic::GafOptions go;
  go.aero.method = aero::UnsteadyMethod::kStrip;
  go.aero.reference_semichord = b;
  go.aero.reference.area = w.semi_span * w.chord;
  go.aero.reference.chord = w.chord;
  go.aero.reference.span = w.semi_span;
  go.reduced_frequencies = ks;
  return aeroelastic::gaf_table(s, mesh, 0.0, go);
}

}  // namespace

void KeldyshWing::validate() const {
  require(std::isfinite(semi_span) && semi_span > 0.0, "KeldyshWing.semi_span", semi_span, "> 0");
  require(std::isfinite(chord) && chord > 0.0, "KeldyshWing.chord", chord, "> 0");
  require(std::isfinite(bending_stiffness) && bending_stiffness > 0.0, "KeldyshWing.bending_stiffness",
          bending_stiffness, "> 0");
  require(std::isfinite(torsional_stiffness) && torsional_stiffness > 0.0, "KeldyshWing.torsional_stiffness",
          torsional_stiffness, "> 0");
  require(std::isfinite(mass_per_length) && mass_per_length > 0.0, "KeldyshWing.mass_per_length", mass_per_length,
          "> 0");
  require(std::isfinite(elastic_axis) && elastic_axis > 0.25 && elastic_axis < 1.0, "KeldyshWing.elastic_axis",
          elastic_axis, "in (0.25, 1) (aft of the aerodynamic centre at c/4)");
  require(std::isfinite(centre_of_gravity) && centre_of_gravity >= 0.0 && centre_of_gravity <= 1.0,
          "KeldyshWing.centre_of_gravity", centre_of_gravity, "in [0, 1]");
  const double d = (centre_of_gravity - elastic_axis) * chord;
  require(std::isfinite(pitch_inertia) && pitch_inertia > mass_per_length * d * d, "KeldyshWing.pitch_inertia",
          pitch_inertia, "> m d^2 = " + num(mass_per_length * d * d) + " (a positive inertia about the CG)");
}

KeldyshWing KeldyshWing::goland() {
  KeldyshWing w;
  w.semi_span = 20.0 * kFootM;
  w.chord = 6.0 * kFootM;
  w.bending_stiffness = 23.65e6 * kLbfN * kFootM * kFootM;
  w.torsional_stiffness = 2.39e6 * kLbfN * kFootM * kFootM;
  w.mass_per_length = 0.746 * kSlugKg / kFootM;
  w.pitch_inertia = 1.943 * kSlugKg * kFootM;  // slug ft^2 / ft
  w.elastic_axis = 0.33;
  w.centre_of_gravity = 0.43;
  return w;
}

void StrutSupport::validate() const {
  require(std::isfinite(position) && position > 0.0 && position <= 1.0, "StrutSupport.position", position,
          "in (0, 1] (y_s / L)");
  if (stiffness)
    require(std::isfinite(*stiffness) && *stiffness > 0.0, "StrutSupport.stiffness", *stiffness,
            "> 0 and finite (empty = rigid)");
}

void KeldyshModelOptions::validate() const {
  require(n_elements >= 2, "KeldyshModelOptions.n_elements", n_elements, ">= 2");
  require(chordwise_boxes >= 1, "KeldyshModelOptions.chordwise_boxes", chordwise_boxes, ">= 1");
  require(spanwise_strips >= 1, "KeldyshModelOptions.spanwise_strips", spanwise_strips, ">= 1");
}

void KeldyshOptions::validate() const {
  require(std::isfinite(density) && density > 0.0, "KeldyshOptions.density", density, "> 0");
  for (std::size_t i = 0; i < velocities.size(); ++i)
    require(std::isfinite(velocities[i]) && velocities[i] > 0.0 && (i == 0 || velocities[i] > velocities[i - 1]),
            "KeldyshOptions.velocities[" + std::to_string(i) + "]", velocities[i], "> 0 and strictly increasing");
  for (std::size_t i = 0; i < reduced_frequencies.size(); ++i)
    require(std::isfinite(reduced_frequencies[i]) && reduced_frequencies[i] >= 0.0 &&
                (i == 0 || reduced_frequencies[i] > reduced_frequencies[i - 1]),
            "KeldyshOptions.reduced_frequencies[" + std::to_string(i) + "]", reduced_frequencies[i],
            ">= 0 and strictly increasing");
  if (!reduced_frequencies.empty())
    require(reduced_frequencies.size() >= 2, "KeldyshOptions.reduced_frequencies.size()",
            static_cast<double>(reduced_frequencies.size()), ">= 2");
  require(std::isfinite(velocity_step) && velocity_step > 0.0, "KeldyshOptions.velocity_step", velocity_step, "> 0");
  require(n_modes >= 2, "KeldyshOptions.n_modes", n_modes, ">= 2");
  model.validate();
}

double cantilever_divergence_pressure(const KeldyshWing& w) {
  w.validate();
  const double e = (w.elastic_axis - 0.25) * w.chord;
  const double a0 = 2.0 * kPi;
  return kPi * kPi * w.torsional_stiffness / (4.0 * w.semi_span * w.semi_span * e * w.chord * a0);
}

KeldyshModel build_keldysh_model(const KeldyshWing& w, const std::optional<StrutSupport>& support,
                                 const KeldyshModelOptions& o) {
  w.validate();
  if (support) support->validate();
  o.validate();
  KeldyshModel out;
  structure::Model& m = out.model;
  m.name = support ? "Keldysh wing, strut at y_s/L = " + num(support->position) : "Keldysh wing, cantilever";

  // Stations: uniform, with a node exactly at y_s (n_in elements inboard, the rest outboard).
  const double L = w.semi_span;
  std::vector<double> y;
  if (!support) {
    for (int i = 0; i <= o.n_elements; ++i) y.push_back(L * i / o.n_elements);
  } else {
    const double ys = support->position * L;
    int n_in = static_cast<int>(std::lround(support->position * o.n_elements));
    n_in = std::clamp(n_in, 1, support->position < 1.0 ? o.n_elements - 1 : o.n_elements);
    const int n_out = o.n_elements - n_in;
    for (int i = 0; i <= n_in; ++i) y.push_back(ys * i / n_in);
    for (int i = 1; i <= n_out; ++i) y.push_back(ys + (L - ys) * i / n_out);
    out.support_y = ys;
  }

  const double x_ea = w.elastic_axis * w.chord;
  const double d = (w.centre_of_gravity - w.elastic_axis) * w.chord;  // CG aft of the EA
  for (std::size_t i = 0; i < y.size(); ++i) {
    structure::Node n;
    n.id = structure::NodeId{static_cast<int>(i) + 1};
    n.position = Eigen::Vector3d(x_ea, y[i], 0.0);
    m.nodes.push_back(n);
    out.nodes.push_back(n.id);
  }
  out.root = out.nodes.front();
  out.tip = out.nodes.back();

  // Element axes: local x = +y (outboard), local y = +z (up), local z = +x (aft): EI_zz is the
  // vertical bending, cg_z the CG offset aft (beam_properties.hpp).
  structure::BeamProperties p;
  p.EA = Polynomial{1e3 * w.bending_stiffness / (w.chord * w.chord)};  // no axial DOF is free
  p.GJ = Polynomial{w.torsional_stiffness};
  p.EI_zz = Polynomial{w.bending_stiffness};
  p.EI_yy = Polynomial{w.bending_stiffness};  // chordwise: its DOFs are constrained
  p.mass = Polynomial{w.mass_per_length};
  p.mass_inertia_cg = Polynomial{w.pitch_inertia - w.mass_per_length * d * d};
  p.cg_z = Polynomial{d};
  for (std::size_t e = 0; e + 1 < y.size(); ++e) {
    structure::BeamElement b;
    b.id = structure::ElementId{static_cast<int>(e) + 1};
    b.node_a = out.nodes[e];
    b.node_b = out.nodes[e + 1];
    b.orientation = Eigen::Vector3d::UnitZ();
    b.properties = p;
    m.beams.push_back(b);
  }

  // Only the out-of-plane DOFs move: x, y translations and the rotation about z are held.
  m.supports.push_back({out.root, structure::parse_dofs("123456")});
  for (std::size_t i = 1; i < out.nodes.size(); ++i) m.supports.push_back({out.nodes[i], structure::parse_dofs("126")});
  if (support) {
    auto it = std::find_if(m.nodes.begin(), m.nodes.end(), [&](const structure::Node& n) {
      return std::abs(n.position.y() - out.support_y) < 1e-12 * L;
    });
    out.support = it->id;
    if (support->stiffness) {
      structure::Spring s;
      s.node_1 = it->id;
      s.component_1 = 2;
      s.node_2 = structure::NodeId{0};
      s.stiffness = *support->stiffness;
      m.springs.push_back(s);
    } else {
      for (auto& s : m.supports)
        if (s.node == it->id) s.dofs[2] = true;  // the pin: z translation only
    }
  }
  m.reindex();

  // Aerodynamics: the flat wing from the root (a symmetry plane) to the tip, strip theory.
  geometry::LiftingSurface surf;
  surf.name = "wing";
  geometry::Section root, tip;
  root.leading_edge = Eigen::Vector3d(0.0, 0.0, 0.0);
  root.chord = w.chord;
  tip.leading_edge = Eigen::Vector3d(0.0, L, 0.0);
  tip.chord = w.chord;
  surf.sections = {root, tip};
  surf.chordwise = {geometry::Spacing::Kind::kUniform, o.chordwise_boxes, {}};
  surf.spanwise = {{geometry::Spacing::Kind::kUniform, o.spanwise_strips, {}}};
  out.mesh = geometry::build_mesh({surf}, geometry::Symmetry::kSymmetric);

  aeroelastic::BeamSpline sp;
  sp.name = "wing";
  for (int i = 0; i < out.mesh.n_panel(); ++i) sp.panels.push_back(i);
  sp.nodes = out.nodes;
  sp.axis_point = Eigen::Vector3d(x_ea, 0.0, 0.0);
  sp.axis_direction = Eigen::Vector3d::UnitY();
  sp.dtor = w.bending_stiffness / w.torsional_stiffness;
  out.splines = {sp};
  return out;
}

KeldyshResult solve_keldysh(const KeldyshWing& w, const std::optional<StrutSupport>& support, const KeldyshOptions& o) {
  o.validate();
  const KeldyshModel km = build_keldysh_model(w, support, o.model);
  KeldyshResult r;
  r.support_position = support ? support->position : 0.0;
  const structure::AssembledModel am(km.model);
  const double b = 0.5 * w.chord;
  auto worse = [&](Status s, const std::string& what) {
    if (s == Status::kSuccess) return;
    if (r.status == Status::kSuccess) r.status = s;
    r.message += (r.message.empty() ? "" : "; ") + what;
  };

  const auto transfer = aeroelastic::build_spline_transfer(km.mesh, km.model, {}, km.splines);
  if (transfer.status != Status::kSuccess) {
    worse(transfer.status, "spline: " + transfer.message);
    return r;
  }

  // 1. Divergence on all free DOFs: K u = q Q0 u, Q0 the steady strip forces of every DOF.
  {
    const Eigen::MatrixXd g = Eigen::MatrixXd(am.reduction());
    aeroelastic::ModalShapes dofs;
    dofs.h = transfer.w_control * g;
    dofs.dhdx = transfer.slope_control * g;
    dofs.h_load = transfer.w_force * g;
    const aeroelastic::GafTable q0 = strip_table(km.mesh, dofs, {0.0, 1e-3}, b, w);
    const Eigen::MatrixXd k = Eigen::MatrixXd(am.reduce(am.stiffness()));
    const aeroelastic::DivergenceResult d = aeroelastic::solve_divergence(k, q0.q.front().real());
    if (d.dynamic_pressures.empty()) {
      worse(d.status == Status::kSuccess ? Status::kNoSolution : d.status, "divergence: " + d.message);
    } else {
      r.divergence_pressure = d.dynamic_pressures.front();
      r.divergence_speed = std::sqrt(2.0 * *r.divergence_pressure / o.density);
    }
  }

  // 2. Flutter: modes, strip-theory Q(k), PK.
  structure::ModesOptions mo;
  mo.n_modes = std::min(o.n_modes, am.n_free());
  const structure::ModesResult modes = structure::solve_modes(am, mo);
  if (modes.status != Status::kSuccess || modes.omega_squared.size() < mo.n_modes) {
    worse(modes.status == Status::kSuccess ? Status::kPartial : modes.status, "modes: " + modes.message);
    return r;
  }
  r.frequency_hz = modes.frequency_hz;
  const aeroelastic::ModalModel mm = aeroelastic::modal_model_from_modes(modes, transfer);
  const std::vector<double> ks = o.reduced_frequencies.empty() ? default_ks() : o.reduced_frequencies;
  const aeroelastic::GafTable gaf = strip_table(km.mesh, mm.shapes, ks, b, w);
  aeroelastic::FlutterOptions fo;
  fo.method = aeroelastic::FlutterMethod::kPK;
  fo.densities = {o.density};
  fo.max_iterations = 200;  // the divergence branch (k -> 0) converges slowly near its crossing
  fo.velocities = o.velocities;
  if (fo.velocities.empty()) {
    const double vd = std::sqrt(2.0 * cantilever_divergence_pressure(w) / o.density);
    for (double v = 10.0; v <= 2.2 * vd; v += o.velocity_step) fo.velocities.push_back(v);
  }
  r.pk = aeroelastic::solve_flutter(mm.structure, gaf, fo);
  if (r.pk.status == Status::kNotConverged) worse(r.pk.status, "PK: " + r.pk.message);
  // Oscillatory crossings only; and every one counts: the published boundary (Mailybaev &
  // Seyranian) is mathematical stability, where any Re p > 0 is unstable, so no crossing is
  // set aside as a hump here (hump_peak_damping = 0).
  aeroelastic::CrossingClassOptions every_crossing;
  every_crossing.hump_peak_damping = 0.0;
  const aeroelastic::CriticalCrossings x = aeroelastic::critical_crossings(r.pk, 0.0, every_crossing);
  if (x.flutter) {
    r.flutter_speed = x.flutter->velocity;
    r.flutter_frequency = 2.0 * kPi * x.flutter->frequency_hz;
    r.flutter_branch = x.flutter_mode;
  }

  // 3. The critical instability.
  if (r.flutter_speed && (!r.divergence_speed || *r.flutter_speed <= *r.divergence_speed)) {
    r.critical = KeldyshResult::Critical::kFlutter;
    r.critical_speed = *r.flutter_speed;
  } else if (r.divergence_speed) {
    r.critical = KeldyshResult::Critical::kDivergence;
    r.critical_speed = *r.divergence_speed;
  }
  return r;
}

std::string KeldyshResult::report() const {
  std::ostringstream os;
  os.precision(6);
  os << "y_s/L = " << support_position << ": ";
  if (flutter_speed)
    os << "flutter " << *flutter_speed << " m/s (" << *flutter_frequency << " rad/s)";
  else
    os << "no flutter in range";
  if (divergence_speed)
    os << ", divergence " << *divergence_speed << " m/s";
  else
    os << ", no divergence";
  os << "; critical: "
     << (critical == Critical::kFlutter      ? "flutter"
         : critical == Critical::kDivergence ? "divergence"
                                             : "none");
  if (status != Status::kSuccess) os << " [" << to_string(status) << ": " << message << "]";
  return os.str();
}

}  // namespace brace::sbw
