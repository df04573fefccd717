// RandomStream: auvplan's own pseudo-random generator and distributions.
//
// Why not <random>: the standard distributions are implementation-defined (libstdc++ and libc++
// give different numbers for the same seed), and results must be bit-identical on every platform
// and thread count (docs/design/conventions.md#determinism). The generator is xoshiro256** (Blackman & Vigna 2018)
// seeded through SplitMix64; streams are derived from (seed, a, b, c) by hashing, so that each
// (iteration, individual) pair has its own stream independent of scheduling.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "auvplan/config.hpp"

namespace auvplan {

// SplitMix64 step (Steele, Lea & Flood 2014): a bijective mixer, used for seeding and hashing.
constexpr std::uint64_t splitmix64_next(std::uint64_t& state) noexcept {
  state += 0x9e3779b97f4a7c15ULL;
  std::uint64_t z = state;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

class RandomStream {
 public:
  explicit constexpr RandomStream(std::uint64_t seed) noexcept {
    std::uint64_t sm = seed;
    for (auto& word : state_) word = splitmix64_next(sm);
  }
  // An independent stream for (seed, a, b, c), e.g. (seed, iteration, individual, purpose).
  static constexpr RandomStream derive(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0,
                                       std::uint64_t c = 0) noexcept {
    std::uint64_t h = seed;
    std::uint64_t mixed = splitmix64_next(h);
    for (std::uint64_t part : {a, b, c}) {
      h = mixed ^ (part + 0x632be59bd9b4e019ULL);
      mixed = splitmix64_next(h);
    }
    return RandomStream(mixed);
  }

  // Next 64 random bits (xoshiro256**).
  constexpr std::uint64_t next_u64() noexcept {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  // Uniform on [0, 1): the top 53 bits scaled by 2^-53 (every value a multiple of 2^-53).
  constexpr double uniform01() noexcept { return static_cast<double>(next_u64() >> 11) * 0x1p-53; }
  // Uniform on [lo, hi) (lo + (hi - lo) * u; hi itself can appear through rounding).
  constexpr double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform01(); }
  // Uniform integer in [0, n) without modulo bias (Lemire's multiply-shift with rejection).
  constexpr std::uint64_t uniform_index(std::uint64_t n) noexcept {
    if (n <= 1) return 0;
    const std::uint64_t threshold = (0 - n) % n;
    while (true) {
      std::uint64_t high = 0;
      const std::uint64_t low = multiply_64x64(next_u64(), n, high);
      if (low >= threshold) return high;
    }
  }
  // Standard normal by the Marsaglia polar method; the spare value is kept for the next call.
  double normal() noexcept {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u = 0.0;
    double v = 0.0;
    double s = 0.0;
    do {
      u = 2.0 * uniform01() - 1.0;
      v = 2.0 * uniform01() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double factor = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * factor;
    has_spare_ = true;
    return u * factor;
  }
  double normal(double mean, double stddev) noexcept { return mean + stddev * normal(); }

 private:
  // Full 128-bit product of two 64-bit words, returned as (high, low) in portable ISO C++.
  static constexpr std::uint64_t multiply_64x64(std::uint64_t a, std::uint64_t b, std::uint64_t& high) noexcept {
    const std::uint64_t a_lo = a & 0xffffffffULL, a_hi = a >> 32;
    const std::uint64_t b_lo = b & 0xffffffffULL, b_hi = b >> 32;
    const std::uint64_t lo_lo = a_lo * b_lo, hi_lo = a_hi * b_lo, lo_hi = a_lo * b_hi, hi_hi = a_hi * b_hi;
    const std::uint64_t cross = (lo_lo >> 32) + (hi_lo & 0xffffffffULL) + lo_hi;
    high = hi_hi + (hi_lo >> 32) + (cross >> 32);
    return (cross << 32) | (lo_lo & 0xffffffffULL);
  }
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) noexcept { return (x << k) | (x >> (64 - k)); }
  std::array<std::uint64_t, 4> state_{};
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace auvplan
