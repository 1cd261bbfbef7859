#include "brace/io/results/unsteady_results.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <regex>

#include "brace/core/error.hpp"

namespace brace::io {

namespace {
static_assert(std::endian::native == std::endian::little, "the .npy writer assumes a little-endian host");
constexpr char kMagic[] = "\x93NUMPY";

std::string header_dict(Eigen::Index rows, Eigen::Index cols) {
  return "{'descr': '<c16', 'fortran_order': False, 'shape': (" + std::to_string(rows) + ", " + std::to_string(cols) +
         "), }";
}
}  // namespace

std::string npy_bytes(const Eigen::MatrixXcd& m) {
  std::string header = header_dict(m.rows(), m.cols());
  const std::size_t preamble = 10;  // magic 6, version 2, header length 2
  std::size_t total = preamble + header.size() + 1;
  header.append((64 - total % 64) % 64, ' ');
  header.push_back('\n');
  std::string out(kMagic, 6);
  out.push_back('\x01');
  out.push_back('\x00');
  const auto len = static_cast<std::uint16_t>(header.size());
  out.push_back(static_cast<char>(len & 0xff));
  out.push_back(static_cast<char>(len >> 8));
  out += header;
  const std::size_t data = static_cast<std::size_t>(m.rows() * m.cols()) * 16;
  const std::size_t start = out.size();
  out.resize(start + data);
  char* p = out.data() + start;
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      const double re = m(i, j).real(), im = m(i, j).imag();
      std::memcpy(p, &re, 8);
      std::memcpy(p + 8, &im, 8);
      p += 16;
    }
  return out;
}

void write_npy(const std::filesystem::path& path, const Eigen::MatrixXcd& m) {
  write_text_atomically(path, npy_bytes(m));
}

Eigen::MatrixXcd read_npy_complex(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error("cannot read " + path.string());
  const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const auto bad = [&](const std::string& why) {
    return Error(path.string() + ": not a complex128 .npy matrix: " + why);
  };
  if (bytes.size() < 10 || bytes.compare(0, 6, kMagic, 6) != 0) throw bad("no NUMPY magic");
  if (bytes[6] != '\x01') throw bad("format version " + std::to_string(static_cast<int>(bytes[6])) + " (1 expected)");
  const std::size_t len =
      static_cast<unsigned char>(bytes[8]) | (static_cast<std::size_t>(static_cast<unsigned char>(bytes[9])) << 8);
  if (bytes.size() < 10 + len) throw bad("truncated header");
  const std::string header = bytes.substr(10, len);
  std::smatch s;
  if (header.find("'descr': '<c16'") == std::string::npos) throw bad("dtype is not '<c16'");
  if (header.find("'fortran_order': False") == std::string::npos) throw bad("not C order");
  if (!std::regex_search(header, s, std::regex(R"('shape': \((\d+), (\d+)\))"))) throw bad("not a 2-D shape");
  const long rows = std::stol(s[1]), cols = std::stol(s[2]);
  const std::size_t start = 10 + len;
  if (bytes.size() != start + static_cast<std::size_t>(rows * cols) * 16)
    throw bad("data size does not match the shape");
  Eigen::MatrixXcd m(rows, cols);
  const char* p = bytes.data() + start;
  for (long i = 0; i < rows; ++i)
    for (long j = 0; j < cols; ++j) {
      double re, im;
      std::memcpy(&re, p, 8);
      std::memcpy(&im, p + 8, 8);
      m(i, j) = {re, im};
      p += 16;
    }
  return m;
}

CsvWriter complex_matrix_csv(const Eigen::MatrixXcd& m) {
  CsvWriter w({"row", "col", "re", "im"});
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      w.add_row({static_cast<std::int64_t>(i), static_cast<std::int64_t>(j), m(i, j).real(), m(i, j).imag()});
  return w;
}

CsvWriter panels_csv(const geometry::Mesh& mesh) {
  CsvWriter w({"panel", "surface", "strip", "chordwise", "control", "x_cp_m", "y_cp_m", "z_cp_m", "x_load_m",
               "y_load_m", "z_load_m", "nx", "ny", "nz", "area_m2", "chord_m"});
  for (int i = 0; i < mesh.n_panel(); ++i) {
    const geometry::Panel& p = mesh.panels[i];
    const Eigen::Vector3d l = 0.5 * (p.vortex_a + p.vortex_b);
    const std::string surface =
        p.surface < static_cast<int>(mesh.surface_names.size()) ? mesh.surface_names[p.surface] : "";
    const std::string control = p.control >= 0 ? mesh.controls[p.control].name : "";
    w.add_row({static_cast<std::int64_t>(i), surface, static_cast<std::int64_t>(p.strip),
               static_cast<std::int64_t>(p.chordwise), control, p.control_point.x(), p.control_point.y(),
               p.control_point.z(), l.x(), l.y(), l.z(), p.geometric_normal.x(), p.geometric_normal.y(),
               p.geometric_normal.z(), p.area, p.chord});
  }
  return w;
}

CsvWriter gaf_csv(const aero::GafSet& set) {
  CsvWriter w({"k", "row_motion", "col_motion", "Q_re", "Q_im", "status"});
  for (const auto& f : set.frequencies) {
    if (f.gaf.rows() == 0) continue;  // a frequency without a solution (status in the JSON)
    for (std::size_t i = 0; i < set.motion_names.size(); ++i)
      for (std::size_t j = 0; j < set.motion_names.size(); ++j) {
        const auto q = f.gaf(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
        w.add_row({f.reduced_frequency, set.motion_names[i], set.motion_names[j], q.real(), q.imag(),
                   std::string(to_string(f.status))});
      }
  }
  return w;
}

CsvWriter unsteady_coefficients_csv(const aero::GafSet& set) {
  CsvWriter w({"k", "motion", "CL_re", "CL_im", "Cm_re", "Cm_im", "Cl_re", "Cl_im", "Fz_re_m2", "Fz_im_m2", "My_re_m3",
               "My_im_m3"});
  for (const auto& f : set.frequencies)
    for (const auto& m : f.motions)
      w.add_row({f.reduced_frequency, m.name, m.CL.real(), m.CL.imag(), m.Cm.real(), m.Cm.imag(), m.Cl.real(),
                 m.Cl.imag(), m.force.z().real(), m.force.z().imag(), m.moment.y().real(), m.moment.y().imag()});
  return w;
}

nlohmann::json gaf_set_to_json(const aero::GafSet& set) {
  nlohmann::json j{
      {"status", std::string(to_string(set.status))}, {"message", set.message}, {"motions", set.motion_names}};
  nlohmann::json fs = nlohmann::json::array();
  for (const auto& f : set.frequencies) {
    nlohmann::json q_re = nlohmann::json::array(), q_im = nlohmann::json::array();
    for (Eigen::Index i = 0; i < f.gaf.rows(); ++i) {
      nlohmann::json r = nlohmann::json::array(), im = nlohmann::json::array();
      for (Eigen::Index c = 0; c < f.gaf.cols(); ++c) r.push_back(f.gaf(i, c).real()), im.push_back(f.gaf(i, c).imag());
      q_re.push_back(r);
      q_im.push_back(im);
    }
    nlohmann::json coefficients = nlohmann::json::object();
    for (const auto& m : f.motions)
      coefficients[m.name] = {
          {"CL", {m.CL.real(), m.CL.imag()}}, {"Cm", {m.Cm.real(), m.Cm.imag()}}, {"Cl", {m.Cl.real(), m.Cl.imag()}}};
    fs.push_back({{"k", f.reduced_frequency},
                  {"status", std::string(to_string(f.status))},
                  {"message", f.message},
                  {"Q_re", q_re},
                  {"Q_im", q_im},
                  {"coefficients", coefficients}});
  }
  j["frequencies"] = fs;
  return j;
}

}  // namespace brace::io
