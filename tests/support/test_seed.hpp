// The seed of randomised tests: printed by every test that uses it, overridable with the
// environment variable AUVPLAN_TEST_SEED (decimal or 0x-hex), and the number of cases scaled by
// AUVPLAN_TEST_CASES_SCALE (a positive decimal factor, default 1) for long local runs.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "auvplan/random/random_stream.hpp"

namespace auvplan::testing {

inline std::uint64_t test_seed(const char* test_name, std::uint64_t default_seed = 0x5eed2026ULL) {
  std::uint64_t seed = default_seed;
  if (const char* env = std::getenv("AUVPLAN_TEST_SEED"); env != nullptr && *env != '\0') {
    seed = std::strtoull(env, nullptr, 0);
  }
  std::printf("[ seed     ] %s: AUVPLAN_TEST_SEED=%llu\n", test_name, static_cast<unsigned long long>(seed));
  std::fflush(stdout);
  return seed;
}

inline std::uint64_t scaled_cases(std::uint64_t cases) {
  if (const char* env = std::getenv("AUVPLAN_TEST_CASES_SCALE"); env != nullptr && *env != '\0') {
    const double scale = std::strtod(env, nullptr);
    if (scale > 0.0) return static_cast<std::uint64_t>(static_cast<double>(cases) * scale);
  }
  return cases;
}

}  // namespace auvplan::testing
