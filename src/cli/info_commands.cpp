#include "cli/info_commands.hpp"

#include <cstdio>

#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/io/netcdf_file_summary.hpp"
#include "cli/commands.hpp"

namespace auvplan::cli {

int run_scenarios() {
  std::printf("built-in scenarios (no data files needed):\n");
  bool first = true;
  for (const BuiltinScenarioInfo& info : list_builtin_scenarios()) {
    std::printf("  %-22s %s%s\n", info.name.c_str(), info.description.c_str(), first ? "  [default]" : "");
    first = false;
  }
  std::printf("scenario files: see data/scenarios/ and docs/scenarios.md\n");
  return kExitOk;
}

int run_inspect(const std::string& path) {
  auto summary = describe_netcdf_file(path);
  if (!summary) return report(summary.error());
  std::printf("%s", summary->to_text().c_str());
  return kExitOk;
}

}  // namespace auvplan::cli
