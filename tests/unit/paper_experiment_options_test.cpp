// PaperExperimentOptions::validate: every limit of the experiment is checked before its first plan
// (a population above the optimiser's limit used to fail only after the first tables were
// computed; docs/reproduction.md, "Running it").
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "auvplan/robustness/paper_experiment.hpp"

namespace {

TEST(PaperExperimentOptions, ValidateChecksEveryLimitBeforeAnyWork) {
  using auvplan::robustness::PaperExperimentOptions;
  EXPECT_TRUE(PaperExperimentOptions{}.validate());
  const std::vector<std::pair<std::string, std::function<void(PaperExperimentOptions&)>>> cases = {
      {"population", [](PaperExperimentOptions& o) { o.population = 100001; }},
      {"population", [](PaperExperimentOptions& o) { o.population = 3; }},
      {"iterations", [](PaperExperimentOptions& o) { o.iterations = 10000001; }},
      {"samples", [](PaperExperimentOptions& o) { o.samples = 100000001; }},
      {"threads", [](PaperExperimentOptions& o) { o.threads = 0; }},
      {"threads", [](PaperExperimentOptions& o) { o.threads = 257; }},
      {"hazard_radius_m", [](PaperExperimentOptions& o) { o.hazard_radius_m = -1.0; }},
      {"hazard_radius_m", [](PaperExperimentOptions& o) { o.hazard_radius_m = std::nan(""); }},
      {"table7_theta_deg", [](PaperExperimentOptions& o) { o.table7_theta_deg = {10.0, 200.0}; }},
      {"table7_phi_mps", [](PaperExperimentOptions& o) { o.table7_phi_mps = {-0.05}; }},
  };
  for (const auto& [field, spoil] : cases) {
    SCOPED_TRACE(field);
    PaperExperimentOptions o;
    spoil(o);
    const auto checked = o.validate();
    ASSERT_FALSE(checked);
    EXPECT_EQ(checked.error().field, field);
    // run_paper_experiment refuses them before its first progress line.
    std::size_t progress_lines = 0;
    const auto run = auvplan::robustness::run_paper_experiment(o, [&](const std::string&) { ++progress_lines; });
    EXPECT_FALSE(run);
    EXPECT_EQ(progress_lines, 0u);
  }
}

}  // namespace
