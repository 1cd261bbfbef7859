#pragma once
/// \file
/// Small text helpers shared by every module: number formatting for messages, trimming and
/// case folding (ASCII, as NASTRAN and YAML keys need), file-safe names and shell quoting.

#include <string>
#include <string_view>

namespace brace {

/// `v` with `significant_digits` significant digits in the shortest of fixed and scientific
/// notation, as printf's "%.*g" (and as an ostream with that precision): 1e+06, 0.25, 3.14159.
[[nodiscard]] std::string format_g(double v, int significant_digits = 10);
/// printf into a std::string, any length (for modules that do not link fmt).
[[nodiscard, gnu::format(printf, 1, 2)]] std::string format_printf(const char* format, ...);

/// `s` without leading and trailing white space (space, tab, CR, LF, FF, VT).
[[nodiscard]] std::string_view trim(std::string_view s) noexcept;
/// ASCII upper / lower case.
[[nodiscard]] std::string to_upper(std::string_view s);
[[nodiscard]] std::string to_lower(std::string_view s);

/// The characters of a file name: letters, digits, '-' and '_' kept, every other one '_'.
[[nodiscard]] std::string file_safe(std::string_view name);
/// `s` in single quotes for a POSIX shell ('it'\''s').
[[nodiscard]] std::string shell_quote(std::string_view s);

}  // namespace brace
