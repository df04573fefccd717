// A program written as a user would, against the installed headers and library only.
#include <auvplan/auvplan.hpp>

#include <cstdio>

int main() {
  if (auto ready = auvplan::kernel_ready(); !ready) {
    std::fprintf(stderr, "%s\n", ready.error().describe().c_str());
    return 1;
  }
  const auvplan::FpEnvironmentGuard guard;
  const auvplan::Interval third = auvplan::Interval(1.0) / auvplan::Interval(3.0);
  // 1/3 is not a double: a rigorous enclosure must have a non-zero width and contain 0.333...
  if (!(third.lo() < third.hi() && third.lo() < 0.3333333333333333 + 1e-16)) return 2;
  std::printf("consumer ok: 1/3 in [%.17g, %.17g], auvplan %s\n", third.lo(), third.hi(),
              auvplan::version_string());
  return 0;
}
