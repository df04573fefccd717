// The C API from C++: separate handles used concurrently from separate threads give the same
// results as sequential use (no shared state), and no exception escapes on bad input.
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <cmath>
#include <thread>
#include <vector>

#include "auvplan/c/auvplan.h"

namespace {

// The chosen route of a short plan on paper-map1 (see tests/c_api/c_api_test.c).
constexpr std::array<double, 12> kRoute = {123.444137, 1.425354, 10.921,   124.043030, 2.475114, 12.607,
                                           125.186154, 3.125073, 1142.428, 124.966811, 2.915392, 1056.488};

struct Outcome {
  int rc = -1;
  int overall = -1;
  auvplan_interval time{0, 0};
  auvplan_interval danger{0, 0};
};

Outcome run_once(double hull_radius_m) {
  Outcome o;
  auvplan_scenario* s = nullptr;
  o.rc = auvplan_scenario_load("paper-map1", &s);
  if (o.rc != AUVPLAN_OK) return o;
  auvplan_certificate* c = nullptr;
  o.rc = auvplan_certify_route(s, 4, kRoute.data(), hull_radius_m, &c);
  if (o.rc == AUVPLAN_OK) {
    auvplan_certificate_overall(c, &o.overall);
    auvplan_certificate_time_s(c, &o.time);
    auvplan_certificate_danger(c, &o.danger);
  }
  auvplan_certificate_free(c);
  auvplan_scenario_free(s);
  return o;
}

TEST(CApiThreads, SeparateHandlesInSeparateThreadsGiveTheSequentialResults) {
  const Outcome reference = run_once(10.0);
  ASSERT_EQ(reference.rc, AUVPLAN_OK);
  std::vector<Outcome> outcomes(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < outcomes.size(); ++t) threads.emplace_back([&, t] { outcomes[t] = run_once(10.0); });
  for (auto& th : threads) th.join();
  for (const Outcome& o : outcomes) {
    EXPECT_EQ(o.rc, AUVPLAN_OK);
    EXPECT_EQ(o.overall, reference.overall);
    EXPECT_EQ(o.time.lo, reference.time.lo);
    EXPECT_EQ(o.time.hi, reference.time.hi);
    EXPECT_EQ(o.danger.hi, reference.danger.hi);
  }
}

TEST(CApiThreads, BadArgumentsReturnCodesNotExceptions) {
  EXPECT_EQ(auvplan_scenario_load(nullptr, nullptr), AUVPLAN_INVALID_ARGUMENT);
  auvplan_scenario* s = nullptr;
  EXPECT_NE(auvplan_scenario_load("no-such-builtin", &s), AUVPLAN_OK);
  EXPECT_EQ(s, nullptr);
  EXPECT_EQ(auvplan_certify_route(nullptr, 4, kRoute.data(), 0.0, nullptr), AUVPLAN_INVALID_ARGUMENT);
  ASSERT_EQ(auvplan_scenario_load("paper-map1", &s), AUVPLAN_OK);
  auvplan_evaluation* e = nullptr;
  EXPECT_EQ(auvplan_evaluate_route(s, 4, nullptr, &e), AUVPLAN_INVALID_ARGUMENT);
  EXPECT_EQ(e, nullptr);
  EXPECT_NE(std::string(auvplan_scenario_last_error(s)).find("lon_lat_depth"), std::string::npos);
  const double inf_route[] = {INFINITY, 1.0, 10.0};
  EXPECT_EQ(auvplan_evaluate_route(s, 1, inf_route, &e), AUVPLAN_NON_FINITE_INPUT);
  auvplan_scenario_free(s);
}

}  // namespace
