#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "cli/time_options.hpp"

namespace auvplan::cli {

struct PlanArguments {
  std::string scenario;          // empty: the embedded default
  std::string algorithm = "sboa";
  std::uint64_t seed = 1;
  std::size_t population = 30;
  std::size_t iterations = 600;
  std::size_t threads = 1;
  std::string out = "auvplan-out";
  bool plots = false;
  bool no_certify = false;       // skip the certificate of the chosen route
  bool require_proven = false;   // exit 4 unless the chosen curve's certificate is Proven
  bool quiet = false;
  bool verbose = false;
  std::string between_samples;   // "sampled" | "curve"; empty: the scenario's route.between_samples
  TimeArguments time;
  std::string command_line;
};

void add_plan_options(CLI::App& command, PlanArguments& args);
int run_plan(const PlanArguments& args);

}  // namespace auvplan::cli
