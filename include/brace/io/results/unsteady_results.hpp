#pragma once
/// \file
/// Writing the results of unsteady aerodynamics: influence-matrix sets, generalized
/// aerodynamic force (GAF) tables, coefficients and the panel table, in forms that Python
/// reads without brace.
///
/// Influence matrices as NumPy .npy files (format version 1.0, "NEP 1", numpy.lib.format):
/// the 6 bytes "\x93NUMPY", the bytes 1 and 0, a little-endian uint16 header length, an ASCII
/// header "{'descr': '<c16', 'fortran_order': False, 'shape': (R, C), }" padded with spaces
/// and a final newline so that the data start at a multiple of 64 bytes, then R x C complex128
/// values in row-major order (real, imaginary; IEEE 754 binary64, little-endian).
/// numpy.load(path) gives the matrix; entry [i, j] is D_ij (row = receiving panel i,
/// column = sending panel j, the panel order of panels_csv).
/// The same matrices as CSV (for tools without NumPy): header "row,col,re,im", one line per
/// entry, row-major, 0-based indices, 17 significant digits.
///
/// Files are written atomically (results.hpp). Throws brace::Error naming the path if a file
/// cannot be written or read, and for a file that is not such an .npy matrix.

#include <filesystem>
#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "brace/aero/unsteady_loads.hpp"
#include "brace/geometry/lifting_surface.hpp"
#include "brace/io/results/results.hpp"

namespace brace::io {

/// The bytes of an .npy file holding `m` (complex128, row-major; see the file comment).
[[nodiscard]] std::string npy_bytes(const Eigen::MatrixXcd& m);
/// Writes npy_bytes(m) to `path` atomically.
void write_npy(const std::filesystem::path& path, const Eigen::MatrixXcd& m);
/// Reads an .npy file written by write_npy (or by numpy.save of a 2-D complex128 C-order
/// array). Throws brace::Error for any other content.
[[nodiscard]] Eigen::MatrixXcd read_npy_complex(const std::filesystem::path& path);

/// `m` as CSV "row,col,re,im" (see the file comment).
[[nodiscard]] CsvWriter complex_matrix_csv(const Eigen::MatrixXcd& m);

/// The panels of a mesh, one row per panel in mesh order (the rows and columns of the AIC):
/// panel, surface, strip, chordwise, control (name or ""), control point x,y,z [m], load point
/// x,y,z [m] (bound-vortex midpoint), normal nx,ny,nz (flat panel), area [m^2], chord [m].
[[nodiscard]] CsvWriter panels_csv(const geometry::Mesh& mesh);

/// The GAF set as a table: k, row motion, column motion, Q re, Q im (one line per k and entry,
/// rows i then columns j), status of the frequency.
[[nodiscard]] CsvWriter gaf_csv(const aero::GafSet& set);
/// The coefficients: k, motion, CL re/im, Cm re/im, Cl re/im, Fz re/im [m^2], My re/im [m^3]
/// (per unit dynamic pressure).
[[nodiscard]] CsvWriter unsteady_coefficients_csv(const aero::GafSet& set);
/// {"status", "message", "motions": [...], "frequencies": [{"k", "status", "message",
///  "Q_re": [[...]], "Q_im": [[...]], "coefficients": {motion: {"CL": [re, im], "Cm": [...], "Cl": [...]}}}]}.
[[nodiscard]] nlohmann::json gaf_set_to_json(const aero::GafSet& set);

}  // namespace brace::io
