// The shared text helpers (core/text.hpp): what the messages and file names of every module rely on.
#include <gtest/gtest.h>

#include <sstream>

#include "brace/core/text.hpp"

TEST(Text, FormatGIsTheOstreamWithThatPrecision) {
  for (double v : {0.0, -0.0, 1.0, 0.1, 1e6, 123456789.123, 3.14159265358979, -2.5e-12, 1e300})
    for (int p : {6, 8, 10, 17}) {
      std::ostringstream os;
      os.precision(p);
      os << v;
      EXPECT_EQ(brace::format_g(v, p), os.str()) << v << " at " << p;
    }
  EXPECT_EQ(brace::format_g(0.25), "0.25");
  EXPECT_EQ(brace::format_g(1e-7, 3), "1e-07");
}

TEST(Text, TrimAndCase) {
  EXPECT_EQ(brace::trim("  GRID \t\r\n"), "GRID");
  EXPECT_EQ(brace::trim("   "), "");
  EXPECT_EQ(brace::to_upper("Caero1 x"), "CAERO1 X");
  EXPECT_EQ(brace::to_lower("PK-Method"), "pk-method");
}

TEST(Text, FileSafeAndShellQuote) {
  EXPECT_EQ(brace::file_safe("cruise M0.8/sea level"), "cruise_M0_8_sea_level");
  EXPECT_EQ(brace::file_safe("a-b_c"), "a-b_c");
  EXPECT_EQ(brace::shell_quote("it's"), "'it'\\''s'");
  EXPECT_EQ(brace::shell_quote("/tmp/a b"), "'/tmp/a b'");
}
