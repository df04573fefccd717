// PhaseContext services that need more than a field access: leader and worst member.
#include "auvplan/optimise/strategy.hpp"

#include "optimise/streams.hpp"

namespace auvplan::optimise {

std::size_t PhaseContext::worst_index() const noexcept {
  std::size_t worst = 0;
  for (std::size_t i = 1; i < v_.population_size; ++i) {
    if (fitter(worst, i)) worst = i;
  }
  return worst;
}

std::span<const double> PhaseContext::leader(std::size_t i) const noexcept {
  const auto members = v_.archive->members();
  if (v_.leader_rule == LeaderRule::per_phase) return members[v_.phase_leader].position;
  RandomStream rng = RandomStream::derive(v_.seed, v_.iteration, i,
                                          detail::stream_purpose(v_.phase, detail::StreamKind::leader));
  return members[v_.archive->tournament(rng)].position;
}

}  // namespace auvplan::optimise
