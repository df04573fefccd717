// Reads typed values from a fuzzer's byte string (missing bytes read as zero), and the harness
// check macro that aborts on a violated invariant so both libFuzzer and the replay test see it.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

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

}  // namespace auvplan::fuzzing

#define AUVPLAN_FUZZ_CHECK(condition)                                                      \
  do {                                                                                     \
    if (!(condition)) {                                                                    \
      std::fprintf(stderr, "fuzz invariant violated: %s (%s:%d)\n", #condition, __FILE__, __LINE__); \
      std::abort();                                                                        \
    }                                                                                      \
  } while (false)
