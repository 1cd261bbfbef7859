// Least-squares polynomial response surfaces (see response_surface.hpp).
#include "brace/study/response_surface.hpp"

#include <Eigen/QR>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>

#include "brace/core/error.hpp"
#include "brace/core/text.hpp"

namespace brace::study {

namespace {

std::string num(double v) { return format_g(v, 17); }

double binomial(int n, int k) {
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

Eigen::MatrixXd design(const Eigen::MatrixXd& s, const std::vector<std::vector<int>>& terms) {
  Eigen::MatrixXd x(s.rows(), static_cast<Eigen::Index>(terms.size()));
  for (Eigen::Index i = 0; i < s.rows(); ++i)
    for (std::size_t t = 0; t < terms.size(); ++t) {
      double v = 1.0;
      for (std::size_t j = 0; j < terms[t].size(); ++j)
        for (int k = 0; k < terms[t][j]; ++k) v *= s(i, static_cast<Eigen::Index>(j));
      x(i, static_cast<Eigen::Index>(t)) = v;
    }
  return x;
}

std::string expression(const ResponseSurface& r, std::vector<std::string> names, bool python) {
  if (names.empty()) names = r.identifiers();
  if (names.size() != r.variables.size())
    throw ArgumentError("ResponseSurface expression: " + std::to_string(names.size()) + " names for " +
                        std::to_string(r.variables.size()) + " variables");
  const Eigen::VectorXd c = r.unscaled_coefficients();
  std::string s;
  for (std::size_t t = 0; t < r.exponents.size(); ++t) {
    const double v = c[static_cast<Eigen::Index>(t)];
    std::string term = (s.empty() ? (v < 0 ? "-" : "") : (v < 0 ? " - " : " + ")) + num(std::abs(v));
    for (std::size_t j = 0; j < names.size(); ++j) {
      const int e = r.exponents[t][j];
      if (e == 0) continue;
      if (python) {
        term += "*" + names[j] + (e > 1 ? "**" + std::to_string(e) : "");
      } else {
        for (int k = 0; k < e; ++k) term += "*" + names[j];
      }
    }
    s += term;
  }
  return s.empty() ? "0" : s;
}

}  // namespace

void ResponseSurfaceOptions::validate(int n_variables) const {
  if (degree < 1 || degree > 3)
    throw ArgumentError("response surface: degree must be 1..3, got " + std::to_string(degree));
  if (!lower.empty() || !upper.empty()) {
    if (lower.size() != static_cast<std::size_t>(n_variables) || upper.size() != lower.size())
      throw ArgumentError("response surface: scaling ranges need one lower and one upper per variable");
    for (std::size_t j = 0; j < lower.size(); ++j)
      if (!(lower[j] < upper[j]))
        throw ArgumentError("response surface: scaling range " + std::to_string(j) + " must have lower < upper");
  }
}

std::vector<std::vector<int>> polynomial_terms(int p, int degree, bool interactions) {
  std::vector<std::vector<int>> terms;
  terms.emplace_back(static_cast<std::size_t>(p), 0);
  for (int d = 1; d <= degree; ++d) {
    if (!interactions) {
      for (int j = 0; j < p; ++j) {
        std::vector<int> e(static_cast<std::size_t>(p), 0);
        e[static_cast<std::size_t>(j)] = d;
        terms.push_back(e);
      }
      continue;
    }
    // all exponent vectors of total degree d, lexicographically descending (x0^d first)
    std::vector<int> e(static_cast<std::size_t>(p), 0);
    std::function<void(int, int)> rec = [&](int j, int left) {
      if (j == p - 1) {
        e[static_cast<std::size_t>(j)] = left;
        terms.push_back(e);
        return;
      }
      for (int k = left; k >= 0; --k) {
        e[static_cast<std::size_t>(j)] = k;
        rec(j + 1, left - k);
      }
    };
    rec(0, d);
  }
  return terms;
}

ResponseSurface fit_response_surface(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                     const std::vector<std::string>& variables, const ResponseSurfaceOptions& options,
                                     const std::string& output) {
  const int p = static_cast<int>(x.cols());
  options.validate(p);
  if (static_cast<int>(variables.size()) != p)
    throw ArgumentError("response surface: " + std::to_string(variables.size()) + " names for " + std::to_string(p) +
                        " variables");
  if (x.rows() != y.size()) throw ArgumentError("response surface: x and y have different numbers of points");
  if (!x.allFinite() || !y.allFinite()) throw ArgumentError("response surface of '" + output + "': non-finite data");
  ResponseSurface r;
  r.output = output;
  r.variables = variables;
  r.exponents = polynomial_terms(p, options.degree, options.interactions);
  const auto n = x.rows();
  const auto m = static_cast<Eigen::Index>(r.exponents.size());
  r.n_points = static_cast<int>(n);
  if (n <= m)
    throw ArgumentError("response surface of '" + output + "': " + std::to_string(n) + " points for " +
                        std::to_string(m) + " terms (need more points than terms)");
  for (int j = 0; j < p; ++j) {
    double lo = options.lower.empty() ? x.col(j).minCoeff() : options.lower[static_cast<std::size_t>(j)];
    double hi = options.upper.empty() ? x.col(j).maxCoeff() : options.upper[static_cast<std::size_t>(j)];
    if (!(hi > lo)) {
      r.status = Status::kSingular;
      r.message = "variable '" + variables[static_cast<std::size_t>(j)] + "' does not vary over the points";
      lo -= 0.5;
      hi += 0.5;
    }
    r.lower.push_back(lo);
    r.upper.push_back(hi);
  }
  if (r.status != Status::kSuccess) return r;
  Eigen::MatrixXd s(n, p);
  for (int j = 0; j < p; ++j) {
    const double lo = r.lower[static_cast<std::size_t>(j)], hi = r.upper[static_cast<std::size_t>(j)];
    s.col(j) = ((2.0 * x.col(j)).array() - (hi + lo)) / (hi - lo);
  }
  const Eigen::MatrixXd a = design(s, r.exponents);
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < m) {
    r.status = Status::kSingular;
    r.message = "design matrix has rank " + std::to_string(qr.rank()) + " < " + std::to_string(m) +
                " terms: the points do not determine the polynomial";
    return r;
  }
  r.coefficients = qr.solve(y);
  const Eigen::VectorXd e = y - a * r.coefficients;
  const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(n, m);
  const double sse = e.squaredNorm();
  const double sst = (y.array() - y.mean()).square().sum();
  r.r_squared = sst > 0.0 ? 1.0 - sse / sst : 1.0;
  r.adjusted_r_squared = 1.0 - (1.0 - r.r_squared) * static_cast<double>(n - 1) / static_cast<double>(n - m);
  r.rms = std::sqrt(sse / static_cast<double>(n));
  double press = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double h = q.row(i).squaredNorm();
    r.max_leverage = std::max(r.max_leverage, h);
    if (1.0 - h < 1e-12) {
      r.status = Status::kPartial;
      r.message = "point " + std::to_string(i) + " has leverage 1: no leave-one-out residual";
      continue;
    }
    press += (e[i] / (1.0 - h)) * (e[i] / (1.0 - h));
  }
  r.press = press;
  r.loo_rms = std::sqrt(press / static_cast<double>(n));
  r.r_squared_prediction = sst > 0.0 ? 1.0 - press / sst : 1.0;
  return r;
}

double ResponseSurface::evaluate(std::span<const double> x) const {
  if (x.size() != variables.size())
    throw ArgumentError("ResponseSurface::evaluate: " + std::to_string(x.size()) + " values for " +
                        std::to_string(variables.size()) + " variables");
  double sum = 0.0;
  for (std::size_t t = 0; t < exponents.size(); ++t) {
    double v = coefficients[static_cast<Eigen::Index>(t)];
    for (std::size_t j = 0; j < x.size(); ++j) {
      const double sj = (2.0 * x[j] - (upper[j] + lower[j])) / (upper[j] - lower[j]);
      for (int k = 0; k < exponents[t][j]; ++k) v *= sj;
    }
    sum += v;
  }
  return sum;
}

Eigen::VectorXd ResponseSurface::unscaled_coefficients() const {
  std::map<std::vector<int>, double> acc;
  const std::size_t p = variables.size();
  for (std::size_t t = 0; t < exponents.size(); ++t) {
    // prod_j (a_j x_j + b_j)^e_j expanded: iterate over k_j in 0..e_j
    std::vector<int> k(p, 0);
    for (;;) {
      double c = coefficients[static_cast<Eigen::Index>(t)];
      for (std::size_t j = 0; j < p; ++j) {
        const double a = 2.0 / (upper[j] - lower[j]), b = -(upper[j] + lower[j]) / (upper[j] - lower[j]);
        const int e = exponents[t][j];
        c *= binomial(e, k[j]) * std::pow(a, k[j]) * std::pow(b, e - k[j]);
      }
      acc[k] += c;
      std::size_t j = 0;
      while (j < p && ++k[j] > exponents[t][j]) k[j++] = 0;
      if (j == p) break;
    }
  }
  Eigen::VectorXd c(static_cast<Eigen::Index>(exponents.size()));
  for (std::size_t t = 0; t < exponents.size(); ++t) c[static_cast<Eigen::Index>(t)] = acc[exponents[t]];
  return c;
}

std::vector<std::string> ResponseSurface::identifiers() const {
  std::vector<std::string> v;
  for (const auto& n : variables) {
    std::string s;
    for (char ch : n) s += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
    if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) s = "x_" + s;
    v.push_back(s);
  }
  return v;
}

std::string ResponseSurface::c_expression(const std::vector<std::string>& names) const {
  return expression(*this, names, false);
}

std::string ResponseSurface::python_expression(const std::vector<std::string>& names) const {
  return expression(*this, names, true);
}

std::string ResponseSurface::to_json() const {
  using nlohmann::json;
  json j{{"output", output},
         {"status", std::string(brace::to_string(status))},
         {"message", message},
         {"variables", variables},
         {"identifiers", identifiers()},
         {"scaling", {{"lower", lower}, {"upper", upper}, {"rule", "s = (2 x - (upper + lower)) / (upper - lower)"}}}};
  if (status == Status::kSuccess || status == Status::kPartial) {
    const Eigen::VectorXd c = unscaled_coefficients();
    json terms = json::array();
    for (std::size_t t = 0; t < exponents.size(); ++t)
      terms.push_back({{"exponents", exponents[t]},
                       {"coefficient_scaled", coefficients[static_cast<Eigen::Index>(t)]},
                       {"coefficient", c[static_cast<Eigen::Index>(t)]}});
    j["terms"] = terms;
    j["statistics"] = {{"n_points", n_points},
                       {"n_terms", exponents.size()},
                       {"r_squared", r_squared},
                       {"adjusted_r_squared", adjusted_r_squared},
                       {"rms", rms},
                       {"press", press},
                       {"loo_rms", loo_rms},
                       {"r_squared_prediction", r_squared_prediction},
                       {"max_leverage", max_leverage}};
    j["c_expression"] = c_expression();
    j["python_expression"] = python_expression();
  }
  return j.dump(2);
}

}  // namespace brace::study
