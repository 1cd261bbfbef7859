// Parameter lookup and value checks of a parameterised model (see model.hpp).
#include "brace/study/model.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "brace/core/error.hpp"

namespace brace::study {

namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Optimal string alignment, ASCII case ignored.
  auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

}  // namespace

std::optional<std::string> nearest_name(std::string_view word, const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

const ParameterInfo& find_parameter(const std::vector<ParameterInfo>& all, std::string_view name) {
  for (const auto& p : all)
    if (p.name == name) return p;
  std::vector<std::string> names;
  for (const auto& p : all) names.push_back(p.name);
  std::ostringstream os;
  os << "unknown study parameter '" << name << "'";
  if (auto s = nearest_name(name, names)) os << " (did you mean '" << *s << "'?)";
  os << "; known parameters:";
  for (const auto& n : names) os << " " << n;
  throw ArgumentError(os.str());
}

void check_parameter_value(const ParameterInfo& info, double value) {
  if (!std::isfinite(value))
    throw ArgumentError("study parameter '" + info.name + "' must be finite, got " + std::to_string(value));
  if (info.kind == ParameterKind::kBoolean && value != 0.0 && value != 1.0)
    throw ArgumentError("study parameter '" + info.name + "' is a boolean: 0 or 1, got " + std::to_string(value));
  if (info.kind == ParameterKind::kInteger && value != std::round(value))
    throw ArgumentError("study parameter '" + info.name + "' is an integer, got " + std::to_string(value));
}

}  // namespace brace::study
