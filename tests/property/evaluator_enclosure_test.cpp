// Enclosure property of the evaluator on synthetic Map-1-like environments (docs/evaluator.md#enclosure-property); the built-in
// Map 1 and the real Paria scenario are in tests/integration/evaluator_scenarios_test.cpp.
#include <gtest/gtest.h>

#include "support/evaluator_enclosure.hpp"
#include "support/synthetic_environment.hpp"

namespace auvplan {
namespace {

using testing::run_enclosure;

TEST(EvaluatorEnclosure, RealisedTimeAndDangerLieInsideTheIntervalsOnSyntheticMap1) {
  run_enclosure(testing::make_synthetic_environment(), "EvaluatorEnclosure.SyntheticMap1",
                auvplan::testing::scaled_cases(500), 200);
}

TEST(EvaluatorEnclosure, HoldsWithWideDirectionArcsAndLargeSpeedBoxes) {
  testing::SyntheticOptions o;
  o.speed_halfwidth_mps = 0.3;
  o.direction_halfwidth_rad = 2.0;  // arcs of 229 degrees
  o.hazard_radius_m = 15000.0;
  o.seed = 7;
  run_enclosure(testing::make_synthetic_environment(o), "EvaluatorEnclosure.WideBoxes", auvplan::testing::scaled_cases(200),
                100);
}

TEST(EvaluatorEnclosure, HoldsOnFineGridsWithManyCrossingsPerLeg) {
  testing::SyntheticOptions o;
  o.nx = 160;
  o.ny = 160;
  o.cell_m = 2775.0;
  o.seed = 11;
  run_enclosure(testing::make_synthetic_environment(o), "EvaluatorEnclosure.FineGrid", auvplan::testing::scaled_cases(100),
                50);
}

// Time-varying currents (docs/evaluator.md#time-varying-currents) (12 snapshots 10 h apart, turning by 0.7 rad and changing speed
// between snapshots), realisations drawn per snapshot and flown time-consistently. First with the
// fixed departure at the first snapshot, then with a departure window of 3 days in the decision.
TEST(EvaluatorEnclosure, HoldsForTimeConsistentRealisationsOfATimeVaryingField) {
  run_enclosure(testing::make_time_varying_environment(), "EvaluatorEnclosure.TimeVarying",
                auvplan::testing::scaled_cases(500), 200);
}

TEST(EvaluatorEnclosure, HoldsWhenTheDepartureIsADecisionVariable) {
  auto env = testing::make_time_varying_environment({}, 16, 6.0 * 3600.0);
  EvaluatorOptions options;
  options.departure_earliest_s = env->currents.times_s.front() - 86400.0;  // before the data: persistence
  options.departure_latest_s = env->currents.times_s.front() + 2.0 * 86400.0;
  run_enclosure(env, "EvaluatorEnclosure.DepartureWindow", auvplan::testing::scaled_cases(200), 100, options);
}

}  // namespace
}  // namespace auvplan
