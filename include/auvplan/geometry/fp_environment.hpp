// FpEnvironmentGuard: establishes the floating-point environment the kernel's proofs assume, for
// the lifetime of the guard, and restores the caller's environment afterwards.
//
// Why: a library built with -ffast-math anywhere in the process sets FTZ/DAZ on x86 (subnormals
// flushed to zero), and a caller may have left a directed rounding mode or unmasked exceptions.
// Every enclosure in auvplan is proven for IEEE-754 binary64 with round-to-nearest, gradual
// underflow and masked exceptions (docs/numerics.md). Every public kernel entry point takes a
// guard; hot loops take one guard per batch and pass it down (the parameter proves it is held).
#pragma once

#include <cstdint>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"

namespace auvplan {

class FpEnvironmentGuard {
 public:
  FpEnvironmentGuard() noexcept;
  ~FpEnvironmentGuard();
  FpEnvironmentGuard(const FpEnvironmentGuard&) = delete;
  FpEnvironmentGuard& operator=(const FpEnvironmentGuard&) = delete;
  FpEnvironmentGuard(FpEnvironmentGuard&&) = delete;
  FpEnvironmentGuard& operator=(FpEnvironmentGuard&&) = delete;

  // True if the caller's environment differed from the kernel's and had to be changed.
  [[nodiscard]] bool changed_environment() const noexcept { return changed_; }

 private:
  std::uint32_t saved_sse_control_ = 0;
  std::uint16_t saved_x87_control_ = 0;
  int saved_rounding_mode_ = 0;
  bool changed_ = false;
};

// What the start-up self-test found about this machine and build.
struct FpSelfTestReport {
  bool round_to_nearest_ties_even = false;  // 1 + 2^-53 == 1 and 1 + 3*2^-53 == 1 + 2^-51 ...
  bool gradual_underflow = false;           // DBL_MIN / 2 is a non-zero subnormal (no FTZ/DAZ)
  bool directed_rounding_honoured = false;  // fesetround(FE_UPWARD) changes a sum, FE_DOWNWARD too
  bool correctly_rounded_sqrt = false;      // sqrt on a few exactly known cases
  bool outward_widening_sound = false;      // round_down(x) < x < round_up(x) at the binade edges
  bool guard_restores_environment = false;  // the caller's mode comes back after a guard ends
};

// Runs the self-test (about a microsecond) every time it is called; see kernel_ready() for the
// cached check the library performs once per process.
FpSelfTestReport run_fp_self_test() noexcept;

// Once per process (thread-safe): runs the self-test and returns an fp_environment error naming
// every failed check if the kernel's arithmetic cannot be trusted on this build or machine. Runs
// in release builds: it does not depend on assert().
Expected<void> kernel_ready() noexcept;

}  // namespace auvplan
