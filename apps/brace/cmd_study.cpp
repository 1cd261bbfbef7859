// brace study FILE: a design study of the strut-braced wing (docs/studies.md): points in
// parallel (threads, or MPI ranks under mpirun), a journal for restart, table.csv / table.json
// with provenance, response surfaces, sensitivities and the seed-style plots.
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "brace/io/results/results.hpp"
#include "brace/io/results/study_results.hpp"
#include "brace/io/yaml/study_yaml.hpp"
#include "brace/study/mpi_runner.hpp"
#include "brace/study/results.hpp"
#include "brace/study/sensitivity.hpp"
#include "cli_common.hpp"

namespace brace::cli {

namespace {
namespace fs = std::filesystem;

std::string clock(double s) {
  if (!(s > 0.0)) return "--";
  const long t = static_cast<long>(s + 0.5);
  return t >= 3600 ? fmt::format("{}h{:02d}m", t / 3600, static_cast<int>(t / 60 % 60))
                   : fmt::format("{}m{:02d}s", t / 60, static_cast<int>(t % 60));
}

struct Args {
  std::string file, out;
  int threads = 0;
  bool restart = false, overwrite = false, quiet = false, no_plots = false;
  bool no_reuse = false;  ///< a fresh AIC cache per point (RunnerOptions::share_aic_cache false)
};

int run(const Args& a, int& exit_code) {
#ifdef BRACE_HAVE_MPI
  const study::MpiSession session;
  const bool root = session.rank() == 0;
  const int ranks = session.size();
#else
  const bool root = true;
  const int ranks = 1;
  if (study::launched_under_mpi())
    std::cerr << "brace study: launched by an MPI launcher but built without MPI: every rank runs the whole study\n";
#endif
  io::StudyInput in = io::read_study_yaml_file(a.file);
  const study::Study& s = in.study;
  const fs::path dir = a.out.empty() ? fs::path("brace-study-" + file_safe(s.name)) : fs::path(a.out);
  std::string signature = s.signature();
  for (const auto& f : in.files) signature += "\nfile " + io::sha256_file_hex(f);
  if (root) check_output_folder(dir, "brace study");  // before any point is computed
  const fs::path journal = dir / "journal.jsonl";
  const auto outputs = study::resolved_outputs(s);

  study::RunnerOptions ro;
  ro.threads = a.threads > 0 ? a.threads : in.threads;
  ro.share_aic_cache = !a.no_reuse;
  std::unique_ptr<study::JournalWriter> writer;
  if (root) {
    fs::create_directories(dir);
    std::error_code ec;
    // Never discard computed points unasked: a journal of an earlier run needs --restart or --overwrite.
    if (!a.restart && !a.overwrite && fs::exists(journal, ec) && fs::file_size(journal, ec) > 0 && !ec)
      throw Error("brace study: " + journal.string() +
                  " holds the journal of an earlier run (its finished points): --restart resumes it, --overwrite "
                  "discards it; nothing was changed");
    if (a.restart && fs::exists(journal, ec)) {
      const study::JournalContents c = study::read_journal(journal);
      if (c.signature != signature)
        throw Error("brace study --restart: " + journal.string() +
                    " was written by another study or another version of this study file; run without --restart");
      ro.completed = c.points;
      std::cerr << fmt::format("brace study: restart: {} finished point(s) in {}{}\n", c.points.size(),
                               journal.string(),
                               c.ignored_lines ? fmt::format(" ({} cut line ignored)", c.ignored_lines) : "");
    }
    writer = std::make_unique<study::JournalWriter>(journal, signature, s.sample.names, outputs, a.restart);
    ro.on_point = [&](const study::PointResult& p) {
      writer->append(p);
      return true;
    };
    const bool tty = isatty(fileno(stderr)) != 0;
    ro.progress = [&, tty](const study::Progress& p) {
      if (a.quiet) return;
      if (tty) {
        const int width = 30;
        const int filled = p.total > 0 ? width * p.done / p.total : width;
        std::cerr << fmt::format("\r[{}{}] {}/{} done, {} failed, {:.2f} points/s, {} left   ",
                                 std::string(filled, '#'), std::string(width - filled, '.'), p.done, p.total, p.failed,
                                 p.rate, clock(p.remaining))
                  << std::flush;
        if (p.done == p.total) std::cerr << "\n";
      } else {
        std::cerr << fmt::format("brace study: point {} finished: {}/{} done, {} failed, {:.3f} points/s, {} left\n",
                                 p.last_index, p.done, p.total, p.failed, p.rate, clock(p.remaining));
      }
    };
    if (!a.quiet)
      std::cerr << fmt::format("brace study: '{}': {} points x {} outputs, base {}, {} rank(s){}\n", s.name,
                               s.sample.size(), outputs.size(), in.base_source, ranks,
                               a.no_reuse ? ", no AIC reuse between points (--no-reuse)" : "");
  }
  auto cache = std::make_shared<aero::AicCache>();
  ro.aic_cache = cache;
#ifdef BRACE_HAVE_MPI
  study::StudyResult r = session.active() && ranks > 1 ? study::run_study_mpi(s, ro, session) : study::run_study(s, ro);
#else
  study::StudyResult r = study::run_study(s, ro);
#endif
  if (!root) return kExitSuccess;
  r.ranks = ranks;
  writer.reset();
  nlohmann::json opts{{"output", dir.string()},
                      {"threads", r.threads},
                      {"ranks", ranks},
                      {"restart", a.restart},
                      {"base", in.base_source},
                      {"signature_sha256", io::sha256_hex(signature)},
                      {"aic_reuse_between_points", !a.no_reuse}};
  const nlohmann::json prov = io::make_provenance(arguments(), opts, in.files).to_json();
  std::vector<std::string> written = io::write_study_tables(dir, r, prov);
  written.emplace_back("journal.jsonl");
  if (!s.response_surfaces.empty()) {
    const auto surfaces = io::fit_study_surfaces(r, s.response_surfaces);
    written.push_back(io::write_response_surfaces(dir, surfaces, prov));
    for (const auto& x : surfaces) {
      if (x.status == Status::kSuccess || x.status == Status::kPartial)
        std::cout << fmt::format(
            "response surface {} ({} points): R^2 {:.6f}, adjusted {:.6f}, LOO rms {:.6g}\n  {} = {}\n", x.output,
            x.n_points, x.r_squared, x.adjusted_r_squared, x.loo_rms, x.output, x.python_expression());
      else
        std::cout << "response surface " << x.output << ": " << to_string(x.status) << ": " << x.message << "\n";
    }
  }
  if (in.sensitivities && r.complete) {
    study::Study ss = s;
    ss.outputs = in.sensitivities->outputs;
    ss.reference_from_base = false;
    if (r.reference_speed) ss.reference_speed = r.reference_speed;
    study::RunnerOptions so;
    so.threads = ro.threads;
    so.aic_cache = cache;
    so.share_aic_cache = ro.share_aic_cache;
    const auto d = study::study_sensitivities(ss, std::nullopt, in.sensitivities->options, so);
    written.push_back(io::write_sensitivities(dir, d, prov));
    for (const auto& x : d)
      std::cout << fmt::format("d {} / d {} = {:.6g} ({}{})\n", x.output, x.parameter, x.value, to_string(x.status),
                               x.message.empty() ? "" : ": " + x.message);
  }
  if (in.plots && !a.no_plots)
    for (const auto& f : make_plots(dir / "table.json", dir, "brace study", "plot_study.py")) written.push_back(f);
  std::cout << r.report();
  if (a.no_reuse)
    std::cout << "  reuse between points is OFF (--no-reuse): every point had its own AIC cache; the counts above "
                 "are the reuse within each point (with / without P Kg)\n";
  finish_results_folder(dir, written);
  exit_code = !r.complete      ? exit_code_of(Status::kPartial)
              : r.n_failed > 0 ? exit_code_of(Status::kPartial)
                               : kExitSuccess;
  return exit_code;
}

}  // namespace

void register_study(CLI::App& app, int& exit_code) {
  auto* sub =
      app.add_subcommand("study",
                         "a design study of the strut-braced wing (docs/studies.md): parameters by name, grid / "
                         "list / Latin hypercube, points in parallel, restart, tables, response surfaces, plots; "
                         "under mpirun the points are spread over the ranks");
  auto args = std::make_shared<Args>();
  sub->add_option("file", args->file, "study file (YAML)")->required()->check(CLI::ExistingFile);
  sub->add_option("-o,--output", args->out, "results folder (default brace-study-<name>)");
  sub->add_option("--threads", args->threads, "points in parallel (default: the file's threads, else all cores)")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--restart", args->restart,
                "resume from the folder's journal.jsonl: finished points are not recomputed");
  sub->add_flag("--overwrite", args->overwrite,
                "start afresh in a folder whose journal.jsonl holds an earlier run (its finished points are lost)")
      ->excludes("--restart");
  sub->add_flag("--quiet", args->quiet, "no progress output");
  sub->add_flag("--no-plots", args->no_plots, "do not run scripts/plot_study.py");
  sub->add_flag("--no-reuse", args->no_reuse,
                "no AIC reuse between points (each point its own cache; its with / without P Kg cases still "
                "share): to measure what reuse saves; the table is the same");
  sub->callback([args, &exit_code] { exit_code = run(*args, exit_code); });
}

}  // namespace brace::cli
