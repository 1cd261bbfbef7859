#pragma once
/// \file
/// The analysis plan of a structural model file (`brace run MODEL.yaml`, docs/model-format.md
/// "analyses"): assembly, then every analysis the file asks for, in this order: static (each
/// load case), buckling (standard or refined geometric stiffness), modes without the preload and,
/// when the modes name a preload case, with it (K - P Kg). The library entry of the main job for
/// a model; the CLI prints and writes what it returns (io/results/structure_results.hpp).
/// Units SI; results as structure::solve_static / solve_buckling / solve_modes return them
/// (numerical trouble is their status, never an exception).

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "brace/io/yaml/structure_yaml.hpp"
#include "brace/structure/assembly.hpp"
#include "brace/structure/eigen_analysis.hpp"
#include "brace/structure/static_analysis.hpp"

namespace brace::io {

struct ModelRunResult {
  std::shared_ptr<const structure::AssembledModel> model;  ///< the assembled model of the file
  std::vector<std::pair<std::string, structure::StaticResult>> statics;  ///< (load case, result), in file order
  std::optional<structure::BucklingResult> buckling;
  std::optional<structure::ModesResult> modes;            ///< without the preload
  std::optional<structure::ModesResult> modes_preloaded;  ///< with the preload case of the modes request
  structure::ModesOptions modes_options;                  ///< of `modes` (the request without its preload case)
  std::vector<std::pair<std::string, double>> seconds;    ///< stage -> wall time [s]
};

/// Called when a stage starts (seconds empty) and when it ends (its wall time [s]).
using StageObserver = std::function<void(const std::string& stage, std::optional<double> seconds)>;

/// The stages run_model will go through for `in` (assembly included), for a progress counter.
[[nodiscard]] int model_run_stages(const StructureInput& in);

/// Runs the plan. Throws what structure::AssembledModel throws for an invalid model (InputErrors,
/// ArgumentError) and ArgumentError for a load case the file does not have.
[[nodiscard]] ModelRunResult run_model(const StructureInput& in, const StageObserver& observer = {});

}  // namespace brace::io
