// brace: aeroelastic analysis of strut-braced and conventional wings (command-line tool).
#include <CLI/CLI.hpp>
#include <iostream>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "brace/core/error.hpp"
#include "brace/core/version.hpp"
#include "cli_common.hpp"

int main(int argc, char** argv) {
#if defined(__GLIBC__)
  // glibc maps each allocation above its dynamic threshold (128 kB to 32 MB) afresh and unmaps it
  // when freed, so every new influence matrix or temporary of that size pays its page faults again
  // (about 2 us per 4 kB page on this VM). Blocks below 256 MiB stay in the heap, and up to 1 GiB
  // of freed memory is kept for reuse: brace run's trim 0.51 -> 0.20 s (4.6 s wall instead of
  // 5.1), the example junction sweep's peak resident memory 173 -> 170 MB.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
  using namespace brace::cli;
  set_arguments(argc, argv);
  CLI::App app{"brace: aeroelastic analysis of strut-braced and conventional wings\n"
               "Exit codes: 0 success, 1 usage, 2 input error, 3 not converged, 4 singular,\n"
               "5 not positive definite, 6 no solution, 7 partial result, 8 output error, 10 internal error.",
               "brace"};
  app.set_version_flag("--version", std::string("brace ") + brace::kVersion);
  app.require_subcommand(1);
  int exit_code = kExitSuccess;
  register_run(app, exit_code);
  register_structure_commands(app, exit_code);
  register_vlm(app, exit_code);
  register_unsteady(app, exit_code);
  register_flutter(app, exit_code);
  register_nastran(app, exit_code);
  register_export_nastran(app, exit_code);
  register_sbw(app, exit_code);
#ifdef BRACE_HAS_CMD_STUDY
  register_study(app, exit_code);
#endif
#ifdef BRACE_HAS_CMD_ENVELOPE
  register_envelope(app, exit_code);
#endif
#ifdef BRACE_HAS_CMD_CALIBRATE
  register_calibrate(app, exit_code);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitUsage;
  } catch (const OutputError& e) {
    std::cerr << "brace: output error: " << e.what() << "\n";
    return kExitOutput;
  } catch (const brace::InputErrors& e) {
    std::cerr << "brace: " << e.what() << "\n";
    return kExitInput;
  } catch (const brace::InputError& e) {
    std::cerr << "brace: input error: " << e.what() << "\n";
    return kExitInput;
  } catch (const brace::Error& e) {
    std::cerr << "brace: error: " << e.what() << "\n";
    return kExitInput;
  } catch (const std::exception& e) {
    std::cerr << "brace: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
  return exit_code;
}
