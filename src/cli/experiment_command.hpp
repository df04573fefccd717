// `auvplan experiment paper [--quick] --out DIR`: the paper's Section 5 tables (docs/reproduction.md).
#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace auvplan::cli {

struct ExperimentArguments {
  std::string which;                 // "paper"
  bool quick = false;
  std::string out;
  std::vector<std::uint64_t> seeds;  // empty: the mode's default
  // Absent: the mode's default. (A 0 used to stand for "absent", so an explicit --population 0 or
  // --samples 0 ran the defaults silently.)
  std::optional<std::size_t> population;
  std::optional<std::size_t> iterations;
  std::optional<std::size_t> samples;
  std::size_t threads = 1;
  bool stress = false;
  bool replan = false;               // Table 7 also in mode replan
  std::string map1 = "paper-map1";   // scenario of Tables 1, 2, 4-7 (built-in name or file)
  std::string map2 = "paper-map2";   // scenario of Table 3; "none" leaves Table 3 out
  std::optional<double> hazard_radius_m;  // tested r; absent: map1's own
};

void add_experiment_options(CLI::App& command, ExperimentArguments& args);
int run_experiment(const ExperimentArguments& args);

}  // namespace auvplan::cli
