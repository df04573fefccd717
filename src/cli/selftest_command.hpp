#pragma once

namespace auvplan::cli {
// Prints the FP self-test report and a demonstration of the kernel's enclosures.
int run_selftest(bool quiet);
}  // namespace auvplan::cli
