// `auvplan compare SCENARIO`: every strategy on one scenario over several seeds.
#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace auvplan::cli {

struct CompareArguments {
  std::string scenario;
  std::vector<std::uint64_t> seeds{1, 2, 3};
  std::size_t population = 30;
  std::size_t iterations = 600;
  std::size_t samples = 1000;
  std::size_t threads = 1;
  std::string out = "auvplan-compare-out";
};

void add_compare_options(CLI::App& command, CompareArguments& args);
int run_compare(const CompareArguments& args);

}  // namespace auvplan::cli
