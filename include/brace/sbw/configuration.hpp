#pragma once
/// \file
/// The parametric strut-braced wing (SBW): planform, wing box, strut, offset beam, materials,
/// masses and the reference flight condition (seed: Sulaeman 2001, Ch. 2, Table 2.1 = Table
/// 5.2, Sec. 2.4 and 5.6). SI units inside; angles in radians.
///
/// Frame (the aerodynamic frame of geometry/lifting_surface.hpp): origin at the leading edge
/// of the wing root chord on the plane of symmetry, x aft (downstream), y to starboard, z up.
/// The model is the right half wing (y >= 0).
///
/// Planform: a straight-tapered trapezoid from y = 0 (root chord) to y = half_span (tip chord),
/// leading-edge x from the sweep of the 3/4-chord line (Table 2.1 gives the sweep there), chord
/// along x, dihedral as z = y tan(dihedral). Thickness ratio linear from root to tip (Table 2.1
/// gives only root and tip). Every value the seed does not give is our choice, documented with
/// its reason in docs/sbw-reference.md and never tuned to the seed's outputs.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "brace/section/hexagonal_box.hpp"
#include "brace/section/material.hpp"

namespace brace::sbw {

/// Unit conversions used by seed_reference() (exact definitions).
inline constexpr double kFoot = 0.3048;                  ///< [m]
inline constexpr double kPoundMass = 0.45359237;         ///< [kg]
inline constexpr double kPoundForce = 4.4482216152605;   ///< [N]
inline constexpr double kStandardGravity = 9.80665;      ///< [m/s^2]
inline constexpr double kDegree = 0.017453292519943295;  ///< [rad]

/// Double-plate cover thickness t_d [m] (seed Eq. 2.3, the input of the equivalent hexagonal
/// model EHM 3, Eqs 2.17-2.19) at spanwise fractions eta = y / half_span, linear between them.
struct SkinThicknessTable {
  std::vector<double> eta;        ///< strictly increasing, eta.front() <= root clamp, eta.back() = 1
  std::vector<double> thickness;  ///< [m], > 0, one per eta
  /// Linear interpolation; throws ArgumentError for eta outside the table.
  [[nodiscard]] double at(double eta_value) const;
};

/// A concentrated mass on the wing (engine and pylon), attached to the nearest wing node.
struct WingPointMass {
  std::string name;
  double eta = 0.5;                                   ///< spanwise station y / half_span, in (root, 1]
  double mass = 0.0;                                  ///< [kg], > 0
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();   ///< from the elastic axis at eta to the CG [m], global
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the CG, global axes [kg m^2]
};

struct SbwConfiguration {
  std::string name = "strut-braced wing";

  // --- wing planform -------------------------------------------------------------------
  double half_span = 0.0;             ///< b/2, from the plane of symmetry [m], > 0
  double root_chord = 0.0;            ///< at y = 0 [m], > 0
  double tip_chord = 0.0;             ///< at y = half_span [m], > 0
  double sweep_three_quarter = 0.0;   ///< sweep of the 3/4-chord line [rad], |.| < 60 deg
  double dihedral = 0.0;              ///< [rad], |.| < 30 deg
  double root_thickness_ratio = 0.0;  ///< t/c at the root, in (0, 0.4)
  double tip_thickness_ratio = 0.0;   ///< t/c at the tip, in (0, 0.4)

  // --- wing box ------------------------------------------------------------------------
  section::HexagonalBoxLayout wing_box;  ///< spars (default 15 % / 65 %) and apex
  section::AreaRatioTable wing_area_ratios = section::AreaRatioTable::assumed_default();
  /// Chord fraction of the wing's elastic (beam) axis, a straight line at constant fraction
  /// of the streamwise chord. Empty: the mean shear-centre fraction of the wing's hexagonal
  /// sections (computed by the generator and reported).
  std::optional<double> elastic_axis_fraction;
  double wing_root_y = 0.0;      ///< spanwise station of the wing clamp [m], in [0, half_span / 2)
  SkinThicknessTable wing_skin;  ///< double-plate thickness t_d along the span
  section::Material wing_material = section::aluminium_7075_t6();  ///< all 14 box components

  // --- strut ---------------------------------------------------------------------------
  double junction_eta = 0.0;  ///< wing-strut junction y_j / half_span, in (root, 1]; 1 = at the tip (no outboard wing)
  /// Chord fraction of the wing-strut junction (where the offset beam meets the wing; a rigid
  /// arm links it to the elastic axis). Empty: on the elastic axis (the seed's reference, Fig. 2.14).
  std::optional<double> junction_chord_fraction;
  double strut_chord = 0.0;               ///< constant, streamwise [m], > 0
  double strut_thickness_ratio = 0.0;     ///< t/c, in (0, 0.4)
  double fuselage_junction_x = 0.0;       ///< strut axis at the fuselage, x aft of the root LE [m]
  double fuselage_junction_y = 0.0;       ///< ... y [m], in [0, junction y)
  double fuselage_junction_z = 0.0;       ///< ... z [m], < -offset_length (below the wing)
  double fuselage_diameter = 0.0;         ///< [m], >= 0 (recorded; seed_reference puts the strut at z = -diameter)
  section::HexagonalBoxLayout strut_box;  ///< strut box layout (default 15 % / 65 %)
  section::AreaRatioTable strut_area_ratios = section::AreaRatioTable::assumed_default();
  std::optional<double> strut_axis_fraction;  ///< empty: the strut section's shear-centre fraction
  double strut_skin_thickness = 0.0;          ///< double-plate t_d of the strut box (constant) [m], > 0
  section::Material strut_material = section::aluminium_7075_t6();
  double offset_length = 0.0;  ///< vertical offset beam, wing axis to strut end [m], > 0
  /// Multiplies EA, GJ and EI of the offset beam (its section is the strut's box): the seed's
  /// Fig. 3.12 study (1, 10, 100 EI). > 0.
  double offset_stiffness_factor = 1.0;

  // --- masses --------------------------------------------------------------------------
  /// Non-structural wing mass (secondary structure, systems) per unit planform area, spread
  /// uniformly over the chord [kg/m^2], >= 0.
  double nonstructural_areal_density = 0.0;
  /// Where the non-structural wing mass is centred, as a fraction of the normal chord from the
  /// leading edge, in (0, 1); 0.5 (default): spread uniformly over the chord. Its own polar
  /// inertia about that centre is m (r c)^2 with r = nonstructural_radius_of_gyration, moved
  /// with it. An unpublished input of the seed's aircraft that a calibration may identify
  /// (brace calibrate).
  double nonstructural_chord_position = 0.5;
  /// Radius of gyration of the non-structural wing mass about its centre, as a fraction of the
  /// normal chord, in (0, 0.5]; default 1/sqrt(12) = 0.2887 (a uniform spread over the chord).
  /// Leading- and trailing-edge devices concentrate the mass at the chord's ends (two equal
  /// masses at the LE and TE about the mid-chord: 0.5); it sets the wing's pitch inertia, hence
  /// its torsion frequencies.
  double nonstructural_radius_of_gyration = 0.28867513459481287;
  double strut_nonstructural_mass_per_length = 0.0;  ///< [kg/m], >= 0
  double fuel_mass = 0.0;                   ///< in the half wing's box [kg], >= 0 (0 at the reference condition)
  double fuel_outboard_eta = 0.85;          ///< fuel from the root to this y / half_span, in (root, 1]
  std::vector<WingPointMass> point_masses;  ///< engines, pylons (none on the seed's aircraft)

  // --- aircraft and flight -------------------------------------------------------------
  double gross_weight = 0.0;       ///< take-off gross weight W [N], > 0
  double reference_area = 0.0;     ///< S_ref of the aircraft (both sides) [m^2], > 0
  double cruise_mach = 0.0;        ///< in (0, 1)
  double cruise_altitude = 0.0;    ///< [m] (our choice: the seed gives none; V_C follows from it)
  double slack_load_factor = 0.8;  ///< SLF of the strut (seed Sec. 5.4), >= 0
  /// Given: the trim solves the strut's engagement gap for this 1 g strut force [N, tension]
  /// instead of taking it from slack_load_factor (aeroelastic/trim.hpp), and reports the slack
  /// load factor it implies (negative: a pre-tension). Empty (default): the seed's procedure.
  std::optional<double> strut_force_target;

  // --- reference condition of the aeroelastic analysis (seed Sec. 2.4 / 5.6) ---------------
  double analysis_altitude = 0.0;   ///< [m] (sea level)
  int n_modes = 10;                 ///< modes of the flutter analysis
  double structural_damping = 0.0;  ///< g
  bool compressive_force = true;    ///< include the strut-induced P Kg

  /// The seed's aircraft (Table 2.1 = Table 5.2) with our documented choices
  /// (docs/sbw-reference.md): junction 74.52 ft (0.687 of the half span), offset 2.74 ft,
  /// fuselage junction 29.01 ft aft of the root LE at z = -20.33 ft (the fuselage diameter:
  /// the wing on the crown, the strut at the keel), wing clamped at y = 0, 7075-T6 throughout,
  /// skins from size_reference_skins (3.75 g ultimate, elliptic lift), 4 lb/ft^2
  /// non-structural mass, zero fuel, no engines on the wing, M 0.85 at 39,000 ft.
  [[nodiscard]] static SbwConfiguration seed_reference();

  /// Throws ArgumentError naming the field, its value and the rule.
  void validate() const;

  // --- derived planform quantities (no validation beyond the fields they use) ----------
  [[nodiscard]] double chord(double y) const;            ///< streamwise chord at y [m]
  [[nodiscard]] double thickness_ratio(double y) const;  ///< t/c at y
  [[nodiscard]] double leading_edge_x(double y) const;   ///< [m]
  /// Sweep of the line at chord fraction f [rad] (tan L_f = tan L_3/4 + (f - 0.75) dc/dy).
  [[nodiscard]] double sweep(double chord_fraction) const;
  [[nodiscard]] double junction_y() const { return junction_eta * half_span; }
  [[nodiscard]] double planform_area() const;  ///< both sides, trapezoid from y = 0 [m^2]
  [[nodiscard]] double aspect_ratio() const;   ///< (2 b/2)^2 / planform_area()
  [[nodiscard]] double taper_ratio() const { return tip_chord / root_chord; }
};

/// The default skin sizing of seed_reference() (our choice, docs/sbw-reference.md): the
/// double plate (seed Eqs 2.1-2.3, section::size_double_plate) fully stressed at
/// sigma_all of the wing material under the ultimate load n_ult W / 2 (n_ult = 1.5 x 2.5,
/// FAR 25.303 / 25.337) with an elliptic spanwise lift over the half span, no inertia relief,
/// the strut idealised as a rigid vertical prop at the junction (a propped cantilever, clamped
/// at wing_root_y, its redundant from uniform EI along the mid-box line), enveloped with the
/// -1 g push-over with the strut slack (the cantilever under -1.5 / n_ult of that lift; seed
/// Sec. 5.4 lists 2.5 g pull-up, -1 g push-over, -2 g taxi bump). Sections normal to the
/// mid-box line (chord c cos L). The strut box: t_d = F / (2 sigma_all c_b) for the axial
/// force F = R / sin(strut elevation) of that prop reaction R.
struct SkinSizing {
  SkinThicknessTable wing;       ///< t_d at 21 stations from wing_root_y to the tip
  double strut_thickness = 0.0;  ///< t_d of the strut [m]
  double prop_reaction = 0.0;    ///< R, vertical [N] at n_ult
  double strut_force = 0.0;      ///< F at n_ult (tension) [N]
  double root_moment = 0.0;      ///< M at the clamp [N m]
  double junction_moment = 0.0;  ///< M at the junction [N m]
};
/// Requires the planform, strut geometry and materials to be valid (validate() except the
/// skin fields). `minimum_gauge` [m] >= 0. Throws ArgumentError.
[[nodiscard]] SkinSizing size_reference_skins(const SbwConfiguration& c, double ultimate_load_factor = 3.75,
                                              double minimum_gauge = 1.0e-3);

}  // namespace brace::sbw
