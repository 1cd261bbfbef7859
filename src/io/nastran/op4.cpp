#include "brace/io/nastran/op4.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <istream>
#include <map>
#include <optional>
#include <ostream>
#include <set>
#include <sstream>

#include "brace/io/nastran/lexer.hpp"
#include "brace/io/nastran/value.hpp"
#include "brace/io/results/results.hpp"
#include "brace/core/text.hpp"

namespace brace::io::nastran {

namespace {

// ---------------------------------------------------------------------------------------
// Shared helpers

void check_name(const std::string& name, const std::string& what) {
  bool ok = !name.empty() && name.size() <= 8 && name[0] >= 'A' && name[0] <= 'Z';
  for (char c : name) ok = ok && ((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'));
  if (!ok) {
    throw ArgumentError(what + ": matrix name '" + name +
                        "' must have 1-8 characters, an upper-case letter then upper-case letters or digits "
                        "(a NASTRAN data block name)");
  }
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}


// Fortran 1P,Ew.d: one digit before the point, d after, the exponent as E+dd, or +ddd
// without the E when it needs three digits (so the field keeps its width w = d + 7).
std::string fortran_e(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*E", digits, v);
  std::string s = buf;
  const std::size_t e = s.find('E');
  if (e != std::string::npos && s.size() - e - 2 >= 3) s.erase(e, 1);
  const std::size_t width = static_cast<std::size_t>(digits) + 7;
  if (s.size() < width) s.insert(0, width - s.size(), ' ');
  return s;
}

// ---------------------------------------------------------------------------------------
// OP4 writer

int words_per_value(int type) { return type == 1 ? 1 : type == 4 ? 4 : 2; }

void write_matrix(std::ostream& out, const Op4Matrix& m, int digits) {
  const Eigen::Index nrows = m.values.rows();
  const Eigen::Index ncols = m.values.cols();
  const int type = m.complex ? 4 : 2;
  const int form = m.form != 0 ? m.form : (nrows == ncols ? 1 : 2);
  const int width = digits + 7;
  const int per_line = std::max(1, 80 / width);
  char buf[128];
  const long long nrow_field = nrows > 65535 ? -static_cast<long long>(nrows) : static_cast<long long>(nrows);
  std::snprintf(buf, sizeof buf, "%8lld%8lld%8d%8d%-8s1P,%dE%d.%d\n", static_cast<long long>(ncols), nrow_field, form,
                type, m.name.c_str(), per_line, width, digits);
  out << buf;
  std::string line;
  for (Eigen::Index j = 0; j < ncols; ++j) {
    Eigen::Index first = -1;
    Eigen::Index last = -1;
    for (Eigen::Index i = 0; i < nrows; ++i) {
      if (m.values(i, j) != std::complex<double>(0.0, 0.0)) {
        if (first < 0) first = i;
        last = i;
      }
    }
    if (first < 0) continue;  // a null column is omitted
    const long long count = last - first + 1;
    std::snprintf(buf, sizeof buf, "%8lld%8lld%8lld\n", static_cast<long long>(j + 1),
                  static_cast<long long>(first + 1), count * words_per_value(type));
    out << buf;
    int on_line = 0;
    line.clear();
    auto put = [&](double x) {
      line += fortran_e(x, digits);
      if (++on_line == per_line) {
        out << line << '\n';
        line.clear();
        on_line = 0;
      }
    };
    for (Eigen::Index i = first; i <= last; ++i) {
      put(m.values(i, j).real());
      if (m.complex) put(m.values(i, j).imag());
    }
    if (on_line > 0) out << line << '\n';
  }
  std::snprintf(buf, sizeof buf, "%8lld%8d%8d\n", static_cast<long long>(ncols + 1), 1, 1);
  out << buf << fortran_e(1.0, digits) << '\n';
}

void check_matrix(const Op4Matrix& m) {
  const std::string what = "write_op4: matrix '" + m.name + "'";
  if (m.values.rows() == 0 || m.values.cols() == 0) {
    throw ArgumentError(what + " is empty (" + std::to_string(m.values.rows()) + " x " +
                        std::to_string(m.values.cols()) + "); OP4 matrices have at least one row and column");
  }
  if (m.values.rows() > 20'000'000 || m.values.cols() > 99'999'998) {
    throw ArgumentError(what + " is too large for the I8 fields of OP4");
  }
  for (Eigen::Index j = 0; j < m.values.cols(); ++j) {
    for (Eigen::Index i = 0; i < m.values.rows(); ++i) {
      const std::complex<double> v = m.values(i, j);
      if (!std::isfinite(v.real()) || !std::isfinite(v.imag())) {
        throw ArgumentError(what + " has a non-finite value at (" + std::to_string(i) + ", " + std::to_string(j) + ")");
      }
      if (!m.complex && v.imag() != 0.0) {
        throw ArgumentError(what + " is marked real but has an imaginary part at (" + std::to_string(i) + ", " +
                            std::to_string(j) + ")");
      }
    }
  }
  const bool square = m.values.rows() == m.values.cols();
  if (m.form != 0 && m.form != 1 && m.form != 2 && m.form != 6) {
    throw ArgumentError(what + ": form " + std::to_string(m.form) +
                        " is not written (0 = from the shape, 1 square, 2 rectangular, 6 symmetric)");
  }
  if ((m.form == 1 || m.form == 6) && !square) {
    throw ArgumentError(what + ": form " + std::to_string(m.form) + " needs a square matrix, this one is " +
                        std::to_string(m.values.rows()) + " x " + std::to_string(m.values.cols()));
  }
  if (m.form == 6 && m.values != m.values.transpose()) {
    throw ArgumentError(what + ": form 6 (symmetric) but the matrix is not symmetric");
  }
}

// ---------------------------------------------------------------------------------------
// OP4 reader

class Op4Reader {
 public:
  Op4Reader(std::istream& in, std::string name) : name_(std::move(name)) {
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines_.push_back(std::move(line));
    }
  }

  std::vector<Op4Matrix> read() {
    std::vector<Op4Matrix> out;
    while (true) {
      while (next_ < lines_.size() && trim(lines_[next_]).empty()) ++next_;
      if (next_ >= lines_.size()) break;
      out.push_back(matrix());
    }
    return out;
  }

 private:
  [[noreturn]] void fail(std::size_t index, const std::string& rule) const {
    throw InputErrors({InputError(SourceLocation{name_, static_cast<int>(index) + 1, 0, where_}, rule)});
  }

  // Integers of a record separated by blanks (the I8 fields NASTRAN writes).
  std::vector<long long> integers(std::size_t index, std::size_t expected, const std::string& what) const {
    std::istringstream s{std::string(trim(lines_[index]))};
    std::vector<long long> values;
    std::string token;
    while (s >> token) {
      const auto v = parse_integer(token);
      if (!v) fail(index, what + ": '" + token + "' is not an integer");
      values.push_back(*v);
    }
    if (values.size() != expected) {
      fail(index, what + ": expected " + std::to_string(expected) + " integers, got " + std::to_string(values.size()) +
                      " ('" + std::string(trim(lines_[index])) + "')");
    }
    return values;
  }

  // Reads `count` numbers starting on the line `next_`, per_line_ fields of width_ a line.
  std::vector<double> numbers(std::size_t count) {
    std::vector<double> out;
    out.reserve(count);
    while (out.size() < count) {
      if (next_ >= lines_.size())
        fail(lines_.size() - 1,
             "the file ends inside a column: " + std::to_string(count - out.size()) + " more values expected");
      const std::string& line = lines_[next_];
      const std::size_t here = std::min<std::size_t>(static_cast<std::size_t>(per_line_), count - out.size());
      for (std::size_t k = 0; k < here; ++k) {
        const std::size_t col = k * static_cast<std::size_t>(width_);
        const std::string text =
            to_upper(trim(col < line.size() ? std::string_view(line).substr(col, static_cast<std::size_t>(width_)) : ""));
        const auto v = parse_real(text);
        if (!v || !std::isfinite(*v)) {
          fail(next_, "value " + std::to_string(k + 1) + " of the line (columns " + std::to_string(col + 1) + "-" +
                          std::to_string(col + static_cast<std::size_t>(width_)) + ") is " +
                          (text.empty() ? std::string("blank") : "'" + text + "'") + ", not a number in the format " +
                          format_);
        }
        out.push_back(*v);
      }
      ++next_;
    }
    return out;
  }

  void parse_format(std::size_t index, std::string text) {
    format_ = text;
    text = to_upper(text);
    std::size_t i = 0;
    if (text.rfind("1P,", 0) == 0) i = 3;
    auto number = [&](int& value) {
      const std::size_t begin = i;
      while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
      if (i == begin || i - begin > 3) return false;
      value = std::stoi(text.substr(begin, i - begin));
      return true;
    };
    int decimals = 0;
    const bool ok = number(per_line_) && i < text.size() && (text[i] == 'E' || text[i] == 'D') &&
                    (++i, number(width_)) && i < text.size() && text[i] == '.' && (++i, number(decimals)) &&
                    i == text.size() && per_line_ > 0 && width_ > 0;
    if (!ok) fail(index, "value format '" + format_ + "' is not of the form 1P,nEw.d (e.g. 1P,3E23.16)");
  }

  Op4Matrix matrix() {
    const std::size_t head = next_++;
    const std::string& h = lines_[head];
    where_.clear();
    // 4I8: NCOL NROW FORM TYPE, then NAME (A8) and the format.
    std::array<long long, 4> ints{};
    for (std::size_t k = 0; k < 4; ++k) {
      const std::string text(trim(k * 8 < h.size() ? std::string_view(h).substr(k * 8, 8) : ""));
      const auto v = parse_integer(text);
      if (!v) {
        fail(head, "matrix header: columns " + std::to_string(8 * k + 1) + "-" + std::to_string(8 * k + 8) +
                       " must hold an integer (NCOL NROW FORM TYPE in 4I8), got '" + text + "'");
      }
      ints[k] = *v;
    }
    Op4Matrix m;
    m.name = std::string(trim(h.size() > 32 ? std::string_view(h).substr(32, 8) : ""));
    where_ = "matrix " + (m.name.empty() ? std::string("(no name)") : m.name);
    if (m.name.empty()) fail(head, "matrix header: no name in columns 33-40");
    parse_format(head, std::string(trim(h.size() > 40 ? std::string_view(h).substr(40) : "")));
    const long long ncol = ints[0];
    const bool bigmat = ints[1] < 0;
    const long long nrow = bigmat ? -ints[1] : ints[1];
    m.form = static_cast<int>(ints[2]);
    const int type = static_cast<int>(ints[3]);
    if (ncol <= 0 || nrow <= 0 || ncol > 100'000'000 || nrow > 100'000'000) {
      fail(head, "matrix header: NCOL = " + std::to_string(ncol) + " and NROW = " + std::to_string(ints[1]) +
                     " must be non-zero (and NCOL positive)");
    }
    if (type < 1 || type > 4) {
      fail(head, "matrix header: TYPE = " + std::to_string(type) +
                     " is not 1 (real single), 2 (real double), 3 (complex single) or 4 (complex double)");
    }
    m.complex = type >= 3;
    m.values = Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(nrow), static_cast<Eigen::Index>(ncol));
    const int wpv = words_per_value(type);
    long long previous = 0;
    while (true) {
      if (next_ >= lines_.size()) fail(lines_.size() - 1, "the file ends before the end record (column NCOL + 1)");
      const std::size_t rec = next_++;
      const auto r = integers(rec, 3, "column record (ICOL IROW NW)");
      const long long icol = r[0];
      const long long irow = r[1];
      const long long nw = r[2];
      if (icol == ncol + 1) {
        // the end record and its one value (written by NASTRAN, missing in some files)
        if (next_ < lines_.size() && looks_like_values(lines_[next_])) ++next_;
        break;
      }
      if (icol < 1 || icol > ncol + 1) {
        fail(rec, "column record: ICOL = " + std::to_string(icol) + " outside 1.." + std::to_string(ncol + 1));
      }
      if (icol <= previous) {
        fail(rec, "column record: column " + std::to_string(icol) + " after column " + std::to_string(previous) +
                      " (columns are written in increasing order, each once)");
      }
      previous = icol;
      if (nw <= 0) fail(rec, "column record: NW = " + std::to_string(nw) + " must be positive");
      const Eigen::Index j = static_cast<Eigen::Index>(icol - 1);
      if (irow > 0) {
        fill(rec, m, j, irow, nw, wpv);
      } else if (irow == 0) {
        long long left = nw;  // words of strings
        while (left > 0) {
          if (next_ >= lines_.size()) fail(rec, "the file ends inside sparse column " + std::to_string(icol));
          const std::size_t sh = next_++;
          long long l = 0;
          long long row = 0;
          if (bigmat) {
            const auto v = integers(sh, 2, "BIGMAT string header (L+1 IROW)");
            l = v[0] - 1;
            row = v[1];
            left -= l + 2;
          } else {
            const auto v = integers(sh, 1, "string header (IS = IROW + 65536 (L + 1))");
            l = v[0] / 65536 - 1;
            row = v[0] - 65536 * (l + 1);
            left -= l + 1;
          }
          if (l <= 0 || row <= 0 || left < 0) {
            fail(sh, "string header gives " + std::to_string(l) + " words from row " + std::to_string(row) + " with " +
                         std::to_string(left + (bigmat ? l + 2 : l + 1)) + " words left in the column");
          }
          fill(sh, m, j, row, l, wpv);
        }
      } else {
        fail(rec, "column record: IROW = " + std::to_string(irow) + " is negative");
      }
    }
    return m;
  }

  bool looks_like_values(const std::string& line) const {
    const std::string t = to_upper(trim(line));
    if (t.empty()) return false;
    const std::string first = to_upper(
        trim(std::string_view(line).substr(0, std::min<std::size_t>(line.size(), static_cast<std::size_t>(width_)))));
    return parse_real(first).has_value() && first.find('.') != std::string::npos;
  }

  // Reads `words` words of values into column j from row `row` (1-based).
  void fill(std::size_t rec, Op4Matrix& m, Eigen::Index j, long long row, long long words, int wpv) {
    if (words % wpv != 0) {
      fail(rec, std::to_string(words) + " words are not a whole number of values (" + std::to_string(wpv) +
                    " words each for TYPE " + (m.complex ? (wpv == 4 ? "4" : "3") : (wpv == 2 ? "2" : "1")) + ")");
    }
    const long long count = words / wpv;
    if (row - 1 + count > m.values.rows()) {
      fail(rec, "rows " + std::to_string(row) + ".." + std::to_string(row + count - 1) + " of column " +
                    std::to_string(j + 1) + " exceed NROW = " + std::to_string(m.values.rows()));
    }
    const std::vector<double> v = numbers(static_cast<std::size_t>(count * (m.complex ? 2 : 1)));
    for (long long k = 0; k < count; ++k) {
      const Eigen::Index i = static_cast<Eigen::Index>(row - 1 + k);
      m.values(i, j) =
          m.complex ? std::complex<double>(v[static_cast<std::size_t>(2 * k)], v[static_cast<std::size_t>(2 * k + 1)])
                    : std::complex<double>(v[static_cast<std::size_t>(k)], 0.0);
    }
  }

  std::string name_;
  std::vector<std::string> lines_;
  std::size_t next_ = 0;
  std::string where_;
  std::string format_;
  int per_line_ = 3;
  int width_ = 23;
};

// ---------------------------------------------------------------------------------------
// DMIG

// The value of `v` in at most 16 characters, closest to v: fixed point with the most
// decimals that fit, or NASTRAN's exponent form (mantissa, sign, exponent; no E).
std::string dmig_real(double v) {
  constexpr std::size_t kWidth = 16;
  if (v == 0.0) return "0.";
  std::vector<std::string> candidates;
  char buf[512];
  for (int p = 15; p >= 0; --p) {
    std::snprintf(buf, sizeof buf, "%#.*f", p, v);
    std::string s = buf;
    if (s.rfind("0.", 0) == 0) s.erase(0, 1);
    if (s.rfind("-0.", 0) == 0) s.erase(1, 1);
    if (s.size() <= kWidth) {
      candidates.push_back(s);
      break;
    }
  }
  for (int p = 14; p >= 0; --p) {
    std::snprintf(buf, sizeof buf, "%#.*E", p, v);
    std::string s = buf;
    const std::size_t e = s.find('E');
    const char sign = s[e + 1];
    std::string exponent = s.substr(e + 2);
    while (exponent.size() > 1 && exponent.front() == '0') exponent.erase(0, 1);
    s = s.substr(0, e) + sign + exponent;
    if (s.size() <= kWidth) {
      candidates.push_back(s);
      break;
    }
  }
  std::string best;
  double best_error = INFINITY;
  for (const std::string& c : candidates) {
    const auto parsed = parse_real(c);
    if (!parsed) continue;
    const double error = std::abs(*parsed - v);
    if (error < best_error) {
      best_error = error;
      best = c;
    }
  }
  return best;
}

std::string right16(const std::string& s) { return s.size() >= 16 ? s : std::string(16 - s.size(), ' ') + s; }
std::string left16(const std::string& s) { return s.size() >= 16 ? s : s + std::string(16 - s.size(), ' '); }

void check_dofs(const std::vector<DmigDof>& dofs, const std::string& what) {
  std::set<DmigDof> seen;
  for (const DmigDof& d : dofs) {
    if (d.first <= 0 || d.second < 0 || d.second > 6) {
      throw ArgumentError("write_dmig: " + what + " (" + std::to_string(d.first) + ", " + std::to_string(d.second) +
                          ") is not a point id > 0 with component 0 (scalar/extra point) or 1-6 (grid)");
    }
    if (!seen.insert(d).second) {
      throw ArgumentError("write_dmig: " + what + " (" + std::to_string(d.first) + ", " + std::to_string(d.second) +
                          ") appears twice");
    }
  }
}

}  // namespace

void write_op4(std::ostream& out, const std::vector<Op4Matrix>& matrices, int digits) {
  if (digits < 1 || digits > 17) {
    throw ArgumentError("write_op4: digits = " + std::to_string(digits) +
                        " must be 1..17 (digits after the decimal point of the E format)");
  }
  std::set<std::string> names;
  for (const Op4Matrix& m : matrices) {
    check_name(m.name, "write_op4");
    if (!names.insert(m.name).second) throw ArgumentError("write_op4: two matrices are named '" + m.name + "'");
    check_matrix(m);
  }
  for (const Op4Matrix& m : matrices) write_matrix(out, m, digits);
  if (!out) throw Error("write_op4: the output stream failed");
}

void write_op4_file(const std::filesystem::path& path, const std::vector<Op4Matrix>& matrices, int digits) {
  std::ostringstream s;
  write_op4(s, matrices, digits);
  write_text_atomically(path, s.str());
}

std::vector<Op4Matrix> read_op4(std::istream& in, const std::string& name) { return Op4Reader(in, name).read(); }

std::vector<Op4Matrix> read_op4_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputErrors({InputError(SourceLocation{path.string(), 0, 0, ""}, "cannot open the OP4 file")});
  return read_op4(in, path.string());
}

void write_dmig(std::ostream& out, const std::string& name, const Eigen::MatrixXcd& matrix,
                const std::vector<DmigDof>& row_dofs, const std::vector<DmigDof>& col_dofs, bool complex) {
  check_name(name, "write_dmig");
  if (static_cast<Eigen::Index>(row_dofs.size()) != matrix.rows() ||
      static_cast<Eigen::Index>(col_dofs.size()) != matrix.cols()) {
    throw ArgumentError("write_dmig: matrix '" + name + "' is " + std::to_string(matrix.rows()) + " x " +
                        std::to_string(matrix.cols()) + " but " + std::to_string(row_dofs.size()) + " row and " +
                        std::to_string(col_dofs.size()) + " column DOFs are given");
  }
  check_dofs(row_dofs, "row DOF");
  check_dofs(col_dofs, "column DOF");
  for (Eigen::Index j = 0; j < matrix.cols(); ++j) {
    for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
      const std::complex<double> v = matrix(i, j);
      if (!std::isfinite(v.real()) || !std::isfinite(v.imag())) {
        throw ArgumentError("write_dmig: matrix '" + name + "' has a non-finite value at (" + std::to_string(i) + ", " +
                            std::to_string(j) + ")");
      }
      if (!complex && v.imag() != 0.0) {
        throw ArgumentError("write_dmig: matrix '" + name + "' is written real but has an imaginary part at (" +
                            std::to_string(i) + ", " + std::to_string(j) + ")");
      }
    }
  }
  const bool square = row_dofs == col_dofs;
  const int ifo = square ? 1 : 9;
  const int tin = complex ? 4 : 2;
  out << "DMIG*   " << left16(name) << right16("0") << right16(std::to_string(ifo)) << right16(std::to_string(tin))
      << '\n';
  out << "*       " << right16("0") << right16("0") << right16("")
      << (square ? std::string() : right16(std::to_string(matrix.cols()))) << '\n';
  for (Eigen::Index j = 0; j < matrix.cols(); ++j) {
    bool any = false;
    for (Eigen::Index i = 0; i < matrix.rows() && !any; ++i) any = matrix(i, j) != std::complex<double>(0.0, 0.0);
    if (!any) continue;
    const DmigDof& c = col_dofs[static_cast<std::size_t>(j)];
    out << "DMIG*   " << left16(name) << right16(std::to_string(c.first)) << right16(std::to_string(c.second)) << '\n';
    for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
      const std::complex<double> v = matrix(i, j);
      if (v == std::complex<double>(0.0, 0.0)) continue;
      const DmigDof& r = row_dofs[static_cast<std::size_t>(i)];
      out << "*       " << right16(std::to_string(r.first)) << right16(std::to_string(r.second))
          << right16(dmig_real(v.real()));
      if (complex) out << right16(dmig_real(v.imag()));
      out << '\n';
    }
  }
  if (!out) throw Error("write_dmig: the output stream failed");
}

std::vector<DmigMatrix> read_dmig_string(std::string_view text, const std::string& name) {
  LexOptions options;
  options.follow_includes = false;
  const LexedDeck deck = lex_deck_string(text, options, name);
  std::vector<InputError> errors;
  std::vector<DmigMatrix> out;
  std::map<std::string, std::size_t> index;
  // headers first: the bulk data need not be sorted
  for (const RawCard& card : deck.cards) {
    if (card.name != "DMIG" || card.text(1) != "0") continue;
    CardView f(card, deck.files, errors);
    DmigMatrix m;
    m.name = f.word(0, "NAME");
    m.ifo = f.integer(2, "IFO");
    m.tin = f.integer(3, "TIN");
    m.tout = f.integer_or(4, "TOUT", 0);
    m.polar = f.integer_or(5, "POLAR", 0);
    m.ncol = f.integer_or(7, "NCOL", 0);
    m.line = card.source.line;
    f.expect_at_most(8);
    if (m.ifo != 1 && m.ifo != 2 && m.ifo != 6 && m.ifo != 9) f.fail(2, "IFO", "must be 1, 2, 6 or 9");
    if (m.tin < 1 || m.tin > 4) f.fail(3, "TIN", "must be 1-4");
    if (m.polar != 0 && m.polar != 1) f.fail(5, "POLAR", "must be 0 or 1");
    if (index.count(m.name)) {
      f.fail_card("a second DMIG header of matrix " + m.name);
      continue;
    }
    index[m.name] = out.size();
    out.push_back(std::move(m));
  }
  std::map<std::string, std::set<DmigDof>> columns;
  for (const RawCard& card : deck.cards) {
    if (card.name != "DMIG" || card.text(1) == "0") continue;
    CardView f(card, deck.files, errors);
    const std::string matrix = f.word(0, "NAME");
    const auto it = index.find(matrix);
    if (it == index.end()) {
      if (!matrix.empty()) f.fail_card("DMIG column entry of matrix " + matrix + " without its header (field 3 = 0)");
      continue;
    }
    DmigMatrix& m = out[it->second];
    const DmigDof column{f.integer(1, "GJ"), f.integer_or(2, "CJ", 0)};
    if (!columns[matrix].insert(column).second) {
      f.fail_card("column (" + std::to_string(column.first) + ", " + std::to_string(column.second) + ") of " + matrix +
                  " is given twice");
    }
    if (!f.blank(3)) f.fail(3, "", "field 5 of a DMIG column entry is blank");
    std::set<DmigDof> rows;
    const bool complex = m.tin >= 3;
    for (std::size_t i = 4; i < f.size(); i += 4) {
      const DmigDof row{f.integer(i, "G"), f.integer_or(i + 1, "C", 0)};
      const double a = f.number(i + 2, "A");
      double b = 0.0;
      if (complex) {
        b = f.blank(i + 3) ? 0.0 : f.number(i + 3, "B");
      } else if (!f.blank(i + 3)) {
        f.fail(i + 3, "B", "must be blank for a real matrix (TIN = " + std::to_string(m.tin) + ")");
      }
      if (!rows.insert(row).second) {
        f.fail(
            i, "G",
            "row (" + std::to_string(row.first) + ", " + std::to_string(row.second) + ") appears twice in one column");
      }
      const std::complex<double> value =
          m.polar == 1 ? std::polar(a, b * std::acos(-1.0) / 180.0) : std::complex<double>(a, b);
      m.terms.push_back(DmigTerm{column, row, value});
    }
  }
  if (!errors.empty()) throw InputErrors(std::move(errors));
  return out;
}

Eigen::MatrixXcd dmig_to_dense(const DmigMatrix& dmig, const std::vector<DmigDof>& row_dofs,
                               const std::vector<DmigDof>& col_dofs) {
  std::map<DmigDof, Eigen::Index> rows;
  std::map<DmigDof, Eigen::Index> cols;
  for (std::size_t i = 0; i < row_dofs.size(); ++i) rows.emplace(row_dofs[i], static_cast<Eigen::Index>(i));
  for (std::size_t j = 0; j < col_dofs.size(); ++j) cols.emplace(col_dofs[j], static_cast<Eigen::Index>(j));
  Eigen::MatrixXcd out =
      Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(row_dofs.size()), static_cast<Eigen::Index>(col_dofs.size()));
  auto dof = [](const DmigDof& d) { return "(" + std::to_string(d.first) + ", " + std::to_string(d.second) + ")"; };
  for (const DmigTerm& t : dmig.terms) {
    const auto r = rows.find(t.row);
    const auto c = cols.find(t.column);
    if (r == rows.end() || c == cols.end()) {
      throw ArgumentError("dmig_to_dense: term of " + dmig.name + " at row " + dof(t.row) + ", column " +
                          dof(t.column) + ": the " + (r == rows.end() ? "row" : "column") +
                          " is not in the given DOFs");
    }
    out(r->second, c->second) = t.value;
    if (dmig.ifo == 6) {
      // symmetric: one triangle is given, the other mirrors it
      const auto rt = rows.find(t.column);
      const auto ct = cols.find(t.row);
      if (rt != rows.end() && ct != cols.end()) out(rt->second, ct->second) = t.value;
    }
  }
  return out;
}

}  // namespace brace::io::nastran
