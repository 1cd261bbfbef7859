#include "brace/io/yaml/yaml_input.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

using brace::io::Dimension;
using brace::io::ErrorCollector;
using brace::io::YamlDocument;
using brace::io::YamlView;

constexpr double kFt = 0.3048;  // m, exact

// Lines are numbered in the comments: the tests check that messages point at them.
constexpr const char* kWing =
    "span: 108.44 ft\n"             // 1
    "name: strut-braced wing\n"     // 2
    "n_station: 12\n"               // 3
    "elements:\n"                   // 4
    "  - EI_zz: 2.1e6 N*m^2\n"      // 5
    "    GJ: 1.5e6\n"                // 6
    "  - EI_zz: abc\n"              // 7
    "    EI_z: 3\n"                 // 8
    "stations: [0, 10 ft, 3.5 m]\n";// 9

YamlDocument wing() { return YamlDocument::load_string(kWing, "wing.yaml"); }

template <class F>
brace::InputError input_error_of(F&& f) {
  try {
    f();
  } catch (const brace::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return brace::InputError({}, "");
}

template <class F>
brace::InputErrors input_errors_of(F&& f) {
  try {
    f();
  } catch (const brace::InputErrors& e) {
    return e;
  }
  ADD_FAILURE() << "no InputErrors thrown";
  return brace::InputErrors(std::vector<brace::InputError>{});
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

TEST(YamlInput, ReadsTypedValuesAndQuantities) {
  const auto doc = wing();
  const YamlView root = doc.root();
  EXPECT_DOUBLE_EQ(root.quantity("span", Dimension::kLength), 108.44 * kFt);
  EXPECT_EQ(root.required<std::string>("name"), "strut-braced wing");
  EXPECT_EQ(root.required<int>("n_station"), 12);
  EXPECT_EQ(root.required<std::size_t>("n_station"), 12u);
  EXPECT_EQ(root.optional<int>("n_mode", 6), 6);
  EXPECT_DOUBLE_EQ(root.optional_quantity("chord", Dimension::kLength, 2.0), 2.0);
  const std::vector<YamlView> elements = root.at("elements").elements();
  ASSERT_EQ(elements.size(), 2u);
  EXPECT_DOUBLE_EQ(elements[0].quantity("EI_zz", Dimension::kStiffnessEI), 2.1e6);
  EXPECT_DOUBLE_EQ(elements[0].required<double>("GJ"), 1.5e6);
  const std::vector<double> stations = root.quantities("stations", Dimension::kLength);
  ASSERT_EQ(stations.size(), 3u);
  EXPECT_DOUBLE_EQ(stations[0], 0.0);
  EXPECT_DOUBLE_EQ(stations[1], 10 * kFt);
  EXPECT_DOUBLE_EQ(stations[2], 3.5);
  EXPECT_TRUE(root.has("span"));
  EXPECT_FALSE(root.has("chord"));
  EXPECT_EQ(root.keys(), (std::vector<std::string>{"span", "name", "n_station", "elements", "stations"}));
}

TEST(YamlInput, NodesKnowTheirPathAndPosition) {
  const auto doc = wing();
  const YamlView gj = doc.root().at("elements").elements()[0].at("GJ");
  EXPECT_EQ(gj.path(), "elements[0].GJ");
  const brace::SourceLocation where = gj.location();
  EXPECT_EQ(where.file, "wing.yaml");
  EXPECT_EQ(where.line, 6);
  EXPECT_EQ(where.column, 9);
  EXPECT_EQ(doc.root().path(), "");
  EXPECT_EQ(doc.root().at("stations").elements()[2].path(), "stations[2]");
}

TEST(YamlInput, TypeErrorNamesFileLineColumnAndKeyPath) {
  const auto doc = wing();
  const YamlView second = doc.root().at("elements").elements()[1];
  const brace::InputError e = input_error_of([&] { (void)second.required<double>("EI_zz"); });
  EXPECT_EQ(e.where().line, 7);
  EXPECT_EQ(e.where().column, 12);
  EXPECT_EQ(e.where().path, "elements[1].EI_zz");
  EXPECT_STREQ(e.what(), "wing.yaml:7:12: elements[1].EI_zz: expected a number, got 'abc'");
  // The same through the quantity reader.
  const brace::InputError q = input_error_of([&] { (void)second.quantity("EI_zz", Dimension::kStiffnessEI); });
  EXPECT_STREQ(q.what(), "wing.yaml:7:12: elements[1].EI_zz: expected a number, got 'abc'");
}

TEST(YamlInput, UnitMismatchIsLocated) {
  const auto doc = wing();
  const brace::InputError e = input_error_of([&] { (void)doc.root().quantity("span", Dimension::kPressure); });
  EXPECT_EQ(e.where().line, 1);
  EXPECT_TRUE(contains(e.what(), "wing.yaml:1:7: span: value '108.44 ft': unit 'ft' is a length but this key "
                                 "expects a pressure"))
      << e.what();
}

TEST(YamlInput, StrictScalarConversions) {
  const auto doc = YamlDocument::load_string(
      "ratio: 1.5\nflag: yes\ncount: -3\nempty:\nlist: [1, 2]\nunit_number: 5 m\nbig: 99999999999\nok: true\n",
      "t.yaml");
  const YamlView r = doc.root();
  EXPECT_TRUE(contains(input_error_of([&] { (void)r.required<int>("ratio"); }).what(),
                       "expected an integer, got the non-integer '1.5'"));
  EXPECT_TRUE(contains(input_error_of([&] { (void)r.required<bool>("flag"); }).what(),
                       "expected a boolean (true or false), got 'yes'"));
  EXPECT_TRUE(contains(input_error_of([&] { (void)r.required<std::size_t>("count"); }).what(),
                       "expected a non-negative integer, got '-3'"));
  EXPECT_EQ(r.required<std::int64_t>("count"), -3);
  EXPECT_TRUE(contains(input_error_of([&] { (void)r.required<double>("empty"); }).what(),
                       "expected a number, got an empty value"));
  // A key present with an empty value is an error, not the default.
  EXPECT_THROW((void)r.optional<double>("empty", 1.0), brace::InputError);
  EXPECT_TRUE(contains(input_error_of([&] { (void)r.required<double>("list"); }).what(),
                       "expected a number, got a sequence"));
  EXPECT_TRUE(contains(input_error_of([&] { (void)r.required<double>("unit_number"); }).what(),
                       "this key takes no unit"));
  EXPECT_TRUE(contains(input_error_of([&] { (void)r.required<int>("big"); }).what(), "out of range"));
  EXPECT_EQ(r.required<std::int64_t>("big"), 99999999999);
  EXPECT_TRUE(r.required<bool>("ok"));
  EXPECT_EQ(r.required<std::vector<int>>("list"), (std::vector<int>{1, 2}));
  EXPECT_TRUE(contains(input_error_of([&] { (void)r.at("ratio").at("x"); }).what(),
                       "expected a map with key 'x', got '1.5'"));
}

TEST(YamlInput, MissingRequiredKeyPointsAtItsMap) {
  const auto doc = wing();
  const YamlView first = doc.root().at("elements").elements()[0];
  const brace::InputError e = input_error_of([&] { (void)first.quantity("EA", Dimension::kForce); });
  EXPECT_EQ(e.where().path, "elements[0].EA");
  EXPECT_EQ(e.where().line, 5);
  EXPECT_EQ(e.rule(), "missing required key 'EA'");
}

TEST(YamlInput, UnknownKeySuggestsAndGivesTheKeysLine) {
  const auto doc = wing();
  const YamlView second = doc.root().at("elements").elements()[1];
  ErrorCollector errors;
  second.check_keys({"EI_zz", "EI_yy", "GJ"}, errors);
  ASSERT_EQ(errors.size(), 1u);
  const brace::InputError& e = errors.errors()[0];
  EXPECT_EQ(e.where().line, 8);
  EXPECT_EQ(e.where().column, 5);
  EXPECT_EQ(e.where().path, "elements[1].EI_z");
  EXPECT_EQ(e.rule(), "unknown key 'EI_z', did you mean 'EI_zz'?");
}

TEST(YamlInput, UnknownKeyWithoutCloseMatchListsTheAllowedOnes) {
  const auto doc = YamlDocument::load_string("span: 3\nwibble: 4\n", "t.yaml");
  const brace::InputErrors all = input_errors_of([&] { doc.root().check_keys({"span", "chord"}); });
  ASSERT_EQ(all.errors().size(), 1u);
  EXPECT_EQ(all.errors()[0].rule(), "unknown key 'wibble' (allowed here: span, chord)");
  EXPECT_EQ(all.errors()[0].where().line, 2);
}

TEST(YamlInput, DuplicateKeysAreErrors) {
  const auto doc = YamlDocument::load_string("span: 3\nchord: 1\nspan: 4\n", "t.yaml");
  ErrorCollector errors;
  doc.root().check_keys({"span", "chord"}, errors);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors.errors()[0].rule(), "duplicate key 'span' (first at line 1)");
  EXPECT_EQ(errors.errors()[0].where().line, 3);
}

TEST(YamlInput, ReaderCollectsEveryError) {
  const auto doc = YamlDocument::load_string(
      "span: 30 fts\n"         // 1: unknown unit
      "chord: 2 m\n"           // 2: fine
      "sweep: 25 m\n"          // 3: wrong dimension
      "tapr: 0.3\n"            // 4: misspelt key
      "stations: [0, x, 1 s]\n",  // 5: two bad elements
      "w.yaml");
  const YamlView root = doc.root();
  ErrorCollector errors;
  root.check_keys({"span", "chord", "sweep", "taper", "stations"}, errors);
  const auto span = errors.attempt([&] { return root.quantity("span", Dimension::kLength); });
  const auto chord = errors.attempt([&] { return root.quantity("chord", Dimension::kLength); });
  const auto sweep = errors.attempt([&] { return root.quantity("sweep", Dimension::kAngle); });
  const bool stations_ok = errors.capture([&] { (void)root.quantities("stations", Dimension::kLength); });
  EXPECT_FALSE(span.has_value());
  ASSERT_TRUE(chord.has_value());
  EXPECT_DOUBLE_EQ(*chord, 2.0);
  EXPECT_FALSE(sweep.has_value());
  EXPECT_FALSE(stations_ok);

  const brace::InputErrors all = input_errors_of([&] { errors.throw_if_any(); });
  ASSERT_EQ(all.errors().size(), 5u);
  EXPECT_EQ(all.errors()[0].where().line, 4);
  EXPECT_TRUE(contains(all.errors()[0].rule(), "did you mean 'taper'?"));
  EXPECT_EQ(all.errors()[1].where().line, 1);
  EXPECT_TRUE(contains(all.errors()[1].rule(), "did you mean 'ft'?"));
  EXPECT_EQ(all.errors()[2].where().line, 3);
  EXPECT_TRUE(contains(all.errors()[2].rule(), "is a length but this key expects an angle"));
  EXPECT_EQ(all.errors()[3].where().path, "stations[1]");
  EXPECT_EQ(all.errors()[4].where().path, "stations[2]");
  EXPECT_TRUE(contains(all.what(), "5 input errors"));
}

TEST(YamlInput, EmptyCollectorDoesNotThrow) {
  ErrorCollector errors;
  EXPECT_NO_THROW(errors.throw_if_any());
  EXPECT_TRUE(errors.capture([] {}));
  EXPECT_EQ(errors.attempt([] { return 3; }), 3);
  EXPECT_TRUE(errors.empty());
}

TEST(YamlInput, SyntaxErrorHasLine) {
  const brace::InputError e =
      input_error_of([] { (void)YamlDocument::load_string("a: 1\nb: [1, 2\nc: 3\n", "bad.yaml"); });
  EXPECT_EQ(e.where().file, "bad.yaml");
  EXPECT_GT(e.where().line, 1);
  EXPECT_TRUE(contains(e.what(), "YAML syntax error"));
}

TEST(YamlInput, OneDocumentOnly) {
  const brace::InputError e = input_error_of([] { (void)YamlDocument::load_string("a: 1\n---\nb: 2\n", "two.yaml"); });
  EXPECT_TRUE(contains(e.what(), "2 YAML documents"));
}

TEST(YamlInput, EmptyDocumentIsAnEmptyMap) {
  const auto doc = YamlDocument::load_string("", "empty.yaml");
  EXPECT_NO_THROW(doc.root().check_keys({"span"}));
  EXPECT_FALSE(doc.root().has("span"));
  EXPECT_EQ(doc.root().optional<double>("span", 1.0), 1.0);
  EXPECT_THROW((void)doc.root().required<double>("span"), brace::InputError);
}

TEST(YamlInput, CopyAssignedViewsLeaveTheDocumentAlone) {
  // yaml-cpp's Node::operator= rebinds the referenced node; a view must not inherit that.
  const auto doc = YamlDocument::load_string("a: 1\nb: 2\n", "t.yaml");
  YamlView v = doc.root().at("a");
  v = doc.root().at("b");
  EXPECT_EQ(v.as<int>(), 2);
  EXPECT_EQ(doc.root().required<int>("a"), 1);
  EXPECT_EQ(doc.root().required<int>("b"), 2);
}

TEST(YamlInput, ViewsOutliveTheirDocument) {
  std::optional<YamlView> v;
  {
    const auto doc = YamlDocument::load_string("a: {b: 4}\n", "t.yaml");
    v = doc.root().at("a");
  }
  EXPECT_EQ(v->required<int>("b"), 4);
  EXPECT_EQ(v->file(), "t.yaml");
}

TEST(YamlInput, LoadsFilesAndNamesThem) {
  const std::filesystem::path path = std::filesystem::path(testing::TempDir()) / "brace_io_yaml_input_test.yaml";
  {
    std::ofstream out(path);
    out << "span: 3 m\nchrd: 1\n";
  }
  const auto doc = YamlDocument::load_file(path);
  EXPECT_EQ(doc.name(), path.string());
  EXPECT_DOUBLE_EQ(doc.root().quantity("span", Dimension::kLength), 3.0);
  const brace::InputErrors all = input_errors_of([&] { doc.root().check_keys({"span", "chord"}); });
  ASSERT_EQ(all.errors().size(), 1u);
  EXPECT_TRUE(contains(all.what(), path.string() + ":2:1: chrd: unknown key 'chrd', did you mean 'chord'?"))
      << all.what();
  std::filesystem::remove(path);

  const brace::InputError missing = input_error_of([&] { (void)YamlDocument::load_file(path); });
  EXPECT_EQ(missing.where().file, path.string());
  EXPECT_EQ(missing.rule(), "no such file");
}

}  // namespace
