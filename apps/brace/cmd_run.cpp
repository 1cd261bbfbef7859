// `brace run [MODEL.yaml]`: the main job. Without a model: the strut-braced wing reference
// analysis on the built-in aircraft (trim, buckling margin, modes and flutter with and without
// the compressive force; cmd_sbw.cpp). With a model: every structural analysis it asks for
// (static, buckling, modes with and without the preload of K - P Kg) and its VLM conditions;
// prints a report and writes a results folder.
#include <fmt/core.h>

#include <filesystem>
#include <iostream>

#include <yaml-cpp/yaml.h>

#include "brace/core/error.hpp"
#include "brace/core/timing.hpp"
#include "brace/io/results/results.hpp"
#include "brace/io/units.hpp"
#include "brace/io/yaml/model_run.hpp"
#if __has_include("brace/io/yaml/sbw_yaml.hpp")
#include "brace/io/yaml/sbw_yaml.hpp"
#define BRACE_RUN_HAS_SBW_YAML 1
#endif
#include "brace/io/results/structure_results.hpp"
#include "cli_common.hpp"

namespace brace::cli {

namespace {
class Steps {
 public:
  explicit Steps(int n) : n_(n) {}
  void start(const std::string& what) {
    t0_ = SteadyClock::now();
    std::cerr << fmt::format("[{}/{}] {} ...", ++i_, n_, what) << std::flush;
  }
  void done() { done(seconds_since(t0_)); }
  void done(double s) { std::cerr << fmt::format(" {:.3f} s\n", s); }

 private:
  int n_, i_ = 0;
  SteadyClock::time_point t0_;
};

// A strut-braced-wing configuration file (io/yaml/sbw_yaml.hpp) rather than a structural model: its
// top level has the configuration's keys and none of a model's (nodes, members, ...).
bool is_sbw_file(const std::string& path) {
  try {
    const YAML::Node root = YAML::LoadFile(path);
    if (!root.IsMap() || root["nodes"] || root["brace"]) return false;
    for (const char* k : {"base", "wing", "strut", "fuselage", "aircraft"})
      if (root[k]) return true;
  } catch (const YAML::Exception&) {
    return false;  // the structural reader reports the syntax error with its location
  }
  return false;
}

}  // namespace

void register_run(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand("run", "run the analyses of a model (default: the built-in reference case)");
  auto model = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("brace-results");
  sub->add_option(
         "model", *model,
         "model file (YAML): a structural model, or a strut-braced-wing configuration (keys base, wing, strut, "
         "... of docs/studies.md: the reference analysis on that aircraft); omitted: the strut-braced wing "
         "reference analysis on the built-in aircraft (seed Table 2.1; the same as brace sbw -o DIR)")
      ->check(CLI::ExistingFile);
  sub->add_option("-o,--output", *out, "results folder (created if needed)");
  auto target = std::make_shared<std::string>();
  sub->add_option("--strut-force-target", *target,
                  "strut-braced wing: trim with this 1 g strut force (e.g. '215387 lbf'; a bare number is N) "
                  "instead of the slack load factor; the implied slack load factor is reported");
  sub->callback([model, out, target, &exit_code] {
    check_output_folder(*out, "brace run");  // before any computation (issue 19 item 5)
    // Beside the seed's procedure (slack load factor 0.8), the trim with the seed's P_s = 215,387
    // lbf, the MDO's design strut force (ERRATA; decision 1 of the strut-braced wing issue).
    sbw::ReferenceOptions ro;
    ro.strut_force_variant = 215387.0 * sbw::kPoundForce;
    auto with_target = [&](sbw::SbwConfiguration c) {
      if (!target->empty())
        c.strut_force_target =
            io::parse_quantity(*target, io::Dimension::kForce, brace::SourceLocation{"", 0, 0, "--strut-force-target"});
      return c;
    };
    if (model->empty()) {
      // The main job: the strut-braced wing reference analysis on the built-in aircraft.
      exit_code = run_sbw_reference(with_target(sbw::SbwConfiguration::seed_reference()), ro, *out, true);
      return;
    }
#ifdef BRACE_RUN_HAS_SBW_YAML
    if (is_sbw_file(*model)) {
      // the reference analysis of issue "the strut-braced wing" on this aircraft
      exit_code = run_sbw_reference(with_target(io::read_sbw_yaml_file(*model)), ro, *out, true, *model);
      return;
    }
#endif
    if (!target->empty())
      throw ArgumentError("brace run: --strut-force-target applies to a strut-braced wing, not to '" + *model + "'");
    const io::StructureInput in = load_model(*model);
    const io::AeroInput aero_in = load_aero(*model);
    std::cout << fmt::format("brace run: {}\n  model: {}\n", in.name.empty() ? "(unnamed)" : in.name, in.source);
    Steps steps(io::model_run_stages(in) + (aero_in.present ? 1 : 0));
    const io::ModelRunResult run = io::run_model(in, [&](const std::string& stage, std::optional<double> seconds) {
      if (seconds)
        steps.done(*seconds);
      else
        steps.start(stage);
    });
    const structure::AssembledModel& am = *run.model;
    std::cout << fmt::format("  {} nodes, {} beam elements in {} members, {} free DOFs\n", in.model.nodes.size(),
                             in.model.beams.size(), in.members.size(), am.n_free());
    nlohmann::json results{{"model", in.name}, {"source", in.source}};
    int worst = kExitSuccess;
    auto note = [&](Status s) { worst = std::max(worst, exit_code_of(s)); };
    std::filesystem::create_directories(*out);
    std::vector<std::string> written;
    auto write_csv = [&](const io::CsvWriter& w, const std::string& name) {
      w.write(std::filesystem::path(*out) / name);
      written.push_back(name);
    };
    if (in.static_analysis) {
      nlohmann::json js = nlohmann::json::array();
      for (const auto& [name, r] : run.statics) {
        note(r.status);
        std::cout << fmt::format("\nstatic, load case '{}': {}\n", name, to_string(r.status));
        if (r.status != Status::kSuccess) {
          std::cout << "  " << r.message << "\n";
          continue;
        }
        double umax = 0.0;
        int nmax = 0;
        for (std::size_t n = 0; n < am.model().nodes.size(); ++n) {
          const double u = r.displacement.segment<3>(6 * n).norm();
          if (u > umax) umax = u, nmax = am.model().nodes[n].id.value;
        }
        std::cout << fmt::format("  largest displacement {:.4g} m at node {}\n", umax, nmax);
        std::cout << "  member axial forces (tension +):\n";
        for (const auto& m : in.members) {
          double lo = 1e300, hi = -1e300;
          for (auto id : m.elements) {
            const double f = r.axial_force[am.model().beam_index(id, "member")];
            lo = std::min(lo, f), hi = std::max(hi, f);
          }
          std::cout << fmt::format("    {:<16} {:>13.6g} N .. {:>13.6g} N\n", m.name, lo, hi);
        }
        js.push_back(io::static_to_json(am, name, r));
        write_csv(io::displacements_csv(am, r), "displacements_" + file_safe(name) + ".csv");
        write_csv(io::element_forces_csv(am, r), "element_forces_" + file_safe(name) + ".csv");
      }
      results["static"] = js;
    }
    if (run.buckling) {
      const auto& r = *run.buckling;
      note(r.status);
      std::cout << fmt::format("\nbuckling under '{}': {}\n", in.buckling->load_case, to_string(r.status));
      if (!r.message.empty()) std::cout << "  " << r.message << "\n";
      for (std::size_t i = 0; i < r.load_factors.size(); ++i)
        std::cout << fmt::format("  mode {}: load factor {:.8g} ({} iterations)\n", i + 1, r.load_factors[i],
                                 r.history[i].size());
      results["buckling"] = io::buckling_to_json(in.buckling->load_case, r, in.buckling->options);
    }
    if (run.modes) {
      const auto& r0 = *run.modes;
      note(r0.status);
      results["modes"] = io::modes_to_json(am, r0, run.modes_options, false);
      write_csv(io::modes_csv(r0), "modes.csv");
      std::cout << fmt::format("\nmodes ({}): {}\n", r0.method, to_string(r0.status));
      if (!r0.message.empty()) std::cout << "  " << r0.message << "\n";
      if (run.modes_preloaded) {
        const auto& r1 = *run.modes_preloaded;
        note(r1.status);
        results["modes_preloaded"] = io::modes_to_json(am, r1, in.modes->options, false);
        write_csv(io::modes_csv(r1), "modes_preloaded.csv");
        std::cout << fmt::format("  mode   f [Hz] no preload   f [Hz] with K - P Kg ('{}' x {})   change\n",
                                 in.modes->options.preload_case, in.modes->options.preload_factor);
        for (Eigen::Index i = 0; i < std::min(r0.frequency_hz.size(), r1.frequency_hz.size()); ++i)
          std::cout << fmt::format("  {:>4}   {:>16.6f}   {:>32.6f}   {:+.3f} %\n", i + 1, r0.frequency_hz[i],
                                   r1.frequency_hz[i], 100.0 * (r1.frequency_hz[i] / r0.frequency_hz[i] - 1.0));
        if (!r1.message.empty()) std::cout << "  " << r1.message << "\n";
      } else {
        for (Eigen::Index i = 0; i < r0.frequency_hz.size(); ++i)
          std::cout << fmt::format("  mode {:>3}: {:.6f} Hz{}\n", i + 1, r0.frequency_hz[i],
                                   r0.rigid_body[i] ? " (rigid body)" : "");
      }
    }
    if (aero_in.present) {
      steps.start("steady aerodynamics (vortex lattice)");
      std::cout << "\n";
      nlohmann::json jv;
      const int code = run_vlm(aero_in, *out, true, jv, written);
      steps.done();
      worst = std::max(worst, code);
      results["vlm"] = jv;
    }
    write_results_folder(*out, "results.json", results, written, *model);
    exit_code = worst;
  });
}

}  // namespace brace::cli
