#pragma once
// Number formatting for error messages of the section module.
#include <string>

#include "brace/core/text.hpp"

namespace brace::section::detail {

inline std::string num(double v) { return format_g(v, 6); }

}  // namespace brace::section::detail
