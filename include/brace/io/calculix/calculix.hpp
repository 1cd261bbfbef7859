#pragma once
/// \file
/// CalculiX (ccx 2.20) cross-check of brace structural models: the model written as a
/// CalculiX input deck with one *FREQUENCY step, the eigenvalue table read back from the
/// .dat file, and a runner that does both around the ccx executable. It is an independent
/// check of the shell, beam and assembly code: CalculiX expands shells and beams into 3-D
/// solids (CalculiX User's Manual, Sec. 6.2 "Element types": S4 -> C3D8I, S4R -> C3D8R,
/// S3 -> C3D6, B31 -> C3D8I; junctions of differently oriented shells, of shells and beams,
/// become "knots", rigid bodies that may expand uniformly), so agreement is a discretisation
/// comparison, not an identity (docs/verification/calculix-cross-check.md).
///
///   brace::io::CalculixOptions o;              // 10 modes, S4
///   std::ofstream f("box.inp");
///   brace::io::write_calculix_input(f, model, o);
///   auto run = brace::io::run_calculix(model, o, "work/box");   // never throws for a missing ccx
///   if (run.status == brace::io::CalculixRunStatus::kSuccess) ... run.frequencies.frequency_hz
///
/// Mapping (SI units in, SI units out: the deck keeps brace's units):
///  - Node -> *NODE (global position), only nodes that an exported element uses.
///  - ShellElement -> *ELEMENT TYPE=S4 (or S4R, CalculixOptions::quad_element) / S3 with the
///    node order of brace (the normals agree: right-hand rule). Each distinct (E, nu, rho,
///    t, offset) gets an *ELSET, a *MATERIAL (*ELASTIC E, nu; *DENSITY rho) and a *SHELL
///    SECTION (thickness; OFFSET = ShellElement::offset / t, CalculiX's unit of offset being
///    the thickness). E, G, nu, rho, t are recovered from the ShellSection, which must be that of
///    homogeneous_section(plane_stress(IsotropicMaterial), t) with the default options
///    (bending ratio 1, shear ratio 5/6, no non-structural mass): checked by rebuilding it
///    (A, B, D, A_s and the mass terms to 1e-10 relative), else ArgumentError "not a homogeneous
///    one-material section". Recovering from the section (instead of a second, parallel
///    material map) keeps one source of truth: the matrices brace assembles are exactly the
///    ones checked. A lumped mass form is an ArgumentError (CalculiX's frequency step uses the
///    consistent mass); the material angle, drilling factor and warp tolerance have no
///    CalculiX counterpart and are ignored.
///  - BeamElement -> *ELEMENT TYPE=B31 with *BEAM SECTION SECTION=RECT, when
///    CalculixOptions::beam_sections gives its solid rectangle (material, width along the
///    element y axis = CalculiX direction 1, height along z = direction 2; direction 1 = the
///    element y axis of element_rotation). Its properties must be those of the rectangle
///    (rectangle_beam_properties: EA, EI_yy, EI_zz, EI_yz = 0, mass, uniform, to 1e-9
///    relative), without offsets or cg offsets; GJ and the inertias are whatever the
///    expanded C3D8I gives (not checked: CalculiX's "C3D8I is not very good in torsion").
///    A beam without a section is an ArgumentError.
///  - RodElement -> *ELEMENT TYPE=T3D2 with *SOLID SECTION (area CalculixOptions::rod_areas,
///    E = EA / A, rho = m / A); GJ > 0 is an ArgumentError (a truss has no torsion).
///    Measured with ccx 2.20 (docs/verification/calculix-cross-check.md): T3D2 is expanded
///    into a hinged C3D8I, and a T3D2 sharing nodes with S4 shells makes the frequency step
///    stop on a singular matrix; use beams for stiffeners that CalculiX must see.
///  - Support -> *BOUNDARY node, first, last (DOFs 1-3 translations, 4-6 rotations, global
///    axes). A node whose frame is not the identity may only have all or none of its
///    translations and all or none of its rotations supported (frame-invariant sets), else
///    ArgumentError. Rotations of a node used only by rods are not written (no rotational
///    DOFs there).
///    A law whose G is not E / 2(1 + nu) (a MAT1 with E, G and nu all given, as the strut-braced
///    wing's detailed box has) is written as *ELASTIC, TYPE=ENGINEERING CONSTANTS (E1 = E2 = E3
///    = E, nu12 = nu13 = nu23 = nu, G12 = G13 = G23 = G; nu in (-1, 0.5)) with one *ORIENTATION
///    per element: its material axes (shell_geometry's x, the G1 -> G2 edge projected, turned
///    by ShellElement::material_angle), since such a law is not invariant under rotation in its
///    plane. Checked by a plate rotated 30 deg: same frequencies in ccx to all 7 printed digits.
///  - PointMass -> *ELEMENT TYPE=MASS + *MASS (translational mass at the node). An offset
///    centre of gravity or a rotary inertia is an ArgumentError (ccx 2.20 does not read
///    *ROTARY INERTIA: measured).
///  - RigidLink of all six DOFs -> *RIGID BODY, NSET = the dependent nodes, REF NODE = the
///    independent node, ROT NODE = a new node (the largest node id + 1, + 2, ...) at it; a
///    support of the independent node's rotations is written on the ROT NODE. ArgumentError:
///    links of fewer DOFs; an independent node on a beam or shell, or any node on a beam
///    (*RIGID BODY ties only the translations of an expanded element's node; measured with
///    ccx 2.20: a beam hanging from a rigid body is hinged, three zero-frequency modes);
///    collinear nodes (their translations leave the rotation about the line free); a node in
///    two links; a supported dependent node. Dependent shell nodes are allowed: their
///    translations are tied, their rotations (which brace's RBE2 ties too) are not, a local
///    difference at the rib that refinement reduces (docs/verification/calculix-cross-check.md).
///  - Not exported (ArgumentError naming the item): scalar masses, springs. Load cases are
///    ignored (frequency step).
///  - Step: *STEP / *FREQUENCY (n_modes) / *END STEP.
///
/// Errors: Model::validate (brace::InputErrors) first; what the deck cannot carry is an
/// ArgumentError naming the element or node and the rule.

#include <filesystem>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "brace/structure/model.hpp"

namespace brace::io {

enum class CalculixQuad {
  kS4,   ///< S4: expanded into C3D8I (incompatible modes, full integration)
  kS4R,  ///< S4R: expanded into C3D8R (one point, hourglass control)
};

/// A solid rectangular beam section for B31 / SECTION=RECT.
struct CalculixBeamSection {
  structure::IsotropicMaterial material;  ///< E, nu (or G), rho
  double width = 0.0;                     ///< along the element y axis (CalculiX direction 1) [m], > 0
  double height = 0.0;                    ///< along the element z axis (CalculiX direction 2) [m], > 0
};

/// The brace beam properties of a solid rectangle: EA = E b h, EI_zz = E h b^3 / 12,
/// EI_yy = E b h^3 / 12 (b = width along y, h = height along z), GJ = G beta b h min(b,h)^2
/// with the Saint-Venant torsion constant of the rectangle (Timoshenko & Goodier, Theory of
/// Elasticity, 3rd ed., Sec. 109, Eq. 168: J = (a c^3 / 3)(1 - 192 c / (pi^5 a) sum_{n odd}
/// tanh(n pi a / 2c) / n^5), a >= c the sides), mass rho b h, torsional inertia
/// rho (I_yy + I_zz), rotary inertias rho I_yy, rho I_zz, polar_radius_sq = (I_yy + I_zz) / A.
/// Throws ArgumentError for a non-positive side or an invalid material.
[[nodiscard]] structure::BeamProperties rectangle_beam_properties(const CalculixBeamSection& s);

struct CalculixOptions {
  int n_modes = 10;                                  ///< *FREQUENCY, >= 1
  CalculixQuad quad_element = CalculixQuad::kS4;     ///< element type of 4-node shells
  std::map<int, CalculixBeamSection> beam_sections;  ///< by beam ElementId value
  std::map<int, double> rod_areas;                   ///< by rod ElementId value [m^2], > 0
  std::string heading;                               ///< *HEADING; empty: the model name
  // run_calculix only:
  std::string executable = "ccx";  ///< a name looked up on PATH, or a path
  std::string job_name = "brace";  ///< job.inp / job.dat / job.log in the work directory
  int n_threads = 2;               ///< OMP_NUM_THREADS and CCX_NPROC_EQUATION_SOLVER, >= 1
  /// Throws ArgumentError naming the value and the rule.
  void validate() const;
};

/// Writes the deck (see the file comment). Throws as the file comment says.
void write_calculix_input(std::ostream& out, const structure::Model& model, const CalculixOptions& options = {});

/// The eigenvalue table of a CalculiX .dat file ("E I G E N V A L U E   O U T P U T": MODE
/// NO, EIGENVALUE, FREQUENCY real part in RAD/TIME and CYCLES/TIME, imaginary part).
struct CalculixFrequencies {
  std::vector<int> mode;             ///< 1, 2, ...
  std::vector<double> eigenvalue;    ///< omega^2 [rad^2/s^2]
  std::vector<double> omega;         ///< [rad/s]
  std::vector<double> frequency_hz;  ///< [Hz]
};

/// Reads the first eigenvalue block of `dat`. The block ends at the first line after its
/// rows that does not start with an integer (a blank line or the next block's title). A row
/// that starts with an integer must hold the mode number and at least three numbers; mode
/// numbers must count up from 1. Throws InputErrors naming file:line for each malformed row
/// (all of them), for a missing block or an empty one, InputError for an unreadable file.
[[nodiscard]] CalculixFrequencies read_calculix_frequencies(const std::filesystem::path& dat);

enum class CalculixRunStatus {
  kSuccess,             ///< n_modes frequencies read
  kExecutableNotFound,  ///< options.executable is not on PATH / not an executable file
  kRunFailed,           ///< ccx exited non-zero, printed *ERROR, or left no eigenvalue table
  kFewerModes,          ///< fewer frequencies than asked (the ones found are returned)
};

struct CalculixRun {
  CalculixRunStatus status = CalculixRunStatus::kSuccess;
  std::string message;  ///< what happened, with ccx's *ERROR lines on failure
  CalculixFrequencies frequencies;
  double seconds = 0.0;                   ///< wall time of the ccx process [s]
  std::filesystem::path input, dat, log;  ///< files in the work directory
};

/// Writes work_dir/<job>.inp, runs `<executable> -i <job>` in work_dir (created if needed)
/// with OMP_NUM_THREADS = CCX_NPROC_EQUATION_SOLVER = CCX_NPROC_STIFFNESS = n_threads,
/// stdout and stderr to <job>.log, and reads <job>.dat. A missing executable or a failed run
/// is a status, never an exception; a model the deck cannot carry throws as
/// write_calculix_input, an uncreatable work directory throws InputError.
[[nodiscard]] CalculixRun run_calculix(const structure::Model& model, const CalculixOptions& options,
                                       const std::filesystem::path& work_dir);

/// "success", "executable_not_found", "run_failed", "fewer_modes".
[[nodiscard]] std::string to_string(CalculixRunStatus s);

}  // namespace brace::io
