#include "brace/io/results/results.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"

#include "brace/core/error.hpp"

namespace {

namespace fs = std::filesystem;
using brace::io::sha256_hex;

// A fresh directory per test, removed afterwards.
class ResultsTest : public brace::test_support::TempDirTest {
 protected:
  static std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
};

// FIPS 180-2, appendix B (SHA-256 examples).
TEST(Sha256, FipsKnownAnswers) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// Lengths around the padding boundaries (55, 56, 63, 64, 65 bytes), digests from GNU
// coreutils sha256sum.
TEST(Sha256, PaddingBoundaries) {
  EXPECT_EQ(sha256_hex(std::string(55, 'a')), "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
  EXPECT_EQ(sha256_hex(std::string(56, 'a')), "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a");
  EXPECT_EQ(sha256_hex(std::string(63, 'a')), "7d3e74a05d7db15bce4ad9ec0658ea98e3f06eeecf16b4c6fff2da457ddc2f34");
  EXPECT_EQ(sha256_hex(std::string(64, 'a')), "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
  EXPECT_EQ(sha256_hex(std::string(65, 'a')), "635361c48bb9eab14198e76ea8ab7f1a41685d6ad62aa9146d301d4f17eb0ae0");
}

TEST_F(ResultsTest, FileDigestMatchesAndRecordsSize) {
  // One million 'a' spans several read chunks; the digest is the FIPS one above.
  const fs::path p = dir_ / "input.yaml";
  brace::io::write_text_atomically(p, std::string(1000000, 'a'));
  EXPECT_EQ(brace::io::sha256_file_hex(p), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  const brace::io::InputFileRecord r = brace::io::record_input_file(p);
  EXPECT_EQ(r.path, p.string());
  EXPECT_EQ(r.size_bytes, 1000000u);
  EXPECT_EQ(r.sha256, "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_F(ResultsTest, UnreadableInputNamesThePath) {
  const fs::path p = dir_ / "missing.yaml";
  try {
    (void)brace::io::record_input_file(p);
    ADD_FAILURE() << "no error";
  } catch (const brace::Error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)brace::io::sha256_file_hex(dir_), brace::Error);
}

TEST(Timestamp, Iso8601Utc) {
  using namespace std::chrono;
  EXPECT_EQ(brace::io::utc_timestamp(system_clock::time_point{}), "1970-01-01T00:00:00Z");
  const sys_days day = year{2024} / May / 1;
  const auto t = day + hours{12} + minutes{34} + seconds{56} + milliseconds{789};
  EXPECT_EQ(brace::io::utc_timestamp(t), "2024-05-01T12:34:56Z");
  const sys_days leap = year{2000} / February / 29;
  EXPECT_EQ(brace::io::utc_timestamp(leap + hours{23} + minutes{59} + seconds{59}), "2000-02-29T23:59:59Z");
  EXPECT_EQ(brace::io::utc_timestamp().size(), std::string("2024-05-01T12:34:56Z").size());
}

TEST_F(ResultsTest, ProvenanceRecordsTheRun) {
  const fs::path input = dir_ / "wing.yaml";
  brace::io::write_text_atomically(input, "abc");
  const char* argv[] = {"brace", "modes", "wing.yaml"};
  const std::vector<fs::path> inputs{input};
  const brace::io::Provenance p = brace::io::make_provenance(brace::io::command_line(3, argv),
                                                             {{"n_mode", 6}, {"shift", 0.0}}, inputs);
  EXPECT_EQ(p.version, brace::kVersion);
  const nlohmann::json j = p.to_json();
  EXPECT_EQ(j.at("program"), "brace");
  EXPECT_EQ(j.at("version"), brace::kVersion);
  EXPECT_EQ(j.at("command_line"), nlohmann::json({"brace", "modes", "wing.yaml"}));
  EXPECT_EQ(j.at("options").at("n_mode"), 6);
  ASSERT_EQ(j.at("inputs").size(), 1u);
  EXPECT_EQ(j.at("inputs")[0].at("sha256"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(j.at("inputs")[0].at("size_bytes"), 3);
  EXPECT_EQ(j.at("inputs")[0].at("path"), input.string());
  EXPECT_EQ(j.at("timestamp_utc").get<std::string>().back(), 'Z');
  EXPECT_FALSE(j.contains("hostname"));  // not recorded unless asked

  const brace::io::Provenance with_host = brace::io::make_provenance({}, nlohmann::json::object(), {}, true);
  EXPECT_EQ(with_host.to_json().contains("hostname"), !brace::io::host_name().empty());
}

TEST_F(ResultsTest, AtomicTextWriteReplacesAndLeavesNoTemporary) {
  const fs::path p = dir_ / "out.txt";
  brace::io::write_text_atomically(p, "first\n");
  EXPECT_EQ(read(p), "first\n");
  brace::io::write_text_atomically(p, "second\n");
  EXPECT_EQ(read(p), "second\n");
  brace::io::write_text_atomically(dir_ / "empty.txt", "");
  EXPECT_EQ(read(dir_ / "empty.txt"), "");
  EXPECT_EQ(listing(), (std::vector<std::string>{"empty.txt", "out.txt"}));
}

TEST_F(ResultsTest, AtomicWriteFailureNamesThePathAndCleansUp) {
  const fs::path p = dir_ / "no_such_dir" / "out.json";
  try {
    brace::io::write_json_atomically(p, {{"a", 1}});
    ADD_FAILURE() << "no error";
  } catch (const brace::Error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
  // The target is a directory: the rename fails, and the temporary file is removed.
  fs::create_directory(dir_ / "taken");
  fs::create_directory(dir_ / "taken" / "child");
  EXPECT_THROW(brace::io::write_text_atomically(dir_ / "taken", "x"), brace::Error);
  EXPECT_EQ(listing(), (std::vector<std::string>{"taken"}));
  EXPECT_THROW(brace::io::write_text_atomically(dir_ / "..", "x"), brace::Error);
}

TEST_F(ResultsTest, AtomicJsonRoundTrips) {
  const fs::path p = dir_ / "result.json";
  const nlohmann::json value = {{"status", "success"}, {"frequencies_hz", {1.5, 2.25}},
                                {"missing", std::numeric_limits<double>::quiet_NaN()}};
  brace::io::write_json_atomically(p, value);
  const std::string text = read(p);
  EXPECT_EQ(text.back(), '\n');
  const nlohmann::json back = nlohmann::json::parse(text);
  EXPECT_EQ(back.at("frequencies_hz"), value.at("frequencies_hz"));
  EXPECT_TRUE(back.at("missing").is_null());
  EXPECT_EQ(listing(), (std::vector<std::string>{"result.json"}));
  // Invalid UTF-8 cannot be written as JSON.
  EXPECT_THROW(brace::io::write_json_atomically(dir_ / "bad.json", {{"s", std::string("\xff")}}), brace::Error);
  EXPECT_EQ(listing(), (std::vector<std::string>{"result.json"}));
}

TEST(Csv, FullPrecisionDoublesRoundTrip) {
  EXPECT_EQ(brace::io::format_double(0.1), "0.10000000000000001");
  EXPECT_EQ(brace::io::format_double(1.0), "1");
  EXPECT_EQ(brace::io::format_double(-2.5), "-2.5");
  EXPECT_EQ(brace::io::format_double(1e23), "9.9999999999999992e+22");
  EXPECT_EQ(brace::io::format_double(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(brace::io::format_double(-std::numeric_limits<double>::infinity()), "-inf");
  for (const double x : {1.0 / 3.0, std::numbers::pi, 6.02214076e23, 4.9e-324, 1.7976931348623157e308}) {
    EXPECT_EQ(std::strtod(brace::io::format_double(x).c_str(), nullptr), x);
  }
}

TEST(Csv, Rfc4180Quoting) {
  EXPECT_EQ(brace::io::csv_escape("plain"), "plain");
  EXPECT_EQ(brace::io::csv_escape("a,b"), "\"a,b\"");
  EXPECT_EQ(brace::io::csv_escape("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(brace::io::csv_escape("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(brace::io::csv_escape("cr\r"), "\"cr\r\"");
  EXPECT_EQ(brace::io::csv_escape(""), "");
}

TEST_F(ResultsTest, CsvTableIsWrittenAtomically) {
  brace::io::CsvWriter csv({"mode", "frequency [Hz]", "label, note"});
  csv.add_row({std::int64_t{1}, 0.1, "first bending"});
  csv.add_row({std::int64_t{2}, 2.5, "torsion, \"coupled\""});
  const std::vector<double> numbers{3.0, 1e-3, 7.0};
  csv.add_row(numbers);
  EXPECT_EQ(csv.n_row(), 3u);
  EXPECT_EQ(csv.n_column(), 3u);
  const std::string expected =
      "mode,frequency [Hz],\"label, note\"\n"
      "1,0.10000000000000001,first bending\n"
      "2,2.5,\"torsion, \"\"coupled\"\"\"\n"
      "3,0.001,7\n";
  EXPECT_EQ(csv.to_string(), expected);
  const fs::path p = dir_ / "modes.csv";
  csv.write(p);
  EXPECT_EQ(read(p), expected);
  EXPECT_EQ(listing(), (std::vector<std::string>{"modes.csv"}));
}

TEST(Csv, RowWidthMustMatchTheHeader) {
  brace::io::CsvWriter csv({"a", "b"});
  EXPECT_THROW(csv.add_row({1.0}), brace::ArgumentError);
  EXPECT_THROW(csv.add_row(std::vector<double>{1.0, 2.0, 3.0}), brace::ArgumentError);
  EXPECT_THROW(brace::io::CsvWriter({}), brace::ArgumentError);
}

}  // namespace
