// Change detector (not verification): the built-in strut-braced wing frame's static, buckling,
// modal and VLM numbers against tests/regression/sbw_frame_golden.json. Run with --update to
// rewrite the golden file after an intended change.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "brace/aero/vortex_lattice.hpp"
#include "brace/io/yaml/aero_yaml.hpp"
#include "brace/io/yaml/structure_yaml.hpp"
#include "brace/structure/eigen_analysis.hpp"
#include "brace/structure/static_analysis.hpp"

using namespace brace;

namespace {
bool g_update = false;
const char* kModel = BRACE_SOURCE_DIR "/examples/strut_braced_wing_frame.yaml";
const char* kGolden = BRACE_SOURCE_DIR "/tests/regression/sbw_frame_golden.json";

nlohmann::json compute() {
  const io::StructureInput in = io::read_structure_yaml_file(kModel);
  const structure::AssembledModel am(in.model);
  nlohmann::json j;
  const auto st = structure::solve_static(am, am.model().load_case("1g lift"));
  j["strut_axial_force_n"] = st.axial_force[am.model().beam_index({401}, "")];
  j["wing_root_axial_force_n"] = st.axial_force[am.model().beam_index({101}, "")];
  j["tip_deflection_m"] = st.displacement[6 * am.model().node_index({3}, "") + 2];
  const auto b = structure::solve_buckling(am, am.model().load_case("1g lift"), in.buckling->options);
  j["buckling_load_factors"] = b.load_factors;
  auto o = in.modes->options;
  const auto m1 = structure::solve_modes(am, o);
  o.preload_case.clear();
  const auto m0 = structure::solve_modes(am, o);
  j["frequencies_hz"] = std::vector<double>(m0.frequency_hz.data(), m0.frequency_hz.data() + m0.frequency_hz.size());
  j["frequencies_preloaded_hz"] = std::vector<double>(m1.frequency_hz.data(), m1.frequency_hz.data() + m1.frequency_hz.size());
  const io::AeroInput a = io::read_aero_yaml_file(kModel);
  aero::VlmOptions vo = a.vlm;
  vo.mach = a.conditions[0].mach;
  const aero::VortexLattice vlm(io::build_mesh(a), vo);
  const auto s = vlm.solve(a.conditions[0].condition, *a.reference);
  j["CL"] = s.CL;
  j["CDi"] = s.CD_trefftz;
  j["Cm"] = s.Cm;
  return j;
}

void expect_close(const nlohmann::json& got, const nlohmann::json& want, const std::string& key) {
  if (want.is_array()) {
    ASSERT_EQ(got.size(), want.size()) << key;
    for (std::size_t i = 0; i < want.size(); ++i) expect_close(got[i], want[i], key + "[" + std::to_string(i) + "]");
    return;
  }
  const double g = got.get<double>(), w = want.get<double>();
  EXPECT_NEAR(g, w, 1e-9 * std::max(1.0, std::abs(w))) << key << " moved (change detector)";
}
}  // namespace

TEST(Regression, StrutBracedWingFrame) {
  const nlohmann::json got = compute();
  if (g_update) {
    std::ofstream(kGolden) << got.dump(2) << "\n";
    GTEST_SKIP() << "golden file rewritten";
  }
  std::ifstream f(kGolden);
  ASSERT_TRUE(f.good()) << "missing " << kGolden << " (run with --update)";
  const nlohmann::json want = nlohmann::json::parse(f);
  for (auto it = want.begin(); it != want.end(); ++it) expect_close(got.at(it.key()), it.value(), it.key());
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i) g_update = g_update || std::strcmp(argv[i], "--update") == 0;
  return RUN_ALL_TESTS();
}
