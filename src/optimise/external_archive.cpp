// External archive with iterative crowding truncation (docs/design/algorithms.md#sec-2-5) and the leader
// tournament (2.6).
#include "auvplan/optimise/external_archive.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "auvplan/optimise/ranking.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "optimise/dominance_keys.hpp"

namespace auvplan::optimise {
namespace {

bool close(double a, double b, double tolerance) noexcept {
  if (a == b) return true;
  return std::fabs(a - b) <= tolerance * std::max({1.0, std::fabs(a), std::fabs(b)});
}

// A member of C = archive U candidates, by reference.
struct Pooled {
  std::span<const double> position;
  std::span<const double> decision;
  const IntervalFitness* fitness = nullptr;
};

// Iterative truncation (docs/design/algorithms.md#sec-2-5) of one non-dominated set to `capacity` members: remove
// the member of smallest crowding (ties: larger width, then later position), recompute, repeat.
// Returns the positions of the survivors in increasing order.
//
// Equivalent to recomputing front_crowding after every removal, but incremental for the midpoint
// rule: while no extreme is removed the ranges (hence the normalised widths and every sort order)
// stay the same, and only the two neighbours of the removed member in each objective change. Their
// crowding is re-summed from per-objective contributions in the same order as front_crowding, so
// the values are bit-identical; removing an extreme, or the bounds rule, recomputes in full.
std::vector<std::size_t> truncate_by_crowding(std::span<const IntervalFitness> fitness, std::size_t capacity,
                                              CrowdingRule rule) {
  const std::size_t m_count = fitness.size();
  std::vector<std::size_t> alive(m_count);
  std::iota(alive.begin(), alive.end(), std::size_t{0});
  if (m_count <= capacity) return alive;
  constexpr double inf = std::numeric_limits<double>::infinity();
  constexpr std::size_t none = static_cast<std::size_t>(-1);
  const std::size_t k_count = fitness[0].objective_count;
  std::vector<IntervalFitness> sub;
  std::vector<std::size_t> sub_index;
  std::vector<double> crowding(m_count), width(m_count), c_sub, w_sub;
  // Per objective: linked order and contribution of each member (midpoint rule only).
  std::vector<std::vector<std::size_t>> prev(k_count, std::vector<std::size_t>(m_count, none));
  std::vector<std::vector<std::size_t>> next(k_count, std::vector<std::size_t>(m_count, none));
  std::vector<std::vector<double>> contribution(k_count, std::vector<double>(m_count, 0.0));
  std::vector<double> range(k_count, 0.0);
  std::vector<std::size_t> order;
  auto mid_of = [&](std::size_t m, std::size_t k) {
    return 0.5 * fitness[m].objectives[k].lo() + 0.5 * fitness[m].objectives[k].hi();
  };
  auto contribution_of = [&](std::size_t k, std::size_t m) {
    if (prev[k][m] == none || next[k][m] == none) return inf;
    if (!(range[k] > 0.0) || !std::isfinite(range[k])) return 0.0;
    return (mid_of(next[k][m], k) - mid_of(prev[k][m], k)) / range[k];
  };
  auto resum = [&](std::size_t m) {
    double total = 0.0;
    for (std::size_t k = 0; k < k_count; ++k) {
      const double c = contribution[k][m];
      total = c == inf ? inf : total + c;
    }
    crowding[m] = total;
  };
  // Full recomputation on the alive set (front_crowding itself, plus the linked orders).
  auto rebuild = [&]() {
    sub.clear();
    for (std::size_t m : alive) sub.push_back(fitness[m]);
    sub_index.resize(alive.size());
    std::iota(sub_index.begin(), sub_index.end(), std::size_t{0});
    c_sub.resize(alive.size());
    w_sub.resize(alive.size());
    front_crowding(sub, sub_index, rule, c_sub, w_sub);
    for (std::size_t a = 0; a < alive.size(); ++a) {
      crowding[alive[a]] = c_sub[a];
      width[alive[a]] = w_sub[a];
    }
    if (rule != CrowdingRule::midpoint) return;
    for (std::size_t k = 0; k < k_count; ++k) {
      order = alive;
      std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const double ka = mid_of(a, k);
        const double kb = mid_of(b, k);
        if (ka != kb) return ka < kb;
        if (width[a] != width[b]) return width[a] < width[b];
        return a < b;
      });
      for (std::size_t j = 0; j < order.size(); ++j) {
        prev[k][order[j]] = j == 0 ? none : order[j - 1];
        next[k][order[j]] = j + 1 == order.size() ? none : order[j + 1];
      }
      range[k] = mid_of(order.back(), k) - mid_of(order.front(), k);
      for (std::size_t m : alive) contribution[k][m] = contribution_of(k, m);
    }
  };
  rebuild();
  while (alive.size() > capacity) {
    std::size_t victim_pos = 0;
    for (std::size_t a = 1; a < alive.size(); ++a) {
      const std::size_t m = alive[a];
      const std::size_t v = alive[victim_pos];
      if (crowding[m] < crowding[v] || (crowding[m] == crowding[v] && width[m] >= width[v])) victim_pos = a;
    }
    const std::size_t victim = alive[victim_pos];
    alive.erase(alive.begin() + static_cast<std::ptrdiff_t>(victim_pos));
    bool extreme = rule != CrowdingRule::midpoint || alive.size() < 2;
    for (std::size_t k = 0; k < k_count && !extreme; ++k) {
      extreme = prev[k][victim] == none || next[k][victim] == none;
    }
    if (extreme) {
      rebuild();
      continue;
    }
    for (std::size_t k = 0; k < k_count; ++k) {
      const std::size_t p = prev[k][victim];
      const std::size_t n = next[k][victim];
      next[k][p] = n;
      prev[k][n] = p;
      contribution[k][p] = contribution_of(k, p);
      contribution[k][n] = contribution_of(k, n);
    }
    for (std::size_t k = 0; k < k_count; ++k) {
      resum(prev[k][victim]);
      resum(next[k][victim]);
    }
  }
  return alive;
}

}  // namespace

bool same_objectives(const IntervalFitness& a, const IntervalFitness& b, double relative_tolerance) noexcept {
  if (a.objective_count != b.objective_count) return false;
  for (std::size_t k = 0; k < a.objective_count; ++k) {
    if (!close(a.objectives[k].lo(), b.objectives[k].lo(), relative_tolerance) ||
        !close(a.objectives[k].hi(), b.objectives[k].hi(), relative_tolerance)) {
      return false;
    }
  }
  return true;
}

ExternalArchive::ExternalArchive(std::size_t capacity, DominanceRule dominance, CrowdingRule crowding,
                                 double duplicate_tolerance)
    : capacity_(capacity), dominance_(dominance), crowding_(crowding), duplicate_tolerance_(duplicate_tolerance) {}

bool ExternalArchive::all_feasible() const noexcept {
  return std::all_of(members_.begin(), members_.end(), [](const ArchiveMember& m) { return m.fitness.feasible; });
}

void ExternalArchive::update(const CandidateRows& candidates) {
  const FpEnvironmentGuard guard;
  // C: archive members first (so that an existing member wins a duplicate), then candidates.
  std::vector<Pooled> pool;
  pool.reserve(members_.size() + candidates.fitness.size());
  for (const ArchiveMember& m : members_) pool.push_back({m.position, m.decision, &m.fitness});
  const std::size_t offered = candidates.rows.empty() ? candidates.fitness.size() : candidates.rows.size();
  for (std::size_t r = 0; r < offered; ++r) {
    const std::size_t i = candidates.rows.empty() ? r : candidates.rows[r];
    pool.push_back({candidates.positions.subspan(i * candidates.position_dimension, candidates.position_dimension),
                    candidates.decisions.subspan(i * candidates.decision_dimension, candidates.decision_dimension),
                    &candidates.fitness[i]});
  }
  const bool any_feasible = std::any_of(pool.begin(), pool.end(), [](const Pooled& p) { return p.fitness->feasible; });

  // Keep the feasible ones (if any), without duplicates.
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < pool.size(); ++i) {
    if (any_feasible && !pool[i].fitness->feasible) continue;
    bool duplicate = false;
    for (std::size_t j : kept) {
      // Infeasible members (kept only while nothing is feasible) are duplicates only by position:
      // their objectives are never read (docs/optimiser.md, "Infeasible individuals").
      if (std::equal(pool[i].decision.begin(), pool[i].decision.end(), pool[j].decision.begin(),
                     pool[j].decision.end()) ||
          (pool[i].fitness->feasible && pool[j].fitness->feasible &&
           same_objectives(*pool[i].fitness, *pool[j].fitness, duplicate_tolerance_))) {
        duplicate = true;
        break;
      }
    }
    if (!duplicate) kept.push_back(i);
  }

  std::vector<std::size_t> selected;
  if (any_feasible) {
    // Non-dominated members of C (each unordered pair compared once). Feasible archive members
    // come from an earlier update with a feasible member, so they do not dominate one another; nor
    // do offered rows flagged as a first front: such pairs need no comparison.
    const std::size_t from_archive = members_.size();
    std::vector<char> dominated(kept.size(), 0);
    std::vector<detail::DominanceKey> keys(kept.size());
    for (std::size_t a = 0; a < kept.size(); ++a) keys[a] = detail::make_dominance_key(*pool[kept[a]].fitness);
    for (std::size_t a = 0; a < kept.size(); ++a) {
      for (std::size_t b = a + 1; b < kept.size(); ++b) {
        if (dominated[a] != 0 && dominated[b] != 0) continue;
        const bool both_archive = kept[b] < from_archive;
        const bool both_offered = kept[a] >= from_archive && candidates.mutually_non_dominated;
        if (both_archive || both_offered) continue;
        const DominanceRelation relation = detail::keyed_relation(keys[a], keys[b], dominance_);
        if (relation == DominanceRelation::first_dominates) dominated[b] = 1;
        if (relation == DominanceRelation::second_dominates) dominated[a] = 1;
      }
    }
    for (std::size_t a = 0; a < kept.size(); ++a) {
      if (dominated[a] == 0) selected.push_back(kept[a]);
    }
    // Iterative truncation: drop the most crowded member, recompute, repeat.
    if (selected.size() > capacity_) {
      std::vector<IntervalFitness> front_fitness;
      front_fitness.reserve(selected.size());
      for (std::size_t i : selected) front_fitness.push_back(*pool[i].fitness);
      const std::vector<std::size_t> survivors = truncate_by_crowding(front_fitness, capacity_, crowding_);
      std::vector<std::size_t> kept_selected;
      kept_selected.reserve(survivors.size());
      for (std::size_t m : survivors) kept_selected.push_back(selected[m]);
      selected = std::move(kept_selected);
    }
  } else {
    // Nothing feasible yet: the `capacity` smallest-CV members (stable: earlier first on ties).
    selected = kept;
    std::stable_sort(selected.begin(), selected.end(), [&](std::size_t a, std::size_t b) {
      return pool[a].fitness->constraint_violation < pool[b].fitness->constraint_violation;
    });
    if (selected.size() > capacity_) selected.resize(capacity_);
    std::sort(selected.begin(), selected.end());
  }

  // Build the new member list in the spare storage (whose vectors keep their capacity from the
  // previous update), then swap: no allocation once the sizes have settled.
  spare_.resize(selected.size());
  for (std::size_t m = 0; m < selected.size(); ++m) {
    const Pooled& p = pool[selected[m]];
    spare_[m].position.assign(p.position.begin(), p.position.end());
    spare_[m].decision.assign(p.decision.begin(), p.decision.end());
    spare_[m].fitness = *p.fitness;
  }
  members_.swap(spare_);

  // Crowding of the archive, for the leader tournament.
  std::vector<IntervalFitness> fitness;
  fitness.reserve(members_.size());
  for (const ArchiveMember& m : members_) fitness.push_back(m.fitness);
  std::vector<std::size_t> all(members_.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  std::vector<double> crowding(members_.size());
  std::vector<double> width(members_.size());
  front_crowding(fitness, all, crowding_, crowding, width);
  for (std::size_t m = 0; m < members_.size(); ++m) {
    members_[m].crowding = crowding[m];
    members_[m].width = width[m];
  }
}

std::size_t ExternalArchive::tournament(RandomStream& rng) const noexcept {
  if (members_.size() <= 1) return 0;
  const auto a = static_cast<std::size_t>(rng.uniform_index(members_.size()));
  const auto b = static_cast<std::size_t>(rng.uniform_index(members_.size()));
  const ArchiveMember& ma = members_[a];
  const ArchiveMember& mb = members_[b];
  if (ma.crowding != mb.crowding) return ma.crowding > mb.crowding ? a : b;
  if (ma.width != mb.width) return ma.width < mb.width ? a : b;
  return std::min(a, b);
}

}  // namespace auvplan::optimise
