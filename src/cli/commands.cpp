#include "cli/commands.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>

#include "auvplan/auvplan.hpp"
#include "cli/selftest_command.hpp"

namespace auvplan::cli {

int run(int argc, char** argv) {
  CLI::App app{"auvplan: rigorous 3-D route planning for AUVs in interval currents"};
  app.set_version_flag("--version", std::string(version_string()) + " (" + git_revision() + ")");
  app.require_subcommand(0, 1);

  CLI::App* selftest = app.add_subcommand("selftest", "Run the kernel's floating-point self-test and show its bounds");
  bool quiet = false;
  selftest->add_flag("--quiet", quiet, "Only the verdict line");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }

  // Default job (no subcommand): the self-test and demo. Becomes `plan` on the default scenario
  // once the planner exists.
  return run_selftest(quiet);
}

}  // namespace auvplan::cli
