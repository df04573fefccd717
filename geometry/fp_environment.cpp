// FP environment guard and the start-up self-test (docs/design/conventions.md#rigour-contract).
#include "auvplan/geometry/fp_environment.hpp"

#include <cfenv>
#include <cfloat>
#include <cmath>
#include <mutex>
#include <string>

#include "auvplan/geometry/interval.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <xmmintrin.h>
#define AUVPLAN_X86 1
#else
#define AUVPLAN_X86 0
#endif

namespace auvplan {

namespace {

#if AUVPLAN_X86
// MXCSR layout (Intel SDM vol. 1, 10.2.3): bits 0-5 exception flags, 6 DAZ, 7-12 exception masks,
// 13-14 rounding control (00 = nearest), 15 FTZ.
constexpr std::uint32_t kMxcsrDaz = 1u << 6;
constexpr std::uint32_t kMxcsrMasks = 0x3fu << 7;
constexpr std::uint32_t kMxcsrRounding = 3u << 13;
constexpr std::uint32_t kMxcsrFtz = 1u << 15;
constexpr std::uint32_t kMxcsrFlags = 0x3fu;

// x87 control word: bits 0-5 exception masks, 8-9 precision control (11 = 64-bit significand),
// 10-11 rounding control (00 = nearest). Only long double uses x87 on x86-64, but glibc's fesetround
// keeps both units in step, so the guard does too.
constexpr std::uint16_t kX87Masks = 0x3f;
constexpr std::uint16_t kX87Rounding = 3u << 10;

std::uint16_t read_x87_control() noexcept {
  std::uint16_t cw = 0;
  __asm__ volatile("fnstcw %0" : "=m"(cw));
  return cw;
}
void write_x87_control(std::uint16_t cw) noexcept { __asm__ volatile("fldcw %0" : : "m"(cw)); }

std::uint32_t kernel_sse_control(std::uint32_t current) noexcept {
  return (current & ~(kMxcsrDaz | kMxcsrRounding | kMxcsrFtz | kMxcsrFlags)) | kMxcsrMasks |
         (current & kMxcsrFlags);
}
#endif

}  // namespace

FpEnvironmentGuard::FpEnvironmentGuard() noexcept {
#if AUVPLAN_X86
  saved_sse_control_ = _mm_getcsr();
  saved_x87_control_ = read_x87_control();
  const std::uint32_t wanted_sse = kernel_sse_control(saved_sse_control_);
  const auto wanted_x87 = static_cast<std::uint16_t>((saved_x87_control_ & ~kX87Rounding) | kX87Masks);
  if ((saved_sse_control_ & ~kMxcsrFlags) != (wanted_sse & ~kMxcsrFlags)) {
    _mm_setcsr(wanted_sse);
    changed_ = true;
  }
  if (saved_x87_control_ != wanted_x87) {
    write_x87_control(wanted_x87);
    changed_ = true;
  }
#else
  saved_rounding_mode_ = std::fegetround();
  if (saved_rounding_mode_ != FE_TONEAREST) {
    std::fesetround(FE_TONEAREST);
    changed_ = true;
  }
#endif
}

FpEnvironmentGuard::~FpEnvironmentGuard() {
  if (!changed_) return;
#if AUVPLAN_X86
  // Restore the caller's control bits; keep the exception flags raised meanwhile, as any
  // arithmetic would.
  const std::uint32_t flags = _mm_getcsr() & kMxcsrFlags;
  _mm_setcsr((saved_sse_control_ & ~kMxcsrFlags) | flags | (saved_sse_control_ & kMxcsrFlags));
  write_x87_control(saved_x87_control_);
#else
  std::fesetround(saved_rounding_mode_);
#endif
}

namespace {

// volatile keeps the compiler from folding the arithmetic at compile time in the default
// rounding mode (the point is to observe the run-time environment).
double add_at_runtime(double a, double b) noexcept {
  volatile double x = a;
  volatile double y = b;
  return x + y;
}
double sqrt_at_runtime(double a) noexcept {
  volatile double x = a;
  return std::sqrt(x);
}

}  // namespace

FpSelfTestReport run_fp_self_test() noexcept {
  FpSelfTestReport report;
  {
    const FpEnvironmentGuard guard;
    // Ties to even: 1 + 2^-53 is halfway between 1 and 1 + 2^-52 and rounds to 1 (even);
    // 1 + 3*2^-53 is halfway between 1 + 2^-52 and 1 + 2^-51 and rounds to 1 + 2^-51.
    report.round_to_nearest_ties_even = add_at_runtime(1.0, 0x1p-53) == 1.0 &&
                                        add_at_runtime(1.0, 0x3p-53) == 1.0 + 0x1p-51 &&
                                        add_at_runtime(1.0, 0x1p-60) == 1.0;
    volatile double smallest_normal = DBL_MIN;
    const double half = smallest_normal / 2.0;
    volatile double tiny = 0x1p-1074;
    report.gradual_underflow = half != 0.0 && half == 0x1p-1023 && add_at_runtime(tiny, tiny) == 0x1p-1073;
    report.correctly_rounded_sqrt = sqrt_at_runtime(4.0) == 2.0 && sqrt_at_runtime(0x1p-1074) == 0x1p-537 &&
                                    sqrt_at_runtime(2.0) == 1.4142135623730951;
    const double samples[] = {1.0, -1.0, 0x1p-1022, -0x1p-1022, 0x1p-1074, DBL_MAX, -DBL_MAX, 3.0, 0.1, 0.0};
    bool widening = true;
    for (double x : samples) {
      widening = widening && round_down(x) < x && round_up(x) > x && std::nextafter(x, -INFINITY) >= round_down(x) &&
                 std::nextafter(x, INFINITY) <= round_up(x);
    }
    report.outward_widening_sound = widening;
  }
  // Directed rounding must be observable at run time (the compiler must not have folded it away).
  const int caller_mode = std::fegetround();
  std::fesetround(FE_UPWARD);
  const double up = add_at_runtime(1.0, 0x1p-60);
  std::fesetround(FE_DOWNWARD);
  const double down = add_at_runtime(-1.0, -0x1p-60);
  bool restores = false;
  {
    const FpEnvironmentGuard guard;
    restores = add_at_runtime(1.0, 0x1p-60) == 1.0;  // the guard gave us round-to-nearest
  }
  restores = restores && std::fegetround() == FE_DOWNWARD;
  std::fesetround(caller_mode);
  report.directed_rounding_honoured = up == 1.0 + 0x1p-52 && down == -1.0 - 0x1p-52;
  report.guard_restores_environment = restores;
  return report;
}

Expected<void> kernel_ready() noexcept {
  static std::once_flag once;
  static std::string failures;
  std::call_once(once, [] {
    const FpSelfTestReport r = run_fp_self_test();
    if (!r.round_to_nearest_ties_even) failures += " round-to-nearest-even;";
    if (!r.gradual_underflow) failures += " gradual underflow (FTZ/DAZ still active);";
    if (!r.directed_rounding_honoured) failures += " directed rounding;";
    if (!r.correctly_rounded_sqrt) failures += " correctly rounded sqrt;";
    if (!r.outward_widening_sound) failures += " outward widening;";
    if (!r.guard_restores_environment) failures += " environment restore;";
  });
  if (!failures.empty()) {
    return fail(ErrorCode::fp_environment, "floating-point self-test failed:" + failures, "kernel_ready");
  }
  return {};
}

}  // namespace auvplan
