// The interval multi-objective framework's main loop (docs/design/algorithms.md#sec-2-11) for any Strategy.
#include "auvplan/optimise/optimiser.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <exception>
#include <optional>
#include <string>

#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/optimise/hypervolume.hpp"
#include "auvplan/optimise/ranking.hpp"
#include "optimise/streams.hpp"
#include "optimise/thread_pool.hpp"

namespace auvplan::optimise {
namespace {

using detail::stream_purpose;
using detail::StreamKind;

Unexpected bad_problem(std::string field, std::string expected) {
  return fail(ErrorCode::invalid_argument, std::move(expected), "Problem", std::move(field));
}

Expected<void> check_box(std::span<const double> lower, std::span<const double> upper, std::size_t dim,
                         const std::string& what) {
  if (lower.size() != dim || upper.size() != dim) {
    return bad_problem(what, "expected " + std::to_string(dim) + " lower and upper bounds");
  }
  for (std::size_t j = 0; j < dim; ++j) {
    if (!std::isfinite(lower[j]) || !std::isfinite(upper[j]) || !(lower[j] < upper[j])) {
      return bad_problem(what + "[" + std::to_string(j) + "]", "expected finite bounds with lower < upper");
    }
  }
  return {};
}

// The checks on what a problem returned: the optimiser's comparisons need them to be meaningful.
Expected<void> check_fitness(const IntervalFitness& f, std::size_t objectives) {
  if (f.objective_count != objectives) {
    return fail(ErrorCode::internal, "evaluation returned " + std::to_string(f.objective_count) +
                                         " objectives, expected " + std::to_string(objectives),
                "Problem::evaluate", "objective_count");
  }
  for (std::size_t k = 0; k < objectives; ++k) {
    const Interval& x = f.objectives[k];
    if (std::isnan(x.lo()) || std::isnan(x.hi()) || x.lo() > x.hi()) {
      return fail(ErrorCode::internal, "evaluation returned an objective that is NaN or has lower > upper",
                  "Problem::evaluate", "objectives[" + std::to_string(k) + "]");
    }
  }
  if (std::isnan(f.constraint_violation) || f.constraint_violation < 0.0) {
    return fail(ErrorCode::internal, "evaluation returned a constraint violation that is NaN or negative",
                "Problem::evaluate", "constraint_violation");
  }
  if (f.feasible && f.constraint_violation != 0.0) {
    return fail(ErrorCode::internal, "evaluation returned feasible with a non-zero constraint violation",
                "Problem::evaluate", "feasible");
  }
  return {};
}

bool identical_evaluations(const IntervalFitness& a, const IntervalFitness& b) noexcept {
  if (a.feasible != b.feasible || a.constraint_violation != b.constraint_violation) return false;
  // The objectives of an infeasible individual are never read (docs/optimiser.md, "Infeasible
  // individuals"): two infeasible evaluations of equal CV are identical.
  return !a.feasible || same_objectives(a, b, 0.0);
}

class Run {
 public:
  Run(const Problem& problem, Strategy& strategy, const OptimiserOptions& options, const ProgressCallback& progress)
      : problem_(problem),
        strategy_(strategy),
        options_(options),
        progress_(progress),
        archive_(options.archive_capacity, options.dominance, options.crowding, options.duplicate_tolerance) {}

  Expected<OptimiserResult> execute();

 private:
  Expected<void> prepare();
  Expected<void> evaluate(std::span<const std::size_t> rows);
  void propose(const PhaseContext& context, std::size_t phase, std::size_t i);
  void accept(std::size_t phase, std::size_t i);
  void replace(std::size_t i);
  void update_archive();
  std::size_t remaining_evaluations() const noexcept;
  Expected<void> mutation_step();
  bool is_clone(std::size_t i) const noexcept;
  ConvergenceRecord record() const;
  [[nodiscard]] std::span<double> row(std::vector<double>& data, std::size_t i, std::size_t width) const {
    return std::span<double>(data).subspan(i * width, width);
  }

  const Problem& problem_;
  Strategy& strategy_;
  const OptimiserOptions& options_;
  const ProgressCallback& progress_;

  std::size_t n_ = 0;        // population size
  std::size_t dim_ = 0;      // strategy coordinates
  std::size_t ddim_ = 0;     // problem decision vector
  std::size_t k_ = 0;        // objectives
  const DecisionEncoding* encoding_ = nullptr;
  std::vector<double> lower_, upper_, offset_;  // strategy frame bounds and frame offset
  std::vector<double> reference_;

  std::vector<double> pos_, dec_, cand_pos_, cand_dec_;
  std::vector<IntervalFitness> fit_, cand_fit_;
  std::vector<std::optional<Error>> errors_;
  std::vector<std::unique_ptr<EvaluationWorkspace>> workspaces_;
  std::vector<std::vector<double>> shifted_;  // per worker: strategy position + offset, before decoding
  std::optional<detail::ThreadPool> pool_;
  ExternalArchive archive_;
  PopulationRanking ranking_;               // full ranking (when the strategy uses it)
  std::vector<std::size_t> front_;          // first front of the population as it stands
  std::vector<char> in_front_;

  std::size_t iteration_ = 0;
  std::size_t evaluations_ = 0;
};

Expected<void> Run::prepare() {
  if (auto ok = options_.validate(); !ok) return Unexpected(ok.error());
  if (auto ok = strategy_.validate(); !ok) return Unexpected(ok.error());
  ddim_ = problem_.dimension();
  k_ = problem_.objective_count();
  if (ddim_ < 1) return bad_problem("dimension", "expected at least one decision variable");
  if (k_ < 1 || k_ > IntervalFitness::max_objectives) {
    return bad_problem("objective_count", "expected 1 to " + std::to_string(IntervalFitness::max_objectives) +
                                              " objectives");
  }
  if (auto ok = check_box(problem_.lower_bounds(), problem_.upper_bounds(), ddim_, "bounds"); !ok) {
    return Unexpected(ok.error());
  }
  n_ = options_.population_size;
  if (n_ < strategy_.minimum_population()) {
    return fail(ErrorCode::invalid_argument,
                "expected a population of at least " + std::to_string(strategy_.minimum_population()) + " for " +
                    std::string(strategy_.name()),
                "OptimiserOptions", "population_size");
  }
  encoding_ = strategy_.prefers_problem_encoding() ? problem_.encoding() : nullptr;
  std::span<const double> lo = problem_.lower_bounds();
  std::span<const double> hi = problem_.upper_bounds();
  dim_ = ddim_;
  if (encoding_ != nullptr) {
    dim_ = encoding_->encoded_dimension();
    lo = encoding_->encoded_lower_bounds();
    hi = encoding_->encoded_upper_bounds();
    if (auto ok = check_box(lo, hi, dim_, "encoding.bounds"); !ok) return Unexpected(ok.error());
  }
  if (options_.mutation.enabled && options_.mutation.block_size > dim_) {
    return fail(ErrorCode::invalid_argument,
                "expected a mutation block size of at most the dimension " + std::to_string(dim_),
                "OptimiserOptions", "mutation.block_size");
  }
  offset_.assign(dim_, 0.0);
  lower_.resize(dim_);
  upper_.resize(dim_);
  for (std::size_t j = 0; j < dim_; ++j) {
    if (options_.frame == DecisionFrame::lower_bound_origin) offset_[j] = lo[j];
    lower_[j] = lo[j] - offset_[j];
    upper_[j] = hi[j] - offset_[j];
  }
  reference_ = options_.hypervolume_reference.empty() ? problem_.hypervolume_reference()
                                                      : options_.hypervolume_reference;
  if (!reference_.empty() && reference_.size() != k_) {
    return fail(ErrorCode::invalid_argument, "expected one reference value per objective (" + std::to_string(k_) + ")",
                "OptimiserOptions", "hypervolume_reference");
  }
  if (options_.early_stop.enabled && reference_.empty()) {
    return fail(ErrorCode::invalid_argument, "early stop needs a hypervolume reference point", "OptimiserOptions",
                "early_stop.enabled");
  }
  pos_.assign(n_ * dim_, 0.0);
  cand_pos_.assign(n_ * dim_, 0.0);
  dec_.assign(n_ * ddim_, 0.0);
  cand_dec_.assign(n_ * ddim_, 0.0);
  fit_.assign(n_, IntervalFitness{});
  cand_fit_.assign(n_, IntervalFitness{});
  errors_.assign(n_, std::nullopt);
  const std::size_t threads = std::min(options_.threads, n_);
  for (std::size_t w = 0; w < threads; ++w) {
    try {
      auto ws = problem_.make_workspace();
      if (!ws) return fail(ErrorCode::internal, "make_workspace returned no workspace", "Problem", "make_workspace");
      workspaces_.push_back(std::move(ws));
    } catch (const std::exception& e) {
      return fail(ErrorCode::internal, std::string("make_workspace threw: ") + e.what(), "Problem", "make_workspace");
    }
    shifted_.emplace_back(dim_, 0.0);
  }
  pool_.emplace(threads);
  return {};
}

Expected<void> Run::evaluate(std::span<const std::size_t> rows) {
  const detail::ThreadPool::Task task = [&](std::size_t m, std::size_t worker) {
    const std::size_t i = rows[m];
    const std::span<const double> z = std::span<const double>(cand_pos_).subspan(i * dim_, dim_);
    const std::span<double> decision = std::span<double>(cand_dec_).subspan(i * ddim_, ddim_);
    std::vector<double>& x = shifted_[worker];
    for (std::size_t j = 0; j < dim_; ++j) x[j] = z[j] + offset_[j];
    if (encoding_ != nullptr) {
      encoding_->decode(x, decision);
    } else {
      std::copy(x.begin(), x.end(), decision.begin());
    }
    try {
      Expected<IntervalFitness> r = problem_.evaluate(decision, *workspaces_[worker]);
      if (!r) {
        errors_[i] = r.error();
        return;
      }
      if (auto ok = check_fitness(*r, k_); !ok) {
        errors_[i] = ok.error();
        return;
      }
      cand_fit_[i] = *r;
    } catch (const std::exception& e) {
      errors_[i] = make_error(ErrorCode::internal, std::string("evaluation threw: ") + e.what(), "Problem::evaluate");
    } catch (...) {
      errors_[i] = make_error(ErrorCode::internal, "evaluation threw a non-standard exception", "Problem::evaluate");
    }
  };
  pool_->run(rows.size(), task);
  evaluations_ += rows.size();
  for (std::size_t i : rows) {  // the first error in index order, whatever the schedule
    if (errors_[i]) return Unexpected(*errors_[i]);
  }
  return {};
}

void Run::propose(const PhaseContext& context, std::size_t phase, std::size_t i) {
  RandomStream rng = RandomStream::derive(options_.seed, iteration_, i, stream_purpose(phase, StreamKind::move));
  const std::span<double> y = row(cand_pos_, i, dim_);
  strategy_.propose(context, i, rng, y);
  const std::span<const double> parent = row(pos_, i, dim_);
  const bool redraw = strategy_.bound_repair(phase) == BoundRepair::redraw;
  for (std::size_t j = 0; j < dim_; ++j) {
    if (std::isnan(y[j])) y[j] = parent[j];  // a 0 * inf of a heavy-tailed step: no move
    if (redraw && (y[j] < lower_[j] || y[j] > upper_[j])) y[j] = rng.uniform(lower_[j], upper_[j]);
    y[j] = std::clamp(y[j], lower_[j], upper_[j]);
  }
}

void Run::replace(std::size_t i) {
  std::copy_n(cand_pos_.begin() + static_cast<std::ptrdiff_t>(i * dim_), dim_,
              pos_.begin() + static_cast<std::ptrdiff_t>(i * dim_));
  std::copy_n(cand_dec_.begin() + static_cast<std::ptrdiff_t>(i * ddim_), ddim_,
              dec_.begin() + static_cast<std::ptrdiff_t>(i * ddim_));
  fit_[i] = cand_fit_[i];
}

// Acceptance (docs/design/algorithms.md#sec-2-7): dominance decides; between mutually non-dominated evaluations a
// fair coin of the individual's own stream (MOPSO's personal-best rule); identical ones replace.
void Run::accept(std::size_t phase, std::size_t i) {
  if (strategy_.acceptance(phase) == Acceptance::always) {
    replace(i);
    return;
  }
  const IntervalFitness& y = cand_fit_[i];
  const IntervalFitness& x = fit_[i];
  if (constrained_dominates(y, x, options_.dominance)) {
    replace(i);
  } else if (constrained_dominates(x, y, options_.dominance)) {
    return;
  } else if (identical_evaluations(x, y)) {
    replace(i);
  } else {
    RandomStream coin = RandomStream::derive(options_.seed, iteration_, i, stream_purpose(phase, StreamKind::accept));
    if (coin.uniform01() < 0.5) replace(i);
  }
}

// Ranks the population as it now stands (the ranking the next phase and the mutation start from)
// and offers the archive its first front: with any feasible member that front holds exactly the
// feasible non-dominated members (docs/design/algorithms.md#sec-2-5); without one, every member is offered so
// that the archive can keep the smallest violations. Members of later fronts are dominated by a
// first-front member, so offering them would change nothing.
void Run::update_archive() {
  if (strategy_.uses_population_ranking()) {
    rank_population(fit_, options_.dominance, options_.crowding, ranking_);
    front_ = ranking_.fronts.front();
  } else {
    first_front(fit_, options_.dominance, front_);
  }
  in_front_.assign(n_, 0);
  for (std::size_t i : front_) in_front_[i] = 1;
  const bool any_feasible = std::any_of(fit_.begin(), fit_.end(), [](const IntervalFitness& f) { return f.feasible; });
  CandidateRows rows{pos_, dim_, dec_, ddim_, fit_};
  if (any_feasible) {
    rows.rows = front_;
    rows.mutually_non_dominated = true;
  }
  archive_.update(rows);
}

std::size_t Run::remaining_evaluations() const noexcept {
  if (options_.budget.kind == BudgetKind::iterations) return static_cast<std::size_t>(-1);
  return options_.budget.max_evaluations > evaluations_ ? options_.budget.max_evaluations - evaluations_ : 0;
}

// Single-point Gaussian mutation of the disadvantaged members (seed Eq. 18, docs/design/algorithms.md#z10, docs/design/algorithms.md#sec-2-9).
Expected<void> Run::mutation_step() {
  // ranking_ is that of the population after the last phase (update_archive()).
  const std::size_t block = options_.mutation.block_size;
  // A dimension that is not a multiple of the block (a route's control points plus its departure
  // time, docs/evaluator.md#time-varying-currents) ends with one shorter block.
  const std::size_t blocks = (dim_ + block - 1) / block;
  std::vector<std::size_t> mutants;
  for (std::size_t i = 0; i < n_; ++i) {
    if (fit_[i].feasible && in_front_[i] != 0 && !(options_.mutation.mutate_clones && is_clone(i))) continue;
    RandomStream rng = RandomStream::derive(options_.seed, iteration_, i,
                                            stream_purpose(detail::mutation_phase, StreamKind::mutation));
    if (!(rng.uniform01() < options_.mutation.probability)) continue;
    const std::size_t b = static_cast<std::size_t>(rng.uniform_index(blocks));
    const std::span<double> y = row(cand_pos_, i, dim_);
    const std::span<const double> x = row(pos_, i, dim_);
    std::copy(x.begin(), x.end(), y.begin());
    for (std::size_t j = b * block; j < std::min(dim_, (b + 1) * block); ++j) {
      const double sigma = options_.mutation.sigma_fraction * (upper_[j] - lower_[j]);
      y[j] = std::clamp(y[j] + sigma * rng.normal(), lower_[j], upper_[j]);
    }
    mutants.push_back(i);
  }
  if (mutants.size() > remaining_evaluations()) mutants.resize(remaining_evaluations());
  if (mutants.empty()) return {};
  if (auto ok = evaluate(mutants); !ok) return ok;
  for (std::size_t i : mutants) replace(i);  // unconditional (the seed's intent, docs/design/algorithms.md#z10)
  update_archive();
  return {};
}

// Whether member i repeats the position of an earlier member (a population of clones is all in
// the first front, so without this it would never be mutated again).
bool Run::is_clone(std::size_t i) const noexcept {
  const auto xi = pos_.begin() + static_cast<std::ptrdiff_t>(i * dim_);
  for (std::size_t j = 0; j < i; ++j) {
    const auto xj = pos_.begin() + static_cast<std::ptrdiff_t>(j * dim_);
    if (std::equal(xi, xi + static_cast<std::ptrdiff_t>(dim_), xj)) return true;
  }
  return false;
}

ConvergenceRecord Run::record() const {
  ConvergenceRecord r;
  r.iteration = iteration_;
  r.evaluations = evaluations_;
  r.archive_size = archive_.size();
  r.feasible_in_population = static_cast<std::size_t>(
      std::count_if(fit_.begin(), fit_.end(), [](const IntervalFitness& f) { return f.feasible; }));
  std::vector<const IntervalFitness*> members;
  for (const ArchiveMember& m : archive_.members()) members.push_back(&m.fitness);
  r.hypervolume = worst_case_hypervolume(members, reference_);
  return r;
}

Expected<OptimiserResult> Run::execute() {
  if (auto ok = prepare(); !ok) return Unexpected(ok.error());
  OptimiserResult result;
  result.options = options_;
  result.strategy = std::string(strategy_.name());
  result.strategy_options = strategy_.describe_options();
  result.seed = options_.seed;
  result.used_problem_encoding = encoding_ != nullptr;
  result.hypervolume_reference = reference_;

  // Initial population: the problem's own points if it offers them, else uniform in the box.
  std::vector<double> decision(ddim_);
  std::vector<double> encoded(dim_);
  std::vector<std::size_t> all(n_);
  for (std::size_t i = 0; i < n_; ++i) {
    all[i] = i;
    RandomStream rng = RandomStream::derive(options_.seed, 0, i, stream_purpose(detail::initial_phase, StreamKind::init));
    const std::span<double> z = row(cand_pos_, i, dim_);
    if (problem_.initial_decision(i, rng, decision)) {
      if (encoding_ != nullptr) {
        encoding_->encode(decision, encoded);
      } else {
        encoded = decision;
      }
      for (std::size_t j = 0; j < dim_; ++j) z[j] = std::clamp(encoded[j] - offset_[j], lower_[j], upper_[j]);
    } else {
      for (std::size_t j = 0; j < dim_; ++j) z[j] = rng.uniform(lower_[j], upper_[j]);
    }
  }
  if (auto ok = evaluate(all); !ok) return Unexpected(ok.error());
  for (std::size_t i = 0; i < n_; ++i) replace(i);
  update_archive();
  std::vector<double> hv_history;
  {
    const ConvergenceRecord r = record();
    hv_history.push_back(r.hypervolume);
    if (options_.record_history) result.history.push_back(r);
  }

  RunInfo info;
  info.population_size = n_;
  info.dimension = dim_;
  info.objective_count = k_;
  info.seed = options_.seed;
  info.using_problem_encoding = encoding_ != nullptr;
  strategy_.start(info);

  const bool by_iterations = options_.budget.kind == BudgetKind::iterations;
  StopReason stop = by_iterations ? StopReason::iterations : StopReason::evaluations;
  std::vector<std::size_t> batch;
  for (iteration_ = 1;; ++iteration_) {
    if (by_iterations && iteration_ > options_.budget.max_iterations) break;
    if (!by_iterations && remaining_evaluations() == 0) break;
    bool budget_spent = false;
    for (std::size_t phase = 0; phase < strategy_.phases_per_iteration(); ++phase) {
      const std::size_t count = std::min(n_, remaining_evaluations());
      if (count == 0) {
        budget_spent = true;
        break;
      }
      // ranking_ is that of the population as it stands (computed by the last update_archive()).
      PhaseContext::View view;
      view.iteration = iteration_;
      view.phase = phase;
      view.progress_numerator = by_iterations ? iteration_ : evaluations_;
      view.progress_denominator = by_iterations ? options_.budget.max_iterations : options_.budget.max_evaluations;
      view.tau = static_cast<double>(view.progress_numerator) / static_cast<double>(view.progress_denominator);
      view.population_size = n_;
      view.dimension = dim_;
      view.positions = pos_;
      view.fitness = fit_;
      view.ranking = strategy_.uses_population_ranking() ? &ranking_ : nullptr;
      view.archive = &archive_;
      view.lower = lower_;
      view.upper = upper_;
      view.seed = options_.seed;
      view.leader_rule = options_.leader;
      if (options_.leader == LeaderRule::per_phase) {
        RandomStream lr = RandomStream::derive(options_.seed, iteration_, detail::whole_population,
                                               stream_purpose(phase, StreamKind::leader));
        view.phase_leader = archive_.tournament(lr);
      }
      const PhaseContext context(view);
      RandomStream phase_rng = RandomStream::derive(options_.seed, iteration_, detail::whole_population,
                                                    stream_purpose(phase, StreamKind::phase));
      strategy_.begin_phase(context, phase_rng);
      if (options_.update == UpdateMode::synchronous) {
        // Generate every candidate from the phase-start population, evaluate in parallel, then
        // accept in index order: the same result for any number of threads.
        batch.resize(count);
        for (std::size_t i = 0; i < count; ++i) {
          batch[i] = i;
          propose(context, phase, i);
        }
        if (auto ok = evaluate(batch); !ok) return Unexpected(ok.error());
        for (std::size_t i = 0; i < count; ++i) accept(phase, i);
      } else {
        // In-place update: bird i sees the accepted moves of birds < i (context reads pos_).
        for (std::size_t i = 0; i < count; ++i) {
          propose(context, phase, i);
          const std::size_t one[1] = {i};
          if (auto ok = evaluate(one); !ok) return Unexpected(ok.error());
          accept(phase, i);
        }
      }
      update_archive();
      if (remaining_evaluations() == 0) {
        budget_spent = true;
        break;
      }
    }
    if (!budget_spent && options_.mutation.enabled && options_.mutation.probability > 0.0) {
      if (auto ok = mutation_step(); !ok) return Unexpected(ok.error());
    }
    result.iterations = iteration_;
    const ConvergenceRecord r = record();
    hv_history.push_back(r.hypervolume);
    if (options_.record_history) result.history.push_back(r);
    if (progress_) {
      ProgressReport report;
      report.record = r;
      report.max_iterations = by_iterations ? options_.budget.max_iterations : 0;
      report.max_evaluations = by_iterations ? 0 : options_.budget.max_evaluations;
      if (!progress_(report)) {
        stop = StopReason::cancelled;
        break;
      }
    }
    if (options_.early_stop.enabled && iteration_ >= options_.early_stop.window_iterations) {
      const double now = hv_history.back();
      const double then = hv_history[hv_history.size() - 1 - options_.early_stop.window_iterations];
      if (now > 0.0 && now <= then * (1.0 + options_.early_stop.min_relative_improvement)) {
        stop = StopReason::early_stop;
        break;
      }
    }
    if (budget_spent) break;
  }
  result.stop_reason = stop;
  result.evaluations = evaluations_;

  // The archive and the final choice by smoothness (docs/design/algorithms.md#sec-2-10).
  for (const ArchiveMember& m : archive_.members()) {
    ArchiveEntry e;
    e.decision = m.decision;
    e.fitness = m.fitness;
    e.smoothness = problem_.smoothness(m.decision, m.fitness);
    result.archive.push_back(std::move(e));
  }
  std::optional<std::size_t> chosen;
  for (std::size_t a = 0; a < result.archive.size(); ++a) {
    const ArchiveEntry& e = result.archive[a];
    if (!chosen) {
      chosen = a;
      continue;
    }
    const ArchiveEntry& c = result.archive[*chosen];
    if (e.fitness.feasible != c.fitness.feasible) {
      if (e.fitness.feasible) chosen = a;
      continue;
    }
    if (!e.fitness.feasible) {
      if (e.fitness.constraint_violation < c.fitness.constraint_violation) chosen = a;
      continue;
    }
    const double se = std::isnan(e.smoothness) ? HUGE_VAL : e.smoothness;
    const double sc = std::isnan(c.smoothness) ? HUGE_VAL : c.smoothness;
    if (se < sc) chosen = a;
  }
  result.chosen = chosen.value_or(0);
  return result;
}

inline void mix(std::uint64_t& h, std::uint64_t value) noexcept {
  std::uint64_t state = h ^ value;
  h = splitmix64_next(state);
}

}  // namespace

Expected<OptimiserResult> optimise(const Problem& problem, Strategy& strategy, const OptimiserOptions& options,
                                   const ProgressCallback& progress) {
  // The same seed must give the same archive whatever floating-point state the caller left: the
  // strategies' plain-double arithmetic (and the helper threads, which start with a copy of this
  // thread's state) runs in round-to-nearest without FTZ/DAZ. Found by the hostile-FP suite run
  // (docs/testing.md): rounding upward changed the pinned SBOA fingerprint.
  const FpEnvironmentGuard fp_guard;
  Run run(problem, strategy, options, progress);
  return run.execute();
}

std::uint64_t archive_hash(const OptimiserResult& result) noexcept {
  std::uint64_t h = 0x6175767061726368ULL;
  mix(h, result.archive.size());
  for (const ArchiveEntry& e : result.archive) {
    for (double x : e.decision) mix(h, std::bit_cast<std::uint64_t>(x));
    for (std::size_t k = 0; k < e.fitness.objective_count; ++k) {
      mix(h, std::bit_cast<std::uint64_t>(e.fitness.objectives[k].lo()));
      mix(h, std::bit_cast<std::uint64_t>(e.fitness.objectives[k].hi()));
    }
    mix(h, std::bit_cast<std::uint64_t>(e.fitness.constraint_violation));
    mix(h, e.fitness.feasible ? 1U : 0U);
  }
  mix(h, result.chosen);
  return h;
}

}  // namespace auvplan::optimise
