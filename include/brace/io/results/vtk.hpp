#pragma once
/// \file
/// Lifting-surface meshes as legacy VTK files (ASCII, "# vtk DataFile Version 3.0",
/// DATASET POLYDATA), for looking at them in ParaView or VisIt.
///
/// Format: "The VTK User's Guide", Kitware, 11th ed., 2010, Ch. 19 "VTK File Formats",
/// simple legacy format. Numbers are written with 17 significant digits ("%.17g"), so the
/// doubles read back unchanged. Coordinates are in the aerodynamic frame of
/// geometry/lifting_surface.hpp, in metres. Files are written atomically
/// (write_text_atomically in results.hpp): the parent directory must exist.
///
/// Mirror half. With `include_mirror` and a mesh of Symmetry::kSymmetric or kAntisymmetric,
/// the image of every panel in the plane y = 0 is appended after the panels of the mesh, in
/// the same order: points y -> -y, normals mirrored the same way (n_y -> -n_y), and the corner
/// order reversed so that the polygon winding still agrees with the normal. Field values are
/// copied to the mirror half as follows:
///  - symmetric mesh: scalars unchanged, vectors mirrored (v_x, -v_y, v_z);
///  - antisymmetric mesh: scalars negated, vectors mirrored and negated (-v_x, v_y, -v_z),
///    i.e. the field of the antisymmetric motion on the image panels.
/// The integer indices of a mirror panel are those of the panel it is the image of; the
/// cell scalar "mirror" is 1 there and 0 on the mesh itself. With Symmetry::kNone,
/// `include_mirror` is ignored (the mesh is already the whole configuration).
///
/// Complex fields (e.g. unsteady pressures) go in as two fields, "<name>_re" and "<name>_im".

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "brace/geometry/lifting_surface.hpp"
#include "brace/structure/eigen_analysis.hpp"
#include "brace/structure/model.hpp"

namespace brace::io {

/// A scalar per panel, written as "SCALARS <name> double 1" with "LOOKUP_TABLE default".
struct VtkField {
  std::string name;       ///< whitespace is replaced by '_' in the file (VTK names have none)
  Eigen::VectorXd values; ///< one per panel, in mesh order (size Mesh::n_panel())
};

/// A vector per panel (a force, a displacement), written as "VECTORS <name> double".
struct VtkVectorField {
  std::string name;        ///< whitespace is replaced by '_' in the file
  Eigen::Matrix3Xd values; ///< one column per panel, in mesh order, aerodynamic frame
};

/// Writes the panels of `mesh` to `path` as polygons, with cell data.
///
/// POINTS holds the 4 corners of each panel, point 4 i + k = Panel::corners[k] of panel i
/// (corners are not shared between panels, so cell data is not smeared). Each polygon lists
/// them as 4i, 4i+3, 4i+2, 4i+1, counter-clockwise seen from the side the normal points to
/// (VTK's right-hand rule), so ParaView's own normals agree with Panel::geometric_normal.
///
/// CELL_DATA, in this order: SCALARS (int) panel_index, surface_index, strip_index,
/// chordwise_index, control_index (-1 off any control surface), mirror (0 or 1); SCALARS
/// (double) area [m^2]; NORMALS normal (Panel::normal: with camber and incidence); VECTORS
/// geometric_normal (of the flat panel); then `scalar_fields` and `vector_fields` in the
/// order given. The title line names the surfaces and controls by index.
///
/// Throws brace::ArgumentError, before anything is written, if a field does not have one
/// value per panel, holds a non-finite value, has an empty name, or has the same name (after
/// whitespace replacement) as another field or a built-in array. Throws brace::Error naming
/// the path if the file cannot be written.
void write_mesh_vtk(const std::filesystem::path& path, const geometry::Mesh& mesh,
                    const std::vector<VtkField>& cell_fields = {}, bool include_mirror = false);

/// As above, with per-panel vectors as well.
void write_mesh_vtk(const std::filesystem::path& path, const geometry::Mesh& mesh,
                    const std::vector<VtkField>& scalar_fields, const std::vector<VtkVectorField>& vector_fields,
                    bool include_mirror = false);

/// Writes the collocation geometry of `mesh` to `path` as VERTICES, to check normals and
/// control points: point i = Panel::control_point of panel i, point n + i = the midpoint of
/// its bound vortex (vortex_a + vortex_b)/2, n = Mesh::n_panel().
///
/// POINT_DATA: SCALARS (int) panel_index, point_kind (0 control point, 1 bound-vortex
/// midpoint), mirror; NORMALS normal (Panel::normal of the panel, on both of its points).
/// With `include_mirror` (see the file comment) the 2n image points follow in the same
/// order. Throws brace::Error naming the path if the file cannot be written.
void write_points_vtk(const std::filesystem::path& path, const geometry::Mesh& mesh, bool include_mirror = false);

/// A structural model and its mode shapes as legacy VTK polydata (ParaView: "Warp By Vector"
/// on a mode field animates it). POINTS are the nodes (global frame, metres, model order);
/// LINES the beams and rods, POLYGONS the shells (3 or 4 nodes). POINT_DATA: for each mode k
/// (1-based) a VECTORS field "mode_<k>" with the node translations in the global frame (the
/// node's displacement frame rotated out), scaled so that the largest translation of the mode
/// is 1 (unitless: a shape, not a response), and a FIELD "frequency_hz" listing the frequencies.
/// `modes.shapes` must have 6 x nodes rows (full DOFs). Throws ArgumentError for a size
/// mismatch or a non-finite shape before writing; brace::Error naming the path on I/O failure.
void write_modes_vtk(const std::filesystem::path& path, const structure::Model& model,
                     const structure::ModesResult& modes, const std::string& title);

}  // namespace brace::io
