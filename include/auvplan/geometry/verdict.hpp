// Three-state answers of geometric and numeric predicates. There is deliberately no implicit
// conversion to bool: callers say which conservative reading they want.
#pragma once

#include <cstdint>
#include <string_view>

#include "auvplan/config.hpp"

namespace auvplan {

enum class Verdict : std::uint8_t {
  Proven = 0,   // the property holds for every admissible value, rounding included
  Refuted = 1,  // the property is proven false (it fails for the true value, rounding included)
  Unknown = 2,  // neither could be shown with the precision or budget available
};

constexpr bool is_proven(Verdict v) noexcept { return v == Verdict::Proven; }
constexpr bool is_refuted(Verdict v) noexcept { return v == Verdict::Refuted; }
// Conservative readings: "possibly true" treats Unknown as maybe; use it to reject, never to accept.
constexpr bool possibly_true(Verdict v) noexcept { return v != Verdict::Refuted; }
constexpr bool possibly_false(Verdict v) noexcept { return v != Verdict::Proven; }

// Logical connectives in Kleene's strong three-valued logic.
constexpr Verdict verdict_and(Verdict a, Verdict b) noexcept {
  if (a == Verdict::Refuted || b == Verdict::Refuted) return Verdict::Refuted;
  if (a == Verdict::Proven && b == Verdict::Proven) return Verdict::Proven;
  return Verdict::Unknown;
}
constexpr Verdict verdict_or(Verdict a, Verdict b) noexcept {
  if (a == Verdict::Proven || b == Verdict::Proven) return Verdict::Proven;
  if (a == Verdict::Refuted && b == Verdict::Refuted) return Verdict::Refuted;
  return Verdict::Unknown;
}
constexpr Verdict verdict_not(Verdict a) noexcept {
  if (a == Verdict::Proven) return Verdict::Refuted;
  if (a == Verdict::Refuted) return Verdict::Proven;
  return Verdict::Unknown;
}

constexpr std::string_view verdict_name(Verdict v) noexcept {
  switch (v) {
    case Verdict::Proven: return "proven";
    case Verdict::Refuted: return "refuted";
    case Verdict::Unknown: return "unknown";
  }
  return "unknown";
}

}  // namespace auvplan
