#include "brace/io/results/vtk.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdio>
#include <iterator>
#include <map>
#include <string_view>

#include "brace/core/error.hpp"
#include "brace/io/results/results.hpp"

namespace brace::io {

namespace {
using Eigen::Vector3d;
using geometry::Mesh;
using geometry::Panel;
using geometry::Symmetry;

// The names of the arrays write_mesh_vtk always writes (must match write_mesh_vtk).
constexpr std::string_view kMeshArrays[] = {"panel_index", "surface_index", "strip_index", "chordwise_index",
                                            "control_index", "mirror", "area", "normal", "geometric_normal"};

// The legacy reader reads the title line into a 256-byte buffer.
constexpr std::size_t kMaxTitle = 250;

Vector3d reflect(const Vector3d& v) { return {v.x(), -v.y(), v.z()}; }

// Number of halves written: the mesh, and its image if asked for and meaningful.
int n_half(const Mesh& mesh, bool include_mirror) {
  return include_mirror && mesh.symmetry != Symmetry::kNone ? 2 : 1;
}

// Factor applied to field values on a half (the mirror of an antisymmetric mesh flips them).
double field_sign(const Mesh& mesh, int half) {
  return half == 1 && mesh.symmetry == Symmetry::kAntisymmetric ? -1.0 : 1.0;
}

std::string sanitise(std::string_view name) {
  std::string s(name);
  for (char& c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u <= 0x20 || u == 0x7f) c = '_';  // whitespace and control characters
  }
  return s;
}

// Checks the user fields against the mesh and returns their names as written.
std::vector<std::string> checked_names(const Mesh& mesh, const std::vector<VtkField>& scalars,
                                       const std::vector<VtkVectorField>& vectors) {
  const auto n = static_cast<Eigen::Index>(mesh.n_panel());
  std::vector<std::string> names;
  std::vector<std::string> taken(std::begin(kMeshArrays), std::end(kMeshArrays));
  auto check_name = [&](const std::string& raw) {
    if (raw.empty()) throw ArgumentError("write_mesh_vtk: a field has an empty name");
    std::string s = sanitise(raw);
    if (std::find(taken.begin(), taken.end(), s) != taken.end())
      throw ArgumentError("write_mesh_vtk: field '" + raw + "' is written as '" + s +
                          "', a name already used by another field or a built-in array");
    taken.push_back(s);
    names.push_back(std::move(s));
  };
  for (const VtkField& f : scalars) {
    if (f.values.size() != n)
      throw ArgumentError("write_mesh_vtk: field '" + f.name + "' has " + std::to_string(f.values.size()) +
                          " values, the mesh has " + std::to_string(n) + " panels (one value per panel)");
    if (!f.values.allFinite()) throw ArgumentError("write_mesh_vtk: field '" + f.name + "' holds a non-finite value");
    check_name(f.name);
  }
  for (const VtkVectorField& f : vectors) {
    if (f.values.cols() != n)
      throw ArgumentError("write_mesh_vtk: vector field '" + f.name + "' has " + std::to_string(f.values.cols()) +
                          " columns, the mesh has " + std::to_string(n) + " panels (one column per panel)");
    if (!f.values.allFinite())
      throw ArgumentError("write_mesh_vtk: vector field '" + f.name + "' holds a non-finite value");
    check_name(f.name);
  }
  return names;
}

std::string title(const Mesh& mesh, std::string_view what, int halves) {
  std::string t = "brace ";
  t += what;
  t += "; surfaces:";
  for (std::size_t i = 0; i < mesh.surface_names.size(); ++i)
    t += (i ? ", " : " ") + std::to_string(i) + " " + mesh.surface_names[i];
  if (!mesh.controls.empty()) {
    t += "; controls:";
    for (std::size_t i = 0; i < mesh.controls.size(); ++i)
      t += (i ? ", " : " ") + std::to_string(i) + " " + mesh.controls[i].name;
  }
  if (mesh.symmetry != Symmetry::kNone) {
    t += mesh.symmetry == Symmetry::kSymmetric ? "; symmetric half" : "; antisymmetric half";
    if (halves == 2) t += ", mirror appended";
  }
  for (char& c : t)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  if (t.size() > kMaxTitle) t.resize(kMaxTitle);
  return t;
}

void append_header(std::string& out, const std::string& title_line) {
  out += "# vtk DataFile Version 3.0\n";
  out += title_line;
  out += "\nASCII\nDATASET POLYDATA\n";
}

void append_vector(std::string& out, const Vector3d& v) {
  out += format_double(v.x());
  out += ' ';
  out += format_double(v.y());
  out += ' ';
  out += format_double(v.z());
  out += '\n';
}

// An int scalar array over all halves: value(half, panel index).
template <typename Value>
void append_int_scalars(std::string& out, std::string_view name, const Mesh& mesh, int halves, int repeat,
                        Value value) {
  out += "SCALARS ";
  out += name;
  out += " int 1\nLOOKUP_TABLE default\n";
  for (int h = 0; h < halves; ++h)
    for (int r = 0; r < repeat; ++r)
      for (int i = 0; i < mesh.n_panel(); ++i) {
        out += std::to_string(value(h, i));
        out += '\n';
      }
}

}  // namespace

void write_mesh_vtk(const std::filesystem::path& path, const Mesh& mesh, const std::vector<VtkField>& cell_fields,
                    bool include_mirror) {
  write_mesh_vtk(path, mesh, cell_fields, {}, include_mirror);
}

void write_mesh_vtk(const std::filesystem::path& path, const Mesh& mesh, const std::vector<VtkField>& scalar_fields,
                    const std::vector<VtkVectorField>& vector_fields, bool include_mirror) {
  const std::vector<std::string> names = checked_names(mesh, scalar_fields, vector_fields);
  const int halves = n_half(mesh, include_mirror);
  const int n = mesh.n_panel();
  const auto n_cell = static_cast<std::size_t>(halves) * static_cast<std::size_t>(n);
  const auto& panels = mesh.panels;

  std::string out;
  append_header(out, title(mesh, "lifting-surface mesh", halves));

  out += "POINTS " + std::to_string(4 * n_cell) + " double\n";
  for (int h = 0; h < halves; ++h)
    for (const Panel& p : panels)
      for (const Vector3d& c : p.corners) append_vector(out, h == 0 ? c : reflect(c));

  // Corners 0..3 run clockwise about the normal (lifting_surface.hpp); VTK wants them
  // counter-clockwise. The reflection reverses the winding once more.
  out += "POLYGONS " + std::to_string(n_cell) + " " + std::to_string(5 * n_cell) + "\n";
  for (std::size_t cell = 0; cell < n_cell; ++cell) {
    const std::size_t b = 4 * cell;
    const bool mirrored = cell >= static_cast<std::size_t>(n);
    out += "4 " + std::to_string(b);
    for (const std::size_t k : mirrored ? std::array<std::size_t, 3>{1, 2, 3} : std::array<std::size_t, 3>{3, 2, 1})
      out += " " + std::to_string(b + k);
    out += '\n';
  }

  out += "CELL_DATA " + std::to_string(n_cell) + "\n";
  const auto panel = [&](int i) -> const Panel& { return panels[static_cast<std::size_t>(i)]; };
  append_int_scalars(out, "panel_index", mesh, halves, 1, [](int, int i) { return i; });
  append_int_scalars(out, "surface_index", mesh, halves, 1, [&](int, int i) { return panel(i).surface; });
  append_int_scalars(out, "strip_index", mesh, halves, 1, [&](int, int i) { return panel(i).strip; });
  append_int_scalars(out, "chordwise_index", mesh, halves, 1, [&](int, int i) { return panel(i).chordwise; });
  append_int_scalars(out, "control_index", mesh, halves, 1, [&](int, int i) { return panel(i).control; });
  append_int_scalars(out, "mirror", mesh, halves, 1, [](int h, int) { return h; });
  out += "SCALARS area double 1\nLOOKUP_TABLE default\n";
  for (int h = 0; h < halves; ++h)
    for (const Panel& p : panels) out += format_double(p.area) + "\n";
  out += "NORMALS normal double\n";
  for (int h = 0; h < halves; ++h)
    for (const Panel& p : panels) append_vector(out, h == 0 ? p.normal : reflect(p.normal));
  out += "VECTORS geometric_normal double\n";
  for (int h = 0; h < halves; ++h)
    for (const Panel& p : panels) append_vector(out, h == 0 ? p.geometric_normal : reflect(p.geometric_normal));

  std::size_t k = 0;
  for (const VtkField& f : scalar_fields) {
    out += "SCALARS " + names[k++] + " double 1\nLOOKUP_TABLE default\n";
    for (int h = 0; h < halves; ++h) {
      const double s = field_sign(mesh, h);
      for (Eigen::Index i = 0; i < f.values.size(); ++i) out += format_double(s * f.values[i]) + "\n";
    }
  }
  for (const VtkVectorField& f : vector_fields) {
    out += "VECTORS " + names[k++] + " double\n";
    for (int h = 0; h < halves; ++h) {
      const double s = field_sign(mesh, h);
      for (Eigen::Index i = 0; i < f.values.cols(); ++i) {
        const Vector3d v = f.values.col(i);
        append_vector(out, h == 0 ? v : Vector3d(s * reflect(v)));
      }
    }
  }
  write_text_atomically(path, out);
}

void write_points_vtk(const std::filesystem::path& path, const Mesh& mesh, bool include_mirror) {
  const int halves = n_half(mesh, include_mirror);
  const auto n_point = 2 * static_cast<std::size_t>(halves) * mesh.panels.size();

  std::string out;
  append_header(out, title(mesh, "control points and bound-vortex midpoints", halves));
  out += "POINTS " + std::to_string(n_point) + " double\n";
  for (int h = 0; h < halves; ++h) {
    for (const Panel& p : mesh.panels) append_vector(out, h == 0 ? p.control_point : reflect(p.control_point));
    for (const Panel& p : mesh.panels) {
      const Vector3d m = 0.5 * (p.vortex_a + p.vortex_b);
      append_vector(out, h == 0 ? m : reflect(m));
    }
  }
  out += "VERTICES " + std::to_string(n_point) + " " + std::to_string(2 * n_point) + "\n";
  for (std::size_t i = 0; i < n_point; ++i) out += "1 " + std::to_string(i) + "\n";

  out += "POINT_DATA " + std::to_string(n_point) + "\n";
  append_int_scalars(out, "panel_index", mesh, halves, 2, [](int, int i) { return i; });
  out += "SCALARS point_kind int 1\nLOOKUP_TABLE default\n";
  for (int h = 0; h < halves; ++h)
    for (int kind = 0; kind < 2; ++kind)
      for (int i = 0; i < mesh.n_panel(); ++i) out += kind ? "1\n" : "0\n";
  append_int_scalars(out, "mirror", mesh, halves, 2, [](int h, int) { return h; });
  out += "NORMALS normal double\n";
  for (int h = 0; h < halves; ++h)
    for (int kind = 0; kind < 2; ++kind)
      for (const Panel& p : mesh.panels) append_vector(out, h == 0 ? p.normal : reflect(p.normal));
  write_text_atomically(path, out);
}

void write_modes_vtk(const std::filesystem::path& path, const structure::Model& model,
                     const structure::ModesResult& modes, const std::string& title_text) {
  const auto n_node = static_cast<Eigen::Index>(model.nodes.size());
  if (modes.shapes.rows() != 6 * n_node)
    throw ArgumentError("write_modes_vtk: the shapes have " + std::to_string(modes.shapes.rows()) +
                        " rows, the model has " + std::to_string(6 * n_node) + " full DOFs (6 per node)");
  if (!modes.shapes.allFinite()) throw ArgumentError("write_modes_vtk: a mode shape holds a non-finite value");
  std::map<int, int> index;
  for (int i = 0; i < static_cast<int>(n_node); ++i) index[model.nodes[i].id.value] = i;
  auto at = [&](structure::NodeId id) {
    const auto it = index.find(id.value);
    if (it == index.end()) throw ArgumentError("write_modes_vtk: element node " + std::to_string(id.value) + " is not a node of the model");
    return it->second;
  };
  std::string out = "# vtk DataFile Version 3.0\n";
  std::string t = title_text.empty() ? std::string("brace mode shapes") : title_text;
  for (char& c : t)
    if (c == '\n' || c == '\r') c = ' ';
  out += t.substr(0, 250) + "\nASCII\nDATASET POLYDATA\n";
  out += "POINTS " + std::to_string(n_node) + " double\n";
  for (const auto& n : model.nodes) append_vector(out, n.position);
  const std::size_t n_line = model.beams.size() + model.rods.size();
  if (n_line > 0) {
    out += "LINES " + std::to_string(n_line) + " " + std::to_string(3 * n_line) + "\n";
    for (const auto& b : model.beams) out += "2 " + std::to_string(at(b.node_a)) + " " + std::to_string(at(b.node_b)) + "\n";
    for (const auto& r : model.rods) out += "2 " + std::to_string(at(r.node_a)) + " " + std::to_string(at(r.node_b)) + "\n";
  }
  if (!model.shells.empty()) {
    std::size_t size = 0;
    for (const auto& s : model.shells) size += s.nodes[3].value == 0 ? 4 : 5;
    out += "POLYGONS " + std::to_string(model.shells.size()) + " " + std::to_string(size) + "\n";
    for (const auto& s : model.shells) {
      const int nv = s.nodes[3].value == 0 ? 3 : 4;
      out += std::to_string(nv);
      for (int k = 0; k < nv; ++k) out += " " + std::to_string(at(s.nodes[k]));
      out += "\n";
    }
  }
  const auto n_mode = modes.shapes.cols();
  out += "POINT_DATA " + std::to_string(n_node) + "\n";
  for (Eigen::Index m = 0; m < n_mode; ++m) {
    Eigen::Matrix3Xd v(3, n_node);
    for (Eigen::Index i = 0; i < n_node; ++i)
      v.col(i) = model.nodes[i].frame * modes.shapes.col(m).segment<3>(6 * i);
    const double peak = v.colwise().norm().maxCoeff();
    if (peak > 0.0) v /= peak;
    out += "VECTORS mode_" + std::to_string(m + 1) + " double\n";
    for (Eigen::Index i = 0; i < n_node; ++i) append_vector(out, v.col(i));
  }
  out += "FIELD properties 1\nfrequency_hz 1 " + std::to_string(n_mode) + " double\n";
  for (Eigen::Index m = 0; m < n_mode; ++m) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g\n", m < modes.frequency_hz.size() ? modes.frequency_hz[m] : 0.0);
    out += buf;
  }
  write_text_atomically(path, out);
}

}  // namespace brace::io
