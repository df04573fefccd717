// End-to-end comparison with peer optimisers (docs/performance.md): on one problem (the built-in Map 1 by
// default, --scenario paria for the real Paria scenario), one evaluator and one evaluation budget,
// our IMOSBOA ("sboa") and the other four strategies of the framework (woa, jaya, boa, sswo) beside
// pagmo2's NSGA-II and MOEA/D. A plain program (not Google Benchmark) because it reports tables.
//
//   ./build/bench/bench_peer_comparison                 # 11 seeds, 32 x 600 SBOA iterations budget
//   ./build/bench/bench_peer_comparison --quick         # 5 seeds, budget of 60 SBOA iterations (3872 evaluations)
//   ./build/bench/bench_peer_comparison --scenario paria --seeds 11 --out peers.json
//
// Budget: population 32 for everyone (NSGA-II needs a multiple of 4); every run gets the same
// number of evaluations E = 32 + 2 * 32 * T (SBOA's two phases per iteration; T = --iterations):
// our strategies through BudgetKind::evaluations, pagmo through (E - 32) / 32 generations after
// the initial population of 32.
//
// Constraints for pagmo: nsga2 and moead of pagmo 2.18 reject problems with constraints, and
// pagmo::unconstrain's methods do not fit: "death penalty" gives every infeasible point the same
// value (no gradient towards feasibility), "kuri" grades by the share of satisfied constraints
// (binary for our single CV), "weighted" does not put feasible points first unless its weights
// are tuned to the objective scales, "ignore_c"/"ignore_o" drop one side. So the wrapper below
// applies a graded death penalty: a feasible route has f = (T+ / T_ref, H+); an
// infeasible one f = (P + CV, P + CV) with P = 1000 (> any feasible value). Every infeasible point
// is then dominated by every feasible one, and infeasible points are ordered by CV alone - the
// same order as Deb's constrained domination used by our framework. T+ is divided by the
// hypervolume reference time so that MOEA/D's (unnormalised) Tchebycheff weights see both
// objectives on the same scale; a positive scale does not change Pareto dominance for NSGA-II.
//
// Metrics per run: wall time (and process CPU time) of the optimisation (1 thread; pagmo: population + evolve), the
// share of the wall time spent outside PathProblem::evaluate ("outside": the optimiser's own work,
// timed by the counting wrapper with steady_clock, ~40 ns per evaluation), the
// hypervolume of the worst-case front (T+, H+) against the problem's reference point (3 x the
// straight-line time, danger 1) over the feasible archive members (pagmo: the feasible
// non-dominated members of the final population), the feasible share of all evaluations and of
// the final set, and the Monte Carlo infeasible frequency of the chosen route (the smoothest
// feasible member of the final set, docs/design/algorithms.md#sec-2-10) over --mc realisations drawn uniformly in
// the boxes and balls (the same draws for every algorithm).
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <pagmo/algorithms/moead.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>

#include "auvplan/optimise/hypervolume.hpp"
#include "auvplan/optimise/optimiser.hpp"
#include "auvplan/optimise/strategy_factory.hpp"
#include "peer_support.hpp"

namespace {

using namespace auvplan;

constexpr std::size_t kPopulation = 32;

double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
constexpr double kPenalty = 1000.0;

struct Config {
  std::string scenario = "map1";
  std::size_t seeds = 11;
  std::size_t iterations = 600;
  std::size_t mc = 200;
  std::size_t archive = 7;         // archive capacity of our strategies (the paper's 7)
  // Interval dominance of our strategies (docs/design/algorithms.md#sec-2-2, docs/design/algorithms.md#z2): the default possibility
  // dominance (midpoints), or Limbourg & Aponte's bounds order, which also orders the worst cases
  // that the hypervolume here measures.
  optimise::DominanceRule dominance = optimise::DominanceRule::pareto_possibility;
  std::string algorithms;          // comma-separated subset; empty: all seven
  std::string out;
  bool quick = false;
  bool search_skip = true;  // EvaluatorOptions::search_skips_infeasible_objectives
};

struct RunResult {
  std::string algorithm;
  std::uint64_t seed = 0;
  double wall_s = 0.0;
  double cpu_s = 0.0;  // process CPU time of the optimisation (less inflated by a shared machine)
  double outside_share = 0.0;  // wall time outside PathProblem::evaluate / wall time (optimiser's own cost)
  double feasible_eval_us = 0.0;    // mean wall time of one feasible evaluation
  double infeasible_eval_us = 0.0;  // mean wall time of one infeasible evaluation
  double hypervolume = 0.0;
  std::size_t evaluations = 0;
  double feasible_share_evaluations = 0.0;
  double feasible_share_final = 0.0;
  std::size_t front_size = 0;               // feasible non-dominated members used for the HV
  double mc_infeasible = std::numeric_limits<double>::quiet_NaN();  // NaN: no feasible member
  double chosen_time_hi_s = std::numeric_limits<double>::quiet_NaN();
  double chosen_danger_hi = std::numeric_limits<double>::quiet_NaN();
};

// pagmo user-defined problem around the (counting) PathProblem; see the header comment.
struct PagmoPath {
  const bench::CountingProblem* problem = nullptr;
  std::shared_ptr<optimise::EvaluationWorkspace> workspace;
  double time_scale_s = 1.0;

  [[nodiscard]] pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    auto r = problem->evaluate(x, *workspace);
    if (!r) return {kPenalty * 10.0, kPenalty * 10.0};
    if (!r->feasible) return {kPenalty + r->constraint_violation, kPenalty + r->constraint_violation};
    return {r->objective(0).hi() / time_scale_s, r->objective(1).hi()};
  }
  [[nodiscard]] std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    const auto lo = problem->lower_bounds();
    const auto hi = problem->upper_bounds();
    return {pagmo::vector_double(lo.begin(), lo.end()), pagmo::vector_double(hi.begin(), hi.end())};
  }
  [[nodiscard]] pagmo::vector_double::size_type get_nobj() const { return 2; }
  [[nodiscard]] std::string get_name() const { return "auvplan PathProblem (worst-case bounds, graded death penalty)"; }
};

struct Candidate {
  std::vector<double> decision;
  optimise::IntervalFitness fitness;
  double smoothness = 0.0;
};

bool dominates(const Candidate& a, const Candidate& b) {
  const double at = a.fitness.objective(0).hi(), ah = a.fitness.objective(1).hi();
  const double bt = b.fitness.objective(0).hi(), bh = b.fitness.objective(1).hi();
  return at <= bt && ah <= bh && (at < bt || ah < bh);
}

// Feasible non-dominated members of `set` (worst-case bounds).
std::vector<const Candidate*> feasible_front(const std::vector<Candidate>& set) {
  std::vector<const Candidate*> front;
  for (const Candidate& c : set) {
    if (!c.fitness.feasible) continue;
    bool dominated = false;
    for (const Candidate& o : set) {
      if (o.fitness.feasible && dominates(o, c)) {
        dominated = true;
        break;
      }
    }
    if (!dominated) front.push_back(&c);
  }
  return front;
}

class Bench {
 public:
  Bench(const Config& config, bench::BenchProblemSetup setup)
      : config_(config), setup_(std::move(setup)), counting_(*setup_.problem, true) {
    reference_ = setup_.problem->hypervolume_reference();
    RandomStream stream = RandomStream::derive(20261213, 6);
    realisations_.resize(config_.mc);
    for (Realisation& r : realisations_) setup_.evaluator->sample_realisation(stream, RealisationSampling::uniform, r);
  }

  [[nodiscard]] std::size_t budget_evaluations() const { return kPopulation + 2 * kPopulation * config_.iterations; }
  [[nodiscard]] const std::vector<double>& reference() const { return reference_; }

  Expected<RunResult> run_ours(const std::string& name, std::uint64_t seed) {
    auto strategy = optimise::make_strategy(name);
    if (!strategy) return Unexpected(strategy.error());
    optimise::OptimiserOptions options;
    options.seed = seed;
    options.population_size = kPopulation;
    options.budget.kind = optimise::BudgetKind::evaluations;
    options.budget.max_evaluations = budget_evaluations();
    options.threads = 1;
    options.mutation.block_size = 3;  // as plan_routes_in does
    options.archive_capacity = config_.archive;
    options.dominance = config_.dominance;
    options.record_history = false;
    counting_.reset();
    const double c0 = process_cpu_s();
    const auto t0 = std::chrono::steady_clock::now();
    auto run = optimise::optimise(counting_, **strategy, options);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = process_cpu_s() - c0;
    if (!run) return Unexpected(run.error());
    std::vector<Candidate> set;
    for (const auto& e : run->archive) set.push_back({e.decision, e.fitness, e.smoothness});
    RunResult r = summarise(name, seed, wall, set);
    r.cpu_s = cpu;
    r.outside_share = wall > 0.0 ? (wall - counting_.inside_s()) / wall : 0.0;
    r.feasible_eval_us = counting_.mean_feasible_us();
    r.infeasible_eval_us = counting_.mean_infeasible_us();
    // Our final set is the archive: its own chosen index (smallest smoothness) is the same rule.
    return r;
  }

  Expected<RunResult> run_pagmo(const std::string& name, std::uint64_t seed) {
    PagmoPath udp;
    udp.problem = &counting_;
    udp.workspace = std::shared_ptr<optimise::EvaluationWorkspace>(counting_.make_workspace());
    udp.time_scale_s = reference_.empty() ? 1.0 : reference_[0];
    const unsigned generations = static_cast<unsigned>((budget_evaluations() - kPopulation) / kPopulation);
    counting_.reset();
    std::vector<Candidate> set;
    double wall = 0.0;
    try {
      const double c0 = process_cpu_s();
      const auto t0 = std::chrono::steady_clock::now();
      pagmo::problem prob{udp};
      pagmo::population pop{prob, kPopulation, static_cast<unsigned>(seed)};
      if (name == "nsga2") {
        pagmo::nsga2 algo(generations, 0.95, 10.0, 1.0 / static_cast<double>(udp.get_bounds().first.size()), 50.0,
                          static_cast<unsigned>(seed));
        pop = algo.evolve(pop);
      } else {
        pagmo::moead algo(generations, "grid", "tchebycheff", 20u, 1.0, 0.5, 20.0, 0.9, 2u, true,
                          static_cast<unsigned>(seed));
        pop = algo.evolve(pop);
      }
      wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double cpu = process_cpu_s() - c0;
      // Re-evaluate the final population to recover the intervals (outside the timing and the count).
      const double inside = counting_.inside_s();
      const double feasible_us = counting_.mean_feasible_us();
      const double infeasible_us = counting_.mean_infeasible_us();
      const auto evals = counting_.evaluations();
      const auto feas = counting_.feasible();
      auto ws = setup_.problem->make_workspace();
      for (const auto& x : pop.get_x()) {
        auto f = setup_.problem->evaluate(x, *ws);
        if (!f) return Unexpected(f.error());
        set.push_back({x, *f, setup_.problem->smoothness(x, *f)});
      }
      RunResult r = summarise(name, seed, wall, set);
      r.cpu_s = cpu;
      r.outside_share = wall > 0.0 ? (wall - inside) / wall : 0.0;
      r.feasible_eval_us = feasible_us;
      r.infeasible_eval_us = infeasible_us;
      r.evaluations = evals;
      r.feasible_share_evaluations = evals ? static_cast<double>(feas) / static_cast<double>(evals) : 0.0;
      return r;
    } catch (const std::exception& e) {
      return fail(ErrorCode::invalid_argument, std::string("a pagmo run that does not throw: ") + e.what(), name, "pagmo");
    }
  }

 private:
  RunResult summarise(const std::string& name, std::uint64_t seed, double wall, const std::vector<Candidate>& set) {
    RunResult r;
    r.algorithm = name;
    r.seed = seed;
    r.wall_s = wall;
    r.evaluations = counting_.evaluations();
    r.feasible_share_evaluations =
        r.evaluations ? static_cast<double>(counting_.feasible()) / static_cast<double>(r.evaluations) : 0.0;
    std::size_t feasible = 0;
    for (const Candidate& c : set) feasible += c.fitness.feasible ? 1 : 0;
    r.feasible_share_final = set.empty() ? 0.0 : static_cast<double>(feasible) / static_cast<double>(set.size());
    const auto front = feasible_front(set);
    r.front_size = front.size();
    std::vector<std::vector<double>> points;
    for (const Candidate* c : front) points.push_back({c->fitness.objective(0).hi(), c->fitness.objective(1).hi()});
    r.hypervolume = reference_.empty() ? 0.0 : optimise::hypervolume(points, reference_);
    // Chosen: smoothest feasible member of the final set (ties: first).
    const Candidate* chosen = nullptr;
    for (const Candidate* c : front) {
      if (chosen == nullptr || c->smoothness < chosen->smoothness) chosen = c;
    }
    if (chosen != nullptr) {
      r.chosen_time_hi_s = chosen->fitness.objective(0).hi();
      r.chosen_danger_hi = chosen->fitness.objective(1).hi();
      auto ws = setup_.evaluator->make_workspace();
      std::size_t bad = 0;
      for (const Realisation& real : realisations_) {
        const RealisedValues v = setup_.evaluator->evaluate_realisation(chosen->decision, real, ws);
        if (!v.passable || !std::isfinite(v.time_s)) ++bad;
      }
      r.mc_infeasible = realisations_.empty() ? 0.0 : static_cast<double>(bad) / static_cast<double>(realisations_.size());
    }
    return r;
  }

  Config config_;
  bench::BenchProblemSetup setup_;
  bench::CountingProblem counting_;
  std::vector<double> reference_;
  std::vector<Realisation> realisations_;
};

double median(std::vector<double> v) {
  std::vector<double> finite;
  for (double x : v) {
    if (!std::isnan(x)) finite.push_back(x);
  }
  if (finite.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(finite.begin(), finite.end());
  const std::size_t n = finite.size();
  return n % 2 ? finite[n / 2] : 0.5 * (finite[n / 2 - 1] + finite[n / 2]);
}

bool parse(int argc, char** argv, Config& c) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* what) -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", what);
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--quick") {
      c.quick = true;
    } else if (a == "--scenario") {
      c.scenario = value("--scenario");
    } else if (a == "--seeds") {
      c.seeds = std::stoul(value("--seeds"));
    } else if (a == "--iterations") {
      c.iterations = std::stoul(value("--iterations"));
    } else if (a == "--mc") {
      c.mc = std::stoul(value("--mc"));
    } else if (a == "--archive") {
      c.archive = std::stoul(value("--archive"));
    } else if (a == "--search-skip") {
      const std::string v = value("--search-skip");
      if (v != "on" && v != "off") {
        std::fprintf(stderr, "--search-skip: expected on or off, got '%s'\n", v.c_str());
        return false;
      }
      c.search_skip = v == "on";
    } else if (a == "--dominance") {
      const std::string d = value("--dominance");
      if (d == "pareto") {
        c.dominance = optimise::DominanceRule::pareto_possibility;
      } else if (d == "bounds") {
        c.dominance = optimise::DominanceRule::bounds;
      } else if (d == "strict_both") {
        c.dominance = optimise::DominanceRule::strict_both;
      } else {
        std::fprintf(stderr, "--dominance: expected pareto, bounds or strict_both, got '%s'\n", d.c_str());
        return false;
      }
    } else if (a == "--algorithms") {
      c.algorithms = value("--algorithms");
    } else if (a == "--out") {
      c.out = value("--out");
    } else {
      std::fprintf(stderr,
                   "usage: bench_peer_comparison [--quick] [--scenario map1|paria] [--seeds N] [--iterations T] "
                   "[--mc N] [--archive N] [--dominance pareto|bounds|strict_both] [--search-skip on|off] [--algorithms sboa,nsga2,...] "
                   "[--out file.json]\n");
      return false;
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Config config;
  // --quick first, so that explicit --seeds/--iterations after it still win.
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--quick") {
      config.seeds = 5;
      config.iterations = 60;
    }
  }
  if (!parse(argc, argv, config)) return 2;
  auto setup = bench::make_setup(config.scenario, config.search_skip);
  if (!setup) {
    std::fprintf(stderr, "%s\n", setup.error().describe().c_str());
    return 1;
  }
  Bench bench(config, std::move(*setup));
  std::vector<std::string> ours{"sboa", "woa", "jaya", "boa", "sswo"};
  std::vector<std::string> peers{"nsga2", "moead"};
  if (!config.algorithms.empty()) {
    const std::string list = "," + config.algorithms + ",";
    auto keep = [&](std::vector<std::string>& v) {
      std::erase_if(v, [&](const std::string& n) { return list.find("," + n + ",") == std::string::npos; });
    };
    keep(ours);
    keep(peers);
    if (std::find(ours.begin(), ours.end(), "sboa") == ours.end() ||
        std::find(peers.begin(), peers.end(), "nsga2") == peers.end()) {
      std::fprintf(stderr, "--algorithms must include sboa and nsga2 (the ratios compare them)\n");
      return 2;
    }
  }
  std::printf(
      "scenario=%s seeds=%zu population=%zu budget_evaluations=%zu (SBOA iterations %zu) mc=%zu archive=%zu "
      "dominance=%s search_skip=%s quick=%d\n",
      config.scenario.c_str(), config.seeds, kPopulation, bench.budget_evaluations(), config.iterations, config.mc,
      config.archive,
      config.dominance == optimise::DominanceRule::bounds
          ? "bounds"
          : (config.dominance == optimise::DominanceRule::strict_both ? "strict_both" : "pareto"),
      config.search_skip ? "on" : "off", config.quick ? 1 : 0);
  std::printf("hypervolume reference: T+ = %.6g s, H+ = %.6g\n", bench.reference().empty() ? 0.0 : bench.reference()[0],
              bench.reference().size() > 1 ? bench.reference()[1] : 0.0);
  std::vector<RunResult> runs;
  for (std::size_t s = 0; s < config.seeds; ++s) {
    const std::uint64_t seed = 1000 + s;
    for (const auto& name : ours) {
      auto r = bench.run_ours(name, seed);
      if (!r) {
        std::fprintf(stderr, "%s seed %llu: %s\n", name.c_str(), static_cast<unsigned long long>(seed), r.error().describe().c_str());
        return 1;
      }
      runs.push_back(*r);
    }
    for (const auto& name : peers) {
      auto r = bench.run_pagmo(name, seed);
      if (!r) {
        std::fprintf(stderr, "%s seed %llu: %s\n", name.c_str(), static_cast<unsigned long long>(seed), r.error().describe().c_str());
        return 1;
      }
      runs.push_back(*r);
    }
  }

  std::vector<std::string> names = ours;
  names.insert(names.end(), peers.begin(), peers.end());
  std::map<std::string, std::map<std::string, double>> med;
  std::printf("\n%-6s %9s %9s %9s %8s %8s %8s %12s %9s %9s %7s %9s %11s %8s\n", "algo", "evals", "wall_s", "cpu_s", "outside",
              "us_feas", "us_infe", "hypervolume", "feas_eval", "feas_final", "front", "mc_infeas", "chosen_T+_s", "chosen_H+");
  for (const auto& n : names) {
    std::vector<double> outside, cpu, wall, hv, fe, ff, fr, mc, ct, ch, ev, ufe, uin;
    for (const RunResult& r : runs) {
      if (r.algorithm != n) continue;
      wall.push_back(r.wall_s);
      cpu.push_back(r.cpu_s);
      outside.push_back(r.outside_share);
      ufe.push_back(r.feasible_eval_us);
      uin.push_back(r.infeasible_eval_us);
      hv.push_back(r.hypervolume);
      fe.push_back(r.feasible_share_evaluations);
      ff.push_back(r.feasible_share_final);
      fr.push_back(static_cast<double>(r.front_size));
      mc.push_back(r.mc_infeasible);
      ct.push_back(r.chosen_time_hi_s);
      ch.push_back(r.chosen_danger_hi);
      ev.push_back(static_cast<double>(r.evaluations));
    }
    auto& m = med[n];
    m["evaluations"] = median(ev);
    m["wall_s"] = median(wall);
    m["cpu_s"] = median(cpu);
    m["outside_share"] = median(outside);
    m["feasible_eval_us"] = median(ufe);
    m["infeasible_eval_us"] = median(uin);
    m["hypervolume"] = median(hv);
    m["feasible_share_evaluations"] = median(fe);
    m["feasible_share_final"] = median(ff);
    m["front_size"] = median(fr);
    m["mc_infeasible"] = median(mc);
    m["chosen_time_hi_s"] = median(ct);
    m["chosen_danger_hi"] = median(ch);
    std::printf("%-6s %9.0f %9.4f %9.4f %8.4f %8.2f %8.2f %12.6g %9.3f %9.3f %7.1f %9.4f %11.6g %8.4f\n", n.c_str(), m["evaluations"], m["wall_s"],
                m["cpu_s"], m["outside_share"], m["feasible_eval_us"], m["infeasible_eval_us"], m["hypervolume"], m["feasible_share_evaluations"], m["feasible_share_final"], m["front_size"],
                m["mc_infeasible"], m["chosen_time_hi_s"], m["chosen_danger_hi"]);
  }
  std::printf("(medians over %zu seeds; hypervolume in s x danger units)\n", config.seeds);
  std::printf("\nratios to NSGA-II (medians): \n");
  for (const auto& n : names) {
    std::printf("  %-6s wall %.3f  cpu %.3f  hypervolume %.3f  mc_infeasible %.4f vs %.4f\n", n.c_str(),
                med[n]["wall_s"] / med["nsga2"]["wall_s"], med[n]["cpu_s"] / med["nsga2"]["cpu_s"],
                med[n]["hypervolume"] / med["nsga2"]["hypervolume"], med[n]["mc_infeasible"], med["nsga2"]["mc_infeasible"]);
  }

  if (!config.out.empty()) {
    nlohmann::json j;
    j["scenario"] = config.scenario;
    j["seeds"] = config.seeds;
    j["population"] = kPopulation;
    j["budget_evaluations"] = bench.budget_evaluations();
    j["iterations"] = config.iterations;
    j["archive_capacity"] = config.archive;
    j["search_skip"] = config.search_skip;
    j["mc_realisations"] = config.mc;
    j["hypervolume_reference"] = bench.reference();
    j["constraint_handling_pagmo"] = "graded death penalty: feasible (T+/T_ref, H+), infeasible (1000 + CV, 1000 + CV)";
    auto num = [](double x) { return std::isnan(x) ? nlohmann::json(nullptr) : nlohmann::json(x); };
    for (const RunResult& r : runs) {
      j["runs"].push_back({{"algorithm", r.algorithm},
                           {"seed", r.seed},
                           {"wall_s", r.wall_s},
                           {"cpu_s", r.cpu_s},
                           {"outside_share", r.outside_share},
                           {"feasible_eval_us", r.feasible_eval_us},
                           {"infeasible_eval_us", r.infeasible_eval_us},
                           {"hypervolume", r.hypervolume},
                           {"evaluations", r.evaluations},
                           {"feasible_share_evaluations", r.feasible_share_evaluations},
                           {"feasible_share_final", r.feasible_share_final},
                           {"front_size", r.front_size},
                           {"mc_infeasible", num(r.mc_infeasible)},
                           {"chosen_time_hi_s", num(r.chosen_time_hi_s)},
                           {"chosen_danger_hi", num(r.chosen_danger_hi)}});
    }
    for (const auto& [n, m] : med) {
      for (const auto& [k, v] : m) j["medians"][n][k] = num(v);
    }
    std::ofstream out(config.out);
    out << j.dump(2) << '\n';
    if (!out) {
      std::fprintf(stderr, "could not write %s\n", config.out.c_str());
      return 1;
    }
  }
  std::printf("(time_ratio uses the median wall time, as the issue asks; cpu ratio %.4f)\n",
              med["sboa"]["cpu_s"] / med["nsga2"]["cpu_s"]);
  std::printf("time_ratio=%.4f hv_ratio=%.4f\n", med["sboa"]["wall_s"] / med["nsga2"]["wall_s"],
              med["sboa"]["hypervolume"] / med["nsga2"]["hypervolume"]);
  return 0;
}
