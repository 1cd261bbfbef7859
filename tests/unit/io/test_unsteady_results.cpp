// Writers of the unsteady results (io/results/unsteady_results.hpp): the .npy layout of NEP 1
// (numpy.lib.format, version 1.0), round trips, and the GAF and panel tables.
#include "brace/io/results/unsteady_results.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "brace/core/error.hpp"
#include "support/temp_dir.hpp"

using namespace brace;

namespace {
class UnsteadyResultsTest : public test_support::TempDirTest {};

geometry::Mesh small_mesh() {
  geometry::LiftingSurface w;
  w.name = "wing";
  geometry::Section a, b;
  b.leading_edge = {0.0, 2.0, 0.0};
  w.sections = {a, b};
  w.chordwise = {geometry::Spacing::Kind::kUniform, 2, {}};
  w.spanwise = {{geometry::Spacing::Kind::kUniform, 2, {}}};
  w.controls.push_back({"flap", 0.5, 0.0, 1.0});
  return geometry::build_mesh({w}, geometry::Symmetry::kSymmetric);
}
}  // namespace

TEST(UnsteadyResults, NpyLayoutFollowsTheFormatSpecification) {
  Eigen::MatrixXcd m(2, 3);
  m << std::complex<double>(1.0, 2.0), 0.0, 0.0, 0.0, 0.0, std::complex<double>(-0.5, 0.25);
  const std::string b = io::npy_bytes(m);
  ASSERT_GE(b.size(), 10u);
  EXPECT_EQ(b.substr(0, 6), std::string("\x93NUMPY", 6));
  EXPECT_EQ(b[6], '\x01');
  EXPECT_EQ(b[7], '\x00');
  const std::size_t len =
      static_cast<unsigned char>(b[8]) | (static_cast<std::size_t>(static_cast<unsigned char>(b[9])) << 8);
  EXPECT_EQ((10 + len) % 64, 0u);  // data aligned to 64 bytes
  const std::string header = b.substr(10, len);
  EXPECT_EQ(header.rfind("{'descr': '<c16', 'fortran_order': False, 'shape': (2, 3), }", 0), 0u) << header;
  EXPECT_EQ(header.back(), '\n');
  EXPECT_EQ(b.size(), 10 + len + 6 * 16);
  // first entry 1 + 2i: IEEE 754 binary64 little-endian 1.0 = 00 .. 00 f0 3f, 2.0 = 00 .. 00 00 40
  const unsigned char one[8] = {0, 0, 0, 0, 0, 0, 0xf0, 0x3f}, two[8] = {0, 0, 0, 0, 0, 0, 0x00, 0x40};
  EXPECT_EQ(std::memcmp(b.data() + 10 + len, one, 8), 0);
  EXPECT_EQ(std::memcmp(b.data() + 10 + len + 8, two, 8), 0);
  // row-major: the last entry is (1, 2)
  double re, im;
  std::memcpy(&re, b.data() + b.size() - 16, 8);
  std::memcpy(&im, b.data() + b.size() - 8, 8);
  EXPECT_EQ(re, -0.5);
  EXPECT_EQ(im, 0.25);
}

TEST_F(UnsteadyResultsTest, NpyRoundTripIsExact) {
  const Eigen::MatrixXcd m = Eigen::MatrixXcd::Random(7, 5) * 1e-3;
  const auto path = dir_ / "m.npy";
  io::write_npy(path, m);
  const Eigen::MatrixXcd r = io::read_npy_complex(path);
  ASSERT_EQ(r.rows(), 7);
  ASSERT_EQ(r.cols(), 5);
  EXPECT_EQ((r - m).cwiseAbs().maxCoeff(), 0.0);
  io::write_text_atomically(dir_ / "bad.npy", "not numpy");
  EXPECT_THROW((void)io::read_npy_complex(dir_ / "bad.npy"), Error);
}

TEST(UnsteadyResults, TablesOfAGafSet) {
  const auto mesh = small_mesh();
  aero::UnsteadyOptions o;
  o.reference = {4.0, 1.0, 4.0, {0.25, 0, 0}};
  const std::vector<double> ks{0.0, 0.5};
  const auto set =
      aero::compute_gaf_set(mesh, aero::dlm_aic_provider(mesh, {}), ks,
                            {aero::Motion::plunge("h"), aero::Motion::control_rotation("f", "flap", 0.1)}, o);
  const auto gaf = io::gaf_csv(set);
  EXPECT_EQ(gaf.n_row(), 2u * 2u * 2u);
  const std::string text = gaf.to_string();
  EXPECT_EQ(text.rfind("k,row_motion,col_motion,Q_re,Q_im,status\n0,h,h,", 0), 0u) << text;
  EXPECT_EQ(io::unsteady_coefficients_csv(set).n_row(), 4u);
  const auto j = io::gaf_set_to_json(set);
  EXPECT_EQ(j["frequencies"].size(), 2u);
  EXPECT_EQ(j["frequencies"][1]["Q_im"][0][1].get<double>(), set.frequencies[1].gaf(0, 1).imag());
  const auto panels = io::panels_csv(mesh);
  EXPECT_EQ(panels.n_row(), static_cast<std::size_t>(mesh.n_panel()));
  EXPECT_NE(panels.to_string().find(",flap,"), std::string::npos);
  EXPECT_EQ(io::complex_matrix_csv(Eigen::MatrixXcd::Identity(2, 2)).to_string(),
            "row,col,re,im\n0,0,1,0\n0,1,0,0\n1,0,0,0\n1,1,1,0\n");
}
