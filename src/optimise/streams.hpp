// The random-stream scheme of a run (docs/optimiser.md "determinism"): every draw comes from
// RandomStream::derive(seed, iteration, individual, purpose), so no draw depends on which thread
// evaluates what or in which order.
#pragma once

#include <cstddef>
#include <cstdint>

namespace auvplan::optimise::detail {

// "individual" of draws that belong to a whole phase (SBOA's r, SWO's permutation).
inline constexpr std::uint64_t whole_population = ~std::uint64_t{0};
// Phase number of the mutation step and of the initial population in the purpose code.
inline constexpr std::size_t mutation_phase = 1000;
inline constexpr std::size_t initial_phase = 1001;

enum class StreamKind : std::uint64_t { move = 0, leader = 1, accept = 2, phase = 3, mutation = 4, init = 5 };

constexpr std::uint64_t stream_purpose(std::size_t phase, StreamKind kind) noexcept {
  return (static_cast<std::uint64_t>(phase) << 3) | static_cast<std::uint64_t>(kind);
}

}  // namespace auvplan::optimise::detail
