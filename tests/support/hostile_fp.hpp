// Running one call in a hostile caller floating-point environment, for the tests that check that a
// public function establishes its own (docs/numerics.md, "FP environment"): a directed rounding
// mode, optionally with flush-to-zero and denormals-are-zero on, as a -ffast-math library or an
// interval library would leave them. The caller's environment is restored before the result is
// returned, so the test compares and reports in the default environment.
#pragma once

#include <cfenv>

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

namespace auvplan::testing {

struct HostileFpEnvironment {
  int rounding_mode;
  bool flush_denormals;  // FTZ + DAZ (MXCSR bits 15 and 6); ignored without SSE2
  const char* name;
};

// The three directed modes, each without and with FTZ/DAZ.
inline constexpr HostileFpEnvironment kHostileFpEnvironments[] = {
    {FE_UPWARD, false, "upward"},          {FE_DOWNWARD, false, "downward"},
    {FE_TOWARDZERO, false, "toward zero"}, {FE_UPWARD, true, "upward + FTZ/DAZ"},
    {FE_DOWNWARD, true, "downward + FTZ/DAZ"}, {FE_TOWARDZERO, true, "toward zero + FTZ/DAZ"},
};

// f() called in `environment`; the previous rounding mode and MXCSR are restored afterwards.
template <class Function>
auto in_fp_environment(const HostileFpEnvironment& environment, Function&& f) {
  const int saved_mode = std::fegetround();
#if defined(__SSE2__)
  const unsigned int saved_csr = _mm_getcsr();
#endif
  std::fesetround(environment.rounding_mode);
#if defined(__SSE2__)
  if (environment.flush_denormals) _mm_setcsr(_mm_getcsr() | 0x8040u);
#endif
  auto result = f();
#if defined(__SSE2__)
  _mm_setcsr(saved_csr);
#endif
  std::fesetround(saved_mode);
  return result;
}

}  // namespace auvplan::testing
