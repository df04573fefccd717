// The check of every seed option (plan --seed, robustness --seed, compare / experiment --seeds).
// CLI11 2.1 converts an unsigned option without a word about range: "-1" wrapped round to
// 2^64 - 1 and "18446744073709551616" saturated to it, so two different seeds on the command line
// ran the same stream. This accepts exactly the decimal integers 0 .. 2^64 - 1.
#pragma once

#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdint>
#include <string>
#include <system_error>

namespace auvplan::cli {

inline CLI::Validator seed_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const char* first = text.data();
        const char* last = first + text.size();
        const auto [end, error] = std::from_chars(first, last, value);
        if (text.empty() || error != std::errc() || end != last) {
          return "expected a decimal integer in [0, 18446744073709551615], got '" + text + "'";
        }
        return std::string();
      },
      "SEED");
}

}  // namespace auvplan::cli
