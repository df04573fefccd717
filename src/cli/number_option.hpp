// The check of a real-valued option with a range: a finite decimal number in [lo, hi], with a
// message that reads as the help does ("expected a number in 0 .. 1e+06 m, got '-1'"). CLI11 2.1's
// CLI::Range prints its bounds with %f ("not in range 0.000000 to 1000000.000000"), and a library
// option checked only after parsing (MonteCarloOptions::validate) names its field, not the option
// the user typed ("MonteCarloOptions: phi_mps" for --phi).
#pragma once

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan::cli {

namespace number_option_detail {
inline std::string shown(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}
}  // namespace number_option_detail

// hi = +infinity: any finite number >= lo.
inline CLI::Validator plain_range(double lo, double hi, const std::string& unit) {
  const std::string wanted = std::isinf(hi) ? "a finite number >= " + number_option_detail::shown(lo)
                                            : "a number in " + number_option_detail::shown(lo) + " .. " +
                                                  number_option_detail::shown(hi);
  const std::string expected = wanted + (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [lo, hi, expected](std::string& text) -> std::string {
        // strtod rounds in the caller's rounding mode; the CLI's own conversion runs in the
        // default environment too, so parse under the kernel's (round to nearest).
        const FpEnvironmentGuard guard;
        errno = 0;
        char* end = nullptr;
        const double value = text.empty() ? 0.0 : std::strtod(text.c_str(), &end);
        const bool parsed = !text.empty() && end == text.c_str() + text.size();
        if (!parsed || !std::isfinite(value) || !(value >= lo && value <= hi)) {
          return "expected " + expected + ", got '" + text + "'";
        }
        return std::string();
      },
      "NUMBER");
}

}  // namespace auvplan::cli
