#include "cli/commands.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>

#include "auvplan/auvplan.hpp"
#include "cli/certify_command.hpp"
#include "cli/compare_command.hpp"
#include "cli/evaluate_command.hpp"
#include "cli/export_command.hpp"
#include "cli/experiment_command.hpp"
#include "cli/info_commands.hpp"
#include "cli/output_directory.hpp"
#include "cli/plan_command.hpp"
#include "cli/robustness_command.hpp"
#include "cli/selftest_command.hpp"
#include "cli/sweep_command.hpp"

namespace auvplan::cli {

int exit_code_for(const Error& error) noexcept {
  switch (error.code) {
    case ErrorCode::invalid_argument:
      return kExitUsage;
    case ErrorCode::fp_environment:
      return kExitEnvironment;
    case ErrorCode::io_write_failed:
      return kExitOutput;
    case ErrorCode::internal:
      return kExitInternal;
    default:
      return kExitInput;
  }
}

int report(const Error& error) {
  std::fprintf(stderr, "auvplan: %s\n", error.describe().c_str());
  return exit_code_for(error);
}

int run(int argc, char** argv) {
  CLI::App app{"auvplan: rigorous 3-D route planning for AUVs in interval currents.\n"
               "Without a subcommand it plans the embedded default scenario (the paper's Map 1)."};
  app.set_version_flag("--version", std::string(version_string()) + " (" + git_revision() + ")");
  app.require_subcommand(0, 1);

  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);

  PlanArguments plan_args;
  plan_args.command_line = command_line;
  CLI::App* plan = app.add_subcommand("plan", "Plan routes on a scenario and write result files");
  add_plan_options(*plan, plan_args);

  app.add_subcommand("scenarios", "List the built-in scenarios");

  EvaluateArguments evaluate_args;
  CLI::App* evaluate = app.add_subcommand("evaluate", "Evaluate a given route (route JSON or result.json) on a scenario");
  add_evaluate_options(*evaluate, evaluate_args);

  CertifyArguments certify_args;
  CLI::App* certify = app.add_subcommand("certify", "Certify a route over its whole continuous curve");
  add_certify_options(*certify, certify_args);

  ExportArguments export_args;
  CLI::App* export_command =
      app.add_subcommand("export", "Write an archived route of a result.json as GPX, CSV or GeoJSON for navigation");
  add_export_options(*export_command, export_args);

  std::string inspect_path;
  CLI::App* inspect = app.add_subcommand("inspect", "Say what a NetCDF file or MEDSLIK-II dtm.bath holds and how auvplan would read it");
  inspect->add_option("file", inspect_path, "NetCDF file or MEDSLIK-II dtm.bath")->required()->check(reject_empty_input);

  bool selftest_quiet = false;
  CLI::App* selftest = app.add_subcommand("selftest", "Run the kernel's floating-point self-test and show its bounds");
  selftest->add_flag("--quiet", selftest_quiet, "Only the verdict line");

  RobustnessArguments robustness_args;
  CLI::App* robustness = app.add_subcommand("robustness", "Monte Carlo robustness of the routes of a result.json");
  add_robustness_options(*robustness, robustness_args);
  ExperimentArguments experiment_args;
  CLI::App* experiment = app.add_subcommand("experiment", "Regenerate the paper's experiments (Tables 1-7)");
  add_experiment_options(*experiment, experiment_args);
  CompareArguments compare_args;
  CLI::App* compare = app.add_subcommand("compare", "All strategies on one scenario over several seeds");
  add_compare_options(*compare, compare_args);
  SweepArguments sweep_args;
  CLI::App* sweep = app.add_subcommand("sweep", "Run a sweep of plans and Monte Carlo tests (one process or MPI ranks)");
  add_sweep_options(*sweep, sweep_args);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0; CLI11 prints them.
    if (e.get_exit_code() == 0) return app.exit(e) == 0 ? kExitOk : kExitUsage;
    // Anything else: one line naming the problem (docs/cli.md), not CLI11's two-line message.
    std::fprintf(stderr, "auvplan: %s (see auvplan --help)\n", e.what());
    return kExitUsage;
  }

  if (*selftest) return run_selftest(selftest_quiet);
  if (app.got_subcommand("scenarios")) return run_scenarios();
  if (*inspect) return run_inspect(inspect_path);
  if (*evaluate) return run_evaluate(evaluate_args);
  if (*certify) return run_certify(certify_args);
  if (*export_command) return run_export(export_args);
  if (*robustness) return run_robustness(robustness_args);
  if (*experiment) return run_experiment(experiment_args);
  if (*compare) return run_compare(compare_args);
  if (*sweep) return run_sweep(sweep_args);
  // `plan`, or no subcommand: the default job on the embedded default scenario.
  return run_plan(plan_args);
}

}  // namespace auvplan::cli
