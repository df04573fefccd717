// `auvplan robustness RESULT.json`: Monte Carlo robustness of a plan's routes (docs/design/algorithms.md#sec-8-5).
#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace auvplan::cli {

struct RobustnessArguments {
  std::string result;              // result.json written by auvplan plan
  std::size_t samples = 1000;
  std::uint64_t seed = 1;
  bool truncate = false;
  bool global_field = false;
  std::optional<double> phi_mps;    // tested half-widths; absent: the scenario's
  std::optional<double> theta_deg;
  std::optional<double> hazard_radius_m;
  std::size_t threads = 1;
  std::string out;                // empty: the folder of `result`
  bool plots = false;              // also monte_carlo.png (tools/auvplan_plot.py)
};

void add_robustness_options(CLI::App& command, RobustnessArguments& args);
int run_robustness(const RobustnessArguments& args);

}  // namespace auvplan::cli
