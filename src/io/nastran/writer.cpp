// NASTRAN deck writer: one function per card, each placing its fields at the data field
// indices bulk_reader.cpp reads them from (0 = field 2 of the first line), then one renderer
// for the small, large and free field formats.
#include "brace/io/nastran/writer.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "brace/core/error.hpp"
#include "brace/io/results/results.hpp"

namespace brace::io::nastran {

namespace {

// ---------------------------------------------------------------- reals

// A positive decimal d1.d2d3... x 10^exponent (digits without trailing zeros).
struct Decimal {
  std::string digits;
  int exponent = 0;
};

// Parses the scientific text of std::to_chars ("7.175e-02", "1e+07").
Decimal parse_scientific(std::string_view s) {
  Decimal d;
  const std::size_t e = s.find('e');
  for (char c : s.substr(0, e)) {
    if (c != '.') d.digits.push_back(c);
  }
  std::string_view x = s.substr(e + 1);
  const bool negative = !x.empty() && x.front() == '-';
  if (!x.empty() && (x.front() == '-' || x.front() == '+')) x.remove_prefix(1);
  int value = 0;
  std::from_chars(x.data(), x.data() + x.size(), value);
  d.exponent = negative ? -value : value;
  while (d.digits.size() > 1 && d.digits.back() == '0') d.digits.pop_back();
  return d;
}

// The shortest decimal that reads back as `a` (> 0, finite).
Decimal shortest_decimal(double a) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, a, std::chars_format::scientific);
  return parse_scientific(std::string_view(buffer, static_cast<std::size_t>(r.ptr - buffer)));
}

// `a` rounded to `digits` significant digits (correctly rounded); when that rounds past the
// largest double, `full` truncated instead (so that the text still reads as a finite real).
Decimal rounded_decimal(double a, int digits, const Decimal& full) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, a, std::chars_format::scientific, digits - 1);
  Decimal d = parse_scientific(std::string_view(buffer, static_cast<std::size_t>(r.ptr - buffer)));
  double back = 0.0;
  std::string text = d.digits.substr(0, 1) + "." + d.digits.substr(1) + "e" + std::to_string(d.exponent);
  const auto p = std::from_chars(text.data(), text.data() + text.size(), back);
  if (p.ec == std::errc::result_out_of_range || !std::isfinite(back)) {
    d = full;
    d.digits.resize(static_cast<std::size_t>(digits));
    while (d.digits.size() > 1 && d.digits.back() == '0') d.digits.pop_back();
  }
  return d;
}

std::string exponent_text(int x) {
  std::string s(1, x > 0 ? '+' : '-');
  s += std::to_string(std::abs(x));
  return s;
}

// The shortest NASTRAN text of a decimal: plain notation, or a mantissa with the point
// after p digits and a sign-only exponent. Preference on ties: plain, p = 1, p = 0, p > 1.
std::string shortest_text(bool negative, const Decimal& x) {
  const std::string& D = x.digits;
  const int n = static_cast<int>(D.size());
  const int e = x.exponent;
  std::string best;
  auto offer = [&](std::string t) {
    if (best.empty() || t.size() < best.size()) best = std::move(t);
  };
  // plain
  if (e >= n - 1) {
    offer(D + std::string(static_cast<std::size_t>(e - n + 1), '0') + ".");
  } else if (e >= 0) {
    offer(D.substr(0, static_cast<std::size_t>(e + 1)) + "." + D.substr(static_cast<std::size_t>(e + 1)));
  } else {
    offer("." + std::string(static_cast<std::size_t>(-e - 1), '0') + D);
  }
  auto with_point = [&](int p) {
    return D.substr(0, static_cast<std::size_t>(p)) + "." + D.substr(static_cast<std::size_t>(p));
  };
  if (e != 0) offer(with_point(1) + exponent_text(e));
  if (e + 1 != 0) offer(with_point(0) + exponent_text(e + 1));
  for (int p = 2; p <= n; ++p) {
    const int xp = e - (p - 1);
    if (xp != 0) offer(with_point(p) + exponent_text(xp));
  }
  return negative ? "-" + best : best;
}

void check_digits(int significant_digits) {
  if (significant_digits < 1 || significant_digits > 17) {
    throw ArgumentError("significant_digits = " + std::to_string(significant_digits) + ": must lie in [1, 17]");
  }
}

// format_real, also telling whether the width forced fewer digits than significant_digits
// (or than the value has).
std::string format_real_impl(double value, int width, int significant_digits, bool& reduced) {
  check_digits(significant_digits);
  if (!std::isfinite(value)) {
    throw ArgumentError("cannot write the real " +
                        std::string(std::isnan(value) ? "NaN" : (value > 0 ? "+inf" : "-inf")) +
                        ": NASTRAN reals must be finite");
  }
  reduced = false;
  const bool negative = std::signbit(value);
  const double a = std::fabs(value);
  if (a == 0.0) {
    std::string t = negative ? "-0." : "0.";
    if (static_cast<int>(t.size()) <= width) return t;
  } else {
    const Decimal full = shortest_decimal(a);
    const int natural = std::min(static_cast<int>(full.digits.size()), significant_digits);
    for (int d = natural; d >= 1; --d) {
      const Decimal x = d == static_cast<int>(full.digits.size()) ? full : rounded_decimal(a, d, full);
      std::string t = shortest_text(negative, x);
      if (static_cast<int>(t.size()) <= width) {
        reduced = d < natural;
        return t;
      }
    }
  }
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, value);
  throw ArgumentError("cannot write the real " + std::string(buffer, r.ptr) + " in " + std::to_string(width) +
                      " columns (too narrow for one significant digit)");
}

// ---------------------------------------------------------------- cards

struct Field {
  enum class Kind : std::uint8_t { kBlank, kText, kReal };
  Kind kind = Kind::kBlank;
  std::string text;
  double value = 0.0;
};

bool same(double a, double b) { return a == b && std::signbit(a) == std::signbit(b); }

// One card being built: fields placed by data field index, as bulk_reader.cpp reads them.
class Card {
 public:
  explicit Card(std::string name) : name_(std::move(name)) {}

  const std::string& name() const { return name_; }
  const std::vector<Field>& fields() const { return fields_; }

  void text(std::size_t i, std::string s) {
    if (s.empty()) return;
    Field& f = at(i);
    f.kind = Field::Kind::kText;
    f.text = std::move(s);
  }
  void text_or_blank(std::size_t i, const std::string& s, std::string_view fallback) {
    if (s != fallback) text(i, s);
  }
  void integer(std::size_t i, int v) { text(i, std::to_string(v)); }
  void integer_or_blank(std::size_t i, int v, int fallback) {
    if (v != fallback) integer(i, v);
  }
  void optional_integer(std::size_t i, const std::optional<int>& v) {
    if (v) integer(i, *v);
  }
  void real(std::size_t i, double v) {
    Field& f = at(i);
    f.kind = Field::Kind::kReal;
    f.value = v;
  }
  void real_or_blank(std::size_t i, double v, double fallback) {
    if (!same(v, fallback)) real(i, v);
  }
  void optional_real(std::size_t i, const std::optional<double>& v) {
    if (v) real(i, *v);
  }
  void reals(std::size_t i, const Vec3& v) {
    for (std::size_t k = 0; k < 3; ++k) real(i + k, v[k]);
  }
  void reals_or_blank(std::size_t i, const Vec3& v) {
    for (std::size_t k = 0; k < 3; ++k) real_or_blank(i + k, v[k], 0.0);
  }

  // "CBAR 12" for messages.
  std::string label() const {
    std::string s = name_;
    if (!fields_.empty() && fields_[0].kind == Field::Kind::kText) s += " " + fields_[0].text;
    return s;
  }

 private:
  Field& at(std::size_t i) {
    if (fields_.size() <= i) fields_.resize(i + 1);
    return fields_[i];
  }
  std::string name_;
  std::vector<Field> fields_;
};

std::string field_label(std::size_t i) {
  std::string s = "field " + std::to_string(i % 8 + 2);
  if (i >= 8) s += " of continuation " + std::to_string(i / 8);
  return s;
}

// Removes characters that would end a comment line.
std::string comment_safe(std::string s) {
  for (char& c : s) {
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';
  }
  return s;
}

class Writer {
 public:
  Writer(const WriteOptions& options, std::string& out) : options_(options), out_(out) {}

  void comment(const std::string& text) {
    if (!options_.write_comments) return;
    out_ += "$ " + comment_safe(text) + "\n";
  }
  void heading(const char* kind, std::size_t count) {
    if (count == 0) return;
    comment("---- " + std::string(kind) + " (" + std::to_string(count) + ")");
  }

  void emit(const Card& card);

 private:
  enum class Layout { kSmall, kLarge, kFree };

  const WriteOptions& options_;
  std::string& out_;
};

void Writer::emit(const Card& card) {
  const std::vector<Field>& fields = card.fields();
  std::size_t n = fields.size();
  while (n > 0 && fields[n - 1].kind == Field::Kind::kBlank) --n;
  const int digits = options_.significant_digits;
  try {
    // Choose the layout: the narrowest that holds every field.
    Layout layout = options_.format == WriteOptions::Format::kLarge ? Layout::kLarge : Layout::kSmall;
    for (std::size_t i = 0; i < n; ++i) {
      const Field& f = fields[i];
      if (f.kind == Field::Kind::kText) {
        for (char c : f.text) {
          if (c == ',' || c == '$' || static_cast<unsigned char>(c) < 0x20) {
            throw ArgumentError("text '" + comment_safe(f.text) +
                                "' holds a comma, a '$' or a control character, which no NASTRAN field can hold");
          }
        }
        if (f.text.size() > 16) {
          layout = Layout::kFree;
        } else if (f.text.size() > 8 && layout == Layout::kSmall) {
          layout = Layout::kLarge;
        }
      } else if (f.kind == Field::Kind::kReal && layout == Layout::kSmall) {
        bool reduced = false;
        format_real_impl(f.value, 8, digits, reduced);
        if (reduced && options_.large_when_inexact) layout = Layout::kLarge;
      }
    }
    const int width = layout == Layout::kSmall ? 8 : layout == Layout::kLarge ? 16 : 32;
    std::vector<std::string> texts(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Field& f = fields[i];
      try {
        bool reduced = false;
        if (f.kind == Field::Kind::kText) texts[i] = f.text;
        if (f.kind == Field::Kind::kReal) texts[i] = format_real_impl(f.value, width, digits, reduced);
      } catch (const ArgumentError& e) {
        throw ArgumentError(field_label(i) + ": " + e.what());
      }
    }
    auto pad = [](std::string& line, const std::string& s, std::size_t w) {
      line += s;
      line.append(w - s.size(), ' ');
    };
    auto finish = [&](std::string& line) {
      while (!line.empty() && line.back() == ' ') line.pop_back();
      out_ += line;
      out_ += '\n';
    };
    if (layout == Layout::kFree) {
      for (std::size_t i = 0; i == 0 || i < n; i += 8) {
        std::string line = i == 0 ? card.name() : std::string();
        for (std::size_t k = i; k < std::min(n, i + 8); ++k) line += "," + texts[k];
        out_ += line;
        out_ += '\n';
      }
      return;
    }
    const std::size_t per_line = layout == Layout::kSmall ? 8 : 4;
    for (std::size_t i = 0; i == 0 || i < n; i += per_line) {
      std::string line;
      if (i == 0) {
        pad(line, layout == Layout::kSmall ? card.name() : card.name() + "*", 8);
      } else {
        pad(line, layout == Layout::kSmall ? "+" : "*", 8);
      }
      for (std::size_t k = i; k < std::min(n, i + per_line); ++k) pad(line, texts[k], static_cast<std::size_t>(width));
      finish(line);
    }
  } catch (const ArgumentError& e) {
    throw ArgumentError(card.label() + ": " + e.what());
  }
}

// ---------------------------------------------------------------- the cards, one by one

template <class T, class Less>
std::vector<const T*> sorted(const std::vector<T>& v, Less less) {
  std::vector<const T*> out;
  out.reserve(v.size());
  for (const T& x : v) out.push_back(&x);
  std::stable_sort(out.begin(), out.end(), [&](const T* a, const T* b) { return less(*a, *b); });
  return out;
}

void write_grid(Writer& w, const Grid& g, const std::optional<Grdset>& d) {
  Card c("GRID");
  c.integer(0, g.id.value);
  c.integer_or_blank(1, g.cp.value, d && d->cp ? d->cp->value : 0);
  c.reals_or_blank(2, g.x);
  c.integer_or_blank(5, g.cd.value, d && d->cd ? d->cd->value : 0);
  // A blank PS takes the GRDSET PS; an empty PS under a GRDSET PS has no text (see header).
  c.text_or_blank(6, g.ps, d ? d->ps : std::string());
  c.integer_or_blank(7, g.seid, d && d->seid ? *d->seid : 0);
  w.emit(c);
}

void write_grdset(Writer& w, const Grdset& d) {
  Card c("GRDSET");
  if (d.cp) c.integer(1, d.cp->value);
  if (d.cd) c.integer(5, d.cd->value);
  c.text(6, d.ps);
  c.optional_integer(7, d.seid);
  w.emit(c);
}

void write_cord2(Writer& w, const Cord2& s) {
  const char* name = s.kind == CoordKind::kRectangular   ? "CORD2R"
                     : s.kind == CoordKind::kCylindrical ? "CORD2C"
                                                         : "CORD2S";
  Card c(name);
  c.integer(0, s.id.value);
  c.integer_or_blank(1, s.rid.value, 0);
  c.reals(2, s.a);
  c.reals(5, s.b);
  c.reals(8, s.c);
  w.emit(c);
}

// X1 X2 X3 (always written: MSC reads a blank X1 as "BAROR default") or the grid G0.
void put_orientation(Card& c, std::size_t i, const Orientation& o) {
  if (o.g0) {
    c.integer(i, o.g0->value);
  } else {
    c.reals(i, o.x);
  }
}

void write_cbar(Writer& w, const Cbar& e) {
  Card c("CBAR");
  c.integer(0, e.id.value);
  c.integer_or_blank(1, e.pid.value, e.id.value);
  c.integer(2, e.ga.value);
  c.integer(3, e.gb.value);
  put_orientation(c, 4, e.orientation);
  c.text_or_blank(7, e.offt, "GGG");
  c.text(8, e.pa);
  c.text(9, e.pb);
  c.reals_or_blank(10, e.wa);
  c.reals_or_blank(13, e.wb);
  w.emit(c);
}

void put_stress_points(Card& c, std::size_t i, const StressPoints& p) {
  for (std::size_t k = 0; k < 8; ++k) c.real_or_blank(i + k, p[k], 0.0);
}

bool all_zero(const StressPoints& p) {
  return std::all_of(p.begin(), p.end(), [](double v) { return same(v, 0.0); });
}

void write_pbar(Writer& w, const Pbar& p) {
  Card c("PBAR");
  c.integer(0, p.id.value);
  c.integer(1, p.mid.value);
  c.real_or_blank(2, p.a, 0.0);
  c.real_or_blank(3, p.i1, 0.0);
  c.real_or_blank(4, p.i2, 0.0);
  c.real_or_blank(5, p.j, 0.0);
  c.real_or_blank(6, p.nsm, 0.0);
  put_stress_points(c, 8, p.stress_points);
  c.optional_real(16, p.k1);
  c.optional_real(17, p.k2);
  c.real_or_blank(18, p.i12, 0.0);
  w.emit(c);
}

void write_cbeam(Writer& w, const Cbeam& e) {
  Card c("CBEAM");
  c.integer(0, e.id.value);
  c.integer_or_blank(1, e.pid.value, e.id.value);
  c.integer(2, e.ga.value);
  c.integer(3, e.gb.value);
  put_orientation(c, 4, e.orientation);
  if (e.bit) {
    c.real(7, *e.bit);
  } else {
    c.text_or_blank(7, e.offt, "GGG");
  }
  c.text(8, e.pa);
  c.text(9, e.pb);
  c.reals_or_blank(10, e.wa);
  c.reals_or_blank(13, e.wb);
  c.integer_or_blank(16, e.sa.value, 0);
  c.integer_or_blank(17, e.sb.value, 0);
  w.emit(c);
}

std::array<double, 6> section_of(const BeamStation& s) { return {s.a, s.i1, s.i2, s.i12, s.j, s.nsm}; }

// PBEAM, laid out line by line as bulk_reader.cpp reads it: end A, its C..F line, then
// (SO X/XB section) lines with a C..F line after SO = YES, then the K and M lines. A blank
// C..F line is left out when an SO line follows (the reader recognises SO), kept as a blank
// continuation when the K line follows.
void write_pbeam(Writer& w, const Pbeam& p) {
  if (p.stations.empty())
    throw ArgumentError("PBEAM " + std::to_string(p.id.value) + ": no stations (end A is required)");
  Card c("PBEAM");
  c.integer(0, p.id.value);
  c.integer(1, p.mid.value);
  const BeamStation& a = p.stations.front();
  const std::array<double, 6> av = section_of(a);
  c.real(2, av[0]);
  for (std::size_t k = 1; k < 6; ++k) c.real_or_blank(2 + k, av[k], 0.0);
  std::size_t line = 1;
  bool blank_pending = false;  // a blank C..F line that is needed only if the K line follows
  auto stress_line = [&](const StressPoints& sp) {
    if (all_zero(sp)) {
      blank_pending = true;
    } else {
      put_stress_points(c, line * 8, sp);
      ++line;
    }
  };
  stress_line(a.stress_points);
  const BeamStation& b = p.stations.back();
  const bool uniform = p.stations.size() == 2 && b.x_over_l == 1.0 && b.stress_output == "YES" && section_of(b) == av &&
                       b.stress_points == a.stress_points;
  if (p.stations.size() >= 2 && !uniform) {
    const std::array<double, 6> bv = section_of(b);
    for (std::size_t s = 1; s < p.stations.size(); ++s) {
      const BeamStation& m = p.stations[s];
      blank_pending = false;
      const std::size_t f = line * 8;
      c.text(f, m.stress_output);
      c.real(f + 1, m.x_over_l);
      const std::array<double, 6> mv = section_of(m);
      for (std::size_t k = 0; k < 6; ++k) {
        // The value a blank gives: end B takes end A's, an intermediate station the linear
        // interpolation (the reader's own expression, so the comparison is exact).
        const double fallback = s + 1 == p.stations.size() ? av[k] : av[k] + m.x_over_l * (bv[k] - av[k]);
        c.real_or_blank(f + 2 + k, mv[k], fallback);
      }
      ++line;
      if (m.stress_output == "YES") stress_line(m.stress_points);
    }
  }
  const bool k_line = !same(p.k1, 1.0) || !same(p.k2, 1.0) || !same(p.s1, 0.0) || !same(p.s2, 0.0) ||
                      !same(p.nsi_a, 0.0) || !same(p.nsi_b, p.nsi_a) || !same(p.cw_a, 0.0) || !same(p.cw_b, p.cw_a);
  const bool m_line = !same(p.m1a, 0.0) || !same(p.m2a, 0.0) || !same(p.m1b, p.m1a) || !same(p.m2b, p.m2a) ||
                      !same(p.n1a, 0.0) || !same(p.n2a, 0.0) || !same(p.n1b, p.n1a) || !same(p.n2b, p.n2a);
  if (k_line || m_line) {
    if (blank_pending) ++line;
    std::size_t f = line * 8;
    c.real_or_blank(f, p.k1, 1.0);
    c.real_or_blank(f + 1, p.k2, 1.0);
    c.real_or_blank(f + 2, p.s1, 0.0);
    c.real_or_blank(f + 3, p.s2, 0.0);
    c.real_or_blank(f + 4, p.nsi_a, 0.0);
    c.real_or_blank(f + 5, p.nsi_b, p.nsi_a);
    c.real_or_blank(f + 6, p.cw_a, 0.0);
    c.real_or_blank(f + 7, p.cw_b, p.cw_a);
    // A K line of defaults only is all blank: keep it as a line (the M line follows).
    ++line;
    if (m_line) {
      f = line * 8;
      c.real_or_blank(f, p.m1a, 0.0);
      c.real_or_blank(f + 1, p.m2a, 0.0);
      c.real_or_blank(f + 2, p.m1b, p.m1a);
      c.real_or_blank(f + 3, p.m2b, p.m2a);
      c.real_or_blank(f + 4, p.n1a, 0.0);
      c.real_or_blank(f + 5, p.n2a, 0.0);
      c.real_or_blank(f + 6, p.n1b, p.n1a);
      c.real_or_blank(f + 7, p.n2b, p.n2a);
    }
  }
  w.emit(c);
}

void write_crod(Writer& w, const Crod& e) {
  Card c("CROD");
  c.integer(0, e.id.value);
  c.integer_or_blank(1, e.pid.value, e.id.value);
  c.integer(2, e.g1.value);
  c.integer(3, e.g2.value);
  w.emit(c);
}

void write_prod(Writer& w, const Prod& p) {
  Card c("PROD");
  c.integer(0, p.id.value);
  c.integer(1, p.mid.value);
  c.real(2, p.a);
  c.real_or_blank(3, p.j, 0.0);
  c.real_or_blank(4, p.c, 0.0);
  c.real_or_blank(5, p.nsm, 0.0);
  w.emit(c);
}

// THETA (real) or MCID (integer) in field i.
void put_material_angle(Card& c, std::size_t i, const std::optional<double>& theta, const std::optional<int>& mcid) {
  if (mcid) {
    c.integer(i, *mcid);
  } else {
    c.optional_real(i, theta);
  }
}

void write_cquad4(Writer& w, const Cquad4& e) {
  Card c("CQUAD4");
  c.integer(0, e.id.value);
  c.integer_or_blank(1, e.pid.value, e.id.value);
  for (std::size_t k = 0; k < 4; ++k) c.integer(2 + k, e.g[k].value);
  put_material_angle(c, 6, e.theta, e.mcid);
  c.real_or_blank(7, e.zoffs, 0.0);
  c.integer_or_blank(9, e.tflag, 0);
  for (std::size_t k = 0; k < 4; ++k) c.optional_real(10 + k, e.t[k]);
  w.emit(c);
}

void write_ctria3(Writer& w, const Ctria3& e) {
  Card c("CTRIA3");
  c.integer(0, e.id.value);
  c.integer_or_blank(1, e.pid.value, e.id.value);
  for (std::size_t k = 0; k < 3; ++k) c.integer(2 + k, e.g[k].value);
  put_material_angle(c, 5, e.theta, e.mcid);
  c.real_or_blank(6, e.zoffs, 0.0);
  c.integer_or_blank(9, e.tflag, 0);
  for (std::size_t k = 0; k < 3; ++k) c.optional_real(10 + k, e.t[k]);
  w.emit(c);
}

void write_pshell(Writer& w, const Pshell& p) {
  Card c("PSHELL");
  c.integer(0, p.id.value);
  c.integer_or_blank(1, p.mid1.value, 0);
  c.optional_real(2, p.t);
  c.integer_or_blank(3, p.mid2.value, 0);
  c.real_or_blank(4, p.bending_ratio, 1.0);
  c.integer_or_blank(5, p.mid3.value, 0);
  c.real_or_blank(6, p.ts_over_t, 0.833333);
  c.real_or_blank(7, p.nsm, 0.0);
  c.optional_real(8, p.z1);
  c.optional_real(9, p.z2);
  c.integer_or_blank(10, p.mid4.value, 0);
  w.emit(c);
}

void write_conm1(Writer& w, const Conm1& m) {
  Card c("CONM1");
  c.integer(0, m.id.value);
  c.integer(1, m.grid.value);
  c.integer_or_blank(2, m.cid.value, 0);
  for (std::size_t k = 0; k < 21; ++k) c.real_or_blank(3 + k, m.lower[k], 0.0);
  w.emit(c);
}

void write_conm2(Writer& w, const Conm2& m) {
  Card c("CONM2");
  c.integer(0, m.id.value);
  c.integer(1, m.grid.value);
  c.integer_or_blank(2, m.cid, 0);
  c.real_or_blank(3, m.mass, 0.0);
  c.reals_or_blank(4, m.x);
  for (std::size_t k = 0; k < 6; ++k) c.real_or_blank(8 + k, m.inertia[k], 0.0);
  w.emit(c);
}

void write_cmass2(Writer& w, const Cmass2& m) {
  Card c("CMASS2");
  c.integer(0, m.id.value);
  c.real_or_blank(1, m.mass, 0.0);
  c.integer_or_blank(2, m.g1.value, 0);
  c.text(3, m.c1);
  c.integer_or_blank(4, m.g2.value, 0);
  c.text(5, m.c2);
  w.emit(c);
}

void write_celas2(Writer& w, const Celas2& s) {
  Card c("CELAS2");
  c.integer(0, s.id.value);
  c.real(1, s.k);
  c.integer_or_blank(2, s.g1.value, 0);
  c.text(3, s.c1);
  c.integer_or_blank(4, s.g2.value, 0);
  c.text(5, s.c2);
  c.real_or_blank(6, s.ge, 0.0);
  c.real_or_blank(7, s.s, 0.0);
  w.emit(c);
}

void write_rbe2(Writer& w, const Rbe2& r) {
  Card c("RBE2");
  c.integer(0, r.id.value);
  c.integer(1, r.gn.value);
  c.text(2, r.cm);
  std::size_t i = 3;
  for (GridId g : r.gm) c.integer(i++, g.value);
  c.real_or_blank(i, r.alpha, 0.0);  // the first real after the grids is ALPHA
  w.emit(c);
}

void write_rbar(Writer& w, const Rbar& r) {
  Card c("RBAR");
  c.integer(0, r.id.value);
  c.integer(1, r.ga.value);
  c.integer(2, r.gb.value);
  c.text(3, r.cna);
  c.text(4, r.cnb);
  c.text(5, r.cma);
  c.text(6, r.cmb);
  c.real_or_blank(7, r.alpha, 0.0);
  w.emit(c);
}

void write_mat1(Writer& w, const Mat1& m) {
  Card c("MAT1");
  c.integer(0, m.id.value);
  // The fields given (the reader derives the others by QRG MAT1 remark 3, and the same
  // derivation from the same values gives the same doubles); a MAT1 built in code without
  // the flags: all three.
  const bool flags = m.e_given || m.g_given || m.nu_given;
  if (!flags || m.e_given) c.real(1, m.e);
  if (!flags || m.g_given) c.real(2, m.g);
  if (!flags || m.nu_given) c.real(3, m.nu);
  c.real_or_blank(4, m.rho, 0.0);
  c.real_or_blank(5, m.a, 0.0);
  c.real_or_blank(6, m.tref, 0.0);
  c.real_or_blank(7, m.ge, 0.0);
  c.real_or_blank(8, m.st, 0.0);
  c.real_or_blank(9, m.sc, 0.0);
  c.real_or_blank(10, m.ss, 0.0);
  c.integer_or_blank(11, m.mcsid, 0);
  w.emit(c);
}

void write_spc1(Writer& w, const Spc1& s) {
  Card c("SPC1");
  c.integer(0, s.sid.value);
  c.text(1, s.c);
  std::size_t i = 2;
  for (GridId g : s.grids) c.integer(i++, g.value);
  w.emit(c);
}

void write_spc(Writer& w, const Spc& s) {
  // Two (G, C, D) triples per card (QRG SPC); more entries: more cards of the same set.
  for (std::size_t first = 0; first == 0 || first < s.entries.size(); first += 2) {
    Card c("SPC");
    c.integer(0, s.sid.value);
    for (std::size_t k = first; k < std::min(s.entries.size(), first + 2); ++k) {
      const std::size_t f = k == first ? 1 : 4;
      c.integer(f, s.entries[k].grid.value);
      c.text(f + 1, s.entries[k].c);
      c.real_or_blank(f + 2, s.entries[k].d, 0.0);
    }
    w.emit(c);
  }
}

// (grid, components) pairs from field `from`, `per_card` pairs on a card.
void write_pairs(Writer& w, const char* name, const std::optional<SetId>& sid,
                 const std::vector<std::pair<GridId, std::string>>& entries, std::size_t per_card) {
  for (std::size_t first = 0; first == 0 || first < entries.size(); first += per_card) {
    Card c(name);
    std::size_t i = 0;
    if (sid) c.integer(i++, sid->value);
    for (std::size_t k = first; k < std::min(entries.size(), first + per_card); ++k) {
      c.integer(i++, entries[k].first.value);
      c.text(i++, entries[k].second);
    }
    w.emit(c);
  }
}

void write_aset1(Writer& w, const Aset1& s) {
  Card c("ASET1");
  c.text(0, s.c);
  std::size_t i = 1;
  for (GridId g : s.grids) c.integer(i++, g.value);
  w.emit(c);
}

void write_set1(Writer& w, const Set1& s) {
  Card c("SET1");
  c.integer(0, s.sid.value);
  std::size_t i = 1;
  if (s.skin) c.text(i++, "SKIN");
  for (int id : s.ids) c.integer(i++, id);
  w.emit(c);
}

void write_eigr(Writer& w, const Eigr& m) {
  Card c("EIGR");
  c.integer(0, m.sid.value);
  c.text(1, m.method);
  c.optional_real(2, m.f1);
  c.optional_real(3, m.f2);
  c.optional_integer(4, m.ne);
  c.optional_integer(5, m.nd);
  c.text_or_blank(8, m.norm, "MASS");
  c.integer_or_blank(9, m.g.value, 0);
  c.text(10, m.c);
  w.emit(c);
}

void write_eigrl(Writer& w, const Eigrl& m) {
  Card c("EIGRL");
  c.integer(0, m.sid.value);
  c.optional_real(1, m.v1);
  c.optional_real(2, m.v2);
  c.optional_integer(3, m.nd);
  c.integer_or_blank(4, m.msglvl, 0);
  c.optional_integer(5, m.maxset);
  c.optional_real(6, m.shfscl);
  c.text_or_blank(7, m.norm, "MASS");
  w.emit(c);
}

void write_eigc(Writer& w, const Eigc& m) {
  Card c("EIGC");
  c.integer(0, m.sid.value);
  c.text(1, m.method);
  c.text_or_blank(2, m.norm, "MAX");
  c.integer_or_blank(3, m.g.value, 0);
  c.text(4, m.c);
  c.optional_real(5, m.e);
  c.optional_integer(6, m.nd0);
  std::size_t f = 8;
  for (const Eigc::Region& r : m.regions) {
    c.real(f, r.alpha_a);  // always written: an all-blank trailing region would vanish
    c.real_or_blank(f + 1, r.omega_a, 0.0);
    c.real_or_blank(f + 2, r.alpha_b, 0.0);
    c.real_or_blank(f + 3, r.omega_b, 0.0);
    c.real_or_blank(f + 4, r.width, 0.0);
    c.optional_integer(f + 5, r.ne);
    c.optional_integer(f + 6, r.nd);
    f += 8;
  }
  w.emit(c);
}

void write_tabdmp1(Writer& w, const Tabdmp1& t) {
  Card c("TABDMP1");
  c.integer(0, t.id.value);
  c.text_or_blank(1, t.type, "G");
  std::size_t i = 8;
  for (const auto& [f, g] : t.points) {
    c.real(i++, f);
    c.real(i++, g);
  }
  c.text(i, "ENDT");
  w.emit(c);
}

void write_aero(Writer& w, const Aero& a) {
  Card c("AERO");
  c.integer_or_blank(0, a.acsid.value, 0);
  c.optional_real(1, a.velocity);
  c.real_or_blank(2, a.refc, 1.0);
  c.real_or_blank(3, a.rhoref, 1.0);
  c.integer_or_blank(4, a.symxz, 0);
  c.integer_or_blank(5, a.symxy, 0);
  w.emit(c);
}

void write_aeros(Writer& w, const Aeros& a) {
  Card c("AEROS");
  c.integer_or_blank(0, a.acsid.value, 0);
  c.integer_or_blank(1, a.rcsid.value, 0);
  c.real_or_blank(2, a.refc, 1.0);
  c.real_or_blank(3, a.refb, 1.0);
  c.real_or_blank(4, a.refs, 1.0);
  c.integer_or_blank(5, a.symxz, 0);
  c.integer_or_blank(6, a.symxy, 0);
  w.emit(c);
}

// Corner 1, chord X12, corner 4, chord X43 (no defaults in the QRG: always written).
void put_panel(Card& c, const Vec3& p1, double x12, const Vec3& p4, double x43) {
  c.reals(8, p1);
  c.real(11, x12);
  c.reals(12, p4);
  c.real(15, x43);
}

void write_caero1(Writer& w, const Caero1& p) {
  Card c("CAERO1");
  c.integer(0, p.id.value);
  c.integer(1, p.pid.value);
  c.integer_or_blank(2, p.cp.value, 0);
  c.integer_or_blank(3, p.nspan, 0);
  c.integer_or_blank(4, p.nchord, 0);
  c.integer_or_blank(5, p.lspan.value, 0);
  c.integer_or_blank(6, p.lchord.value, 0);
  c.integer(7, p.igid);
  put_panel(c, p.p1, p.x12, p.p4, p.x43);
  w.emit(c);
}

void write_paero1(Writer& w, const Paero1& p) {
  if (p.bodies.size() > 6) {
    throw ArgumentError("PAERO1 " + std::to_string(p.id.value) + ": " + std::to_string(p.bodies.size()) +
                        " bodies, at most 6 fit the card (B1..B6)");
  }
  Card c("PAERO1");
  c.integer(0, p.id.value);
  std::size_t i = 1;
  for (int b : p.bodies) c.integer(i++, b);
  w.emit(c);
}

void write_caero4(Writer& w, const Caero4& p) {
  Card c("CAERO4");
  c.integer(0, p.id.value);
  c.integer(1, p.pid.value);
  c.integer_or_blank(2, p.cp.value, 0);
  c.integer_or_blank(3, p.nspan, 0);
  c.integer_or_blank(4, p.lspan.value, 0);
  put_panel(c, p.p1, p.x12, p.p4, p.x43);
  w.emit(c);
}

void write_paero4(Writer& w, const Paero4& p) {
  Card c("PAERO4");
  c.integer(0, p.id.value);
  c.integer_or_blank(1, p.cla, 0);
  c.integer_or_blank(2, p.lcla, 0);
  c.integer_or_blank(3, p.circ, 0);
  c.integer_or_blank(4, p.lcirc, 0);
  std::size_t i = 5;
  for (const auto& s : p.strips) {
    for (double v : s) c.real(i++, v);  // written: a blank triple is skipped by the reader
  }
  w.emit(c);
}

void write_real_list(Writer& w, const char* name, SetId sid, const std::vector<double>& values) {
  Card c(name);
  c.integer(0, sid.value);
  std::size_t i = 1;
  for (double v : values) c.real(i++, v);
  w.emit(c);
}

void write_spline1(Writer& w, const Spline1& s) {
  Card c("SPLINE1");
  c.integer(0, s.id.value);
  c.integer(1, s.caero.value);
  c.integer(2, s.box1.value);
  c.integer(3, s.box2.value);
  c.integer(4, s.setg.value);
  c.real_or_blank(5, s.dz, 0.0);
  c.text_or_blank(6, s.method, "IPS");
  c.text_or_blank(7, s.usage, "BOTH");
  c.optional_integer(8, s.nelem);
  c.optional_integer(9, s.melem);
  w.emit(c);
}

void write_spline2(Writer& w, const Spline2& s) {
  Card c("SPLINE2");
  c.integer(0, s.id.value);
  c.integer(1, s.caero.value);
  c.integer(2, s.box1.value);
  c.integer(3, s.box2.value);
  c.integer(4, s.setg.value);
  c.real_or_blank(5, s.dz, 0.0);
  c.real_or_blank(6, s.dtor, 1.0);
  c.integer_or_blank(7, s.cid.value, 0);
  c.optional_real(8, s.dthx);
  c.optional_real(9, s.dthy);
  c.text_or_blank(11, s.usage, "BOTH");
  w.emit(c);
}

void write_mkaero1(Writer& w, const Mkaero1& m) {
  // At most 8 Machs and 8 k per card: one card per pair of blocks gives the same product.
  for (std::size_t i = 0; i == 0 || i < m.machs.size(); i += 8) {
    for (std::size_t j = 0; j == 0 || j < m.kfreqs.size(); j += 8) {
      Card c("MKAERO1");
      for (std::size_t k = i; k < std::min(m.machs.size(), i + 8); ++k) c.real(k - i, m.machs[k]);
      for (std::size_t k = j; k < std::min(m.kfreqs.size(), j + 8); ++k) c.real(8 + k - j, m.kfreqs[k]);
      w.emit(c);
    }
  }
}

void write_mkaero2(Writer& w, const Mkaero2& m) {
  for (std::size_t i = 0; i == 0 || i < m.pairs.size(); i += 4) {
    Card c("MKAERO2");
    for (std::size_t k = i; k < std::min(m.pairs.size(), i + 4); ++k) {
      c.real(2 * (k - i), m.pairs[k].first);
      c.real(2 * (k - i) + 1, m.pairs[k].second);
    }
    w.emit(c);
  }
}

void write_flutter(Writer& w, const Flutter& f) {
  Card c("FLUTTER");
  c.integer(0, f.sid.value);
  c.text(1, f.method);
  c.integer(2, f.density.value);
  c.integer(3, f.mach.value);
  c.integer(4, f.rfreq.value);
  c.text_or_blank(5, f.imeth, "L");
  if (f.omax) {
    c.real(6, *f.omax);
  } else {
    c.optional_integer(6, f.nvalue);
  }
  c.real_or_blank(7, f.eps, 1.0e-3);
  w.emit(c);
}

void write_param(Writer& w, const Param& p) {
  Card c("PARAM");
  c.text(0, p.name);
  c.text(1, p.value);  // as written: the text reads back unchanged
  c.text(2, p.value2);
  w.emit(c);
}

void write_mdlprm(Writer& w, const Mdlprm& m) {
  Card c("MDLPRM");
  std::size_t i = 0;
  for (const auto& [name, value] : m.entries) {
    c.text(i++, name);
    c.text(i++, value);
  }
  w.emit(c);
}

// DMI header, then one card per column: J, the first row, its values; a gap in the rows
// starts a new row index; four or more equal real values in a row become `A THRU I`.
void write_dmi(Writer& w, const Dmi& m) {
  Card h("DMI");
  h.text(0, m.name);
  h.integer(1, 0);
  h.integer(2, m.form);
  h.integer(3, m.tin);
  h.integer_or_blank(4, m.tout, 0);
  h.integer(6, m.rows);
  h.integer(7, m.cols);
  w.emit(h);
  std::vector<Dmi::Entry> entries = m.entries;
  std::stable_sort(entries.begin(), entries.end(), [](const Dmi::Entry& a, const Dmi::Entry& b) {
    return a.col != b.col ? a.col < b.col : a.row < b.row;
  });
  const bool complex = m.tin >= 3;
  for (std::size_t first = 0; first < entries.size();) {
    const int col = entries[first].col;
    std::size_t last = first;
    while (last < entries.size() && entries[last].col == col) ++last;
    Card c("DMI");
    c.text(0, m.name);
    c.integer(1, col);
    c.integer(2, entries[first].row);
    std::size_t i = 3;
    int next_row = entries[first].row;
    for (std::size_t k = first; k < last;) {
      const Dmi::Entry& e = entries[k];
      if (e.row != next_row) c.integer(i++, e.row);
      std::size_t run = 1;
      if (!complex) {
        while (k + run < last && entries[k + run].row == e.row + static_cast<int>(run) &&
               same(entries[k + run].re, e.re))
          ++run;
      }
      c.real(i++, e.re);
      if (complex) c.real(i++, e.im);
      if (run >= 4) {
        c.text(i++, "THRU");
        c.integer(i++, e.row + static_cast<int>(run) - 1);
      } else {
        run = 1;
      }
      next_row = e.row + static_cast<int>(run);
      k += run;
    }
    w.emit(c);
    first = last;
  }
}

template <class Map, class Fn>
void write_map(Writer& w, const char* kind, const Map& m, Fn fn) {
  w.heading(kind, m.size());
  for (const auto& entry : m) fn(w, entry.second);
}

std::string time_text(double t) {
  if (t == std::floor(t) && std::fabs(t) < 1e9) return std::to_string(static_cast<long long>(t));
  return format_real(t, 24, 17);
}

std::string command_text(const CaseCommand& c) {
  std::string s = c.name;
  if (!c.options.empty()) s += "(" + c.options + ")";
  s += c.value.empty() ? " =" : " = " + c.value;
  return s;
}

// Titles first (TITLE, SUBTITLE, LABEL), then the analysis commands by name.
void write_case_commands(std::string& out, const Subcase& s, const std::string& indent) {
  static constexpr const char* kTitles[] = {"TITLE", "SUBTITLE", "LABEL"};
  for (const char* title : kTitles) {
    if (auto it = s.commands.find(title); it != s.commands.end()) out += indent + command_text(it->second) + "\n";
  }
  for (const auto& [name, command] : s.commands) {
    if (name != "TITLE" && name != "SUBTITLE" && name != "LABEL") out += indent + command_text(command) + "\n";
  }
}

}  // namespace

// ---------------------------------------------------------------- public

void WriteOptions::validate() const { check_digits(significant_digits); }

std::string format_real(double value, int width, int significant_digits) {
  bool reduced = false;
  return format_real_impl(value, width, significant_digits, reduced);
}

namespace {

void append_bulk_data(std::string& out, const BulkData& b, const WriteOptions& o) {
  o.validate();
  Writer w(o, out);
  w.comment(std::string("brace NASTRAN bulk data, ") + (o.format == WriteOptions::Format::kSmall ? "small" : "large") +
            " field");
  for (const UnsupportedCard& u : b.unsupported) {
    w.comment("brace: card " + u.name + " at " + b.locate(u.source, "").to_string() +
              " was not modelled and is not written");
  }
  if (b.grdset) {
    w.heading("GRDSET", 1);
    write_grdset(w, *b.grdset);
  }
  w.heading("GRID", b.grids.size());
  for (const auto& [id, g] : b.grids) write_grid(w, g, b.grdset);
  write_map(w, "CORD2R/C/S", b.coords, write_cord2);
  write_map(w, "CBAR", b.cbars, write_cbar);
  write_map(w, "PBAR", b.pbars, write_pbar);
  write_map(w, "CBEAM", b.cbeams, write_cbeam);
  write_map(w, "PBEAM", b.pbeams, write_pbeam);
  write_map(w, "CROD", b.crods, write_crod);
  write_map(w, "PROD", b.prods, write_prod);
  write_map(w, "CQUAD4", b.cquad4s, write_cquad4);
  write_map(w, "CTRIA3", b.ctria3s, write_ctria3);
  write_map(w, "PSHELL", b.pshells, write_pshell);
  write_map(w, "CONM1", b.conm1s, write_conm1);
  write_map(w, "CONM2", b.conm2s, write_conm2);
  write_map(w, "CMASS2", b.cmass2s, write_cmass2);
  write_map(w, "CELAS2", b.celas2s, write_celas2);
  write_map(w, "RBE2", b.rbe2s, write_rbe2);
  write_map(w, "RBAR", b.rbars, write_rbar);
  write_map(w, "MAT1", b.mat1s, write_mat1);

  w.heading("SPC1", b.spc1s.size());
  for (const Spc1* s : sorted(b.spc1s, [](const Spc1&a, const Spc1&c) { return a.sid < c.sid; })) write_spc1(w, *s);
  w.heading("SPC", b.spcs.size());
  for (const Spc* s : sorted(b.spcs, [](const Spc&a, const Spc&c) { return a.sid < c.sid; })) write_spc(w, *s);
  w.heading("SUPORT", b.suports.size());
  for (const Suport& s : b.suports) write_pairs(w, "SUPORT", std::nullopt, s.entries, 4);
  w.heading("SUPORT1", b.suport1s.size());
  for (const Suport1* s : sorted(b.suport1s, [](const Suport1&a, const Suport1&c) { return a.sid < c.sid; }))
    write_pairs(w, "SUPORT1", s->sid, s->entries, 3);
  w.heading("ASET1", b.aset1s.size());
  for (const Aset1& s : b.aset1s) write_aset1(w, s);
  write_map(w, "SET1", b.set1s, write_set1);

  write_map(w, "EIGR", b.eigrs, write_eigr);
  write_map(w, "EIGRL", b.eigrls, write_eigrl);
  write_map(w, "EIGC", b.eigcs, write_eigc);
  write_map(w, "TABDMP1", b.tabdmp1s, write_tabdmp1);

  if (b.aero) {
    w.heading("AERO", 1);
    write_aero(w, *b.aero);
  }
  if (b.aeros) {
    w.heading("AEROS", 1);
    write_aeros(w, *b.aeros);
  }
  write_map(w, "CAERO1", b.caero1s, write_caero1);
  write_map(w, "PAERO1", b.paero1s, write_paero1);
  write_map(w, "CAERO4", b.caero4s, write_caero4);
  write_map(w, "PAERO4", b.paero4s, write_paero4);
  write_map(w, "AEFACT", b.aefacts,
            [](Writer& wr, const Aefact& a) { write_real_list(wr, "AEFACT", a.sid, a.values); });
  write_map(w, "SPLINE1", b.spline1s, write_spline1);
  write_map(w, "SPLINE2", b.spline2s, write_spline2);
  w.heading("MKAERO1", b.mkaero1s.size());
  for (const Mkaero1& m : b.mkaero1s) write_mkaero1(w, m);
  w.heading("MKAERO2", b.mkaero2s.size());
  for (const Mkaero2& m : b.mkaero2s) write_mkaero2(w, m);
  write_map(w, "FLFACT", b.flfacts,
            [](Writer& wr, const Flfact& f) { write_real_list(wr, "FLFACT", f.sid, f.values); });
  write_map(w, "FLUTTER", b.flutters, write_flutter);

  write_map(w, "PARAM", b.params, write_param);
  w.heading("MDLPRM", b.mdlprms.size());
  for (const Mdlprm& m : b.mdlprms) write_mdlprm(w, m);
  write_map(w, "DMI", b.dmis, write_dmi);
}

void append_deck(std::string& out, const Deck& d, const WriteOptions& o) {
  o.validate();
  if (d.has_executive) {
    const ExecutiveControl& e = d.executive;
    if (!e.id.empty()) out += "ID " + e.id + "\n";
    if (!e.app.empty()) out += "APP " + e.app + "\n";
    if (!e.sol.empty()) out += "SOL " + e.sol + "\n";
    if (e.time) out += "TIME " + time_text(*e.time) + "\n";
    if (o.write_comments) {
      if (!e.dmap.empty()) {
        out += "$ brace: " + std::to_string(e.dmap.size()) + " DMAP line(s) (ALTER ... ENDALTER) not written\n";
      }
      // The other statements the reader ignored (DIAG, NASTRAN, ...), outside DMAP blocks.
      bool dmap = false;
      for (const ControlLine& line : e.statements) {
        std::string word;
        for (char ch : line.text) {
          if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_') break;
          word += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
        }
        if (word == "ALTER" || word == "COMPILE" || word == "MALTER" || word == "SUBDMAP") dmap = true;
        const bool end = word == "ENDALTER" || word == "ENDSUBDMAP";
        if (!dmap && !end && word != "ID" && word != "SOL" && word != "APP" && word != "TIME") {
          out += "$ brace: executive statement '" + comment_safe(line.text) + "' at " +
                 locate(d.files, line.source).to_string() + " was ignored by the reader and is not written\n";
        }
        if (end) dmap = false;
      }
    }
    out += "CEND\n";
    const CaseControl& cc = d.case_control;
    write_case_commands(out, cc.defaults, "");
    for (const Subcase& s : cc.subcases) {
      out += "SUBCASE " + std::to_string(s.id) + "\n";
      write_case_commands(out, s, "  ");
    }
    if (o.write_comments) {
      for (const CaseCommand& c : cc.ignored) {
        out += "$ brace: case control " + comment_safe(command_text(c)) + " at " +
               locate(d.files, c.source).to_string() + " was ignored by the reader and is not written\n";
      }
    }
  }
  out += "BEGIN BULK\n";
  append_bulk_data(out, d.bulk, o);
  out += "ENDDATA\n";
}

}  // namespace

void write_bulk_data(std::ostream& out, const BulkData& bulk, const WriteOptions& options) {
  std::string text;
  append_bulk_data(text, bulk, options);
  out << text;
}

void write_deck(std::ostream& out, const Deck& deck, const WriteOptions& options) {
  std::string text;
  append_deck(text, deck, options);
  out << text;
}

void write_deck_file(const std::filesystem::path& path, const Deck& deck, const WriteOptions& options) {
  std::string text;
  append_deck(text, deck, options);
  write_text_atomically(path, text);
}

}  // namespace brace::io::nastran
