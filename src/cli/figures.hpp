// Running the figure tool (tools/auvplan_plot.py) from the CLI: `plan --plots`, `robustness --plots`.
#pragma once

#include <string>
#include <vector>

namespace auvplan::cli {

// Where the figure tool is: $AUVPLAN_PLOT_TOOL, else the source tree's tools/ for a build tree,
// else the installed share directory.
std::string plotting_tool_path();

// The argument quoted for /bin/sh.
std::string shell_quote(const std::string& s);

// Runs the figure tool with `arguments` under the system python (Debian's matplotlib belongs to
// /usr/bin/python3; a python3 earlier on PATH, from pyenv or a virtualenv, may not have it).
// Returns 0, or prints what failed and returns kExitOutput.
int run_plotting_tool(const std::vector<std::string>& arguments);

}  // namespace auvplan::cli
