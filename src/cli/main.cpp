// The auvplan command-line tool. Until the planner lands, the default job is the kernel's
// self-check and a demonstration of its rigorous bounds; each subcommand lives in its own file.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "cli/commands.hpp"

int main(int argc, char** argv) {
  try {
    return auvplan::cli::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "auvplan: internal error: %s\n", e.what());
    return auvplan::cli::kExitInternal;
  } catch (...) {
    std::fprintf(stderr, "auvplan: internal error (unknown exception)\n");
    return auvplan::cli::kExitInternal;
  }
}
