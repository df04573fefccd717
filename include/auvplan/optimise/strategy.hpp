// Strategy: the move operators of one metaheuristic (SBOA, WOA, JAYA, BOA, SSWO, or a user's own),
// plugged into the shared interval framework (docs/design/algorithms.md#sec-3: archive, leader, sorting,
// acceptance and mutation are the framework's; only the moves and the acceptance kind differ).
//
// To add a strategy: derive from Strategy, say how many phases an iteration has and which
// acceptance each phase uses, and write propose(). Nothing in the framework changes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/optimise/external_archive.hpp"
#include "auvplan/optimise/interval_fitness.hpp"
#include "auvplan/optimise/optimiser_options.hpp"
#include "auvplan/optimise/ranking.hpp"
#include "auvplan/random/random_stream.hpp"

namespace auvplan::optimise {

enum class Acceptance : std::uint8_t {
  greedy = 0,  // replace if new dominates (constrained), keep if old dominates, else a coin (2.7)
  always = 1,  // unconditional replacement (WOA)
};

enum class BoundRepair : std::uint8_t {
  clamp = 0,   // clamp each coordinate to [lb, ub] (SBOA, WOA, JAYA, BOA)
  redraw = 1,  // re-draw an out-of-bounds coordinate uniformly in [lb, ub] (SWO)
};

// What a strategy sees while it proposes candidates: the population as it stood at the start of
// the phase (synchronous update), its ranking, the archive and the leader. All coordinates are in
// the strategies' frame (lower bound 0 by default, docs/design/algorithms.md#z32) and, if used, the problem's encoding.
class PhaseContext {
 public:
  struct View {
    std::size_t iteration = 1;          // t = 1..T
    std::size_t phase = 0;              // phase of the iteration, 0-based
    double tau = 0.0;                   // progress t/T (or evaluations/E for evaluation budgets)
    std::uint64_t progress_numerator = 0;    // tau = numerator / denominator exactly
    std::uint64_t progress_denominator = 1;
    std::size_t population_size = 0;
    std::size_t dimension = 0;
    std::span<const double> positions;  // population_size * dimension, row-major
    std::span<const IntervalFitness> fitness;
    const PopulationRanking* ranking = nullptr;
    const ExternalArchive* archive = nullptr;
    std::span<const double> lower;      // dimension
    std::span<const double> upper;      // dimension
    std::uint64_t seed = 0;
    LeaderRule leader_rule = LeaderRule::per_individual;
    std::size_t phase_leader = 0;       // archive index used when leader_rule == per_phase
  };
  explicit PhaseContext(const View& view) noexcept : v_(view) {}

  [[nodiscard]] std::size_t iteration() const noexcept { return v_.iteration; }
  [[nodiscard]] std::size_t phase() const noexcept { return v_.phase; }
  [[nodiscard]] double tau() const noexcept { return v_.tau; }
  // tau <= num / den, decided in integers (stage boundaries t <= T/3 without rounding doubt).
  [[nodiscard]] bool progress_at_most(std::uint64_t num, std::uint64_t den) const noexcept {
    // Counts stay far below 2^40 and num, den are tiny, so the products cannot overflow.
    return v_.progress_numerator * den <= num * v_.progress_denominator;
  }
  // tau < num / den, decided in integers.
  [[nodiscard]] bool progress_below(std::uint64_t num, std::uint64_t den) const noexcept {
    return v_.progress_numerator * den < num * v_.progress_denominator;
  }
  [[nodiscard]] std::size_t population_size() const noexcept { return v_.population_size; }
  [[nodiscard]] std::size_t dimension() const noexcept { return v_.dimension; }
  [[nodiscard]] std::span<const double> position(std::size_t i) const noexcept {
    return v_.positions.subspan(i * v_.dimension, v_.dimension);
  }
  [[nodiscard]] const IntervalFitness& fitness(std::size_t i) const noexcept { return v_.fitness[i]; }
  [[nodiscard]] std::size_t rank(std::size_t i) const noexcept { return v_.ranking->rank[i]; }
  [[nodiscard]] double crowding(std::size_t i) const noexcept { return v_.ranking->crowding[i]; }
  // Crowded comparison (2.8): is a fitter than b?
  [[nodiscard]] bool fitter(std::size_t a, std::size_t b) const noexcept {
    return crowded_fitter(*v_.ranking, v_.fitness, a, b);
  }
  // The least fit member by the crowded comparison (JAYA's "worst": last front, smallest crowding).
  [[nodiscard]] std::size_t worst_index() const noexcept;
  [[nodiscard]] std::span<const double> lower() const noexcept { return v_.lower; }
  [[nodiscard]] std::span<const double> upper() const noexcept { return v_.upper; }
  [[nodiscard]] const ExternalArchive& archive() const noexcept { return *v_.archive; }
  // The leader ("x_best", 2.6) for individual i: a binary crowding tournament on the archive with
  // its own random stream (seed, iteration, i, phase), so asking twice gives the same leader.
  [[nodiscard]] std::span<const double> leader(std::size_t i) const noexcept;

 private:
  View v_;
};

// Per-run facts given to Strategy::start.
struct RunInfo {
  std::size_t population_size = 0;
  std::size_t dimension = 0;
  std::size_t objective_count = 0;
  std::uint64_t seed = 0;
  bool using_problem_encoding = false;
};

class Strategy {
 public:
  virtual ~Strategy() = default;

  // Stable lower-case name ("sboa").
  [[nodiscard]] virtual std::string_view name() const noexcept = 0;
  // "key=value" lines of the strategy's own effective options.
  [[nodiscard]] virtual std::string describe_options() const { return {}; }
  // Phases (each: one candidate per individual, then acceptance and an archive update).
  [[nodiscard]] virtual std::size_t phases_per_iteration() const noexcept = 0;
  [[nodiscard]] virtual Acceptance acceptance(std::size_t phase) const noexcept {
    static_cast<void>(phase);
    return Acceptance::greedy;
  }
  [[nodiscard]] virtual BoundRepair bound_repair(std::size_t phase) const noexcept {
    static_cast<void>(phase);
    return BoundRepair::clamp;
  }
  // Whether propose()/begin_phase() use rank(), crowding(), fitter() or worst_index(). When false
  // the framework computes only the first front of the population (cheaper); the default is true.
  [[nodiscard]] virtual bool uses_population_ranking() const noexcept { return true; }
  // Checks the strategy's own options; optimise() calls it before any work.
  [[nodiscard]] virtual Expected<void> validate() const { return {}; }
  // Smallest population the moves need (e.g. 3 distinct partners).
  [[nodiscard]] virtual std::size_t minimum_population() const noexcept { return 2; }
  // Whether the strategy moves in the problem's DecisionEncoding when the problem offers one.
  [[nodiscard]] virtual bool prefers_problem_encoding() const noexcept { return false; }

  // Called once at the start of a run (reset any per-run state here).
  virtual void start(const RunInfo& info) { static_cast<void>(info); }
  // Called once per phase, before any propose(), with a stream of its own (seed, t, -, phase):
  // draw here what the original draws once per iteration (SBOA's r and X_rand, SWO's permutation).
  virtual void begin_phase(const PhaseContext& context, RandomStream& rng) {
    static_cast<void>(context);
    static_cast<void>(rng);
  }
  // Write individual i's candidate into y (dimension entries). rng is i's own stream for this
  // phase (seed, t, i, phase). The framework repairs bounds afterwards (bound_repair) and maps
  // non-finite coordinates back to the parent's value.
  virtual void propose(const PhaseContext& context, std::size_t i, RandomStream& rng, std::span<double> y) const = 0;
};

}  // namespace auvplan::optimise
