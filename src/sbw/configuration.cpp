#include "brace/sbw/configuration.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "brace/core/error.hpp"
#include "brace/section/double_plate.hpp"
#include "brace/core/text.hpp"

namespace brace::sbw {
namespace {

std::string num(double v) { return format_g(v, 10); }

[[noreturn]] void fail(const std::string& field, double value, const std::string& rule) {
  throw ArgumentError("SbwConfiguration." + field + " = " + num(value) + ": " + rule);
}

void require(bool ok, const std::string& field, double value, const std::string& rule) {
  if (!ok || !std::isfinite(value)) fail(field, value, rule);
}

void check_fraction(const std::optional<double>& f, const std::string& field) {
  if (f) require(*f > 0.0 && *f < 1.0, field, *f, "must be in (0, 1) (a chord fraction)");
}

}  // namespace

double SkinThicknessTable::at(double e) const {
  if (eta.size() < 2 || eta.size() != thickness.size())
    throw ArgumentError("SkinThicknessTable: need >= 2 stations and one thickness per station (got " +
                        std::to_string(eta.size()) + " eta, " + std::to_string(thickness.size()) + " thicknesses)");
  const double tol = 1e-12;
  if (e < eta.front() - tol || e > eta.back() + tol)
    throw ArgumentError("SkinThicknessTable: eta = " + num(e) + " outside the table [" + num(eta.front()) + ", " +
                        num(eta.back()) + "]");
  const auto it = std::upper_bound(eta.begin(), eta.end(), e);
  std::size_t k = static_cast<std::size_t>(std::distance(eta.begin(), it));
  k = std::clamp<std::size_t>(k, 1, eta.size() - 1);
  const double u = (e - eta[k - 1]) / (eta[k] - eta[k - 1]);
  return (1.0 - u) * thickness[k - 1] + u * thickness[k];
}

double SbwConfiguration::chord(double y) const { return root_chord + (tip_chord - root_chord) * y / half_span; }

double SbwConfiguration::thickness_ratio(double y) const {
  return root_thickness_ratio + (tip_thickness_ratio - root_thickness_ratio) * y / half_span;
}

double SbwConfiguration::leading_edge_x(double y) const {
  // x_3/4(y) = 0.75 c_r + y tan L_3/4 (the root LE is the origin); x_LE = x_3/4 - 0.75 c(y).
  return 0.75 * root_chord + y * std::tan(sweep_three_quarter) - 0.75 * chord(y);
}

double SbwConfiguration::sweep(double f) const {
  const double dcdy = (tip_chord - root_chord) / half_span;
  return std::atan(std::tan(sweep_three_quarter) + (f - 0.75) * dcdy);
}

double SbwConfiguration::planform_area() const { return half_span * (root_chord + tip_chord); }

double SbwConfiguration::aspect_ratio() const {
  const double b = 2.0 * half_span;
  return b * b / planform_area();
}

void SbwConfiguration::validate() const {
  const double deg = kDegree;
  require(half_span > 0.0, "half_span", half_span, "must be > 0 [m]");
  require(root_chord > 0.0, "root_chord", root_chord, "must be > 0 [m]");
  require(tip_chord > 0.0, "tip_chord", tip_chord, "must be > 0 [m]");
  require(std::abs(sweep_three_quarter) < 60.0 * deg, "sweep_three_quarter", sweep_three_quarter,
          "must be within +-60 deg (in rad)");
  require(std::abs(dihedral) < 30.0 * deg, "dihedral", dihedral, "must be within +-30 deg (in rad)");
  require(root_thickness_ratio > 0.0 && root_thickness_ratio < 0.4, "root_thickness_ratio", root_thickness_ratio,
          "must be in (0, 0.4)");
  require(tip_thickness_ratio > 0.0 && tip_thickness_ratio < 0.4, "tip_thickness_ratio", tip_thickness_ratio,
          "must be in (0, 0.4)");
  wing_box.validate();
  wing_area_ratios.validate();
  check_fraction(elastic_axis_fraction, "elastic_axis_fraction");
  require(wing_root_y >= 0.0 && wing_root_y < 0.5 * half_span, "wing_root_y", wing_root_y,
          "must be in [0, half_span / 2) [m]");
  wing_material.validate("SbwConfiguration.wing_material");
  const double eta_root = wing_root_y / half_span;
  require(junction_eta > eta_root && junction_eta <= 1.0, "junction_eta", junction_eta,
          "must lie between the wing clamp (" + num(eta_root) + ", excluded) and the tip (1, included)");
  check_fraction(junction_chord_fraction, "junction_chord_fraction");
  require(strut_chord > 0.0, "strut_chord", strut_chord, "must be > 0 [m]");
  require(strut_thickness_ratio > 0.0 && strut_thickness_ratio < 0.4, "strut_thickness_ratio", strut_thickness_ratio,
          "must be in (0, 0.4)");
  require(std::isfinite(fuselage_junction_x), "fuselage_junction_x", fuselage_junction_x, "must be finite [m]");
  require(fuselage_junction_y >= 0.0 && fuselage_junction_y < junction_y(), "fuselage_junction_y", fuselage_junction_y,
          "must be in [0, junction y = " + num(junction_y()) + " m)");
  require(offset_length > 0.0, "offset_length", offset_length, "must be > 0 [m]");
  require(fuselage_junction_z < -offset_length, "fuselage_junction_z", fuselage_junction_z,
          "must be below the lower end of the offset beam (z < -offset_length = " + num(-offset_length) + " m)");
  require(fuselage_diameter >= 0.0, "fuselage_diameter", fuselage_diameter, "must be >= 0 [m]");
  strut_box.validate();
  strut_area_ratios.validate();
  check_fraction(strut_axis_fraction, "strut_axis_fraction");
  strut_material.validate("SbwConfiguration.strut_material");
  require(offset_stiffness_factor > 0.0, "offset_stiffness_factor", offset_stiffness_factor, "must be > 0");
  require(strut_skin_thickness > 0.0, "strut_skin_thickness", strut_skin_thickness,
          "must be > 0 [m] (use size_reference_skins for a default)");
  // The skin table must cover the wing from its clamp to the tip.
  if (wing_skin.eta.size() < 2 || wing_skin.eta.size() != wing_skin.thickness.size())
    fail("wing_skin.eta.size()", static_cast<double>(wing_skin.eta.size()),
         "need >= 2 stations and one thickness per station (" + std::to_string(wing_skin.thickness.size()) +
             " thicknesses)");
  for (std::size_t i = 0; i < wing_skin.eta.size(); ++i) {
    const std::string k = "[" + std::to_string(i) + "]";
    if (i > 0)
      require(wing_skin.eta[i] > wing_skin.eta[i - 1], "wing_skin.eta" + k, wing_skin.eta[i],
              "must be greater than the previous station");
    require(wing_skin.thickness[i] > 0.0, "wing_skin.thickness" + k, wing_skin.thickness[i], "must be > 0 [m]");
  }
  require(wing_skin.eta.front() <= eta_root + 1e-12, "wing_skin.eta[0]", wing_skin.eta.front(),
          "must be <= the clamp station " + num(eta_root));
  require(std::abs(wing_skin.eta.back() - 1.0) < 1e-12, "wing_skin.eta.back()", wing_skin.eta.back(),
          "must be 1 (the tip)");
  require(nonstructural_areal_density >= 0.0, "nonstructural_areal_density", nonstructural_areal_density,
          "must be >= 0 [kg/m^2]");
  require(nonstructural_chord_position > 0.0 && nonstructural_chord_position < 1.0, "nonstructural_chord_position",
          nonstructural_chord_position, "must be in (0, 1) (a fraction of the chord)");
  require(nonstructural_radius_of_gyration > 0.0 && nonstructural_radius_of_gyration <= 0.5,
          "nonstructural_radius_of_gyration", nonstructural_radius_of_gyration,
          "must be in (0, 0.5] (a fraction of the chord; 0.2887 = a uniform spread)");
  require(strut_nonstructural_mass_per_length >= 0.0, "strut_nonstructural_mass_per_length",
          strut_nonstructural_mass_per_length, "must be >= 0 [kg/m]");
  require(fuel_mass >= 0.0, "fuel_mass", fuel_mass, "must be >= 0 [kg]");
  require(fuel_outboard_eta > eta_root && fuel_outboard_eta <= 1.0, "fuel_outboard_eta", fuel_outboard_eta,
          "must be in (clamp station " + num(eta_root) + ", 1]");
  for (std::size_t i = 0; i < point_masses.size(); ++i) {
    const auto& p = point_masses[i];
    const std::string k = "point_masses[" + std::to_string(i) + "]";
    require(p.eta > eta_root && p.eta <= 1.0, k + ".eta", p.eta, "must be in (clamp station, 1]");
    require(p.mass > 0.0, k + ".mass", p.mass, "must be > 0 [kg]");
    if (!p.offset.allFinite() || !p.inertia.allFinite()) fail(k + ".offset", p.offset.norm(), "must be finite");
  }
  require(gross_weight > 0.0, "gross_weight", gross_weight, "must be > 0 [N]");
  require(reference_area > 0.0, "reference_area", reference_area, "must be > 0 [m^2]");
  require(cruise_mach > 0.0 && cruise_mach < 1.0, "cruise_mach", cruise_mach, "must be in (0, 1)");
  require(cruise_altitude >= -500.0 && cruise_altitude <= 20000.0, "cruise_altitude", cruise_altitude,
          "must be in the standard atmosphere's range [-500, 20000] m");
  require(slack_load_factor >= 0.0, "slack_load_factor", slack_load_factor, "must be >= 0");
  if (strut_force_target)
    require(*strut_force_target > 0.0 && std::isfinite(*strut_force_target), "strut_force_target",
            *strut_force_target, "must be > 0 [N] (a tension)");
  require(analysis_altitude >= -500.0 && analysis_altitude <= 20000.0, "analysis_altitude", analysis_altitude,
          "must be in [-500, 20000] m");
  require(n_modes >= 1, "n_modes", n_modes, "must be >= 1");
  require(structural_damping >= 0.0, "structural_damping", structural_damping, "must be >= 0");
}

SkinSizing size_reference_skins(const SbwConfiguration& c, double n_ult, double minimum_gauge) {
  if (!(n_ult > 0.0) || !std::isfinite(n_ult))
    throw ArgumentError("size_reference_skins: ultimate load factor " + num(n_ult) + " must be > 0");
  if (!(minimum_gauge >= 0.0) || !std::isfinite(minimum_gauge))
    throw ArgumentError("size_reference_skins: minimum gauge " + num(minimum_gauge) + " m must be >= 0");
  // Validate what the sizing uses (the skins themselves are its output).
  SbwConfiguration probe = c;
  probe.wing_skin = {{0.0, 1.0}, {1.0, 1.0}};
  probe.strut_skin_thickness = 1.0;
  probe.validate();

  const double b = c.half_span, y0 = c.wing_root_y, yj = c.junction_y();
  const double f_mid = 0.5 * (c.wing_box.front_spar + c.wing_box.rear_spar);
  const double cos_l = std::cos(c.sweep(f_mid));
  // Elliptic lift per unit span over the half span carrying n W / 2.
  const double lift = 0.5 * n_ult * c.gross_weight;
  auto q = [&](double y) {
    const double r = std::clamp(y / b, 0.0, 1.0);
    return lift * 4.0 / (std::numbers::pi * b) * std::sqrt(1.0 - r * r);
  };
  // Cantilever moment about the normal section at y (arm along the mid-box line):
  //   M_q(y) = int_y^b q(y') (y' - y) / cos L dy', by a fine trapezoid rule (the sqrt end
  // singularity of q' costs O(h^1.5), far below the digits that matter here).
  const int n_fine = 4000;
  std::vector<double> yf(n_fine + 1), mq(n_fine + 1, 0.0), shear(n_fine + 1, 0.0);
  for (int i = 0; i <= n_fine; ++i) yf[static_cast<std::size_t>(i)] = y0 + (b - y0) * i / n_fine;
  for (int i = n_fine - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    const double h = yf[k + 1] - yf[k];
    shear[k] = shear[k + 1] + 0.5 * h * (q(yf[k]) + q(yf[k + 1]));
    mq[k] = mq[k + 1] + 0.5 * h * (shear[k] + shear[k + 1]) / cos_l;
  }
  // Propped cantilever with uniform EI, prop at s_j: R = 3 / s_j^3 int_0^{s_j} (s_j - s) M_q ds.
  const double sj = (yj - y0) / cos_l;
  double integral = 0.0;
  for (int i = 0; i < n_fine; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (yf[k] >= yj) break;
    const double ya = yf[k], yb = std::min(yf[k + 1], yj);
    const double sa = (ya - y0) / cos_l, sb = (yb - y0) / cos_l;
    const double mb = yb < yf[k + 1] ? mq[k] + (mq[k + 1] - mq[k]) * (yb - ya) / (yf[k + 1] - ya) : mq[k + 1];
    integral += 0.5 * (sb - sa) * ((sj - sa) * mq[k] + (sj - sb) * mb);
  }
  SkinSizing out;
  out.prop_reaction = 3.0 * integral / (sj * sj * sj);
  auto moment = [&](double y) {
    const double u = (y - y0) / (b - y0) * n_fine;
    const auto k = static_cast<std::size_t>(std::clamp(static_cast<int>(u), 0, n_fine - 1));
    const double t = u - static_cast<double>(k);
    const double m_q = (1.0 - t) * mq[k] + t * mq[k + 1];
    const double s = (y - y0) / cos_l;
    return m_q - (y < yj ? out.prop_reaction * (sj - s) : 0.0);
  };
  auto cantilever_moment = [&](double y) {
    const double u = (y - y0) / (b - y0) * n_fine;
    const auto k = static_cast<std::size_t>(std::clamp(static_cast<int>(u), 0, n_fine - 1));
    const double t = u - static_cast<double>(k);
    return (1.0 - t) * mq[k] + t * mq[k + 1];
  };
  out.root_moment = moment(y0);
  out.junction_moment = moment(yj);

  // Double plate at 21 stations from the clamp to the tip, sections normal to the mid-box line.
  const int n_station = 21;
  std::vector<section::DoublePlateStation> stations;
  section::BendingMomentCase load{"ultimate elliptic lift, propped at the junction", {}, 1.0};
  // The -1 g push-over with the strut disengaged (the seed's telescoping sleeve, Sec. 5.4):
  // the cantilever under the same elliptic lift, scaled to -1 x 1.5 (FAR 25.337(c), 25.303).
  section::BendingMomentCase pushover{"ultimate -1 g push-over, strut slack", {}, 1.5 / n_ult};
  for (int i = 0; i < n_station; ++i) {
    const double y = y0 + (b - y0) * i / (n_station - 1);
    const double cn = c.chord(y) * cos_l;
    stations.push_back(
        {(y - y0) / cos_l, (c.wing_box.rear_spar - c.wing_box.front_spar) * cn, c.thickness_ratio(y) * c.chord(y)});
    load.moment.push_back(moment(y));
    pushover.moment.push_back(-cantilever_moment(y));
    out.wing.eta.push_back(y / b);
  }
  section::DoublePlateOptions dpo;
  dpo.material = c.wing_material;
  dpo.minimum_gauge = minimum_gauge;
  const section::DoublePlateResult dp = section::size_double_plate(stations, {load, pushover}, dpo);
  out.wing.thickness = dp.thickness;
  out.wing.eta.back() = 1.0;

  // Strut: axial force of the prop reaction along the strut direction.
  const double f_j = c.junction_chord_fraction.value_or(f_mid);
  const Eigen::Vector3d top(c.leading_edge_x(yj) + f_j * c.chord(yj), yj, yj * std::tan(c.dihedral) - c.offset_length);
  const Eigen::Vector3d root(c.fuselage_junction_x, c.fuselage_junction_y, c.fuselage_junction_z);
  const Eigen::Vector3d d = (top - root).normalized();
  out.strut_force = out.prop_reaction / d.z();
  const double cn_s = c.strut_chord * std::sqrt(1.0 - d.x() * d.x());
  const double cb_s = (c.strut_box.rear_spar - c.strut_box.front_spar) * cn_s;
  out.strut_thickness = std::max(out.strut_force / (2.0 * c.strut_material.allowable_stress * cb_s), minimum_gauge);
  return out;
}

SbwConfiguration SbwConfiguration::seed_reference() {
  SbwConfiguration c;
  c.name = "Sulaeman 2001 strut-braced wing (Table 2.1)";
  const double ft = kFoot;
  // Table 2.1 / 5.2.
  c.half_span = 108.44 * ft;
  c.root_chord = 32.31 * ft;
  c.tip_chord = 6.77 * ft;
  c.sweep_three_quarter = 25.98 * kDegree;
  c.root_thickness_ratio = 0.1375;
  c.tip_thickness_ratio = 0.0644;
  c.junction_eta = 74.52 / 108.44;  // 0.6872; the reference condition's "69 %" is its rounding
  c.strut_chord = 6.62 * ft;
  c.strut_thickness_ratio = 0.08;
  c.offset_length = 2.74 * ft;  // Table 2.1 / 5.2 (ch. 2's reference condition says 3.17 ft)
  c.fuselage_diameter = 20.33 * ft;
  c.reference_area = 4237.30 * ft * ft;
  c.gross_weight = 504833.0 * kPoundForce;
  c.cruise_mach = 0.85;  // Sec. 2.1 / issue
  // Sec. 2.4: the fuselage-strut junction 29.01 ft aft of the root leading edge.
  c.fuselage_junction_x = 29.01 * ft;
  // Our choices (docs/sbw-reference.md): the wing sits on the fuselage crown, the strut is
  // attached at the keel, one fuselage diameter below the wing, on the plane of symmetry.
  c.fuselage_junction_y = 0.0;
  c.fuselage_junction_z = -c.fuselage_diameter;
  c.wing_root_y = 0.0;
  c.dihedral = 0.0;
  c.nonstructural_areal_density = 4.0 * kPoundMass / (ft * ft);  // 4 lb/ft^2 = 19.53 kg/m^2
  c.strut_nonstructural_mass_per_length = 0.0;
  c.fuel_mass = 0.0;                 // reference condition: zero fuel
  c.cruise_altitude = 39000.0 * ft;  // 11887.2 m: our choice, the seed gives no V_C
  c.analysis_altitude = 0.0;         // sea level
  c.n_modes = 10;
  c.structural_damping = 0.0;
  c.compressive_force = true;
  c.slack_load_factor = 0.8;  // Sec. 5.4
  const SkinSizing s = size_reference_skins(c);
  c.wing_skin = s.wing;
  c.strut_skin_thickness = s.strut_thickness;
  return c;
}

}  // namespace brace::sbw
