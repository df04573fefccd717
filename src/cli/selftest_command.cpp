#include "cli/selftest_command.hpp"

#include <cstdio>

#include "auvplan/auvplan.hpp"
#include "cli/commands.hpp"

namespace auvplan::cli {

namespace {
void print_check(const char* name, bool ok) { std::printf("  %-34s %s\n", name, ok ? "ok" : "FAILED"); }
void print_interval(const char* what, const Interval& x) {
  std::printf("  %-40s [%.17g, %.17g]\n", what, x.lo(), x.hi());
}
}  // namespace

int run_selftest(bool quiet) {
  const auto ready = kernel_ready();
  if (!quiet) {
    const FpSelfTestReport r = run_fp_self_test();
    std::printf("auvplan %s (%s): floating-point self-test\n", version_string(), git_revision());
    print_check("round to nearest, ties to even", r.round_to_nearest_ties_even);
    print_check("gradual underflow (no FTZ/DAZ)", r.gradual_underflow);
    print_check("directed rounding honoured", r.directed_rounding_honoured);
    print_check("correctly rounded sqrt", r.correctly_rounded_sqrt);
    print_check("outward widening sound", r.outward_widening_sound);
    print_check("guard restores caller's mode", r.guard_restores_environment);
  }
  if (!ready) {
    std::fprintf(stderr, "auvplan: %s\n", ready.error().describe().c_str());
    return kExitEnvironment;
  }
  if (!quiet) {
    const FpEnvironmentGuard guard;
    std::printf("\nrigorous enclosures (each contains the exact real value):\n");
    print_interval("1 / 3", Interval(1.0) / Interval(3.0));
    print_interval("0.1 + 0.2 (the doubles, exactly)", Interval(0.1) + Interval(0.2));
    print_interval("sqrt(2)", checked_sqrt(Interval(2.0)).value());
    print_interval("[-1, 2] * [-3, 4]", Interval(-1.0, 2.0) * Interval(-3.0, 4.0));
    const auto negative = checked_sqrt(Interval(-1.0, 4.0));
    std::printf("  %-40s %s\n", "sqrt([-1, 4])", negative ? "accepted (BUG)" : negative.error().describe().c_str());
  }
  std::printf("self-test: kernel arithmetic verified\n");
  return kExitOk;
}

}  // namespace auvplan::cli
