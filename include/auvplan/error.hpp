// The error vocabulary of the whole library: stable codes and a message that names the input,
// the field and what was expected. No exception crosses the public API; failures are values.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "auvplan/config.hpp"

namespace auvplan {

// Stable numeric codes. Values are part of the API (documented in docs/safety-manual.md and used
// by the C API and the CLI's exit codes); never renumber, only append.
enum class ErrorCode : std::int32_t {
  invalid_argument = 1,      // an API argument outside its documented domain
  non_finite_input = 2,      // NaN or infinity where a finite number is required
  out_of_domain = 3,         // finite but outside the supported input domain (|x| <= 1e7 m, ...)
  math_domain = 4,           // e.g. the square root of an interval reaching below zero
  fp_environment = 5,        // the floating-point self-test failed: results cannot be trusted
  degenerate_geometry = 6,   // a triangle, segment or grid that cannot be used as given
  file_not_found = 20,
  file_unreadable = 21,      // exists but cannot be opened or read
  file_format = 22,          // not the expected format, truncated, corrupt
  missing_variable = 23,     // a required variable, attribute or dimension is absent
  unsupported_units = 24,
  invalid_data = 25,         // NaN coordinates, non-monotonic axes, empty data, ...
  invalid_scenario = 30,     // a scenario file or struct that fails validation
  position_outside_data = 31,
  position_on_land = 32,
  time_outside_data = 33,    // a departure or arrival outside the times the current data cover
  io_write_failed = 40,
  budget_exhausted = 50,
  internal = 99,             // a bug in auvplan: please report it
};

// Stable, lower-case identifier of a code ("non_finite_input").
std::string_view error_code_name(ErrorCode code) noexcept;

struct Error {
  ErrorCode code = ErrorCode::internal;
  std::string message;  // one sentence: what is wrong and what was expected
  std::string source;   // the input: a file path, "scenario", an API function name
  std::string field;    // the field path inside the input ("hazards[2].radius_m"), may be empty

  // "source: field: message [code]": the single line the CLI prints.
  [[nodiscard]] std::string describe() const;
};

Error make_error(ErrorCode code, std::string message, std::string source = {}, std::string field = {});

}  // namespace auvplan
