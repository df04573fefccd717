// `auvplan compare SCENARIO`: the five interval strategies on one scenario over several seeds, with
// the Monte Carlo robustness of each chosen route (docs/design/algorithms.md#sec-8-3, 8.5).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/environment/scenario.hpp"
#include "auvplan/expected.hpp"

namespace auvplan::robustness {

struct ComparisonOptions {
  std::vector<std::string> strategies{"woa", "jaya", "boa", "sswo", "sboa", "mosboa"};
  std::vector<std::uint64_t> seeds{1, 2, 3};
  std::size_t population = 30;
  std::size_t iterations = 600;
  std::size_t samples = 1000;  // realisations per chosen route (0: no Monte Carlo)
  std::size_t threads = 1;
};

struct ComparisonOutput {
  std::string markdown;
  std::string json;
};

// Plans `scenario` with every strategy and seed; the chosen routes are tested at the scenario's
// uncertainty (MOSBOA's too), with the same realisations for every strategy of a seed.
Expected<ComparisonOutput> compare_strategies(const Scenario& scenario, const ComparisonOptions& options);

}  // namespace auvplan::robustness
