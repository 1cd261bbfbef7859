// brace nastran on a small deck written here (a straight cantilever wing, CBAR + CMASS2 + CONM2,
// CAERO1 4 x 2, SPLINE2, PK): the JSON shape of the issue, properties of the solution that do
// not depend on reference numbers (a written and re-read deck gives the same results; modes
// punched and read back give the same flutter; exported Q(k) read back equal), and the errors.
// The agreement with NASTRAN's own outputs is in tests/verification/nastran_flutter_decks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "brace/io/nastran/op4.hpp"
#include "brace/io/nastran/reader.hpp"
#include "brace/io/nastran/solve.hpp"
#include "brace/io/nastran/writer.hpp"
#include "support/temp_dir.hpp"

namespace {

using namespace brace::io::nastran;

const char* const kWing = R"(SOL 145
CEND
TITLE = SMALL STRAIGHT WING
SPC = 1
METHOD = 10
FMETHOD = 30
BEGIN BULK
GRID,1,,0.,0.,0.,,126
GRID,2,,0.,1.,0.,,126
GRID,3,,0.,2.,0.,,126
GRID,4,,0.,3.,0.,,126
GRID,5,,0.,4.,0.,,126
SPC1,1,345,1
CBAR,1,1,1,2,0.,0.,1.
CBAR,2,1,2,3,0.,0.,1.
CBAR,3,1,3,4,0.,0.,1.
CBAR,4,1,4,5,0.,0.,1.
PBAR,1,1,0.004,2.E-6,1.E-5,3.E-6
MAT1,1,70.E9,27.E9,,2700.
CMASS2,11,0.6,2,5
CMASS2,12,0.6,3,5
CMASS2,13,0.6,4,5
CMASS2,14,0.3,5,5
CONM2,21,3,,2.0,0.15,0.,0.
CONM2,22,5,,1.0,0.15,0.,0.
PARAM,COUPMASS,1
PARAM,LMODES,4
AERO,0,,1.5,1.225
CAERO1,101,1,,4,2,,,1,+CA
+CA,-0.5,0.,0.,1.5,-0.5,4.,0.,1.5
PAERO1,1
SET1,100,1,THRU,5
SPLINE2,100,101,101,108,100,0.,1.,0,+SP
+SP,0.,0.
MKAERO1,0.3,,,,,,,,+MK
+MK,0.001,0.1,0.2,0.4,0.7,1.0
EIGR,10,LAN,,,,6
FLFACT,1,1.0
FLFACT,2,0.3
FLFACT,3,20.,THRU,200.,37
FLUTTER,30,PK,1,2,3
ENDDATA
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

DeckResult run_text(const std::string& text, const DeckRunOptions& o = {}) {
  return run_deck(read_deck_string(text, {}, "wing.bdf"), o);
}

std::vector<double> crossing_velocities(const DeckResult& r) {
  std::vector<double> v;
  for (const auto& s : r.subcases)
    for (const auto& f : s.flutter)
      for (const auto& x : f.result.crossings) v.push_back(x.velocity);
  return v;
}

TEST(NastranSolve, RunsTheDeckAndWritesTheJsonOfTheIssue) {
  const DeckResult r = run_text(kWing);
  ASSERT_EQ(r.subcases.size(), 1u);
  const auto& s = r.subcases[0];
  EXPECT_EQ(s.mode_table.size(), 6u);  // EIGR ND = 6
  ASSERT_EQ(s.flutter.size(), 1u);
  EXPECT_EQ(s.flutter[0].result.branches.size(), 4u);  // PARAM LMODES 4
  EXPECT_FALSE(s.flutter[0].result.crossings.empty());
  const nlohmann::json j = deck_result_to_json(r, {"wing.bdf"});
  ASSERT_EQ(j["modes"].size(), 6u);
  for (const char* key : {"mode", "frequency_hz", "generalized_mass", "generalized_stiffness"})
    EXPECT_TRUE(j["modes"][0].contains(key)) << key;
  const auto& f = j["flutter"][0];
  for (const char* key : {"subcase", "method", "mach", "density_ratio", "branches", "crossings"})
    EXPECT_TRUE(f.contains(key)) << key;
  EXPECT_EQ(f["method"], "PK");
  EXPECT_DOUBLE_EQ(f["mach"].get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(f["density_ratio"].get<double>(), 1.0);
  for (const char* key : {"velocity", "damping", "frequency_hz", "k"})
    EXPECT_TRUE(f["branches"][0]["points"][0].contains(key)) << key;
  ASSERT_FALSE(f["crossings"].empty());
  for (const char* key : {"kind", "mode", "velocity", "frequency_hz"})
    EXPECT_TRUE(f["crossings"][0].contains(key)) << key;
  // the velocities of the FLFACT THRU list, as given (deck units)
  EXPECT_DOUBLE_EQ(f["branches"][0]["points"][0]["velocity"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(f["branches"][0]["points"].back()["velocity"].get<double>(), 200.0);
  // mass normalisation (EIGR NORM default MASS): generalized mass 1, stiffness = eigenvalue
  EXPECT_DOUBLE_EQ(s.mode_table[0].generalized_mass, 1.0);
  EXPECT_NEAR(s.mode_table[0].generalized_stiffness, s.mode_table[0].eigenvalue, 1e-9 * s.mode_table[0].eigenvalue);
  std::ostringstream os;
  print_summary(os, r, {"wing.bdf"});
  EXPECT_NE(os.str().find("R E A L   E I G E N V A L U E S"), std::string::npos);
  EXPECT_NE(os.str().find("FLUTTER  SUMMARY"), std::string::npos);
  for (double v : crossing_velocities(r)) std::printf("crossing at %.10g m/s\n", v);
}

TEST(NastranSolve, WrittenAndReReadDeckGivesTheSameResults) {
  const Deck deck = read_deck_string(kWing, {}, "wing.bdf");
  for (const auto format : {WriteOptions::Format::kSmall, WriteOptions::Format::kLarge}) {
    WriteOptions w;
    w.format = format;
    std::ostringstream os;
    write_deck(os, deck, w);
    const DeckResult a = run_deck(deck);
    const DeckResult b = run_deck(read_deck_string(os.str(), {}, "rewritten.bdf"));
    ASSERT_EQ(a.subcases[0].mode_table.size(), b.subcases[0].mode_table.size());
    for (std::size_t i = 0; i < a.subcases[0].mode_table.size(); ++i)
      EXPECT_EQ(a.subcases[0].mode_table[i].eigenvalue, b.subcases[0].mode_table[i].eigenvalue);
    EXPECT_EQ(crossing_velocities(a), crossing_velocities(b));
  }
}

TEST(NastranSolve, MaxNormalisationScalesTheGeneralizedMass) {
  const DeckResult mass = run_text(kWing);
  const DeckResult max = run_text(replaced(kWing, "EIGR,10,LAN,,,,6", "EIGR,10,LAN,,,,6,,,+EG\n+EG,MAX"));
  for (std::size_t i = 0; i < 6; ++i) {
    const auto& phi = mass.subcases[0].modes.shapes.col(static_cast<int>(i));
    const double a = phi.cwiseAbs().maxCoeff();
    EXPECT_NEAR(max.subcases[0].mode_table[i].generalized_mass, 1.0 / (a * a), 1e-12 / (a * a));
  }
  EXPECT_EQ(crossing_velocities(mass), crossing_velocities(max));  // normalisation-independent
}

class NastranSolveFiles : public brace::test_support::TempDirTest {};

TEST_F(NastranSolveFiles, PunchedModesReadBackGiveTheSameFlutter) {
  const DeckResult a = run_text(kWing);
  std::ostringstream os;
  write_punch_eigenvectors(os, modes_as_punch(a.subcases[0]));
  const PunchFile punch = read_punch_string(os.str(), "wing.pch");
  ASSERT_EQ(punch.vectors.size(), 6u);
  DeckRunOptions o;
  o.punch_modes = &punch;
  const DeckResult b = run_text(kWing, o);
  EXPECT_EQ(b.subcases[0].modes_source, "wing.pch");
  const auto va = crossing_velocities(a), vb = crossing_velocities(b);
  ASSERT_EQ(va.size(), vb.size());
  // punch files carry 7 significant digits (E13.6)
  for (std::size_t i = 0; i < va.size(); ++i) {
    std::printf("crossing %zu: own modes %.10g, punched modes %.10g\n", i, va[i], vb[i]);
    EXPECT_NEAR(vb[i] / va[i], 1.0, 1e-5);
  }
}

TEST_F(NastranSolveFiles, ExportedGeneralizedForcesReadBackEqual) {
  const DeckResult r = run_text(kWing);
  const auto op4 = dir_ / "qhh.op4", dmig = dir_ / "qhh.dmig";
  const auto list = export_gaf(r, op4, dmig);
  const auto& table = r.subcases[0].gaf.at(0);
  ASSERT_EQ(list.size(), table.k.size());
  const auto matrices = read_op4_file(op4);
  ASSERT_EQ(matrices.size(), table.k.size());
  for (std::size_t i = 0; i < table.k.size(); ++i) {
    EXPECT_EQ(matrices[i].name, list[i].name);
    EXPECT_DOUBLE_EQ(list[i].k, table.k[i]);
    EXPECT_LE((matrices[i].values - table.q[i]).norm(), 1e-15 * table.q[i].norm());
  }
  std::ifstream in(dmig);
  std::stringstream text;
  text << in.rdbuf();
  const auto cards = read_dmig_string(text.str(), "qhh.dmig");
  ASSERT_EQ(cards.size(), table.k.size());
  std::vector<DmigDof> dofs;
  for (int i = 0; i < table.n_mode(); ++i) dofs.push_back({101 + i, 0});
  for (std::size_t i = 0; i < table.k.size(); ++i)
    EXPECT_LE((dmig_to_dense(cards[i], dofs, dofs) - table.q[i]).norm(), 1e-10 * table.q[i].norm());
}

TEST(NastranSolve, UnsupportedSolutionIsRefusedByName) {
  try {
    (void)run_text(replaced(kWing, "SOL 145", "SOL 144"));
    FAIL() << "SOL 144 ran";
  } catch (const brace::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("SOL 144"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not supported"), std::string::npos) << e.what();
  }
}

void expect_error(const std::string& text, const std::string& needle) {
  try {
    (void)run_text(text);
    ADD_FAILURE() << "no error; expected one with '" << needle << "'";
  } catch (const brace::Error& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(NastranSolve, TranslationErrorsNameTheCard) {
  expect_error(replaced(kWing, "PAERO1,1", "PAERO1,1,7"), "PAERO1 1");
  expect_error(replaced(kWing, "CBAR,4,1,4,5,0.,0.,1.", "CBAR,4,1,4,5,0.,0.,1.,,+CB\n+CB,1"), "pin flags");
  expect_error(replaced(kWing, "AERO,0,,1.5,1.225", "AERO,0,,1.5,1.225,,1"), "SYMXY");
  expect_error(replaced(kWing, "FLFACT,2,0.3", "FLFACT,2,1.2"), "subsonic");
  expect_error(replaced(kWing, "SPLINE2,100,101,101,108", "SPLINE2,100,101,101,109"), "not a range of CAERO1 101");
  expect_error(replaced(kWing, "CMASS2,14,0.3,5,5", "CMASS2,14,0.3,5,5,4,5"), "between two DOFs");
  // issue 19 item 3: SPLINE2 on one grid was "success" (divergence at 149.8)
  expect_error(replaced(kWing, "SET1,100,1,THRU,5", "SET1,100,3"),
               "SPLINE2 100 field 6 (SETG): SET1 100 has 1 grid: a beam spline needs at least 2 grids");
}

TEST(NastranSolve, LmodesBeyondTheEigrCountIsComputedAsMscDoes) {
  const DeckResult r = run_text(replaced(kWing, "PARAM,LMODES,4", "PARAM,LMODES,8"));
  EXPECT_EQ(r.subcases[0].mode_table.size(), 8u);
  EXPECT_EQ(r.subcases[0].flutter[0].result.branches.size(), 8u);
  bool noted = false;
  for (const auto& n : r.notes) noted = noted || n.text.find("LMODES") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(NastranSolve, KeAndPkAgreeAtTheCrossing) {
  // K/KE and PK coincide where g = 0 (seed Sec. 5.2): the KE crossing on the same k list.
  const DeckResult pk = run_text(kWing);
  std::string ke = replaced(kWing, "FLUTTER,30,PK,1,2,3", "FLUTTER,30,KE,1,2,4");
  ke = replaced(ke, "FLFACT,3,20.,THRU,200.,37", "FLFACT,3,20.,THRU,200.,37\nFLFACT,4,1.0,THRU,0.05,96");
  const DeckResult k = run_text(ke);
  double v_pk = 0.0, v_ke = 0.0;
  for (const auto& x : pk.subcases[0].flutter[0].result.crossings)
    if (x.kind == brace::aeroelastic::FlutterCrossing::Kind::kFlutter && (v_pk == 0.0 || x.velocity < v_pk))
      v_pk = x.velocity;
  for (const auto& x : k.subcases[0].flutter[0].result.crossings)
    if (x.kind == brace::aeroelastic::FlutterCrossing::Kind::kFlutter && (v_ke == 0.0 || x.velocity < v_ke))
      v_ke = x.velocity;
  std::printf("flutter: PK %.10g m/s, KE %.10g m/s\n", v_pk, v_ke);
  ASSERT_GT(v_pk, 0.0);
  ASSERT_GT(v_ke, 0.0);
  // both interpolate linearly between points 5 m/s (PK) and 0.01 in k (KE) apart
  EXPECT_NEAR(v_ke / v_pk, 1.0, 5e-3);
}

}  // namespace

namespace {

TEST(NastranTranslate, PbeamNsmCentreOfGravityWithStructuralMass) {
  // Uniform CBEAM, RHO > 0 and an NSM at M1 = 0.2 (element y): the section's centre of gravity
  // is NSM M1 / (rho A + NSM), and its inertia about it follows by the parallel-axis theorem
  // from rho (I1 + I2) + NSI + NSM M1^2 about the axis (QRG PBEAM: NSI about the NSM centre).
  const char* deck = R"(SOL 103
CEND
METHOD = 1
BEGIN BULK
GRID,1,,0.,0.,0.
GRID,2,,0.,2.,0.
CBEAM,1,1,1,2,0.,0.,1.
PBEAM,1,1,0.01,1.E-5,2.E-5,,3.E-5,4.0,+P1
+P1,,,,,,,,,+P2
+P2,YESA,1.0,,,,,,,+P3
+P3,0.,0.,,,0.5,0.5,,,+P4
+P4,0.2,0.,0.2,0.
MAT1,1,70.E9,27.E9,,2700.
PARAM,COUPMASS,1
EIGRL,1,,,4
ENDDATA
)";
  const Deck d = read_deck_string(deck, {}, "pbeam.bdf");
  std::vector<Note> notes;
  const TranslatedStructure t = translate_structure(d, {}, notes);
  ASSERT_EQ(t.model.beams.size(), 1u);
  const auto& q = t.model.beams[0].properties;
  const double ms = 2700.0 * 0.01, mn = 4.0, m = ms + mn;
  const double cy = mn * 0.2 / m;
  const double about_axis = 2700.0 * (1e-5 + 2e-5) + 0.5 + mn * 0.2 * 0.2;
  EXPECT_NEAR(q.mass(0.5), m, 1e-12 * m);
  EXPECT_NEAR(q.cg_y(0.5), cy, 1e-14);
  EXPECT_NEAR(q.cg_z(0.5), 0.0, 1e-14);
  EXPECT_NEAR(q.mass_inertia_cg(0.5), about_axis - m * cy * cy, 1e-12);
  std::printf("cg_y %.10g m, I_cg %.10g kg m\n", q.cg_y(0.5), q.mass_inertia_cg(0.5));
}

}  // namespace
