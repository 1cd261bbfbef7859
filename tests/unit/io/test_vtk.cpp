// Legacy VTK output of lifting-surface meshes: the files are read back by a small parser of
// the legacy format and checked against the mesh (counts, coordinates, winding, fields).
#include "brace/io/results/vtk.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"

#include <Eigen/Geometry>

#include "brace/core/error.hpp"
#include "brace/geometry/lifting_surface.hpp"

namespace {

namespace fs = std::filesystem;
using brace::io::VtkField;
using brace::io::VtkVectorField;
using Eigen::Vector3d;
namespace geo = brace::geometry;

// What the parser found in a legacy POLYDATA file.
struct VtkFile {
  std::string version, title;
  std::vector<Vector3d> points;
  std::string cell_keyword;  // POLYGONS or VERTICES
  std::size_t n_cell = 0, cell_size = 0;
  std::vector<std::vector<std::size_t>> cells;
  std::string data_keyword;  // CELL_DATA or POINT_DATA
  std::size_t n_data = 0;
  std::map<std::string, std::vector<double>> scalars;
  std::map<std::string, std::string> scalar_type;
  std::map<std::string, std::vector<Vector3d>> vectors;  // NORMALS and VECTORS
  std::string normals_name;
};

double number(std::istream& in) {
  std::string t;
  in >> t;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || *end != '\0') throw std::runtime_error("not a number: '" + t + "'");
  return v;
}

std::string word(std::istream& in, const char* expected = nullptr) {
  std::string t;
  in >> t;
  if (expected && t != expected) throw std::runtime_error("expected '" + std::string(expected) + "', got '" + t + "'");
  return t;
}

VtkFile parse(const fs::path& path) {
  std::ifstream in(path);
  VtkFile f;
  std::getline(in, f.version);
  std::getline(in, f.title);
  word(in, "ASCII");
  word(in, "DATASET");
  word(in, "POLYDATA");
  word(in, "POINTS");
  const auto n_point = static_cast<std::size_t>(number(in));
  word(in, "double");
  for (std::size_t i = 0; i < n_point; ++i) {
    const double x = number(in), y = number(in), z = number(in);
    f.points.emplace_back(x, y, z);
  }
  f.cell_keyword = word(in);
  f.n_cell = static_cast<std::size_t>(number(in));
  f.cell_size = static_cast<std::size_t>(number(in));
  for (std::size_t c = 0; c < f.n_cell; ++c) {
    std::vector<std::size_t> ids(static_cast<std::size_t>(number(in)));
    for (auto& id : ids) id = static_cast<std::size_t>(number(in));
    f.cells.push_back(ids);
  }
  f.data_keyword = word(in);
  f.n_data = static_cast<std::size_t>(number(in));
  for (std::string kind; in >> kind;) {
    const std::string name = word(in), type = word(in);
    if (kind == "SCALARS") {
      word(in, "1");
      word(in, "LOOKUP_TABLE");
      word(in, "default");
      f.scalar_type[name] = type;
      for (std::size_t i = 0; i < f.n_data; ++i) f.scalars[name].push_back(number(in));
    } else if (kind == "NORMALS" || kind == "VECTORS") {
      if (kind == "NORMALS") f.normals_name = name;
      for (std::size_t i = 0; i < f.n_data; ++i) {
        const double x = number(in), y = number(in), z = number(in);
        f.vectors[name].emplace_back(x, y, z);
      }
    } else {
      throw std::runtime_error("unexpected keyword '" + kind + "'");
    }
  }
  return f;
}

// Unit normal of a polygon by Newell's method (right-hand rule on the vertex order).
Vector3d polygon_normal(const VtkFile& f, const std::vector<std::size_t>& ids) {
  Vector3d n = Vector3d::Zero();
  for (std::size_t k = 0; k < ids.size(); ++k)
    n += f.points[ids[k]].cross(f.points[ids[(k + 1) % ids.size()]]);
  return n.normalized();
}

Vector3d reflect(const Vector3d& v) { return {v.x(), -v.y(), v.z()}; }

// A swept, tapered wing with dihedral, incidence, camber and an aileron, and a tail behind
// it: coordinates like 1/3 that are not exact binary fractions.
std::vector<geo::LiftingSurface> configuration() {
  geo::LiftingSurface wing;
  wing.name = "main wing";
  geo::Section root, tip;
  root.leading_edge = {0.1, 0.0, 0.0};
  root.chord = 1.0 / 3.0;
  root.incidence = 0.05;
  root.camber = geo::Camber::naca("2412");
  tip.leading_edge = {0.3, 1.7, 0.2};
  tip.chord = 0.2;
  tip.camber = root.camber;
  wing.sections = {root, tip};
  wing.chordwise = {geo::Spacing::Kind::kCosine, 4, {}};
  wing.spanwise = {{geo::Spacing::Kind::kUniform, 3, {}}};
  wing.controls.push_back({"aileron", 0.7, 0.5, 1.0});
  geo::LiftingSurface tail;
  tail.name = "tail";
  geo::Section a, b;
  a.leading_edge = {2.0, 0.0, 0.3};
  a.chord = 0.25;
  b.leading_edge = {2.1, 0.6, 0.3};
  b.chord = 0.15;
  tail.sections = {a, b};
  tail.chordwise = {geo::Spacing::Kind::kUniform, 2, {}};
  tail.spanwise = {{geo::Spacing::Kind::kUniform, 2, {}}};
  return {wing, tail};
}

// A fresh directory per test, removed afterwards.
class VtkTest : public brace::test_support::TempDirTest {};

// A scalar and a vector field with a distinct value on every panel.
VtkField ramp(const geo::Mesh& m, const std::string& name) {
  VtkField f{name, Eigen::VectorXd(m.n_panel())};
  for (int i = 0; i < m.n_panel(); ++i) f.values[i] = 0.1 * i - 1.0 / 7.0;
  return f;
}
VtkVectorField forces(const geo::Mesh& m) {
  VtkVectorField f{"force", Eigen::Matrix3Xd(3, m.n_panel())};
  for (int i = 0; i < m.n_panel(); ++i) f.values.col(i) = Vector3d(0.5 + i, -1.0 / 3.0 - i, 2.0 * i + 0.25);
  return f;
}

void expect_relative(const Vector3d& got, const Vector3d& want, double tol) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], tol * std::abs(want[k])) << "component " << k;
}

TEST_F(VtkTest, MeshFileHoldsThePanelsAndTheirData) {
  const geo::Mesh m = geo::build_mesh(configuration());
  const auto n = static_cast<std::size_t>(m.n_panel());
  ASSERT_EQ(n, 16u);
  const fs::path path = dir_ / "mesh.vtk";
  brace::io::write_mesh_vtk(path, m, {ramp(m, "pressure coefficient")}, {forces(m)});
  EXPECT_EQ(listing(), std::vector<std::string>{"mesh.vtk"});  // no temporary left over

  const VtkFile f = parse(path);
  EXPECT_EQ(f.version, "# vtk DataFile Version 3.0");
  EXPECT_NE(f.title.find("main wing"), std::string::npos) << f.title;
  EXPECT_NE(f.title.find("aileron"), std::string::npos) << f.title;
  ASSERT_EQ(f.points.size(), 4 * n);
  EXPECT_EQ(f.cell_keyword, "POLYGONS");
  ASSERT_EQ(f.n_cell, n);
  EXPECT_EQ(f.cell_size, 5 * n);
  EXPECT_EQ(f.data_keyword, "CELL_DATA");
  ASSERT_EQ(f.n_data, n);

  // %.17g round-trips every double: 1e-15 relative is far looser than what we get (0).
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 4; ++k) expect_relative(f.points[4 * i + k], m.panels[i].corners[k], 1e-15);

  // The winding agrees with the flat-panel normal, which the file carries too.
  ASSERT_EQ(f.normals_name, "normal");
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(f.cells[i].size(), 4u);
    const Vector3d winding = polygon_normal(f, f.cells[i]);
    EXPECT_NEAR(winding.dot(m.panels[i].geometric_normal), 1.0, 1e-12) << "panel " << i;
    expect_relative(f.vectors.at("geometric_normal")[i], m.panels[i].geometric_normal, 1e-15);
    expect_relative(f.vectors.at("normal")[i], m.panels[i].normal, 1e-15);
    EXPECT_GT(winding.dot(f.vectors.at("normal")[i]), 0.9);
  }

  // Indices and areas.
  int on_control = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const geo::Panel& p = m.panels[i];
    EXPECT_EQ(f.scalars.at("panel_index")[i], static_cast<double>(i));
    EXPECT_EQ(f.scalars.at("surface_index")[i], p.surface);
    EXPECT_EQ(f.scalars.at("strip_index")[i], p.strip);
    EXPECT_EQ(f.scalars.at("chordwise_index")[i], p.chordwise);
    EXPECT_EQ(f.scalars.at("control_index")[i], p.control);
    EXPECT_EQ(f.scalars.at("mirror")[i], 0.0);
    EXPECT_EQ(f.scalars.at("area")[i], p.area);
    on_control += p.control >= 0;
  }
  EXPECT_GT(on_control, 0);
  EXPECT_LT(on_control, m.n_panel());
  EXPECT_EQ(f.scalar_type.at("control_index"), "int");
  EXPECT_EQ(f.scalar_type.at("area"), "double");

  // User fields, the name with its space replaced.
  ASSERT_EQ(f.scalars.count("pressure_coefficient"), 1u);
  const VtkField cp = ramp(m, "");
  const VtkVectorField force = forces(m);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(f.scalars.at("pressure_coefficient")[i], cp.values[static_cast<Eigen::Index>(i)]);
    EXPECT_EQ(f.vectors.at("force")[i], Vector3d(force.values.col(static_cast<Eigen::Index>(i))));
  }
}

TEST_F(VtkTest, MirrorHalfDoublesTheCellsAndKeepsTheWinding) {
  for (const geo::Symmetry sym : {geo::Symmetry::kSymmetric, geo::Symmetry::kAntisymmetric}) {
    const geo::Mesh m = geo::build_mesh(configuration(), sym);
    const auto n = static_cast<std::size_t>(m.n_panel());
    const double sign = sym == geo::Symmetry::kSymmetric ? 1.0 : -1.0;
    const fs::path path = dir_ / "mirror.vtk";
    brace::io::write_mesh_vtk(path, m, {ramp(m, "cp")}, {forces(m)}, true);
    const VtkFile f = parse(path);
    ASSERT_EQ(f.points.size(), 8 * n);
    ASSERT_EQ(f.n_cell, 2 * n);
    EXPECT_EQ(f.cell_size, 10 * n);
    ASSERT_EQ(f.n_data, 2 * n);
    const VtkField cp = ramp(m, "cp");
    const VtkVectorField force = forces(m);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = n + i;  // the image of panel i
      const auto ie = static_cast<Eigen::Index>(i);
      for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(f.points[4 * j + k], reflect(m.panels[i].corners[k]));
      EXPECT_EQ(f.vectors.at("normal")[j], reflect(m.panels[i].normal));
      EXPECT_NEAR(polygon_normal(f, f.cells[j]).dot(f.vectors.at("geometric_normal")[j]), 1.0, 1e-12) << j;
      EXPECT_EQ(f.scalars.at("panel_index")[j], static_cast<double>(i));
      EXPECT_EQ(f.scalars.at("control_index")[j], m.panels[i].control);
      EXPECT_EQ(f.scalars.at("mirror")[j], 1.0);
      EXPECT_EQ(f.scalars.at("area")[j], m.panels[i].area);  // geometry, never negated
      EXPECT_EQ(f.scalars.at("cp")[i], cp.values[ie]);
      EXPECT_EQ(f.scalars.at("cp")[j], sign * cp.values[ie]);
      EXPECT_EQ(f.vectors.at("force")[j], Vector3d(sign * reflect(force.values.col(ie))));
    }
    EXPECT_EQ(listing(), std::vector<std::string>{"mirror.vtk"});
  }
  // Without a symmetry plane there is nothing to mirror.
  const geo::Mesh whole = geo::build_mesh(configuration());
  brace::io::write_mesh_vtk(dir_ / "whole.vtk", whole, {}, true);
  EXPECT_EQ(parse(dir_ / "whole.vtk").n_cell, static_cast<std::size_t>(whole.n_panel()));
}

TEST_F(VtkTest, BadFieldsThrowBeforeAnythingIsWritten) {
  const geo::Mesh m = geo::build_mesh(configuration());
  const fs::path path = dir_ / "bad.vtk";
  VtkField short_field{"cp", Eigen::VectorXd::Zero(m.n_panel() - 1)};
  EXPECT_THROW(brace::io::write_mesh_vtk(path, m, {short_field}), brace::ArgumentError);
  VtkVectorField wide{"force", Eigen::Matrix3Xd::Zero(3, m.n_panel() + 1)};
  EXPECT_THROW(brace::io::write_mesh_vtk(path, m, {}, {wide}), brace::ArgumentError);
  EXPECT_THROW(brace::io::write_mesh_vtk(path, m, {ramp(m, "area")}), brace::ArgumentError);
  EXPECT_THROW(brace::io::write_mesh_vtk(path, m, {ramp(m, "a b"), ramp(m, "a_b")}), brace::ArgumentError);
  EXPECT_THROW(brace::io::write_mesh_vtk(path, m, {ramp(m, "")}), brace::ArgumentError);
  VtkField nan_field = ramp(m, "cp");
  nan_field.values[3] = std::nan("");
  EXPECT_THROW(brace::io::write_mesh_vtk(path, m, {nan_field}), brace::ArgumentError);
  try {
    brace::io::write_mesh_vtk(path, m, {short_field});
  } catch (const brace::ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("'cp' has 15 values, the mesh has 16 panels"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(listing().empty());
  EXPECT_THROW(brace::io::write_mesh_vtk(dir_ / "missing" / "mesh.vtk", m), brace::Error);
}

TEST_F(VtkTest, PointsFileHoldsControlPointsVortexMidpointsAndNormals) {
  const geo::Mesh m = geo::build_mesh(configuration(), geo::Symmetry::kSymmetric);
  const auto n = static_cast<std::size_t>(m.n_panel());
  const fs::path path = dir_ / "points.vtk";
  brace::io::write_points_vtk(path, m);
  EXPECT_EQ(listing(), std::vector<std::string>{"points.vtk"});
  const VtkFile f = parse(path);
  ASSERT_EQ(f.points.size(), 2 * n);
  EXPECT_EQ(f.cell_keyword, "VERTICES");
  ASSERT_EQ(f.n_cell, 2 * n);
  EXPECT_EQ(f.cell_size, 4 * n);
  EXPECT_EQ(f.data_keyword, "POINT_DATA");
  ASSERT_EQ(f.n_data, 2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const geo::Panel& p = m.panels[i];
    EXPECT_EQ(f.points[i], p.control_point);
    expect_relative(f.points[n + i], 0.5 * (p.vortex_a + p.vortex_b), 1e-15);
    EXPECT_EQ(f.vectors.at("normal")[i], p.normal);
    EXPECT_EQ(f.vectors.at("normal")[n + i], p.normal);
    EXPECT_EQ(f.scalars.at("point_kind")[i], 0.0);
    EXPECT_EQ(f.scalars.at("point_kind")[n + i], 1.0);
    EXPECT_EQ(f.scalars.at("panel_index")[n + i], static_cast<double>(i));
  }
  for (std::size_t c = 0; c < f.n_cell; ++c) EXPECT_EQ(f.cells[c], std::vector<std::size_t>{c});

  brace::io::write_points_vtk(path, m, true);
  const VtkFile g = parse(path);
  ASSERT_EQ(g.points.size(), 4 * n);
  ASSERT_EQ(g.n_data, 4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(g.points[2 * n + i], reflect(m.panels[i].control_point));
    EXPECT_EQ(g.vectors.at("normal")[2 * n + i], reflect(m.panels[i].normal));
    EXPECT_EQ(g.scalars.at("mirror")[2 * n + i], 1.0);
  }
}

}  // namespace
