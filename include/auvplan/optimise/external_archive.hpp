// ExternalArchive: the bounded set of non-dominated solutions (docs/design/algorithms.md#sec-2-5, docs/design/algorithms.md#z4) and the
// leader drawn from it (2.6, docs/design/algorithms.md#z5).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/optimise/interval_fitness.hpp"
#include "auvplan/optimise/optimiser_options.hpp"
#include "auvplan/random/random_stream.hpp"

namespace auvplan::optimise {

struct ArchiveMember {
  std::vector<double> position;  // in the strategies' coordinates (frame and encoding applied)
  std::vector<double> decision;  // the problem's decision vector
  IntervalFitness fitness;
  double crowding = 0.0;         // within the archive, recomputed after each update
  double width = 0.0;            // normalised total width within the archive
};

// Members offered to an archive update: flat row-major arrays of `count` rows.
struct CandidateRows {
  std::span<const double> positions;   // count * position_dimension
  std::size_t position_dimension = 0;
  std::span<const double> decisions;   // count * decision_dimension
  std::size_t decision_dimension = 0;
  std::span<const IntervalFitness> fitness;  // count
  // The rows to offer (indices < count, increasing); empty: every row.
  std::span<const std::size_t> rows{};
  // The caller guarantees that the offered rows do not dominate one another (a first front): the
  // update then compares them only with the archive members, not with each other.
  bool mutually_non_dominated = false;
};

class ExternalArchive {
 public:
  ExternalArchive(std::size_t capacity, DominanceRule dominance, CrowdingRule crowding, double duplicate_tolerance);

  // C <- archive U candidates; drop duplicates (first kept; archive members come first); if any
  // member of C is feasible keep the feasible non-dominated ones (constrained dominance), truncate
  // iteratively by crowding to the capacity (smallest crowding removed first; ties: larger width,
  // then later position in C); if none is feasible keep the `capacity` smallest-CV members.
  void update(const CandidateRows& candidates);

  [[nodiscard]] std::span<const ArchiveMember> members() const noexcept { return members_; }
  [[nodiscard]] std::size_t size() const noexcept { return members_.size(); }
  [[nodiscard]] bool empty() const noexcept { return members_.empty(); }
  [[nodiscard]] std::size_t capacity() const noexcept { return capacity_; }
  [[nodiscard]] bool all_feasible() const noexcept;

  // Binary tournament on crowding (2.6): two uniform members, the larger crowding wins (ties:
  // smaller width, then smaller index); the only member if there is one. Precondition: !empty().
  [[nodiscard]] std::size_t tournament(RandomStream& rng) const noexcept;

 private:
  std::size_t capacity_;
  DominanceRule dominance_;
  CrowdingRule crowding_;
  double duplicate_tolerance_;
  std::vector<ArchiveMember> members_;
  std::vector<ArchiveMember> spare_;  // storage reused by the next update
};

// True when every objective bound of a and b agrees within the relative tolerance.
bool same_objectives(const IntervalFitness& a, const IntervalFitness& b, double relative_tolerance) noexcept;

}  // namespace auvplan::optimise
