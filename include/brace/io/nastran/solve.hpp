#pragma once
/// \file
/// Running a NASTRAN deck's solution with brace: SOL 103 (normal modes) and SOL 145 /
/// SEFLUTTR / NASTRAN-95 APP AERO SOL 10 (modal flutter with K, KE, PK, PKNB, PKS, PKNL),
/// through the translation of translate.hpp. Other solutions are refused with a message that
/// names them (run_deck throws InputError).
///
/// Per subcase: the structure with the subcase's SPC set; the modes of its METHOD (EIGR ND /
/// EIGRL ND, or every mode in [F1, F2] / [V1, V2] when ND is blank), normalised as the card
/// says (MASS, MAX = largest component 1, POINT = component C of grid G is 1); for a flutter
/// subcase the first LMODES modes (all computed ones when PARAM LMODES is absent), the
/// generalized aerodynamic forces Q(k) by the chosen doublet lattice at each FLFACT Mach with
/// the MKAERO reduced frequencies of that Mach (NASTRAN computes QHH at MKAERO points and
/// interpolates in k: for the PK methods by its "linear spline" of Re Q and Im Q / k, whatever
/// IMETH says (NASTRAN-95 mis/fa1.f: "PK METHOD HAS LINEAR SPLINE ONLY"), available as
/// GafInterpolation::kBeamSpline of generalized_forces.hpp; brace interpolates piecewise
/// linearly by default, see DeckRunOptions::pk_interpolation), modal damping from SDAMP / TABDMP1, and the flutter solution of
/// aeroelastic/flutter.hpp:
///  - K, KE: every (density, Mach) pair of the FLFACT lists over the FLFACT reduced frequencies;
///  - PK, PKNB, PKS: every (density, Mach) over the FLFACT velocities (their absolute values,
///    ascending; a negative velocity asks NASTRAN for mode shapes, noted);
///  - PKNL, PKNLS: the i-th density, Mach and velocity together (a matched path, grouped by
///    Mach).
/// Velocities are reported as NASTRAN prints them (V / PARAM VREF), densities as ratios to
/// AERO RHOREF, frequencies in Hz, damping g (2 x the real part of p / |Im p| for PK), in the
/// deck's own units.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "brace/aero/unsteady_method.hpp"
#include "brace/aeroelastic/flutter.hpp"
#include "brace/io/nastran/punch.hpp"
#include "brace/io/nastran/translate.hpp"
#include "brace/structure/eigen_analysis.hpp"

namespace brace::io::nastran {


struct DeckRunOptions {
  /// The unsteady method of the generalized forces (aero/unsteady_method.hpp); NASTRAN's is the
  /// classic doublet lattice, the default.
  aero::UnsteadyMethod aerodynamics = aero::UnsteadyMethod::kDlm;
  /// Solve the PK requests (PK, PKNB, PKS, PKNL) by brace's p-method on a rational
  /// approximation of Q(p) instead (aeroelastic/flutter.hpp, kPRational): every root at every
  /// speed without matching iterations, a cross-check of PK.
  bool p_method = false;
  /// The interpolation of Q(k) in k for the PK methods (PK, PKNB, PKS, PKNL, PKNLS):
  /// kLinear (the default) the piecewise-linear interpolation of Q; kBeamSpline NASTRAN's PK
  /// spline (`brace nastran --k-interpolation spline`; needs every MKAERO k > 0, else the
  /// deck's tables fall back to kLinear with a note). K and KE always use kLinear. The spline
  /// is not (yet) the default: it extrapolates Im Q / k linearly beyond the last MKAERO k, and
  /// every PK deck result would move (docs/verification/nastran-decks.md lists by how much).
  /// PK keeps its branches on distinct roots with either (examples/nastran/small_wing.bdf, k
  /// 4-15 against MKAERO k <= 1, flutters at 177.49 m/s linear, 180.586 m/s spline).
  aeroelastic::GafInterpolation pk_interpolation = aeroelastic::GafInterpolation::kLinear;
  /// Modes from elsewhere: SOL 103 eigenvectors read from a punch file (punch.hpp) replace
  /// brace's eigenvalue solution (the subcase of the punch file with the lowest id, or
  /// `punch_subcase` when > 0). Their generalized masses are computed with brace's mass
  /// matrix of the deck, and the shapes mass-normalised with it.
  const PunchFile* punch_modes = nullptr;
  int punch_subcase = 0;
  /// Called with a line of progress (the CLI prints it to stderr); may be empty.
  std::function<void(const std::string&)> progress;
};

struct DeckMode {
  int mode = 0;             ///< 1-based
  double eigenvalue = 0.0;  ///< omega^2 [rad^2/s^2]
  double frequency_hz = 0.0;
  double generalized_mass = 0.0;       ///< in the METHOD's normalisation
  double generalized_stiffness = 0.0;  ///< eigenvalue x generalized mass
  bool rigid_body = false;
};

/// One flutter solve: a (Mach, density) pair of a FLUTTER request (or a PKNL path).
struct DeckFlutterCase {
  int subcase = 0;
  int flutter_id = 0;
  std::string method;  ///< as on the FLUTTER card
  double mach = 0.0;
  std::vector<double> density_ratios;  ///< one (sweep) or one per velocity (PKNL)
  double vref = 1.0;
  double reference_density = 1.0;     ///< AERO RHOREF
  aeroelastic::FlutterResult result;  ///< in deck units (velocities not divided by VREF)
  std::vector<std::string> notes;
};

struct DeckSubcaseResult {
  SubcaseRequest request;
  structure::ModesResult modes;      ///< mass-normalised (brace's convention)
  std::vector<DeckMode> mode_table;  ///< in the deck's normalisation
  std::vector<DeckFlutterCase> flutter;
  /// Q(k) per Mach of the flutter request (mass-normalised modes), with the interpolation its
  /// flutter solutions used
  std::vector<aeroelastic::GafTable> gaf;
  std::string modes_source = "brace";  ///< "brace" or the punch file
  std::vector<int> grid_ids;           ///< grid of each 6-row block of modes.shapes
  double seconds_modes = 0.0, seconds_aero = 0.0, seconds_flutter = 0.0;
};

struct DeckResult {
  std::string deck_path;
  Solution solution = Solution::kUnknown;
  std::string sol;  ///< as written
  aero::UnsteadyMethod aerodynamics = aero::UnsteadyMethod::kDlm;
  /// Solve the PK requests (PK, PKNB, PKS, PKNL) by brace's p-method on a rational
  /// approximation of Q(p) instead (aeroelastic/flutter.hpp, kPRational): every root at every
  /// speed without matching iterations, a cross-check of PK.
  bool p_method = false;
  /// DeckRunOptions::pk_interpolation of the run.
  aeroelastic::GafInterpolation pk_interpolation = aeroelastic::GafInterpolation::kLinear;
  /// Modes from elsewhere: SOL 103 eigenvectors read from a punch file (punch.hpp) replace
  /// brace's eigenvalue solution (the subcase of the punch file with the lowest id, or
  /// `punch_subcase` when > 0). Their generalized masses are computed with brace's mass
  /// matrix of the deck, and the shapes mass-normalised with it.
  const PunchFile* punch_modes = nullptr;
  int punch_subcase = 0;
  AnalysisParams params;
  std::vector<DeckSubcaseResult> subcases;
  std::vector<Note> notes;  ///< of reading and translating
  int n_grid = 0, n_element = 0, n_box = 0;
};

/// Runs the deck's solution. Throws InputError (unsupported solution) / InputErrors
/// (translation problems, located); numerical trouble is in the statuses of the results.
[[nodiscard]] DeckResult run_deck(const Deck& deck, const DeckRunOptions& options = {});

/// A readable summary laid out like NASTRAN's printout: the REAL EIGENVALUES table and, per
/// flutter case, the FLUTTER SUMMARY of each branch (POINT, KFREQ, 1./KFREQ, VELOCITY, DAMPING,
/// FREQUENCY, COMPLEX EIGENVALUE), then the crossings.
void print_summary(std::ostream& os, const DeckResult& result, const std::vector<std::string>& files);

/// The JSON result: {"brace": provenance, "deck", "solution", "aerodynamics",
/// "k_interpolation" (of the PK methods: "beam_spline" or "linear"), "modes": [{mode,
/// frequency_hz, eigenvalue, generalized_mass, generalized_stiffness}], "flutter": [{subcase,
/// flutter_id, method, mach, density_ratio (or density_ratios), vref, status, message,
/// branches: [{mode, points: [{velocity, damping, frequency_hz, k, density_ratio,
/// eigenvalue_re, eigenvalue_im, converged}]}], crossings: [{kind, mode, velocity,
/// frequency_hz, k, density_ratio}]}], "notes"}. Modes are those of the first subcase with
/// modes (each subcase's own under "subcases").
[[nodiscard]] nlohmann::json deck_result_to_json(const DeckResult& result, const std::vector<std::string>& files);

/// The generalized aerodynamic matrices of every flutter subcase, for NASTRAN or ZAERO: one
/// complex n_mode x n_mode matrix per (subcase, Mach, k), named Q<s><m><kk> within 8
/// characters (s = subcase index, m = Mach index, kk = k index, all 1-based; "QHH" when there
/// is one), for mass-normalised modes. Written as OP4 text (op4.hpp) and/or DMIG cards on
/// extra points 101.. (one per mode, component 0), when the path is not empty; returns the
/// list of (name, subcase, Mach, k) for the record. Throws brace::Error naming a path that
/// cannot be written.
struct GafExport {
  std::string name;
  int subcase = 0;
  double mach = 0.0, k = 0.0;
};
/// The modes of a subcase as punch-file eigenvectors (write_punch_eigenvectors), in the
/// deck's normalisation (the METHOD's NORM: MASS, MAX or POINT).
[[nodiscard]] std::vector<PunchVector> modes_as_punch(const DeckSubcaseResult& subcase);

std::vector<GafExport> export_gaf(const DeckResult& result, const std::filesystem::path& op4_path,
                                  const std::filesystem::path& dmig_path);

}  // namespace brace::io::nastran
