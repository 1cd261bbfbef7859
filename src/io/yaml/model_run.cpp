// The analysis plan of a structural model file (see model_run.hpp).
#include "brace/io/yaml/model_run.hpp"

#include "brace/core/timing.hpp"

namespace brace::io {

int model_run_stages(const StructureInput& in) {
  return 1 + (in.static_analysis ? 1 : 0) + (in.buckling ? 1 : 0) + (in.modes ? 1 : 0) +
         (in.modes && !in.modes->options.preload_case.empty() ? 1 : 0);
}

ModelRunResult run_model(const StructureInput& in, const StageObserver& observer) {
  ModelRunResult r;
  auto stage = [&](const std::string& name, const auto& work) {
    if (observer) observer(name, std::nullopt);
    const Stopwatch watch;
    work();
    r.seconds.emplace_back(name, watch.seconds());
    if (observer) observer(name, r.seconds.back().second);
  };
  stage("assembling", [&] { r.model = std::make_shared<const structure::AssembledModel>(in.model); });
  const structure::AssembledModel& am = *r.model;
  if (in.static_analysis)
    stage("static analysis", [&] {
      for (const auto& name : in.static_analysis->load_cases)
        r.statics.emplace_back(name, structure::solve_static(am, am.model().load_case(name)));
    });
  if (in.buckling) {
    const bool refined = in.buckling->options.form == structure::GeometricStiffnessForm::kRefined;
    stage("buckling (" + std::string(refined ? "refined, iterated" : "standard") + " geometric stiffness)", [&] {
      r.buckling = structure::solve_buckling(am, am.model().load_case(in.buckling->load_case), in.buckling->options);
    });
  }
  if (in.modes) {
    r.modes_options = in.modes->options;
    r.modes_options.preload_case.clear();
    stage("modes without preload", [&] { r.modes = structure::solve_modes(am, r.modes_options); });
    if (!in.modes->options.preload_case.empty())
      stage("modes with the preload of '" + in.modes->options.preload_case + "'",
            [&] { r.modes_preloaded = structure::solve_modes(am, in.modes->options); });
  }
  return r;
}

}  // namespace brace::io
