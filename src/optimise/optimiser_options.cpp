// Validation and description of OptimiserOptions.
#include "auvplan/optimise/optimiser_options.hpp"

#include <cmath>
#include <sstream>

namespace auvplan::optimise {
namespace {

Unexpected bad(std::string field, std::string expected) {
  return fail(ErrorCode::invalid_argument, std::move(expected), "OptimiserOptions", std::move(field));
}

const char* name_of(DominanceRule r) {
  switch (r) {
    case DominanceRule::pareto_possibility: return "pareto_possibility";
    case DominanceRule::strict_both: return "strict_both";
    case DominanceRule::bounds: return "bounds";
  }
  return "?";
}

}  // namespace

Expected<void> OptimiserOptions::validate() const {
  if (population_size < 2) return bad("population_size", "expected a population of at least 2");
  if (population_size > 100000) return bad("population_size", "expected a population of at most 100000");
  if (threads < 1 || threads > 256) return bad("threads", "expected between 1 and 256 threads");
  if (archive_capacity < 1) return bad("archive_capacity", "expected an archive capacity of at least 1");
  if (budget.kind == BudgetKind::iterations) {
    if (budget.max_iterations < 1) return bad("budget.max_iterations", "expected at least 1 iteration");
    if (budget.max_iterations > (std::size_t{1} << 32)) {
      return bad("budget.max_iterations", "expected at most 2^32 iterations");
    }
  } else {
    if (budget.max_evaluations < population_size) {
      return bad("budget.max_evaluations", "expected at least population_size evaluations");
    }
    if (budget.max_evaluations > (std::size_t{1} << 40)) {
      return bad("budget.max_evaluations", "expected at most 2^40 evaluations");
    }
  }
  if (!(mutation.probability >= 0.0 && mutation.probability <= 1.0)) {
    return bad("mutation.probability", "expected a probability in [0, 1]");
  }
  if (!(mutation.sigma_fraction > 0.0) || !std::isfinite(mutation.sigma_fraction)) {
    return bad("mutation.sigma_fraction", "expected a finite positive fraction of the bound range");
  }
  if (mutation.block_size < 1) return bad("mutation.block_size", "expected a block of at least 1 coordinate");
  if (early_stop.enabled) {
    if (early_stop.window_iterations < 1) return bad("early_stop.window_iterations", "expected a window of at least 1");
    if (!(early_stop.min_relative_improvement >= 0.0) || !std::isfinite(early_stop.min_relative_improvement)) {
      return bad("early_stop.min_relative_improvement", "expected a finite non-negative relative improvement");
    }
  }
  for (double r : hypervolume_reference) {
    if (!std::isfinite(r)) return bad("hypervolume_reference", "expected finite reference coordinates");
  }
  if (!(duplicate_tolerance >= 0.0) || !std::isfinite(duplicate_tolerance)) {
    return bad("duplicate_tolerance", "expected a finite non-negative tolerance");
  }
  return {};
}

std::string OptimiserOptions::describe() const {
  std::ostringstream o;
  o.precision(17);
  o << "seed=" << seed << "\npopulation_size=" << population_size
    << "\nbudget.kind=" << (budget.kind == BudgetKind::iterations ? "iterations" : "evaluations")
    << "\nbudget.max_iterations=" << budget.max_iterations << "\nbudget.max_evaluations=" << budget.max_evaluations
    << "\nthreads=" << threads << "\narchive_capacity=" << archive_capacity << "\ndominance=" << name_of(dominance)
    << "\ncrowding=" << (crowding == CrowdingRule::midpoint ? "midpoint" : "bounds")
    << "\nleader=" << (leader == LeaderRule::per_individual ? "per_individual" : "per_phase")
    << "\nupdate=" << (update == UpdateMode::synchronous ? "synchronous" : "asynchronous")
    << "\nframe=" << (frame == DecisionFrame::lower_bound_origin ? "lower_bound_origin" : "native")
    << "\nmutation.enabled=" << (mutation.enabled ? "true" : "false") << "\nmutation.probability=" << mutation.probability
    << "\nmutation.sigma_fraction=" << mutation.sigma_fraction << "\nmutation.block_size=" << mutation.block_size
    << "\nmutation.mutate_clones=" << (mutation.mutate_clones ? "true" : "false")
    << "\nearly_stop.enabled=" << (early_stop.enabled ? "true" : "false")
    << "\nearly_stop.window_iterations=" << early_stop.window_iterations
    << "\nearly_stop.min_relative_improvement=" << early_stop.min_relative_improvement << "\nhypervolume_reference=";
  for (std::size_t k = 0; k < hypervolume_reference.size(); ++k) o << (k ? "," : "") << hypervolume_reference[k];
  o << "\nduplicate_tolerance=" << duplicate_tolerance << "\n";
  return o.str();
}

}  // namespace auvplan::optimise
