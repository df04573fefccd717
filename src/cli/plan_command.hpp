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
  bool no_certify = false;       // make no certificate: the route handed out is marked uncertified
  bool require_proven = false;   // the default behaviour; accepted for scripts that pass it
  bool allow_unproven = false;   // hand out the rule's choice (marked uncertified) when none is proven
  bool allow_time_extrapolation = false;
  std::string choose = "smoothest";
  double spacing_m = 1000.0;     // route point spacing of route.gpx / waypoints.csv
  bool quiet = false;
  bool verbose = false;
  std::string between_samples;   // "sampled" | "curve"; empty: the scenario's route.between_samples
  TimeArguments time;
  std::string command_line;
};

void add_plan_options(CLI::App& command, PlanArguments& args);
int run_plan(const PlanArguments& args);

}  // namespace auvplan::cli
