// Surface (infinite-plate) and beam splines: exactness properties, closed-form fields, the
// transfer over a mesh and a structural model, load equivalence and errors.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "brace/aeroelastic/spline.hpp"
#include "brace/core/error.hpp"

using namespace brace;
using namespace brace::aeroelastic;
using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::VectorXd;

namespace {

constexpr double kPi = std::numbers::pi;

std::vector<Vector2d> scattered(int n, unsigned seed) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> u(-2.0, 3.0);
  std::vector<Vector2d> p;
  for (int i = 0; i < n; ++i) p.emplace_back(u(g), 0.5 * u(g));
  return p;
}

VectorXd values(const std::vector<Vector2d>& p, auto f) {
  VectorXd w(static_cast<int>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i) w(static_cast<int>(i)) = f(p[i]);
  return w;
}

// A flat rectangular wing: chord 2 m along x, semispan 6 m along y, 4 x 6 boxes.
geometry::Mesh wing_mesh(int n_chord = 4, int n_span = 6) {
  geometry::LiftingSurface w;
  w.name = "wing";
  geometry::Section a, b;
  a.leading_edge = {0.0, 0.0, 0.0};
  b.leading_edge = {0.0, 6.0, 0.0};
  a.chord = b.chord = 2.0;
  w.sections = {a, b};
  w.chordwise = {geometry::Spacing::Kind::kUniform, n_chord, {}};
  w.spanwise = {{geometry::Spacing::Kind::kUniform, n_span, {}}};
  return geometry::build_mesh({w});
}

structure::Model wing_model() {
  structure::Model m;
  int id = 1;
  for (double y : {0.0, 1.5, 3.0, 4.5, 6.0})
    for (double x : {0.4, 1.6}) m.nodes.push_back({{id++}, {x, y, 0.1}, Eigen::Matrix3d::Identity()});
  // beam stations on (and one beside) the axis x = 0.8
  for (double y : {0.0, 2.0, 4.0, 6.0})
    m.nodes.push_back({{id++}, {y == 4.0 ? 1.1 : 0.8, y, 0.0}, Eigen::Matrix3d::Identity()});
  // a node frame that is not the global one
  m.nodes[3].frame = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  m.nodes[11].frame = Eigen::AngleAxisd(-0.4, Vector3d(0, 1, 1).normalized()).toRotationMatrix();
  m.reindex();
  return m;
}

std::vector<int> all_panels(const geometry::Mesh& mesh) {
  std::vector<int> p(mesh.n_panel());
  for (int i = 0; i < mesh.n_panel(); ++i) p[i] = i;
  return p;
}

std::vector<structure::NodeId> ids(int first, int last) {
  std::vector<structure::NodeId> v;
  for (int i = first; i <= last; ++i) v.push_back({i});
  return v;
}

// Rigid motion: translation h (global) and rotation omega about p0, as node DOFs (node frames).
VectorXd rigid_dofs(const structure::Model& m, const Vector3d& h, const Vector3d& omega, const Vector3d& p0) {
  VectorXd u = VectorXd::Zero(6 * static_cast<int>(m.nodes.size()));
  for (std::size_t k = 0; k < m.nodes.size(); ++k) {
    const auto& n = m.nodes[k];
    u.segment<3>(6 * static_cast<int>(k)) = n.frame.transpose() * (h + omega.cross(n.position - p0));
    u.segment<3>(6 * static_cast<int>(k) + 3) = n.frame.transpose() * omega;
  }
  return u;
}

SplineTransfer surface_transfer(const geometry::Mesh& mesh, const structure::Model& m, double dz = 0.0) {
  return build_spline_transfer(mesh, m, {{"plate", all_panels(mesh), ids(1, 10), dz}}, {});
}

SplineTransfer beam_transfer(const geometry::Mesh& mesh, const structure::Model& m) {
  BeamSpline b;
  b.name = "beam";
  b.panels = all_panels(mesh);
  b.nodes = ids(11, 14);
  b.axis_point = {0.8, 0.0, 0.0};
  b.axis_direction = {0.0, 1.0, 0.0};
  return build_spline_transfer(mesh, m, {}, {b});
}

}  // namespace

TEST(PlateSpline, InterpolatesTheNodesAndReproducesLinearFields) {
  const auto p = scattered(15, 1);
  const PlateSpline s(p);
  ASSERT_EQ(s.status(), Status::kSuccess);
  std::mt19937 g(7);
  std::normal_distribution<double> n;
  VectorXd w(15);
  for (int i = 0; i < 15; ++i) w(i) = n(g);
  for (int i = 0; i < 15; ++i) EXPECT_NEAR(s.value_weights(p[i]).dot(w), w(i), 1e-12);
  auto lin = [](const Vector2d& q) { return 0.3 + 1.2 * q.x() - 0.7 * q.y(); };
  const VectorXd wl = values(p, lin);
  for (const Vector2d& q : scattered(20, 2)) {
    EXPECT_NEAR(s.value_weights(q).dot(wl), lin(q), 1e-12);
    EXPECT_NEAR(s.slope_weights(q, Vector2d::UnitX()).dot(wl), 1.2, 1e-11);
    EXPECT_NEAR(s.slope_weights(q, Vector2d::UnitY()).dot(wl), -0.7, 1e-11);
  }
}

TEST(PlateSpline, SlopeIsTheDerivativeOfTheValue) {
  const auto p = scattered(10, 3);
  const PlateSpline s(p, 0.05);
  const VectorXd w = values(p, [](const Vector2d& q) { return std::sin(q.x()) * std::cos(q.y()); });
  const Vector2d q(0.37, -0.21), d = Vector2d(0.6, 0.8);
  const double h = 1e-6;
  const double fd = (s.value_weights(q + h * d).dot(w) - s.value_weights(q - h * d).dot(w)) / (2 * h);
  EXPECT_NEAR(s.slope_weights(q, d).dot(w), fd, 1e-8);
}

TEST(PlateSpline, LargeAttachmentFlexibilityTendsToTheLeastSquaresPlane) {
  const auto p = scattered(12, 4);
  const VectorXd w = values(p, [](const Vector2d& q) { return q.x() * q.x() - q.y(); });
  Eigen::MatrixXd r(12, 3);
  for (int i = 0; i < 12; ++i) r.row(i) << 1.0, p[i].x(), p[i].y();
  const Eigen::Vector3d c = r.colPivHouseholderQr().solve(w);
  const PlateSpline s(p, 1e9);
  for (const Vector2d& q : scattered(5, 5))
    EXPECT_NEAR(s.value_weights(q).dot(w), c(0) + c(1) * q.x() + c(2) * q.y(), 1e-6);
  // and DZ = 0 passes through the points while DZ > 0 does not
  const PlateSpline smooth(p, 0.1);
  EXPECT_GT(std::abs(smooth.value_weights(p[0]).dot(w) - w(0)), 1e-6);
}

TEST(PlateSpline, ApproachesASmoothPlateField) {
  // Navier's simply supported plate under a sinusoidal load deflects as
  // w = sin(pi x / a) sin(pi y / b) (Timoshenko & Woinowsky-Krieger Sec. 28): sampled on
  // n x n grids over a x b, the spline converges to it inside the plate.
  const double a = 2.0, b = 1.0;
  auto f = [&](const Vector2d& q) { return std::sin(kPi * q.x() / a) * std::sin(kPi * q.y() / b); };
  double previous = 1e300;
  for (int n : {5, 9, 17}) {
    std::vector<Vector2d> p;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) p.emplace_back(a * i / (n - 1), b * j / (n - 1));
    const PlateSpline s(p);
    const VectorXd w = values(p, f);
    double err = 0.0;
    for (int i = 1; i < 20; ++i)
      for (int j = 1; j < 20; ++j) {
        const Vector2d q(a * (i + 0.3) / 20.5, b * (j + 0.1) / 20.2);
        err = std::max(err, std::abs(s.value_weights(q).dot(w) - f(q)));
      }
    std::printf("plate field, %2d x %2d points: max error %.3e\n", n, n, err);
    EXPECT_LT(err, 0.5 * previous);
    previous = err;
  }
  EXPECT_LT(previous, 2e-3);
}

TEST(PlateSpline, SingularAndBadArguments) {
  const PlateSpline line({{0, 0}, {1, 1}, {2, 2}, {3, 3}});
  EXPECT_EQ(line.status(), Status::kSingular);
  EXPECT_TRUE(line.value_weights({0.5, 0.5}).isZero());
  EXPECT_THROW(PlateSpline({{0, 0}, {1, 0}}), ArgumentError);
  EXPECT_THROW(PlateSpline({{0, 0}, {1, 0}, {0, 1}}, -1.0), ArgumentError);
}

TEST(LineSpline, WithSlopesItIsTheCubicHermiteInterpolant) {
  const std::vector<double> s = {-1.0, 0.5, 1.2, 3.0};
  const LineSpline sp(s, {});
  ASSERT_EQ(sp.status(), Status::kSuccess);
  const double w[4] = {0.1, -0.4, 0.3, 0.9}, d[4] = {1.0, 0.0, -2.0, 0.5};
  VectorXd data = VectorXd::Zero(12);
  for (int i = 0; i < 4; ++i) data(3 * i) = w[i], data(3 * i + 1) = d[i];
  for (int k = 0; k < 3; ++k) {
    const double h = s[k + 1] - s[k];
    for (double t : {0.1, 0.5, 0.77}) {
      const double h00 = 2 * t * t * t - 3 * t * t + 1, h10 = t * t * t - 2 * t * t + t,
                   h01 = -2 * t * t * t + 3 * t * t, h11 = t * t * t - t * t;
      const double ref = h00 * w[k] + h10 * h * d[k] + h01 * w[k + 1] + h11 * h * d[k + 1];
      EXPECT_NEAR(sp.bending_weights(s[k] + t * h).dot(data), ref, 1e-12);
    }
  }
  // beyond the last station the free beam is straight
  EXPECT_NEAR(sp.bending_weights(4.0).dot(data), w[3] + 1.0 * d[3], 1e-12);
  EXPECT_NEAR(sp.bending_slope_weights(-3.0).dot(data), d[0], 1e-12);
}

TEST(LineSpline, ReproducesLinearBendingAndInterpolatesTwistLinearly) {
  const std::vector<double> s = {0.0, 1.0, 2.5, 4.0};
  const LineSpline sp(s, {0.0, -1.0, 0.0, 1.0});  // slopes not attached
  ASSERT_EQ(sp.status(), Status::kSuccess);
  EXPECT_FALSE(sp.slopes_attached());
  VectorXd data = VectorXd::Zero(12);
  const double tw[4] = {0.0, 0.2, -0.1, 0.4};
  for (int i = 0; i < 4; ++i) data(3 * i) = 2.0 - 0.5 * s[i], data(3 * i + 2) = tw[i];
  for (double q : {-1.0, 0.3, 1.7, 3.9, 5.0}) {
    EXPECT_NEAR(sp.bending_weights(q).dot(data), 2.0 - 0.5 * q, 1e-12);
    EXPECT_NEAR(sp.bending_slope_weights(q).dot(data), -0.5, 1e-12);
  }
  EXPECT_NEAR(sp.twist_weights(1.75).dot(data), 0.2 + 0.5 * (-0.3), 1e-12);
  EXPECT_NEAR(sp.twist_rate_weights(1.75).dot(data), -0.3 / 1.5, 1e-12);
  EXPECT_NEAR(sp.twist_weights(-2.0).dot(data), 0.0, 1e-12);
  EXPECT_NEAR(sp.twist_weights(9.0).dot(data), 0.4, 1e-12);
  EXPECT_EQ(LineSpline({1.0}, {0.0, -1.0, 0.0, 1.0}).status(), Status::kSingular);
  EXPECT_EQ(LineSpline({1.0, 1.0}, {0.0, -1.0, 0.0, 1.0}).status(), Status::kSingular);
  EXPECT_EQ(LineSpline({1.0}, {}).status(), Status::kSuccess);  // one station with its slope and twist
  EXPECT_THROW(LineSpline({}, {}), ArgumentError);
  EXPECT_THROW(LineSpline({0.0, 1.0}, {0.0, 0.0, 0.0, 0.0}), ArgumentError);
}

TEST(SplineTransfer, RigidBodyMotionIsReproducedExactly) {
  const auto mesh = wing_mesh();
  const auto m = wing_model();
  const Vector3d p0(0.8, 0.0, 0.0);
  for (const SplineTransfer& t : {surface_transfer(mesh, m), beam_transfer(mesh, m)}) {
    ASSERT_EQ(t.status, Status::kSuccess) << t.message;
    std::printf("%s\n", t.report().c_str());
    const Vector3d h(0.01, -0.02, 0.05), omega(0.03, -0.04, 0.02);  // plunge, roll, pitch, yaw
    const VectorXd u = rigid_dofs(m, h, omega, p0);
    const VectorXd wc = t.w_control * u, sc = t.slope_control * u, wf = t.w_force * u, wm = t.w_centre * u;
    for (int i = 0; i < mesh.n_panel(); ++i) {
      const auto& p = mesh.panels[i];
      auto exact = [&](const Vector3d& q) { return (h + omega.cross(q - p0)).z(); };
      EXPECT_NEAR(wc(i), exact(p.control_point), 1e-12);
      EXPECT_NEAR(wf(i), exact(0.5 * (p.vortex_a + p.vortex_b)), 1e-12);
      EXPECT_NEAR(wm(i), exact(0.25 * (p.corners[0] + p.corners[1] + p.corners[2] + p.corners[3])), 1e-12);
      EXPECT_NEAR(sc(i), -omega.y(), 1e-12);  // dw/dx = -theta_y
      EXPECT_NEAR(t.normal.col(i).z(), 1.0, 1e-14);
    }
  }
}

TEST(SplineTransfer, BeamSplineCarriesTwistOnRigidChordwiseArms) {
  const auto mesh = wing_mesh();
  const auto m = wing_model();
  const SplineTransfer t = beam_transfer(mesh, m);
  // twist theta(y) = 0.01 + 0.002 y and bending w = 0.003 y^2 with its slope, on the stations
  VectorXd u = VectorXd::Zero(6 * static_cast<int>(m.nodes.size()));
  for (int k = 10; k < 14; ++k) {
    const auto& n = m.nodes[k];
    const double y = n.position.y(), th = 0.01 + 0.002 * y, xi = n.position.x() - 0.8;
    const Vector3d trans(0, 0, 0.003 * y * y - xi * th), rot(0.006 * y, th, 0);
    u.segment<3>(6 * k) = n.frame.transpose() * trans;
    u.segment<3>(6 * k + 3) = n.frame.transpose() * rot;
  }
  const VectorXd w = t.w_control * u, s = t.slope_control * u;
  for (int i = 0; i < mesh.n_panel(); ++i) {
    const Vector3d q = mesh.panels[i].control_point;
    const double th = 0.01 + 0.002 * q.y();
    // bending: the cubic Hermite through y^2 data is exact (a quadratic is a cubic)
    EXPECT_NEAR(w(i), 0.003 * q.y() * q.y() - (q.x() - 0.8) * th, 1e-12);
    EXPECT_NEAR(s(i), -th, 1e-12);
  }
}

TEST(SplineTransfer, ForcesGoBackByTheTransposeAndKeepTheirResultants) {
  const auto mesh = wing_mesh();
  const auto m = wing_model();
  std::mt19937 g(11);
  std::normal_distribution<double> n;
  VectorXd f(mesh.n_panel()), mom(mesh.n_panel()), u(6 * static_cast<int>(m.nodes.size()));
  for (int i = 0; i < f.size(); ++i) f(i) = n(g), mom(i) = n(g);
  for (int i = 0; i < u.size(); ++i) u(i) = n(g);
  for (const SplineTransfer& t : {surface_transfer(mesh, m, 0.01), beam_transfer(mesh, m)}) {
    const VectorXd p = t.loads_from_force_points(f);
    // virtual work of an arbitrary load set on an arbitrary displacement, in both spaces
    double w_aero = 0.0;
    const VectorXd wf = t.w_force * u;
    for (int i = 0; i < f.size(); ++i) w_aero += f(i) * wf(i);
    EXPECT_NEAR(p.dot(u), w_aero, 1e-12 * (std::abs(w_aero) + f.norm() * u.norm()));
    const VectorXd pc = t.loads_from_centres(f, mom);
    const VectorXd wc = t.w_centre * u, sc = t.slope_centre * u;
    double w_centre = 0.0;
    for (int i = 0; i < f.size(); ++i) w_centre += f(i) * wc(i) - mom(i) * sc(i);
    EXPECT_NEAR(pc.dot(u), w_centre, 1e-12 * (std::abs(w_centre) + f.norm() * u.norm()));
    // resultants: the virtual work on each rigid motion is the same (splines exact for them)
    for (int k = 0; k < 3; ++k) {
      Vector3d h = Vector3d::Zero(), om = Vector3d::Zero();
      if (k == 0)
        h.z() = 1.0;
      else
        om(k - 1) = 1.0;
      const VectorXd ur = rigid_dofs(m, h, om, Vector3d::Zero());
      double aero = 0.0;
      for (int i = 0; i < f.size(); ++i)
        aero += f(i) * (h + om.cross(0.5 * (mesh.panels[i].vortex_a + mesh.panels[i].vortex_b))).z();
      EXPECT_NEAR(p.dot(ur), aero, 1e-11 * f.lpNorm<1>() * 6.0) << "resultant " << k;
    }
  }
}

TEST(SplineTransfer, SeveralSplinesAndCoverageErrors) {
  const auto mesh = wing_mesh();
  const auto m = wing_model();
  std::vector<int> inner, outer;
  for (int i = 0; i < mesh.n_panel(); ++i) (mesh.panels[i].control_point.y() < 3.0 ? inner : outer).push_back(i);
  BeamSpline b;
  b.name = "outer";
  b.panels = outer;
  b.nodes = ids(11, 14);
  b.axis_point = {0.8, 0, 0};
  const SplineTransfer t = build_spline_transfer(mesh, m, {{"inner", inner, ids(1, 6), 0.0}}, {b});
  EXPECT_EQ(t.status, Status::kSuccess);
  EXPECT_EQ(t.spline_of_panel[inner[0]], 0);
  EXPECT_EQ(t.spline_of_panel[outer[0]], 1);

  auto message = [&](const std::vector<SurfaceSpline>& s, const std::vector<BeamSpline>& bs) {
    try {
      (void)build_spline_transfer(mesh, m, s, bs);
    } catch (const ArgumentError& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  const std::string uncovered = message({{"inner", inner, ids(1, 6), 0.0}}, {});
  EXPECT_NE(uncovered.find("box " + std::to_string(outer[0])), std::string::npos) << uncovered;
  EXPECT_NE(uncovered.find("covered by no spline"), std::string::npos) << uncovered;
  auto both = outer;
  both.push_back(inner[2]);
  b.panels = both;
  const std::string twice = message({{"inner", inner, ids(1, 6), 0.0}}, {b});
  EXPECT_NE(twice.find("box " + std::to_string(inner[2])), std::string::npos) << twice;
  EXPECT_NE(twice.find("two splines"), std::string::npos) << twice;
  EXPECT_NE(message({{"p", all_panels(mesh), {{1}, {2}, {99}}, 0.0}}, {}).find("node 99"), std::string::npos);
  EXPECT_NE(message({{"p", all_panels(mesh), {{1}, {2}}, 0.0}}, {}).find("at least 3"), std::string::npos);
  EXPECT_NE(message({{"p", {0, 1, 500}, ids(1, 4), 0.0}}, {}).find("500"), std::string::npos);
  EXPECT_THROW((void)build_spline_transfer(mesh, m, {{"p", all_panels(mesh), ids(1, 4), -1.0}}, {}), ArgumentError);
  BeamSpline vertical = b;
  vertical.panels = all_panels(mesh);
  vertical.axis_direction = {0, 0, 1};
  EXPECT_NE(message({}, {vertical}).find("normal to the spline plane"), std::string::npos);
  // one station: a beam spline needs two (issue 19 item 3: it was a "success")
  BeamSpline one = b;
  one.panels = all_panels(mesh);
  one.nodes = {b.nodes.front()};
  EXPECT_NE(message({}, {one}).find("1 nodes, at least 2 are needed"), std::string::npos) << message({}, {one});
  // collinear nodes: a status, not an exception
  const SplineTransfer s = build_spline_transfer(mesh, m, {{"line", all_panels(mesh), {{1}, {3}, {5}}, 0.0}}, {});
  EXPECT_EQ(s.status, Status::kSingular);
  EXPECT_NE(s.message.find("line"), std::string::npos);
  EXPECT_TRUE(s.w_control.isZero());
}

TEST(SplineTransfer, BoxesOutOfTheSplinePlaneAreRejected) {
  // a wing and a fin in one spline
  geometry::LiftingSurface w, fin;
  w.name = "wing";
  fin.name = "fin";
  geometry::Section a, b;
  a.leading_edge = {0, 0, 0};
  b.leading_edge = {0, 2, 0};
  w.sections = {a, b};
  a.leading_edge = {3, 0, 0};
  b.leading_edge = {3, 0, 1};
  fin.sections = {a, b};
  w.spanwise = fin.spanwise = {{geometry::Spacing::Kind::kUniform, 1, {}}};
  w.chordwise = fin.chordwise = {geometry::Spacing::Kind::kUniform, 1, {}};
  const auto mesh = geometry::build_mesh({w, fin});
  const auto m = wing_model();
  try {
    (void)build_spline_transfer(mesh, m, {{"all", {0, 1}, ids(1, 10), 0.0}}, {});
    FAIL() << "no throw";
  } catch (const ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("tilted"), std::string::npos) << e.what();
  }
}
