#include "auvplan/error.hpp"

#include <utility>

namespace auvplan {

std::string_view error_code_name(ErrorCode code) noexcept {
  switch (code) {
    case ErrorCode::invalid_argument: return "invalid_argument";
    case ErrorCode::non_finite_input: return "non_finite_input";
    case ErrorCode::out_of_domain: return "out_of_domain";
    case ErrorCode::math_domain: return "math_domain";
    case ErrorCode::fp_environment: return "fp_environment";
    case ErrorCode::degenerate_geometry: return "degenerate_geometry";
    case ErrorCode::file_not_found: return "file_not_found";
    case ErrorCode::file_unreadable: return "file_unreadable";
    case ErrorCode::file_format: return "file_format";
    case ErrorCode::missing_variable: return "missing_variable";
    case ErrorCode::unsupported_units: return "unsupported_units";
    case ErrorCode::invalid_data: return "invalid_data";
    case ErrorCode::invalid_scenario: return "invalid_scenario";
    case ErrorCode::position_outside_data: return "position_outside_data";
    case ErrorCode::position_on_land: return "position_on_land";
    case ErrorCode::time_outside_data: return "time_outside_data";
    case ErrorCode::io_write_failed: return "io_write_failed";
    case ErrorCode::budget_exhausted: return "budget_exhausted";
    case ErrorCode::internal: return "internal";
  }
  return "unknown_error_code";
}

std::string Error::describe() const {
  std::string line;
  if (!source.empty()) line += source + ": ";
  if (!field.empty()) line += field + ": ";
  line += message;
  line += " [";
  line += error_code_name(code);
  line += "]";
  return line;
}

Error make_error(ErrorCode code, std::string message, std::string source, std::string field) {
  return Error{code, std::move(message), std::move(source), std::move(field)};
}

}  // namespace auvplan
