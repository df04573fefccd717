// Reads typed values from a fuzzer's byte string (missing bytes read as zero), and the harness
// check macro that aborts on a violated invariant so both libFuzzer and the replay test see it.
#pragma once

#include <cfenv>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#if defined(__SSE2__)
#include <pmmintrin.h>
#include <xmmintrin.h>
#endif

namespace auvplan::fuzzing {

class FuzzInput {
 public:
  FuzzInput(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  template <class T>
  T take() {
    T value{};
    std::uint8_t bytes[sizeof(T)] = {};
    for (std::size_t i = 0; i < sizeof(T); ++i) bytes[i] = offset_ < size_ ? data_[offset_++] : 0;
    std::memcpy(&value, bytes, sizeof(T));
    return value;
  }
  [[nodiscard]] bool exhausted() const { return offset_ >= size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t offset_ = 0;
};

// A hostile caller's floating-point environment for the duration of the scope, chosen by one
// input byte: bit 0 turns on FTZ + DAZ, bits 1-2 pick the rounding mode (nearest, upward,
// downward, toward zero). Public entry points must establish their own environment
// (FpEnvironmentGuard) and give the same proven answers; the previous environment is restored
// on exit so that the harness's own checks run in the default one.
class HostileFpScope {
 public:
  explicit HostileFpScope(std::uint8_t selector) noexcept {
    std::fegetenv(&saved_);
#if defined(__SSE2__)
    if ((selector & 1U) != 0) {
      _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
      _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    }
#endif
    static const int kModes[] = {FE_TONEAREST, FE_UPWARD, FE_DOWNWARD, FE_TOWARDZERO};
    std::fesetround(kModes[(selector >> 1U) & 3U]);
  }
  ~HostileFpScope() { std::fesetenv(&saved_); }
  HostileFpScope(const HostileFpScope&) = delete;
  HostileFpScope& operator=(const HostileFpScope&) = delete;

 private:
  std::fenv_t saved_{};
};

// The selector byte of a harness: the input's last byte (0 for an empty input), so that it does
// not shift the sequential layout the other bytes are read in.
inline std::uint8_t last_byte(const std::uint8_t* data, std::size_t size) noexcept {
  return size == 0 ? std::uint8_t{0} : data[size - 1];
}

}  // namespace auvplan::fuzzing

#define AUVPLAN_FUZZ_CHECK(condition)                                                      \
  do {                                                                                     \
    if (!(condition)) {                                                                    \
      std::fprintf(stderr, "fuzz invariant violated: %s (%s:%d)\n", #condition, __FILE__, __LINE__); \
      std::abort();                                                                        \
    }                                                                                      \
  } while (false)
