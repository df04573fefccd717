// `auvplan compare SCENARIO [--seeds ...] [--out DIR]`: writes comparison.md and comparison.json.
#include "cli/compare_command.hpp"

#include <cstdio>
#include <filesystem>

#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/output/atomic_file.hpp"
#include "auvplan/robustness/monte_carlo.hpp"
#include "auvplan/robustness/strategy_comparison.hpp"
#include "cli/commands.hpp"
#include "cli/output_directory.hpp"
#include "cli/seed_option.hpp"

namespace auvplan::cli {

void add_compare_options(CLI::App& command, CompareArguments& args) {
  command.add_option("scenario", args.scenario, "Scenario file or built-in name")->required()->check(reject_empty_input);
  command.add_option("--seeds", args.seeds, "Seeds (default 1 2 3)")->check(seed_validator());
  command.add_option("--population", args.population, "Population N (default 30)")->check(CLI::Range(4, 100000));
  command.add_option("--iterations", args.iterations, "Iterations T (default 600)")->check(CLI::Range(1, 10000000));
  command.add_option("--samples", args.samples, "Realisations per chosen route (default 1000, 0: none, at most 10^8)")
      ->check(CLI::Range(std::size_t{0}, robustness::MonteCarloOptions::kMaxSamples));
  command.add_option("--threads", args.threads, "Threads (results do not depend on it)")->check(CLI::Range(1, 256));
  command.add_option("--out", args.out, "Output directory (default auvplan-compare-out)")->check(reject_empty_path);
}

int run_compare(const CompareArguments& args) {
  if (auto ready = kernel_ready(); !ready) return report(ready.error());
  auto scenario = load_scenario(args.scenario);
  if (!scenario) return report(scenario.error());
  // An unusable --out is reported before the plans and their Monte Carlo runs, not after them.
  const std::filesystem::path dir(args.out);
  if (auto usable = prepare_output_directory(dir); !usable) return report(usable.error());
  robustness::ComparisonOptions o;
  o.seeds = args.seeds;
  o.population = args.population;
  o.iterations = args.iterations;
  o.samples = args.samples;
  o.threads = args.threads;
  auto result = robustness::compare_strategies(*scenario, o);
  if (!result) return report(result.error());
  if (auto w = write_file_atomically(dir / "comparison.md", result->markdown); !w) return report(w.error());
  if (auto w = write_file_atomically(dir / "comparison.json", result->json); !w) return report(w.error());
  std::fputs(result->markdown.c_str(), stdout);
  return kExitOk;
}

}  // namespace auvplan::cli
