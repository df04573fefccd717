// A Google Benchmark console reporter that also prints, for each benchmark named
// "<name>/<variant>", its CPU time relative to "<name>/plain" of the same run (docs/performance-kernel-numerics.md quotes these ratios).
#pragma once

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace auvplan::bench {

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.iterations == 0) continue;
      const std::string name = run.benchmark_name();
      times_.emplace_back(name, run.GetAdjustedCPUTime());
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::map<std::string, double> plain;
    for (const auto& [name, t] : times_) {
      const auto slash = name.find('/');
      if (slash != std::string::npos && name.substr(slash + 1) == "plain") plain[name.substr(0, slash)] = t;
    }
    std::printf("\nratios (CPU time / plain-double CPU time of the same group, same run):\n");
    for (const auto& [name, t] : times_) {
      const auto slash = name.find('/');
      if (slash == std::string::npos) continue;
      const auto it = plain.find(name.substr(0, slash));
      if (it == plain.end() || name.substr(slash + 1) == "plain") continue;
      std::printf("  %-50s %6.2fx\n", name.c_str(), t / it->second);
    }
  }

 private:
  std::vector<std::pair<std::string, double>> times_;
};

}  // namespace auvplan::bench

// main() with the ratio reporter.
#define AUVPLAN_BENCHMARK_MAIN_WITH_RATIOS()                        \
  int main(int argc, char** argv) {                                 \
    benchmark::Initialize(&argc, argv);                             \
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1; \
    auvplan::bench::RatioReporter reporter;                         \
    benchmark::RunSpecifiedBenchmarks(&reporter);                   \
    benchmark::Shutdown();                                          \
    return 0;                                                       \
  }
