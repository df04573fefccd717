#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "cli/time_options.hpp"

namespace auvplan::cli {

struct EvaluateArguments {
  std::string route;     // route JSON or a result.json
  std::string scenario;  // empty: the embedded default
  std::string route_id;  // with a result.json: which route (default: the chosen one)
  TimeArguments time;    // --current-time-mode, --depart
  std::string between_samples;  // "sampled" | "curve"; empty: as planned (a result.json), else the scenario's
};

void add_evaluate_options(CLI::App& command, EvaluateArguments& args);
int run_evaluate(const EvaluateArguments& args);

}  // namespace auvplan::cli
