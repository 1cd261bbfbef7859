#pragma once
/// \file
/// Writing a study's results (atomically, io/results/results.hpp): table.csv (study::table_csv),
/// table.json {"study", "parameters", "outputs", "reference_speed_m_s", "rows": [{"index",
/// "parameters": {name: value}, "outputs": {name: value or null}, "status", "reason"}], "run":
/// {counts, threads, ranks, seconds, reuse: {aic_hits, aic_misses, aic_sets, points_from_journal}},
/// "provenance"}, response_surfaces.json (one entry per surface, ResponseSurface::to_json), and
/// sensitivities.json. Rows and CSV hold nothing that depends on timing or thread / rank count.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "brace/study/response_surface.hpp"
#include "brace/study/runner.hpp"
#include "brace/study/sensitivity.hpp"

namespace brace::io {

/// The "rows" array of table.json.
[[nodiscard]] nlohmann::json study_rows_json(const study::StudyResult& r);

/// table.json as above (provenance as given, e.g. Provenance::to_json()).
[[nodiscard]] nlohmann::json study_table_json(const study::StudyResult& r, const nlohmann::json& provenance);

/// Fits the requested surfaces over the successful-or-partial points where the output exists.
/// A surface that cannot be fitted is returned with its status and message (never thrown).
[[nodiscard]] std::vector<study::ResponseSurface> fit_study_surfaces(const study::StudyResult& r,
                                                                     const std::vector<study::SurfaceRequest>& req);

/// Writes table.csv and table.json into `dir` (which must exist); returns the file names.
std::vector<std::string> write_study_tables(const std::filesystem::path& dir, const study::StudyResult& r,
                                            const nlohmann::json& provenance);
/// Writes response_surfaces.json; returns its name.
std::string write_response_surfaces(const std::filesystem::path& dir, const std::vector<study::ResponseSurface>& s,
                                    const nlohmann::json& provenance);
/// Writes sensitivities.json; returns its name.
std::string write_sensitivities(const std::filesystem::path& dir, const std::vector<study::Derivative>& d,
                                const nlohmann::json& provenance);

}  // namespace brace::io
