#pragma once
/// \file
/// Names for structural modes (issue "the strut-braced wing answer"): for every mode, the shares
/// of its kinetic and strain energy in axial motion, torsion, vertical and in-plane bending, and
/// by component (named groups of beams: wing, strut, offset beam), and a name built from them
/// ("wing vertical bending", "strut in-plane bending + torsion").
///
/// Method. For a mode phi (full DOFs), each beam and rod element's energy is u^T k u with
/// u = to_local phi its local end displacements (kinetic: m_local and omega^2 / 2 dropped: shares
/// only; strain: k_local, the elastic stiffness without P Kg). An element's energy is split over
/// the four motions in proportion to the diagonal blocks of its matrix on the local DOF groups
///   axial {u_x}, torsion {theta_x}, bending with deflection along local y {u_y, theta_z},
///   bending with deflection along local z {u_z, theta_y}
/// (the blocks are positive semi-definite, so every share is in [0, 1]; the coupling blocks of a
/// beam with offset centres are thereby allocated pro rata). Of the two bending planes, the one
/// whose deflection axis (a row of the element rotation) is nearer the `vertical` direction
/// (global z by default) is vertical bending, the other in-plane bending. Energy outside beams and
/// rods (shells, springs, point and scalar masses, and for kinetic energy the rigid-link masses)
/// is `other`: total phi^T M phi (phi^T K phi) minus the elements' sum. Shares sum to 1.
/// Units: none (shares); frequencies [Hz] copied from the modes.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "brace/structure/assembly.hpp"
#include "brace/structure/eigen_analysis.hpp"

namespace brace::structure {

/// Shares of one energy (sum 1).
struct EnergyShares {
  double axial = 0.0, torsion = 0.0, vertical_bending = 0.0, in_plane_bending = 0.0, other = 0.0;
};

/// A named group of beam (and rod) elements.
struct ComponentGroup {
  std::string name;
  std::vector<ElementId> elements;
};

struct ComponentShare {
  std::string name;
  double kinetic = 0.0, strain = 0.0;  ///< shares of the mode's totals
};

struct ModeEnergy {
  int mode = 0;  ///< 0-based
  double frequency_hz = 0.0;
  EnergyShares kinetic, strain;
  std::vector<ComponentShare> components;  ///< one per group, then "other elements" if any are left
  /// "<component> <motion>[ + <motion>]": the component with the largest kinetic share (two
  /// joined by " + " when the second has >= 25 %), the motions with >= 25 % of the strain energy
  /// in decreasing order (the largest when none has); rigid-body modes: "rigid body".
  std::string name;
};

/// The energy shares and names of every mode of `modes` (mass-normalised shapes on the full
/// DOFs of `model`). Throws ArgumentError when a group names an element the model does not have
/// or the shapes do not match the model.
[[nodiscard]] std::vector<ModeEnergy> mode_energies(const AssembledModel& model, const ModesResult& modes,
                                                    const std::vector<ComponentGroup>& groups = {},
                                                    const Eigen::Vector3d& vertical = Eigen::Vector3d::UnitZ());

/// "42 % vertical bending, 31 % torsion, ..." (the shares >= 5 %).
[[nodiscard]] std::string describe(const EnergyShares& shares);

}  // namespace brace::structure
