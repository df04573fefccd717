// Golden determinism (docs/design/conventions.md#determinism): the hash of the archive of a fixed-seed run is the
// same at 1 and 2 threads (and 3) and across two runs in one process, for every strategy, in
// both update modes.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "auvplan/optimise/optimiser.hpp"
#include "auvplan/optimise/strategy_factory.hpp"
#include "support/optimiser_test_problems.hpp"

namespace auvplan::optimise {
namespace {

std::uint64_t run_hash(std::string_view name, std::size_t threads, UpdateMode update = UpdateMode::synchronous) {
  // Constrained interval ZDT1 (x1 >= 0.1) so that Deb's rules and infeasible members take part.
  const testing::IntervalZdtProblem problem(testing::ZdtKind::zdt1, 12, 0.02, 0.03, 0.1);
  const std::uint64_t hash = testing::archive_hash_of_run(problem, name, {20260613, 30, 60, threads, update});
  EXPECT_NE(hash, 0u) << name;
  return hash;
}

class GoldenEveryStrategy : public ::testing::TestWithParam<const char*> {};

TEST_P(GoldenEveryStrategy, ArchiveHashIsIndependentOfThreadsAndRepeatable) {
  const std::uint64_t one = run_hash(GetParam(), 1);
  std::printf("[ golden   ] %s: %016llx\n", GetParam(), static_cast<unsigned long long>(one));
  EXPECT_EQ(run_hash(GetParam(), 2), one);
  EXPECT_EQ(run_hash(GetParam(), 3), one);
  EXPECT_EQ(run_hash(GetParam(), 1), one);
}

TEST_P(GoldenEveryStrategy, AsynchronousModeIsDeterministicToo) {
  const std::uint64_t one = run_hash(GetParam(), 1, UpdateMode::asynchronous);
  EXPECT_EQ(run_hash(GetParam(), 2, UpdateMode::asynchronous), one);
  EXPECT_NE(one, run_hash(GetParam(), 1, UpdateMode::synchronous));  // and it is a different algorithm
}

// The fingerprint pinned across processes and builds (produced with g++ 12 on x86-64 with glibc's
// libm; another libm may change it, docs/optimiser.md section 4). It changes only when the algorithm or the random-stream scheme changes on purpose: then
// update it here and say why in the commit message.
TEST(Golden, SboaFingerprintIsPinned) {
  EXPECT_EQ(run_hash("sboa", 2), 0x535e75648ed304feULL);
}

INSTANTIATE_TEST_SUITE_P(Strategies, GoldenEveryStrategy, ::testing::Values("sboa", "woa", "jaya", "boa", "sswo"));

}  // namespace
}  // namespace auvplan::optimise
