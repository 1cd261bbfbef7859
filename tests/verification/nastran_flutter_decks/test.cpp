// The beam-model flutter decks of ../shared/reference/nastran run by `brace nastran` (read,
// translated, solved with the classic doublet lattice) against the numbers NASTRAN printed
// (each case's expected.json, copied from the .f06 / .out; crossings interpolated linearly in g
// between printed rows, as ours are between our rows).
//
// Tolerances are those of the issue (modal frequencies 0.1 %, flutter velocity 1 %, flutter
// frequency 2 %): the printed digits (5-8 significant) are far finer, so the tolerance is the
// agreement claimed between two doublet-lattice implementations, not the printing.
//
// Sources (see each case README in ../shared/reference/nastran):
//  - ha145e_msc_ke: MSC Nastran 2020 SOL 145 KE, pyNastran models/aero/pt145.f06;
//  - ha145e_n95_pk: COSMIC NASTRAN-95 rigid format 10 PK (d10023a), archived output;
//  - ha145e_n95_ke / _k: the nastran95_x86_64_2016 re-run (cross_check_outputs; the archived
//    output has no clean crossing, ERRATA.md);
//  - bah_plane_pk: MSC.Nastran 2005 SOL 145 PK, the printed output ran subcase 2 (ERRATA.md: we
//    enable it in a copy of the deck); modes 9-10 of that run are residual vectors (MSC
//    augmentation), not eigenvectors, and are not compared;
//  - two_mode_flutter: MSC.Nastran 2005 PKNL and the Simcenter Nastran 2412 re-run
//    (cross_check_outputs); the two NASTRAN runs differ by 6.6 % in the crossing frequency.
//    The deck as given (FLFACT Mach 0.5) is compared with Simcenter 2412; MSC 2005's whole
//    table is what the Mach 0.4 aerodynamics give (the diagnosis in
//    docs/verification/nastran-decks.md), so a copy with FLFACT Mach 0.4 is compared with it.
//
// The two_mode_flutter comparisons interpolate Q(k) for PKNL as NASTRAN does, by its PK "linear
// spline" (generalized_forces.hpp, GafInterpolation::kBeamSpline; DeckRunOptions's default is
// piecewise linear, also printed and compared).
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>

#include "brace/io/nastran/reader.hpp"
#include "brace/io/nastran/solve.hpp"
#include "support/nastran_reference.hpp"
#include "support/verification_record.hpp"

namespace {

namespace fs = std::filesystem;
using namespace brace::io::nastran;
using DeckAerodynamics = brace::aero::UnsteadyMethod;

fs::path reference_dir() { return brace::test_support::nastran_reference_dir(); }

nlohmann::json expected(const std::string& folder) {
  std::ifstream in(reference_dir() / folder / "expected.json");
  return nlohmann::json::parse(in);
}

#define REQUIRE_CASE(folder) BRACE_REQUIRE_NASTRAN_CASE(folder)

// The lowest-velocity flutter crossing of all flutter cases of a result.
struct Crossing {
  double velocity = 0.0, frequency_hz = 0.0;
  int mode = 0;
  bool found = false;
};
Crossing first_flutter(const DeckResult& r, int subcase = -1) {
  Crossing c;
  for (const auto& s : r.subcases) {
    if (subcase >= 0 && s.request.id != subcase) continue;
    for (const auto& f : s.flutter)
      for (const auto& x : f.result.crossings) {
        if (x.kind != brace::aeroelastic::FlutterCrossing::Kind::kFlutter) continue;
        const double v = x.velocity / f.vref;
        if (!c.found || v < c.velocity) {
          c = {v, x.frequency_hz, f.result.branches[x.branch].mode + 1, true};
        }
      }
  }
  return c;
}

// Frequencies of the modes NASTRAN used against ours (1-based mode numbers first..last).
void expect_modes(const DeckResult& r, const nlohmann::json& modes_used, int first, int last, const char* label) {
  const auto& cols = modes_used["columns"];
  int col_mode = -1, col_f = -1;
  for (int i = 0; i < static_cast<int>(cols.size()); ++i) {
    if (cols[i] == "mode") col_mode = i;
    if (cols[i] == "frequency_hz") col_f = i;
  }
  ASSERT_GE(col_f, 0);
  const auto& table = r.subcases.front().mode_table;
  for (const auto& row : modes_used["rows"]) {
    const int mode = static_cast<int>(row[col_mode].get<double>());
    if (mode < first || mode > last) continue;
    ASSERT_LE(mode, static_cast<int>(table.size()));
    const double nastran = row[col_f].get<double>();
    const double ours = table[mode - 1].frequency_hz;
    std::printf("%s mode %d: brace %.10g Hz, NASTRAN %.7g Hz, ratio %.6f\n", label, mode, ours, nastran,
                ours / nastran);
    EXPECT_NEAR(ours / nastran, 1.0, 1e-3) << label << " mode " << mode;
    brace::verification::record("nastran_flutter_decks", std::string(label) + " mode " + std::to_string(mode),
                                std::string("NASTRAN printed eigenvalues (shared/reference/nastran, ") + label + ")",
                                nastran, ours, brace::verification::relative(1e-3), "Hz");
  }
}

void expect_crossing(const Crossing& c, double v_ref, double f_ref, const char* label) {
  ASSERT_TRUE(c.found) << label << ": no flutter crossing";
  std::printf("%s flutter: brace V = %.10g, f = %.10g Hz (mode %d); NASTRAN V = %.7g, f = %.7g Hz; ratios %.5f %.5f\n",
              label, c.velocity, c.frequency_hz, c.mode, v_ref, f_ref, c.velocity / v_ref, c.frequency_hz / f_ref);
  EXPECT_NEAR(c.velocity / v_ref, 1.0, 0.01) << label;
  EXPECT_NEAR(c.frequency_hz / f_ref, 1.0, 0.02) << label;
  const std::string src = std::string("NASTRAN printed flutter summary, interpolated at g = 0 (") + label + ")";
  brace::verification::record("nastran_flutter_decks", std::string(label) + " flutter velocity", src, v_ref, c.velocity,
                              brace::verification::relative(0.01), "deck units");
  brace::verification::record("nastran_flutter_decks", std::string(label) + " flutter frequency", src, f_ref,
                              c.frequency_hz, brace::verification::relative(0.02), "Hz");
}

// A flutter_headline: {"rule", "crossings": [...]} for the main output, a bare list for a
// cross-check output.
const nlohmann::json& at_g_zero(const nlohmann::json& headline) {
  return headline.is_array() ? headline[0]["at_g_zero"] : headline["crossings"][0]["at_g_zero"];
}

DeckResult run(const fs::path& deck, DeckAerodynamics aero = DeckAerodynamics::kDlm,
               brace::aeroelastic::GafInterpolation interpolation = brace::aeroelastic::GafInterpolation::kLinear) {
  DeckRunOptions o;
  o.aerodynamics = aero;
  o.pk_interpolation = interpolation;
  return run_deck(read_deck_file(deck), o);
}

TEST(NastranFlutterDecks, Ha145eMscKe) {
  REQUIRE_CASE("ha145e_msc_ke");
  const auto e = expected("ha145e_msc_ke");
  const DeckResult r = run(reference_dir() / "ha145e_msc_ke" / "pt145.bdf");
  expect_modes(r, e["real_eigenvalues"]["modes_used"], 1, 3, "ha145e_msc_ke");
  const auto& g0 = at_g_zero(e["flutter_headline"]);
  expect_crossing(first_flutter(r), g0["velocity"], g0["frequency_hz"], "ha145e_msc_ke KE");
}

TEST(NastranFlutterDecks, Ha145eN95Pk) {
  REQUIRE_CASE("ha145e_n95_pk");
  const auto e = expected("ha145e_n95_pk");
  const DeckResult r = run(reference_dir() / "ha145e_n95_pk" / "d10023a.inp");
  expect_modes(r, e["real_eigenvalues"]["modes_used"], 1, 3, "ha145e_n95_pk");
  const auto& g0 = at_g_zero(e["flutter_headline"]);
  expect_crossing(first_flutter(r), g0["velocity"], g0["frequency_hz"], "ha145e_n95_pk PK");
}

TEST(NastranFlutterDecks, Ha145eN95KeAndKAgainstThe2016Rerun) {
  for (const auto& [folder, deck] :
       {std::pair{"ha145e_n95_ke", "d10021a.inp"}, std::pair{"ha145e_n95_k", "d10022a.inp"}}) {
    if (!fs::exists(reference_dir() / folder)) GTEST_SKIP() << folder << " is not on this machine";
    const auto e = expected(folder);
    const DeckResult r = run(reference_dir() / folder / deck);
    const auto& rerun = e["cross_check_outputs"][0];
    ASSERT_EQ(rerun["label"], "nastran95_x86_64_2016");
    const auto& g0 = at_g_zero(rerun["flutter_headline"]);
    expect_crossing(first_flutter(r), g0["velocity"], g0["frequency_hz"], folder);
  }
}

TEST(NastranFlutterDecks, BahPlaneSubcase2FreeFreePk) {
  REQUIRE_CASE("bah_plane_pk");
  const fs::path dir = reference_dir() / "bah_plane_pk";
  std::ifstream in(dir / "bah_plane.bdf");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  // ERRATA.md: the printed output ran subcase 2, commented out in the committed deck.
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"$SUBCASE 2", "SUBCASE 2"},
                                 std::pair<std::string, std::string>{"$  FMETHOD = 502", "  FMETHOD = 502"}}) {
    const auto pos = text.find(from);
    ASSERT_NE(pos, std::string::npos) << from;
    text.replace(pos, from.size(), to);
  }
  const Deck deck = read_deck_string(text, {}, (dir / "bah_plane_subcase2.bdf").string(), dir);
  const DeckResult r = run_deck(deck);
  const auto e = expected("bah_plane_pk");
  // modes 1-2: rigid body; 3-8 elastic eigenvectors; 9-10 residual vectors in MSC's run
  expect_modes(r, e["real_eigenvalues"]["modes_used"], 3, 8, "bah_plane");
  for (int m = 0; m < 2; ++m) {
    std::printf("bah_plane rigid mode %d: %.3g Hz\n", m + 1, r.subcases.front().mode_table[m].frequency_hz);
    EXPECT_TRUE(r.subcases.front().mode_table[m].rigid_body);
  }
  const auto& g0 = at_g_zero(e["flutter_headline"]);
  expect_crossing(first_flutter(r, 2), g0["velocity"], g0["frequency_hz"], "bah_plane subcase 2 PK");
}

// A copy of the two_mode_flutter deck in a fresh folder of the temporary directory, with every
// entry of the FLFACT 52 Mach list (large-field text, 93 fields "              .5") set to
// `mach_field` (16 columns).
fs::path two_mode_copy(const std::string& tag, const std::string& mach_field) {
  const fs::path src = reference_dir() / "two_mode_flutter";
  const fs::path dir = fs::temp_directory_path() / ("brace_two_mode_flutter_" + tag + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const char* f : {"0012_flutter.bdf", "aero_cards.inc", "flutter_cards.inc", "rigid_modes.inc", "geom.inc"}) {
    std::ifstream in(src / f);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    if (std::string(f) == "flutter_cards.inc") {
      const auto a = text.find("FLFACT*               52");
      const auto b = text.find("FLFACT*               53");
      EXPECT_NE(a, std::string::npos);
      EXPECT_NE(b, std::string::npos);
      std::string block = text.substr(a, b - a);
      const std::string from = "              .5";
      int n = 0;
      for (auto pos = block.find(from, 24); pos != std::string::npos; pos = block.find(from, pos + 16), ++n)
        block.replace(pos, from.size(), mach_field);
      EXPECT_EQ(n, 93) << "Mach fields replaced";
      text.replace(a, b - a, block);
    }
    std::ofstream(dir / f) << text;
  }
  return dir / "0012_flutter.bdf";
}

// Row 1 of a printed POINT table (velocity 152.383, density ratio 0.0179) as p = Re + i Im.
std::complex<double> printed_row1_eigenvalue(const nlohmann::json& table) {
  const auto& cols = table["columns"];
  int re = -1, im = -1;
  for (int i = 0; i < static_cast<int>(cols.size()); ++i) {
    if (cols[i] == "eig_real") re = i;
    if (cols[i] == "eig_imag") im = i;
  }
  EXPECT_GE(re, 0);
  EXPECT_GE(im, 0);
  return {table["rows"][0][re].get<double>(), table["rows"][0][im].get<double>()};
}

// brace's first-row root nearest to p (the two branches are 17 and 66 rad/s apart), with the
// structural frequency of its mode [rad/s] and its modal vector scaled to a largest entry 1.
struct Row1 {
  std::complex<double> p;
  double omega = 0.0;
  Eigen::VectorXcd shape;
};
Row1 brace_row1(const DeckResult& r, std::complex<double> near) {
  Row1 out;
  double best = 1e300;
  const auto& f = r.subcases.front().flutter.front();
  for (const auto& b : f.result.branches) {
    const auto& pt = b.points.front();
    if (std::abs(pt.p - near) < best) {
      best = std::abs(pt.p - near);
      out.p = pt.p;
      out.omega = 2.0 * std::numbers::pi * r.subcases.front().mode_table[b.mode].frequency_hz;
      Eigen::Index i = 0;
      pt.shape.cwiseAbs().maxCoeff(&i);
      out.shape = pt.shape / pt.shape[i];
    }
  }
  return out;
}

TEST(NastranFlutterDecks, TwoModeFlutterPlatePknlAgainstSimcenter2412) {
  // (i) The deck as given (FLFACT Mach 0.5) against the Simcenter Nastran 2412 re-run of it.
  REQUIRE_CASE("two_mode_flutter");
  const auto e = expected("two_mode_flutter");
  const DeckResult r = run(reference_dir() / "two_mode_flutter" / "0012_flutter.bdf", DeckAerodynamics::kDlm,
                           brace::aeroelastic::GafInterpolation::kBeamSpline);
  EXPECT_EQ(r.pk_interpolation, brace::aeroelastic::GafInterpolation::kBeamSpline);
  expect_modes(r, e["real_eigenvalues"]["modes_used"], 1, 2, "two_mode_flutter");
  const Crossing c = first_flutter(r);
  ASSERT_TRUE(c.found);
  const auto& msc = at_g_zero(e["flutter_headline"]);
  const auto& sim = at_g_zero(e["cross_check_outputs"][0]["flutter_headline"]);
  std::printf("two_mode_flutter: MSC 2005 V = %.7g f = %.7g; Simcenter 2412 V = %.7g f = %.7g\n",
              msc["velocity"].get<double>(), msc["frequency_hz"].get<double>(), sim["velocity"].get<double>(),
              sim["frequency_hz"].get<double>());
  expect_crossing(c, sim["velocity"], sim["frequency_hz"], "two_mode_flutter PKNL Mach 0.5 vs Simcenter 2412");
  // For the record: the same deck with Q(k) piecewise linear in k (brace's interpolation
  // before it followed NASTRAN's spline), and MSC 2005 against the deck as given.
  DeckRunOptions lin;
  lin.pk_interpolation = brace::aeroelastic::GafInterpolation::kLinear;
  const Crossing cl =
      first_flutter(run_deck(read_deck_file(reference_dir() / "two_mode_flutter" / "0012_flutter.bdf"), lin));
  ASSERT_TRUE(cl.found);
  std::printf(
      "two_mode_flutter Mach 0.5, Q(k) piecewise linear: V = %.10g f = %.10g Hz (ratios to Simcenter %.5f %.5f)\n",
      cl.velocity, cl.frequency_hz, cl.velocity / sim["velocity"].get<double>(),
      cl.frequency_hz / sim["frequency_hz"].get<double>());
  std::printf(
      "two_mode_flutter Mach 0.5 (spline) vs MSC 2005: ratios V %.5f f %.5f (MSC 2005 ran Mach 0.4: next test)\n",
      c.velocity / msc["velocity"].get<double>(), c.frequency_hz / msc["frequency_hz"].get<double>());
  brace::verification::record("nastran_flutter_decks", "two_mode_flutter Mach 0.5 flutter frequency, Q(k) linear in k",
                              "Simcenter Nastran 2412 PKNL printed output (two_mode_flutter cross_check_outputs)",
                              sim["frequency_hz"].get<double>(), cl.frequency_hz, brace::verification::reported(),
                              "Hz");
}

TEST(NastranFlutterDecks, TwoModeFlutterMsc2005IsTheMach04Aerodynamics) {
  // (ii) A diagnosis, not a fit. The deck asks FLFACT Mach 0.5 (MKAERO1 Machs 0.001 ... 0.5),
  // yet MSC.Nastran 2005's whole V-g table is what the Mach 0.4 aerodynamics give:
  //  - the printed row-1 eigenvectors of its f06 (pyNastran models/aero/2_mode_flutter/
  //    0012_flutter.f06, not copied into expected.json) are [1, -3.81052E-03 - 6.17235E-04 i]
  //    (POINT 1) and [-2.23484E-02 - 1.15277E-03 i, 1] (POINT 2); brace at Mach 0.4 gives
  //    [1, -3.803e-3 - 6.13e-4 i] and [-2.232e-2 - 1.21e-3 i, 1], at Mach 0.5 [1, -3.98e-3 -
  //    5.84e-4 i] and [-2.300e-2 - 7.0e-4 i, 1] (printed below; not asserted: expected.json
  //    holds the V-g tables but not the eigenvector print);
  //  - the row-1 eigenvalues (in expected.json) are matched at Mach 0.4, while Simcenter 2412's
  //    (the same deck) are matched at Mach 0.5 (asserted below);
  //  - the rms mismatch of brace(M) - brace(0.5) against MSC 2005 - Simcenter 2412 over rows
  //    1-54 has a sharp minimum at M = 0.400 (docs/verification/nastran-decks.md).
  // Why MSC 2005 used Mach 0.4 is not known (the exact deck of that run is not in the
  // repository). The copy below changes only the FLFACT 52 Mach list, to 0.4.
  REQUIRE_CASE("two_mode_flutter");
  const auto e = expected("two_mode_flutter");
  const fs::path deck = two_mode_copy("mach04", "              .4");
  const DeckResult r04 = run(deck, DeckAerodynamics::kDlm, brace::aeroelastic::GafInterpolation::kBeamSpline);
  fs::remove_all(deck.parent_path());
  ASSERT_FALSE(r04.subcases.empty());
  ASSERT_FALSE(r04.subcases.front().flutter.empty());
  EXPECT_DOUBLE_EQ(r04.subcases.front().flutter.front().mach, 0.4);
  const Crossing c = first_flutter(r04);
  const auto& msc = at_g_zero(e["flutter_headline"]);
  std::printf(
      "two_mode_flutter DIAGNOSIS (not a fit): MSC 2005's table is reproduced by the Mach 0.4 aerodynamics "
      "(its row-1 eigenvectors [1, -3.81052e-3 - 6.17235e-4 i], [-2.23484e-2 - 1.15277e-3 i, 1] are Mach "
      "0.4's); the deck copy runs FLFACT Mach 0.4 against MSC 2005\n");
  expect_crossing(c, msc["velocity"], msc["frequency_hz"], "two_mode_flutter PKNL Mach 0.4 vs MSC 2005");

  // Row 1 (V 152.383, density ratio 0.0179, k 0.0564 and 0.2167) of both printed POINT
  // tables. The printed 6 digits are not the limit: two doublet-lattice codes agree on the
  // aerodynamic part of a root to about 1 % (brace vs Simcenter 2412 on this row at Mach 0.5:
  // 0.5 % and 1.0 % in Re p, 0.2 % and 0.1 % in Im p - omega_i). The tolerance, 3 % of Re p
  // and of the aerodynamic shift Im p - omega_i (omega_i the structural frequency, MSC's
  // printed one for MSC, brace's for brace), separates the two Machs: brace's Mach 0.5 row is
  // 19 % off MSC 2005 in POINT 2's Re p and 4.2 % in POINT 1's shift.
  const DeckResult r05 = run(reference_dir() / "two_mode_flutter" / "0012_flutter.bdf", DeckAerodynamics::kDlm,
                             brace::aeroelastic::GafInterpolation::kBeamSpline);
  const auto& printed = e["flutter"]["tables_as_printed"];
  const auto& sim_printed = e["cross_check_outputs"][0]["flutter_tables_as_printed"];
  const auto& modes = e["real_eigenvalues"]["modes_used"]["rows"];  // [mode, f, m, k, lambda, rad/s, order]
  for (int point = 0; point < 2; ++point) {
    const std::complex<double> p_msc = printed_row1_eigenvalue(printed[point]);
    const double omega_msc = modes[point][5].get<double>();
    const Row1 b04 = brace_row1(r04, p_msc), b05 = brace_row1(r05, p_msc);
    const std::complex<double> p_sim = printed_row1_eigenvalue(sim_printed[point]);
    std::printf(
        "two_mode_flutter row 1 POINT %d: MSC 2005 p = %.6g %+.6gi; brace Mach 0.4 p = %.10g %+.10gi, "
        "vector [%.5g%+.5gi, %.5g%+.5gi]; brace Mach 0.5 p = %.10g %+.10gi, vector [%.5g%+.5gi, %.5g%+.5gi]; "
        "Simcenter 2412 (Mach 0.5) p = %.6g %+.6gi\n",
        point + 1, p_msc.real(), p_msc.imag(), b04.p.real(), b04.p.imag(), b04.shape[0].real(), b04.shape[0].imag(),
        b04.shape[1].real(), b04.shape[1].imag(), b05.p.real(), b05.p.imag(), b05.shape[0].real(), b05.shape[0].imag(),
        b05.shape[1].real(), b05.shape[1].imag(), p_sim.real(), p_sim.imag());
    const std::string label = "two_mode_flutter row 1 POINT " + std::to_string(point + 1) + " Mach 0.4 ";
    const std::string src = "MSC.Nastran 2005 PKNL printed flutter summary, row 1 (two_mode_flutter)";
    EXPECT_NEAR(b04.p.real() / p_msc.real(), 1.0, 0.03) << label;
    EXPECT_NEAR((b04.p.imag() - b04.omega) / (p_msc.imag() - omega_msc), 1.0, 0.03) << label;
    brace::verification::record("nastran_flutter_decks", label + "Re p", src, p_msc.real(), b04.p.real(),
                                brace::verification::relative(0.03), "1/s");
    brace::verification::record("nastran_flutter_decks", label + "Im p - omega", src, p_msc.imag() - omega_msc,
                                b04.p.imag() - b04.omega, brace::verification::relative(0.03), "rad/s");
    // the Mach of the printed table: 0.4 is nearer to MSC 2005 than 0.5 in both parts
    EXPECT_LT(std::abs(b04.p - p_msc), std::abs(b05.p - p_msc)) << point;
  }
}

TEST(NastranFlutterDecks, SeedDlmOnHa145eFindsTheSameFlutterMechanism) {
  REQUIRE_CASE("ha145e_msc_ke");
  const auto e = expected("ha145e_msc_ke");
  const Crossing classic = first_flutter(run(reference_dir() / "ha145e_msc_ke" / "pt145.bdf"));
  const Crossing seed = first_flutter(run(reference_dir() / "ha145e_msc_ke" / "pt145.bdf", DeckAerodynamics::kSeedDlm));
  ASSERT_TRUE(classic.found);
  ASSERT_TRUE(seed.found);
  const auto& g0 = at_g_zero(e["flutter_headline"]);
  std::printf("ha145e seed DLM: V = %.10g f = %.10g Hz (mode %d); classic V = %.10g f = %.10g; MSC V = %.7g f = %.7g\n",
              seed.velocity, seed.frequency_hz, seed.mode, classic.velocity, classic.frequency_hz,
              g0["velocity"].get<double>(), g0["frequency_hz"].get<double>());
  // The seed's method is a different quadrature of the same kernel: the same branch flutters
  // (bending-torsion coalescence of modes 1 and 2 at about 140 Hz).
  EXPECT_EQ(seed.mode, classic.mode);
}

TEST(NastranFlutterDecks, UnsupportedSolutionsAreRefusedByName) {
  const std::pair<const char*, const char*> cases[] = {
      {"freedlm", "freedlm.bdf"},
      {"aerobeam", "aerobeam.bdf"},
      {"n95_d11031a_gust_frequency_response", "d11031a.inp"},
      {"n95_t09051a_rotor_blade_k", "t09051a.inp"},
      {"freedlm_msc", "freedlm_msc.bdf"},
      {"n95_d11032a_gust_transient_response", "d11032a.inp"},
      {"n95_t09061a_turboprop_ke", "t09061a.inp"},
  };
  int ran = 0;
  for (const auto& [folder, name] : cases) {
    const fs::path dir = reference_dir() / folder;
    if (!fs::exists(dir)) continue;
    fs::path deck = dir / name;
    if (!fs::exists(deck))
      for (const auto& f : fs::directory_iterator(dir))
        if (f.path().extension() == ".bdf" || f.path().extension() == ".inp" || f.path().extension() == ".dat")
          deck = f.path();
    ReadOptions ro;
    ro.skip_unsupported = true;
    const Deck d = read_deck_file(deck, ro);
    try {
      (void)run_deck(d);
      ADD_FAILURE() << folder << ": ran a solution brace does not support";
    } catch (const brace::InputError& x) {
      std::printf("%s: %s\n", folder, x.what());
      EXPECT_NE(std::string(x.what()).find("is not supported"), std::string::npos);
      ++ran;
    }
  }
  if (ran == 0) GTEST_SKIP() << "no reference deck on this machine";
}

TEST(NastranFlutterDecks, SupersonicDeckIsRefusedAtItsFlutterCard) {
  REQUIRE_CASE("ha145z_zona51_pk_deck_only");
  ReadOptions ro;
  ro.skip_unsupported = true;
  const Deck d = read_deck_file(reference_dir() / "ha145z_zona51_pk_deck_only" / "ha145z.bdf", ro);
  try {
    (void)run_deck(d);
    ADD_FAILURE() << "a Mach 1.3 flutter request ran";
  } catch (const brace::InputErrors& x) {
    std::printf("ha145z: %s\n", x.what());
    EXPECT_NE(std::string(x.what()).find("FLUTTER 30 MACH"), std::string::npos);
    EXPECT_NE(std::string(x.what()).find("subsonic"), std::string::npos);
  }
}

}  // namespace
