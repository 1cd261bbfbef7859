#pragma once
// The strut-braced wing models the sbw tests share: the seed reference configuration, its beam
// model and detailed wing box (built once per test binary), and the axis-motion vectors that
// compare the two models' mode shapes by MAC (test_detailed_box.cpp, test_detailed_preload.cpp).
#include <Eigen/Core>

#include "brace/sbw/configuration.hpp"
#include "brace/sbw/detailed_box.hpp"
#include "brace/sbw/generator.hpp"
#include "brace/structure/eigen_analysis.hpp"

namespace brace::test {

inline const sbw::SbwConfiguration& sbw_reference() {
  static const sbw::SbwConfiguration c = sbw::SbwConfiguration::seed_reference();
  return c;
}
inline const sbw::SbwModel& sbw_beam_model() {
  static const sbw::SbwModel m = sbw::build_sbw_model(sbw_reference());
  return m;
}
inline const sbw::DetailedBoxModel& sbw_box_model() {
  static const sbw::DetailedBoxModel m = sbw::build_detailed_box(sbw_reference(), sbw_beam_model());
  return m;
}

/// Axis motion vectors for the MAC: at each box station but the clamp, the translation of the
/// elastic-axis point (3) and the twist times half the normal chord (the motion of the section's
/// edges relative to the axis), both in metres. Beam modes: at the beam model's wing nodes (the
/// same stations: 24 + 12 equal elements = 24 + 12 equal bays).
inline Eigen::MatrixXd beam_axis_vectors(const sbw::SbwModel& b, const sbw::DetailedBoxModel& x,
                                         const structure::ModesResult& r) {
  const Eigen::Vector3d d = x.section_frame.col(1);
  Eigen::MatrixXd v(4 * (static_cast<int>(x.stations.size()) - 1), r.shapes.cols());
  for (std::size_t k = 1; k < x.stations.size(); ++k) {
    const int idx = b.model.node_index(b.wing_nodes[k], "test");
    for (int j = 0; j < r.shapes.cols(); ++j) {
      const auto row = static_cast<Eigen::Index>(4 * (k - 1));
      v.block(row, j, 3, 1) = r.shapes.block(6 * idx, j, 3, 1);
      v(row + 3, j) = 0.5 * x.stations[k].normal_chord * d.dot(Eigen::Vector3d(r.shapes.block(6 * idx + 3, j, 3, 1)));
    }
  }
  return v;
}
/// The same of the detailed box's modes: the least-squares section motion of each station.
inline Eigen::MatrixXd box_axis_vectors(const sbw::DetailedBoxModel& x, const structure::ModesResult& r) {
  const Eigen::Vector3d d = x.section_frame.col(1);
  Eigen::MatrixXd v(4 * (static_cast<int>(x.stations.size()) - 1), r.shapes.cols());
  for (int j = 0; j < r.shapes.cols(); ++j) {
    const Eigen::MatrixXd a = sbw::station_axis_motion(x, r.shapes.col(j));
    for (std::size_t k = 1; k < x.stations.size(); ++k) {
      const auto row = static_cast<Eigen::Index>(4 * (k - 1));
      v.block(row, j, 3, 1) = a.block(0, static_cast<Eigen::Index>(k), 3, 1);
      v(row + 3, j) =
          0.5 * x.stations[k].normal_chord * d.dot(Eigen::Vector3d(a.block(3, static_cast<Eigen::Index>(k), 3, 1)));
    }
  }
  return v;
}

/// Modal assurance criterion of two real shapes.
inline double mac(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const double ab = a.dot(b);
  return ab * ab / (a.squaredNorm() * b.squaredNorm());
}

}  // namespace brace::test
