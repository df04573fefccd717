// External archive with iterative crowding truncation (algorithms.md 2.5) and the leader
// tournament (2.6).
#include "auvplan/optimise/external_archive.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "auvplan/optimise/ranking.hpp"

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
  // C: archive members first (so that an existing member wins a duplicate), then candidates.
  std::vector<Pooled> pool;
  pool.reserve(members_.size() + candidates.fitness.size());
  for (const ArchiveMember& m : members_) pool.push_back({m.position, m.decision, &m.fitness});
  for (std::size_t i = 0; i < candidates.fitness.size(); ++i) {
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
      if (std::equal(pool[i].decision.begin(), pool[i].decision.end(), pool[j].decision.begin(),
                     pool[j].decision.end()) ||
          same_objectives(*pool[i].fitness, *pool[j].fitness, duplicate_tolerance_)) {
        duplicate = true;
        break;
      }
    }
    if (!duplicate) kept.push_back(i);
  }

  std::vector<std::size_t> selected;
  if (any_feasible) {
    // Non-dominated members of C.
    for (std::size_t i : kept) {
      bool dominated = false;
      for (std::size_t j : kept) {
        if (j != i && constrained_dominates(*pool[j].fitness, *pool[i].fitness, dominance_)) {
          dominated = true;
          break;
        }
      }
      if (!dominated) selected.push_back(i);
    }
    // Iterative truncation: drop the most crowded member, recompute, repeat.
    std::vector<IntervalFitness> front_fitness;
    std::vector<std::size_t> front_index;
    std::vector<double> crowding;
    std::vector<double> width;
    while (selected.size() > capacity_) {
      front_fitness.clear();
      for (std::size_t i : selected) front_fitness.push_back(*pool[i].fitness);
      front_index.resize(selected.size());
      std::iota(front_index.begin(), front_index.end(), std::size_t{0});
      crowding.resize(selected.size());
      width.resize(selected.size());
      front_crowding(front_fitness, front_index, crowding_, crowding, width);
      std::size_t victim = 0;
      for (std::size_t m = 1; m < selected.size(); ++m) {
        if (crowding[m] < crowding[victim] || (crowding[m] == crowding[victim] && width[m] >= width[victim])) {
          victim = m;  // smaller crowding; tie: larger width, then the later member
        }
      }
      selected.erase(selected.begin() + static_cast<std::ptrdiff_t>(victim));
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

  std::vector<ArchiveMember> next;
  next.reserve(selected.size());
  for (std::size_t i : selected) {
    ArchiveMember m;
    m.position.assign(pool[i].position.begin(), pool[i].position.end());
    m.decision.assign(pool[i].decision.begin(), pool[i].decision.end());
    m.fitness = *pool[i].fitness;
    next.push_back(std::move(m));
  }
  members_ = std::move(next);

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
