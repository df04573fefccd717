// Shared checks of the search (docs/evaluator.md §5): a search against the report of the same
// route; and the search's skip of infeasible routes' objectives ("Infeasible routes in the
// search"): over random routes, a search evaluation that may skip gives bit for bit the constraint
// side (feasibility, CV, violation list and count, clearance, length) of one that computes
// everything, the objectives of the latter whenever it computed them, and the report's violations
// in the report's order.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include "auvplan/evaluation/evaluator.hpp"
#include "support/evaluator_enclosure.hpp"
#include "support/test_seed.hpp"

namespace auvplan::testing {

// A search evaluation against the report of the same route (docs/evaluator.md §5, the search
// CV): the same feasibility, violation kinds and legs, CV 0 iff 0 and never smaller; seabed
// amounts at least the report's, every other amount equal. Returns how many seabed amounts are
// strictly larger.
inline std::size_t expect_search_agrees_with_report(const EvaluationResult& search, const EvaluationResult& report) {
  EXPECT_EQ(search.feasibility, report.feasibility);
  EXPECT_EQ(search.constraint_violation == 0.0, report.constraint_violation == 0.0);
  EXPECT_GE(search.constraint_violation, report.constraint_violation);
  EXPECT_EQ(search.violation_count, report.violation_count);
  std::size_t larger = 0;
  if (search.violations.size() != report.violations.size()) {
    ADD_FAILURE() << "violations listed: " << search.violations.size() << " vs " << report.violations.size();
    return larger;
  }
  for (std::size_t v = 0; v < search.violations.size(); ++v) {
    EXPECT_EQ(search.violations[v].kind, report.violations[v].kind);
    EXPECT_EQ(search.violations[v].leg, report.violations[v].leg);
    if (search.violations[v].kind == ConstraintKind::seabed_clearance) {
      EXPECT_GE(search.violations[v].amount, report.violations[v].amount);
      larger += search.violations[v].amount > report.violations[v].amount ? 1 : 0;
    } else {
      EXPECT_EQ(search.violations[v].amount, report.violations[v].amount);
    }
  }
  return larger;
}

struct SearchSkipCounts {
  std::uint64_t routes = 0;
  std::uint64_t infeasible = 0;
  std::uint64_t skipped = 0;       // results with objectives_computed == false
  std::uint64_t legs_skipped = 0;  // legs whose time was left unbounded by the skip
};

inline SearchSkipCounts expect_search_skip_keeps_the_constraints(const std::shared_ptr<const Environment>& env,
                                                                 EvaluatorOptions options, const char* name,
                                                                 std::uint64_t cases) {
  SearchSkipCounts counts;
  options.search_skips_infeasible_objectives = true;
  auto skipping = Evaluator::create(env, options);
  options.search_skips_infeasible_objectives = false;
  auto computing = Evaluator::create(env, options);
  EXPECT_TRUE(skipping && computing);
  if (!skipping || !computing) return counts;
  auto ws_skip = skipping->make_workspace();
  auto ws_all = computing->make_workspace();
  auto ws_report = skipping->make_workspace();
  RandomStream rs(test_seed(name));
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  const double inf = std::numeric_limits<double>::infinity();
  for (std::uint64_t n = 0; n < cases; ++n) {
    SCOPED_TRACE(std::string(name) + " case " + std::to_string(n));
    const std::vector<double> d = random_decision(*skipping, rs);
    const EvaluationResult& a = skipping->evaluate(d, ws_skip, EvaluationPurpose::search);
    const EvaluationResult& b = computing->evaluate(d, ws_all, EvaluationPurpose::search);
    ++counts.routes;
    counts.infeasible += b.feasible() ? 0 : 1;
    EXPECT_TRUE(b.objectives_computed);
    EXPECT_EQ(a.objectives_computed, b.feasible());  // a search computes the objectives of feasible routes only
    EXPECT_EQ(a.feasibility, b.feasibility);
    EXPECT_EQ(bits(a.constraint_violation), bits(b.constraint_violation));
    EXPECT_EQ(a.violation_count, b.violation_count);
    EXPECT_EQ(a.violations.size(), b.violations.size());
    for (std::size_t v = 0; v < std::min(a.violations.size(), b.violations.size()); ++v) {
      EXPECT_EQ(a.violations[v].kind, b.violations[v].kind) << v;
      EXPECT_EQ(a.violations[v].leg, b.violations[v].leg) << v;
      EXPECT_EQ(bits(a.violations[v].amount), bits(b.violations[v].amount)) << v;
    }
    EXPECT_EQ(a.min_clearance_m, b.min_clearance_m);
    EXPECT_EQ(a.length_m, b.length_m);
    if (a.objectives_computed) {
      EXPECT_EQ(a.time_s, b.time_s);
      EXPECT_EQ(a.danger, b.danger);
      for (std::size_t leg = 0; leg < ws_skip.legs().size(); ++leg) {
        EXPECT_EQ(ws_skip.legs()[leg].time_s, ws_all.legs()[leg].time_s) << leg;
      }
    } else {
      ++counts.skipped;
      EXPECT_FALSE(b.feasible());
      // Uninformative but true enclosures.
      EXPECT_EQ(a.time_s, Interval(0.0, inf));
      EXPECT_EQ(a.danger, Interval(0.0, 1.0));
      EXPECT_LE(b.time_s.lo(), b.time_s.hi());
      EXPECT_TRUE(a.time_s.contains(b.time_s));
      EXPECT_TRUE(a.danger.contains(b.danger));
      for (std::size_t leg = 0; leg < ws_skip.legs().size(); ++leg) {
        const LegRecord& s = ws_skip.legs()[leg];
        const LegRecord& c = ws_all.legs()[leg];
        if (s.pieces == 0 && c.pieces > 0) {
          ++counts.legs_skipped;
          EXPECT_EQ(s.time_s.hi(), inf) << leg;
          EXPECT_TRUE(s.time_s.contains(c.time_s)) << leg;
        }
      }
    }
    // A report never skips, and the skipping search records what the report records, in the
    // report's order (the deferred seabed and turning violations replayed at their places).
    {
      const EvaluationResult& report = skipping->evaluate(d, ws_report);
      EXPECT_TRUE(report.objectives_computed);
      static_cast<void>(expect_search_agrees_with_report(a, report));
    }
    // The plain twin mirrors the skip (the same work for the benchmark); its CV is a plain sum in
    // another order, so only equal up to rounding.
    const PlainEvaluationResult plain_skip = PlainEvaluator(*skipping).evaluate(d, ws_report, EvaluationPurpose::search);
    const PlainEvaluationResult plain_all = PlainEvaluator(*computing).evaluate(d, ws_report, EvaluationPurpose::search);
    EXPECT_EQ(plain_skip.feasible, plain_all.feasible);
    EXPECT_NEAR(plain_skip.constraint_violation, plain_all.constraint_violation,
                1e-12 * std::max(1.0, plain_all.constraint_violation));
    if (plain_all.feasible) {
      EXPECT_EQ(plain_skip.time_hi_s, plain_all.time_hi_s);
      EXPECT_EQ(plain_skip.danger_hi, plain_all.danger_hi);
    }
  }
  std::printf("%s: %llu routes, %llu infeasible, %llu without objectives, %llu legs not bounded\n", name,
              static_cast<unsigned long long>(counts.routes), static_cast<unsigned long long>(counts.infeasible),
              static_cast<unsigned long long>(counts.skipped), static_cast<unsigned long long>(counts.legs_skipped));
  return counts;
}

}  // namespace auvplan::testing
