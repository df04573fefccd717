// Non-dominated sorting, crowding, archive, leader and hypervolume on hand-made fronts
// (docs/design/algorithms.md#sec-10-3).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "auvplan/optimise/external_archive.hpp"
#include "auvplan/optimise/hypervolume.hpp"
#include "auvplan/optimise/ranking.hpp"
#include "support/test_seed.hpp"

namespace auvplan::optimise {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// A member with midpoints (a, b) and half-width r in both objectives.
IntervalFitness at(double a, double b, double r = 0.0) {
  IntervalFitness f;
  f.set_objectives({Interval(a - r, a + r), Interval(b - r, b + r)});
  return f;
}
IntervalFitness infeasible(double cv) {
  IntervalFitness f = at(cv, -cv);
  f.feasible = false;
  f.constraint_violation = cv;
  return f;
}

TEST(NonDominatedSort, PeelsHandMadeFrontsInOrder) {
  // Front 1: (1,5) (2,3) (3,2) (5,1); front 2: (2,5) (4,3); front 3: (5,5); then infeasibles by CV.
  const std::vector<IntervalFitness> pop{at(5, 5, 0.1), at(1, 5, 0.2), infeasible(2.0), at(2, 3), at(4, 3, 0.5),
                                         at(3, 2), infeasible(1.0), at(5, 1), at(2, 5)};
  std::vector<std::size_t> rank;
  const auto fronts = non_dominated_fronts(pop, DominanceRule::pareto_possibility, rank);
  ASSERT_EQ(fronts.size(), 5U);
  EXPECT_EQ(fronts[0], (std::vector<std::size_t>{1, 3, 5, 7}));
  EXPECT_EQ(fronts[1], (std::vector<std::size_t>{4, 8}));
  EXPECT_EQ(fronts[2], (std::vector<std::size_t>{0}));
  EXPECT_EQ(fronts[3], (std::vector<std::size_t>{6}));
  EXPECT_EQ(fronts[4], (std::vector<std::size_t>{2}));
  EXPECT_EQ(rank[4], 1U);
  EXPECT_EQ(rank[2], 4U);
}

TEST(NonDominatedSort, StrictBothKeepsEqualDangerPathsInOneFront) {
  // Two paths with danger [0,0]: the default ranks the slower one second, strict_both does not.
  const std::vector<IntervalFitness> pop{at(300, 0), at(500, 0)};
  std::vector<std::size_t> rank;
  EXPECT_EQ(non_dominated_fronts(pop, DominanceRule::pareto_possibility, rank).size(), 2U);
  EXPECT_EQ(non_dominated_fronts(pop, DominanceRule::strict_both, rank).size(), 1U);
}

TEST(Crowding, HandMadeFrontGetsNsgaIiDistancesAndInfiniteExtremes) {
  const std::vector<IntervalFitness> pop{at(1, 5), at(2, 3), at(3, 2), at(5, 1)};
  const std::vector<std::size_t> front{0, 1, 2, 3};
  std::vector<double> c(4);
  std::vector<double> w(4);
  front_crowding(pop, front, CrowdingRule::midpoint, c, w);
  EXPECT_EQ(c[0], inf);
  EXPECT_EQ(c[3], inf);
  // (2,3): f1 neighbours 1 and 3 over range 4, f2 neighbours 2 and 5 over range 4: 0.5 + 0.75.
  EXPECT_DOUBLE_EQ(c[1], 1.25);
  // (3,2): f1 neighbours 2 and 5: 0.75; f2 neighbours 1 and 3: 0.5.
  EXPECT_DOUBLE_EQ(c[2], 1.25);
}

TEST(Crowding, MidpointRuleIgnoresWidthsButBoundsRuleSeesThem) {
  // Same midpoints, an extreme member much wider: midpoint crowding is unchanged, bounds crowding
  // (four coordinates lo1, hi1, lo2, hi2, whose ranges the wide extreme changes) is not.
  const std::vector<IntervalFitness> narrow{at(1, 5), at(2, 3), at(3, 2), at(5, 1)};
  std::vector<IntervalFitness> wide = narrow;
  wide[3] = at(5, 1, 0.4);
  const std::vector<std::size_t> front{0, 1, 2, 3};
  std::vector<double> c1(4), c2(4), w(4);
  front_crowding(narrow, front, CrowdingRule::midpoint, c1, w);
  front_crowding(wide, front, CrowdingRule::midpoint, c2, w);
  EXPECT_DOUBLE_EQ(c1[2], c2[2]);
  EXPECT_GT(w[3], w[2]);  // the width tie-break value sees the wider member
  front_crowding(narrow, front, CrowdingRule::bounds, c1, w);
  EXPECT_DOUBLE_EQ(c1[2], 2.5);  // each of lo and hi repeats the midpoint geometry: 2 * 1.25
  front_crowding(wide, front, CrowdingRule::bounds, c2, w);
  EXPECT_NE(c1[2], c2[2]);
}

TEST(Crowding, EqualObjectiveGivesNoContributionButExtremesStayInfinite) {
  const std::vector<IntervalFitness> pop{at(1, 0), at(2, 0), at(3, 0)};
  const std::vector<std::size_t> front{0, 1, 2};
  std::vector<double> c(3), w(3);
  front_crowding(pop, front, CrowdingRule::midpoint, c, w);
  EXPECT_EQ(c[0], inf);
  EXPECT_EQ(c[2], inf);
  EXPECT_DOUBLE_EQ(c[1], 1.0);  // only f1 contributes: (3 - 1) / 2
}

TEST(CrowdedComparison, OrdersByViolationRankCrowdingWidthIndex) {
  const std::vector<IntervalFitness> pop{at(1, 5), at(2, 3), at(3, 2), at(5, 1), at(4, 4), infeasible(1.0),
                                         infeasible(0.5)};
  PopulationRanking ranking;
  rank_population(pop, DominanceRule::pareto_possibility, CrowdingRule::midpoint, ranking);
  EXPECT_TRUE(crowded_fitter(ranking, pop, 0, 1));  // both rank 0: infinite crowding first
  EXPECT_TRUE(crowded_fitter(ranking, pop, 1, 4));  // rank 0 before rank 1
  EXPECT_TRUE(crowded_fitter(ranking, pop, 4, 6));  // feasible before infeasible
  EXPECT_TRUE(crowded_fitter(ranking, pop, 6, 5));  // smaller violation first
  EXPECT_TRUE(crowded_fitter(ranking, pop, 1, 2));  // equal crowding and width: smaller index
  EXPECT_FALSE(crowded_fitter(ranking, pop, 2, 1));
}

struct Rows {
  std::vector<double> positions;
  std::vector<IntervalFitness> fitness;
  CandidateRows view() const { return {positions, 1, positions, 1, fitness}; }
};
Rows rows(const std::vector<IntervalFitness>& f) {
  Rows r;
  r.fitness = f;
  for (std::size_t i = 0; i < f.size(); ++i) r.positions.push_back(static_cast<double>(i) + 0.5);
  return r;
}

TEST(Archive, KeepsOnlyFeasibleNonDominatedMembersWithoutDuplicates) {
  ExternalArchive archive(7, DominanceRule::pareto_possibility, CrowdingRule::midpoint, 1e-12);
  const Rows r = rows({at(1, 5), at(2, 3), at(2, 3), at(4, 4), infeasible(0.1), at(5, 1)});
  archive.update(r.view());
  ASSERT_EQ(archive.size(), 3U);  // (1,5) (2,3) (5,1); the duplicate, (4,4) and the infeasible are out
  EXPECT_TRUE(archive.all_feasible());
  EXPECT_EQ(archive.members()[1].fitness.objectives[0].lo(), 2.0);
}

TEST(Archive, WithoutFeasibleMembersKeepsTheSmallestViolations) {
  ExternalArchive archive(2, DominanceRule::pareto_possibility, CrowdingRule::midpoint, 1e-12);
  Rows r = rows({infeasible(3.0), infeasible(1.0), infeasible(2.0)});
  archive.update(r.view());
  ASSERT_EQ(archive.size(), 2U);
  EXPECT_EQ(archive.members()[0].fitness.constraint_violation, 1.0);
  EXPECT_EQ(archive.members()[1].fitness.constraint_violation, 2.0);
  // The first feasible candidate displaces them all.
  Rows feasible_rows = rows({at(9, 9)});
  feasible_rows.positions = {7.5};
  archive.update(feasible_rows.view());
  ASSERT_EQ(archive.size(), 1U);
  EXPECT_TRUE(archive.all_feasible());
}

TEST(Archive, IterativeTruncationKeepsExtremesAndRemovesTheMostCrowded) {
  // Eight points on a line front; (2.1, 7.9) crowds (2, 8). Capacity 4.
  ExternalArchive archive(4, DominanceRule::pareto_possibility, CrowdingRule::midpoint, 1e-12);
  const Rows r = rows({at(0, 10), at(2, 8), at(2.1, 7.9), at(4, 6), at(5, 5), at(6, 4), at(8, 2), at(10, 0)});
  archive.update(r.view());
  ASSERT_EQ(archive.size(), 4U);
  std::vector<double> f1;
  for (const auto& m : archive.members()) f1.push_back(m.fitness.objectives[0].lo());
  EXPECT_EQ(f1.front(), 0.0);  // extremes survive
  EXPECT_EQ(f1.back(), 10.0);
  // Removal order by the rules of docs/design/algorithms.md#sec-2-5: 5 (crowding 0.4, tied with 2.1: the later
  // member goes), 2.1 (0.4), 8 (all interior 0.8: the last), 4 (0.8, tied with 2: the later).
  EXPECT_EQ(f1, (std::vector<double>{0.0, 2.0, 6.0, 10.0}));
  EXPECT_EQ(archive.members().front().crowding, inf);
}

TEST(Archive, TruncationTieRemovesTheWiderMember) {
  // (1,1) and (1,1)-with-width have equal midpoints (not duplicates: widths differ); capacity 3 of 4.
  ExternalArchive archive(3, DominanceRule::pareto_possibility, CrowdingRule::midpoint, 1e-12);
  const Rows r = rows({at(0, 2), at(1, 1, 0.3), at(1, 1), at(2, 0)});
  archive.update(r.view());
  ASSERT_EQ(archive.size(), 3U);
  EXPECT_EQ(archive.members()[1].fitness.objectives[0].lo(), 1.0);  // the narrow one stayed
}

// Reference: truncation by full recomputation of front_crowding after every removal.
std::vector<double> naive_truncation(std::vector<IntervalFitness> set, std::size_t capacity, CrowdingRule rule) {
  while (set.size() > capacity) {
    std::vector<std::size_t> all(set.size());
    for (std::size_t m = 0; m < set.size(); ++m) all[m] = m;
    std::vector<double> c(set.size()), w(set.size());
    front_crowding(set, all, rule, c, w);
    std::size_t victim = 0;
    for (std::size_t m = 1; m < set.size(); ++m) {
      if (c[m] < c[victim] || (c[m] == c[victim] && w[m] >= w[victim])) victim = m;
    }
    set.erase(set.begin() + static_cast<std::ptrdiff_t>(victim));
  }
  std::vector<double> f1;
  for (const auto& f : set) f1.push_back(f.objectives[0].lo());
  return f1;
}

TEST(Archive, IncrementalTruncationEqualsFullRecomputation) {
  RandomStream rng(testing::test_seed("IncrementalTruncationEqualsFullRecomputation"));
  const std::uint64_t cases = testing::scaled_cases(300);
  for (std::uint64_t c = 0; c < cases; ++c) {
    const std::size_t n = 2 + static_cast<std::size_t>(rng.uniform_index(60));
    const std::size_t capacity = 1 + static_cast<std::size_t>(rng.uniform_index(n));
    std::vector<IntervalFitness> set;
    for (std::size_t m = 0; m < n; ++m) {
      // Mutually non-dominated midpoints on f2 = 1 - f1 (grid values give ties), random widths.
      const double f1 = rng.uniform01() < 0.3 ? static_cast<double>(rng.uniform_index(8)) / 8.0 : rng.uniform01();
      const double r = rng.uniform01() < 0.5 ? 0.0 : static_cast<double>(rng.uniform_index(4)) / 16.0;
      IntervalFitness f;
      f.set_objectives({Interval(f1 - r, f1 + r), Interval(1.0 - f1 - r, 1.0 - f1 + r)});
      set.push_back(f);
    }
    for (CrowdingRule rule : {CrowdingRule::midpoint, CrowdingRule::bounds}) {
      // Duplicates by objectives are removed by the archive first; drop them here the same way.
      std::vector<IntervalFitness> unique;
      for (const auto& f : set) {
        bool dup = false;
        for (const auto& u : unique) dup = dup || same_objectives(f, u, 1e-12);
        if (!dup) unique.push_back(f);
      }
      ExternalArchive archive(capacity, DominanceRule::pareto_possibility, rule, 1e-12);
      std::vector<double> positions(unique.size(), 0.0);
      for (std::size_t m = 0; m < unique.size(); ++m) positions[m] = static_cast<double>(m);
      archive.update(CandidateRows{positions, 1, positions, 1, unique});
      std::vector<double> got;
      for (const auto& m : archive.members()) got.push_back(m.fitness.objectives[0].lo());
      ASSERT_EQ(got, naive_truncation(unique, capacity, rule)) << "case " << c;
    }
  }
}

TEST(Leader, TournamentPrefersLessCrowdedMembers) {
  ExternalArchive archive(7, DominanceRule::pareto_possibility, CrowdingRule::midpoint, 1e-12);
  const Rows r = rows({at(0, 10), at(1, 8), at(1.1, 7.9), at(10, 0)});
  archive.update(r.view());
  RandomStream rng(7);
  std::vector<int> wins(archive.size(), 0);
  for (int trial = 0; trial < 4000; ++trial) ++wins[archive.tournament(rng)];
  EXPECT_GT(wins[0], wins[1]);  // extremes (infinite crowding) win most
  EXPECT_GT(wins[3], wins[2]);
  ExternalArchive single(7, DominanceRule::pareto_possibility, CrowdingRule::midpoint, 1e-12);
  single.update(rows({at(1, 1)}).view());
  EXPECT_EQ(single.tournament(rng), 0U);
}

TEST(Hypervolume, KnownAreasAndVolumes) {
  const std::vector<std::vector<double>> two{{1, 2}, {2, 1}};
  const std::vector<double> ref2{3, 3};
  EXPECT_DOUBLE_EQ(hypervolume(two, ref2), 3.0);  // 2 + 2 - 1 overlap
  const std::vector<std::vector<double>> outside{{4, 0}, {1, 2}};
  EXPECT_DOUBLE_EQ(hypervolume(outside, ref2), 2.0);  // (4,0) does not dominate the reference
  const std::vector<std::vector<double>> three{{1, 1, 1}, {0, 1.5, 1.5}};
  const std::vector<double> ref3{2, 2, 2};
  EXPECT_DOUBLE_EQ(hypervolume(three, ref3), 1.0 + 2.0 * 0.25 - 1.0 * 0.25);
  const std::vector<std::vector<double>> one{{3}, {1}};
  const std::vector<double> ref1{4};
  EXPECT_DOUBLE_EQ(hypervolume(one, ref1), 3.0);
}

TEST(Hypervolume, WorstCaseUsesUpperBoundsOfFeasibleMembers) {
  const IntervalFitness a = at(1, 2, 0.5);  // upper bounds (1.5, 2.5)
  const IntervalFitness b = infeasible(1.0);
  const std::vector<const IntervalFitness*> members{&a, &b};
  const std::vector<double> ref{3, 3};
  EXPECT_DOUBLE_EQ(worst_case_hypervolume(members, ref), 1.5 * 0.5);
}

}  // namespace
}  // namespace auvplan::optimise
