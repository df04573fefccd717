// Enclosure property of the evaluator on synthetic Map-1-like environments (issue 8); the built-in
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

}  // namespace
}  // namespace auvplan
