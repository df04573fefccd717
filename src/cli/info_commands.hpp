#pragma once

#include <string>

namespace auvplan::cli {
int run_scenarios();
int run_inspect(const std::string& path);
}  // namespace auvplan::cli
