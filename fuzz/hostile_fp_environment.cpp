// Hostile floating-point environment for the whole test suite (docs/testing.md#hardening-runs; the requirement: "with FTZ/DAZ forced on
// and the rounding mode set upward before every public call, the whole test suite still passes").
// Linked into every executable of a test build by tools/coverage.sh --hostile-fp (through the
// linker flags, so no CMake file changes); when AUVPLAN_HOSTILE_FP=1 a static constructor turns on
// flush-to-zero and denormals-are-zero and sets the rounding mode to upward before main() runs.
// CTest starts one process per test case (gtest_discover_tests), and the CLI the tests spawn
// inherits the variable, so every test and every public call made from it starts in the hostile
// mode; the kernel's FpEnvironmentGuard must establish its own mode and restore this one.
#include <cfenv>
#include <cstdlib>
#include <cstring>
#if defined(__SSE2__)
#include <pmmintrin.h>
#include <xmmintrin.h>
#endif

namespace {

__attribute__((constructor)) void auvplan_enter_hostile_fp_environment() {
  const char* flag = std::getenv("AUVPLAN_HOSTILE_FP");
  if (flag == nullptr || std::strcmp(flag, "1") != 0) return;
#if defined(__SSE2__)
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
#endif
  std::fesetround(FE_UPWARD);
}

}  // namespace
