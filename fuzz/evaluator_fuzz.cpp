// Fuzzes the rigorous evaluator on arbitrary decision vectors over the built-in paper-map1
// environment (built once). Each coordinate comes from the bytes either as a raw double (NaN,
// +-Inf, subnormals, huge values) or as a fraction of the decision box slightly widened beyond it
// (most routes then reach the interesting, nearly feasible part of the space). Invariants
// (docs/evaluator.md), with the caller's floating-point environment chosen by the last byte
// (FTZ/DAZ, any rounding mode): no crash, no UB; every interval well-formed (lo <= hi, no NaN); danger in
// [0, 1]; CV >= 0 and CV == 0 iff feasible; feasible => finite T+; a non-finite decision is
// infeasible; the search purpose gives the report's verdict and, for a feasible route, its
// objectives (an infeasible one's left out: docs/evaluator.md section 5); a twin evaluator whose
// legs all take the general walk gives the same report bit for bit; and for one realisation
// sampled from the input (alternately uniform and extreme),
// the realised time and danger lie inside the reported intervals (the rigour contract, docs/design/conventions.md
// section 3; tolerances as tests/support/evaluator_enclosure.hpp: the plain-double oracle's own
// rounding). A third evaluator checks the curve between the samples (EvaluatorOptions::
// between_samples = curve): its search gives its report's verdict, it is stricter (a route feasible
// with the curve is feasible without), and its time, danger, length and clearance are the
// sampled report's (the curve changes only the constraints).
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "fuzz_input.hpp"

namespace {

// The evaluator, and a twin of it on the same environment whose legs all take the general walk
// (EvaluatorOptions::ordered_leg_fast_path off), built once.
struct Evaluators {
  auvplan::Evaluator fast;
  auvplan::Evaluator general;
  auvplan::Evaluator curve;
};

const Evaluators& evaluators() {
  static const Evaluators instance = [] {
    auto scenario = auvplan::builtin_scenario("paper-map1");
    if (!scenario) std::abort();
    auto environment = auvplan::build_environment(*scenario);
    if (!environment) std::abort();
    auto shared = std::make_shared<const auvplan::Environment>(std::move(*environment));
    auvplan::EvaluatorOptions options = auvplan::evaluator_options_for(*scenario);
    auto ev = auvplan::Evaluator::create(shared, options);
    options.ordered_leg_fast_path = false;
    auto general = auvplan::Evaluator::create(shared, options);
    options.ordered_leg_fast_path = true;
    options.between_samples = auvplan::BetweenSamples::curve;
    auto curve = auvplan::Evaluator::create(shared, options);
    if (!ev || !general || !curve) std::abort();
    return Evaluators{std::move(*ev), std::move(*general), std::move(*curve)};
  }();
  return instance;
}

bool well_formed(const auvplan::Interval& x) {
  return !std::isnan(x.lo()) && !std::isnan(x.hi()) && x.lo() <= x.hi();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace auvplan;
  const Evaluator& ev = evaluators().fast;
  static auto workspace = ev.make_workspace();
  fuzzing::FuzzInput in(data, size);
  const auto upper = ev.frame().upper_bounds();
  std::vector<double> decision(ev.decision_size());
  bool finite = true;
  for (std::size_t i = 0; i < decision.size(); ++i) {
    const auto mode = in.take<std::uint8_t>();
    if (mode % 8 == 7) {
      decision[i] = in.take<double>();
    } else {
      const double fraction = static_cast<double>(in.take<std::uint16_t>()) / 65535.0;
      decision[i] = (-0.05 + 1.1 * fraction) * upper[i];
    }
    finite = finite && std::isfinite(decision[i]);
  }
  const EvaluationResult& r = [&]() -> const EvaluationResult& {
    const fuzzing::HostileFpScope hostile(fuzzing::last_byte(data, size));
    return ev.evaluate(decision, workspace);
  }();
  AUVPLAN_FUZZ_CHECK(well_formed(r.time_s) && r.time_s.lo() >= 0.0);
  AUVPLAN_FUZZ_CHECK(well_formed(r.danger) && r.danger.lo() >= 0.0 && r.danger.hi() <= 1.0);
  AUVPLAN_FUZZ_CHECK(well_formed(r.length_m) && r.length_m.lo() >= 0.0);
  AUVPLAN_FUZZ_CHECK(!std::isnan(r.min_clearance_m.lo()) && !std::isnan(r.min_clearance_m.hi()));
  AUVPLAN_FUZZ_CHECK(r.constraint_violation >= 0.0);
  AUVPLAN_FUZZ_CHECK(r.feasible() == (r.constraint_violation == 0.0));
  if (r.feasible()) AUVPLAN_FUZZ_CHECK(std::isfinite(r.time_s.hi()) && std::isfinite(r.smoothness));
  AUVPLAN_FUZZ_CHECK(r.objectives_computed || !r.feasible());
  {
    // The search (what every plan evaluates): the report's verdict; for a feasible route the
    // report's objectives; for an infeasible one the trivial enclosures, which contain the
    // report's (docs/evaluator.md §5, "Infeasible routes in the search").
    static auto search_workspace = ev.make_workspace();
    const EvaluationResult& s = [&]() -> const EvaluationResult& {
      const fuzzing::HostileFpScope hostile(fuzzing::last_byte(data, size));
      return ev.evaluate(decision, search_workspace, EvaluationPurpose::search);
    }();
    AUVPLAN_FUZZ_CHECK(s.feasible() == r.feasible());
    AUVPLAN_FUZZ_CHECK(s.constraint_violation >= 0.0 && (s.constraint_violation == 0.0) == s.feasible());
    AUVPLAN_FUZZ_CHECK(s.objectives_computed == s.feasible());
    if (s.objectives_computed) {
      AUVPLAN_FUZZ_CHECK(s.time_s == r.time_s && s.danger == r.danger);
    } else {
      AUVPLAN_FUZZ_CHECK(s.time_s.contains(r.time_s) && s.danger.contains(r.danger));
    }
  }
  {
    // The general walk for every leg gives bit for bit the same report (docs/evaluator.md#ordered-leg-walk,
    // the ordered-leg fast path).
    static auto general_workspace = evaluators().general.make_workspace();
    const EvaluationResult& g = [&]() -> const EvaluationResult& {
      const fuzzing::HostileFpScope hostile(fuzzing::last_byte(data, size));
      return evaluators().general.evaluate(decision, general_workspace);
    }();
    AUVPLAN_FUZZ_CHECK(g.time_s == r.time_s && g.danger == r.danger && g.length_m == r.length_m);
    AUVPLAN_FUZZ_CHECK(g.min_clearance_m == r.min_clearance_m && g.violation_count == r.violation_count);
    AUVPLAN_FUZZ_CHECK(g.constraint_violation == r.constraint_violation && g.feasibility == r.feasibility);
  }
  {
    // The curve between the samples: stricter, same objectives, and the search agrees.
    static auto curve_workspace = evaluators().curve.make_workspace();
    static auto curve_search_workspace = evaluators().curve.make_workspace();
    const fuzzing::HostileFpScope hostile(fuzzing::last_byte(data, size));
    const EvaluationResult& c = evaluators().curve.evaluate(decision, curve_workspace);
    const EvaluationResult& cs = evaluators().curve.evaluate(decision, curve_search_workspace, EvaluationPurpose::search);
    AUVPLAN_FUZZ_CHECK(c.constraint_violation >= 0.0 && c.feasible() == (c.constraint_violation == 0.0));
    AUVPLAN_FUZZ_CHECK(cs.feasible() == c.feasible() && cs.violation_count == c.violation_count);
    AUVPLAN_FUZZ_CHECK(!c.feasible() || r.feasible());
    AUVPLAN_FUZZ_CHECK(c.violation_count >= r.violation_count);
    AUVPLAN_FUZZ_CHECK(c.time_s == r.time_s && c.danger == r.danger && c.length_m == r.length_m);
    AUVPLAN_FUZZ_CHECK(c.min_clearance_m == r.min_clearance_m);
  }
  if (!finite) {
    AUVPLAN_FUZZ_CHECK(!r.feasible());
    return 0;
  }
  const Interval time = r.time_s;
  const Interval danger = r.danger;
  RandomStream stream(in.take<std::uint64_t>());
  static Realisation realisation;
  ev.sample_realisation(stream, in.take<std::uint8_t>() % 2 == 0 ? RealisationSampling::uniform
                                                                  : RealisationSampling::extremes,
                        realisation);
  const RealisedValues v = ev.evaluate_realisation(decision, realisation, workspace);
  const double tolerance = 1e-9 * (std::isfinite(v.time_s) ? v.time_s : 0.0);
  AUVPLAN_FUZZ_CHECK(v.time_s >= time.lo() - tolerance && v.time_s <= time.hi() + tolerance);
  AUVPLAN_FUZZ_CHECK(v.danger >= danger.lo() - 1e-12 && v.danger <= danger.hi() + 1e-12);
  return 0;
}
