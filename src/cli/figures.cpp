#include "cli/figures.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "cli/commands.hpp"

namespace auvplan::cli {

std::string plotting_tool_path() {
  if (const char* env = std::getenv("AUVPLAN_PLOT_TOOL"); env != nullptr && *env != '\0') return env;
#ifdef AUVPLAN_SOURCE_TOOLS_DIR
  const std::filesystem::path in_source = std::filesystem::path(AUVPLAN_SOURCE_TOOLS_DIR) / "auvplan_plot.py";
  if (std::filesystem::exists(in_source)) return in_source.string();
#endif
#ifdef AUVPLAN_INSTALLED_TOOLS_DIR
  return (std::filesystem::path(AUVPLAN_INSTALLED_TOOLS_DIR) / "auvplan_plot.py").string();
#else
  return "auvplan_plot.py";
#endif
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

int run_plotting_tool(const std::vector<std::string>& arguments) {
  const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  std::string command = python;
  command.append(" ").append(shell_quote(plotting_tool_path()));
  for (const std::string& a : arguments) command.append(" ").append(shell_quote(a));
  std::fflush(stdout);
  const int status = std::system(command.c_str());
  if (status != 0) {
    std::fprintf(stderr, "auvplan: the figures could not be made (%s exited with %d)\n", command.c_str(), status);
    return kExitOutput;
  }
  return kExitOk;
}

}  // namespace auvplan::cli
