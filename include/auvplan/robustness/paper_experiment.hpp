// The experiments of the paper's Section 5 (docs/design/algorithms.md 8.2-8.6), regenerated on our built-in
// synthetic maps: Table 1 (IMOSBOA archive, Map 1), Tables 2-3 (five interval strategies, Maps 1
// and 2), Table 4 (MOSBOA archive), Tables 5-6 (Monte Carlo robustness of both archives), Table 7
// (infeasible frequency of both chosen routes over theta x phi, mode plan_once), each over several
// seeds (median and range). docs/reproduction.md discusses the results beside the paper's numbers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"

namespace auvplan::robustness {

struct PaperExperimentOptions {
  std::vector<std::uint64_t> seeds{1, 2, 3, 4, 5};
  std::size_t population = 30;     // N (seed: 30)
  std::size_t iterations = 600;    // T (seed: 600)
  std::size_t samples = 1000;      // Monte Carlo realisations per route (seed: 1000)
  std::size_t threads = 1;         // optimiser and Monte Carlo threads (results do not depend on it)
  std::string map1 = "paper-map1";   // a built-in name or a scenario file (e.g. data/scenarios/paria.json)
  std::string map2 = "paper-map2";   // empty: no second map (Table 3 is left out)
  std::vector<double> table7_theta_deg{5.0, 10.0, 20.0};
  std::vector<double> table7_phi_mps{0.05, 0.10, 0.15};
  // Tested hazard radius of every Monte Carlo run (r); absent: map1's own default radius
  // (paper-map1: 5 km, the paper's r).
  std::optional<double> hazard_radius_m;
  // Supplementary Table 7 levels far outside the planned box (not in the paper): each with its own
  // tested hazard radius. Empty by default; the CLI's --stress adds (30 deg, 0.30, 15 km) and
  // (45 deg, 0.60, 20 km).
  struct StressLevel {
    double theta_deg = 0.0, phi_mps = 0.0, hazard_radius_m = 0.0;
  };
  std::vector<StressLevel> stress_levels;
  // Table 7 mode replan (docs/design/algorithms.md#sec-8-6, docs/design/algorithms.md#z22) in addition to plan_once: IMOSBOA re-planned at
  // every (theta, phi) of the grid and tested there (MOSBOA's plan does not depend on them).
  bool table7_replan = false;
  std::string mode_label = "full";  // recorded in the outputs ("full" or "quick")
  [[nodiscard]] Expected<void> validate() const;
};

struct PaperExperimentOutput {
  std::string markdown;  // every table, with the paper's numbers where they are comparable
  std::string json;      // every number per seed (2-space indented, trailing newline)
  double wall_time_s = 0.0;
};

using ExperimentProgress = std::function<void(const std::string&)>;

Expected<PaperExperimentOutput> run_paper_experiment(const PaperExperimentOptions& options,
                                                     const ExperimentProgress& progress = {});

}  // namespace auvplan::robustness
