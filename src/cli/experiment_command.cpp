// `auvplan experiment paper [--quick] --out DIR`: writes paper_tables.md and paper_tables.json.
// Full mode: the paper's sizes (N 30, T 600, 1000 realisations) over 5 seeds. Quick mode (CI):
// 3 seeds, N 30, T 60, 200 realisations. Every size can be overridden.
#include "cli/experiment_command.hpp"

#include <cstdio>
#include <filesystem>

#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/output/atomic_file.hpp"
#include "auvplan/robustness/monte_carlo.hpp"
#include "auvplan/robustness/paper_experiment.hpp"
#include "cli/commands.hpp"
#include "cli/number_option.hpp"
#include "cli/output_directory.hpp"
#include "cli/seed_option.hpp"

namespace auvplan::cli {

void add_experiment_options(CLI::App& command, ExperimentArguments& args) {
  command.add_option("experiment", args.which, "Which experiment (paper)")->required()->check(CLI::IsMember({"paper"}));
  command.add_flag("--quick", args.quick, "Reduced sizes: 3 seeds, T 60, 200 realisations");
  command.add_option("--out", args.out, "Output directory")->required();
  command.add_option("--seeds", args.seeds, "Seeds (default: 1..5, quick: 1..3)")->check(seed_validator());
  // The limits of PaperExperimentOptions::validate, checked while parsing so that the message names
  // the option.
  command.add_option("--population", args.population, "Population N, 4 .. 100000 (default 30)")
      ->check(CLI::Range(std::size_t{4}, std::size_t{100000}));
  command.add_option("--iterations", args.iterations, "Iterations T, 1 .. 10^7 (default 600, quick 60)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{10000000}));
  command.add_option("--samples", args.samples, "Monte Carlo realisations per route, 1 .. 10^8 (default 1000, quick 200)")
      ->check(CLI::Range(std::size_t{1}, robustness::MonteCarloOptions::kMaxSamples));
  command.add_option("--threads", args.threads, "Threads (results do not depend on it)")->check(CLI::Range(1, 256));
  command.add_flag("--replan", args.replan, "Table 7 also in mode replan (IMOSBOA re-planned at every level)");
  command.add_option("--map1", args.map1,
                     "Scenario of Tables 1, 2 and 4-7: a built-in name or a scenario file (default paper-map1)");
  command.add_option("--map2", args.map2, "Scenario of Table 3 (default paper-map2; none: no Table 3)");
  command.add_option("--hazard-radius", args.hazard_radius_m,
                     "Tested hazard radius r of the Monte Carlo runs, 0 .. 1e6 m (default: map1's own, 5 km on paper-map1)")
      ->check(plain_range(0.0, 1e6, "m"));
  command.add_flag("--stress", args.stress,
                   "Also test the chosen routes at (30 deg, 0.30 m/s, 15 km) and (45 deg, 0.60 m/s, 20 km)");
}

int run_experiment(const ExperimentArguments& args) {
  if (auto ready = kernel_ready(); !ready) return report(ready.error());
  robustness::PaperExperimentOptions o;
  if (args.quick) {
    o.seeds = {1, 2, 3};
    o.iterations = 60;
    o.samples = 200;
    o.mode_label = "quick";
  }
  if (!args.seeds.empty()) o.seeds = args.seeds;
  if (args.population) o.population = *args.population;
  if (args.iterations) o.iterations = *args.iterations;
  if (args.samples) o.samples = *args.samples;
  o.threads = args.threads;
  o.table7_replan = args.replan;
  o.map1 = args.map1;
  o.map2 = args.map2 == "none" ? std::string() : args.map2;
  o.hazard_radius_m = args.hazard_radius_m;
  if (args.stress) o.stress_levels = {{30.0, 0.30, 15000.0}, {45.0, 0.60, 20000.0}};
  if (auto ok = o.validate(); !ok) return report(ok.error());
  // The output directory is made and checked before the run: a full experiment takes tens of
  // minutes, and its tables used to be lost when --out could not be written.
  const std::filesystem::path dir(args.out);
  if (auto usable = prepare_output_directory(dir); !usable) return report(usable.error());
  auto result = robustness::run_paper_experiment(o, [](const std::string& s) { std::fprintf(stderr, "%s\n", s.c_str()); });
  if (!result) return report(result.error());
  for (const auto& [name, content] : {std::pair{"paper_tables.md", &result->markdown}, std::pair{"paper_tables.json", &result->json}}) {
    if (auto written = write_file_atomically(dir / name, *content); !written) return report(written.error());
  }
  std::fputs(result->markdown.c_str(), stdout);
  return kExitOk;
}

}  // namespace auvplan::cli
