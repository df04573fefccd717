// Outward rounding of current boxes to binary32 (packed_current_cells.hpp).
#include "auvplan/environment/packed_current_cells.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace auvplan {

// In round to nearest the cast gives one of the two floats around x (or x itself), so one step
// towards -inf (+inf) at most reaches the float at or below (above) x. The guard rules out directed
// modes (which could be fine, but are not needed) and DAZ/FTZ, under which a subnormal x would be
// read as 0 and 0 taken as an upper bound of a positive x. NaN compares false and stays NaN.
float float_at_or_below(const FpEnvironmentGuard&, double x) noexcept {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}

float float_at_or_above(const FpEnvironmentGuard&, double x) noexcept {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

float float_nearest(const FpEnvironmentGuard&, double x) noexcept { return static_cast<float>(x); }

void PackedCurrentCells::resize(std::size_t count) {
  if (cells_.empty() && count > 0) {
    cells_.reserve(count);
    valid_.reserve(count);
  }
  cells_.resize(count, Packed{0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f});  // CurrentCell{}
  valid_.resize(count, false);
}

void PackedCurrentCells::reserve(std::size_t count) {
  cells_.reserve(count);
  valid_.reserve(count);
}

void PackedCurrentCells::clear() noexcept {
  cells_.clear();
  valid_.clear();
}

void PackedCurrentCells::pop_back() noexcept {
  cells_.pop_back();
  valid_.pop_back();
}

void PackedCurrentCells::set(const FpEnvironmentGuard& guard, std::size_t n, const CurrentCell& cell) noexcept {
  Packed& p = cells_[n];
  p.east_mps = float_nearest(guard, cell.east_mps);
  p.north_mps = float_nearest(guard, cell.north_mps);
  p.speed_lo = float_at_or_below(guard, cell.speed_mps.lo());
  p.speed_hi = float_at_or_above(guard, cell.speed_mps.hi());
  p.direction_lo = float_at_or_below(guard, cell.direction_rad.lo());
  p.direction_hi = float_at_or_above(guard, cell.direction_rad.hi());
  valid_[n] = cell.valid;
}

void PackedCurrentCells::set(std::size_t n, const CurrentCell& cell) noexcept {
  const FpEnvironmentGuard guard;
  set(guard, n, cell);
}

void PackedCurrentCells::push_back(const FpEnvironmentGuard& guard, const CurrentCell& cell) {
  resize(size() + 1);
  set(guard, size() - 1, cell);
}

void PackedCurrentCells::push_back(const CurrentCell& cell) {
  const FpEnvironmentGuard guard;
  push_back(guard, cell);
}

double exact_double(float f) noexcept {
  const auto b = std::bit_cast<std::uint32_t>(f);
  const std::uint64_t sign = static_cast<std::uint64_t>(b >> 31) << 63;
  const std::uint32_t exponent = (b >> 23) & 0xffu;
  const std::uint32_t mantissa = b & 0x7fffffu;
  std::uint64_t bits = sign;
  if (exponent == 0xffu) {  // infinity, NaN (payload kept)
    bits |= (std::uint64_t{0x7ff} << 52) | (static_cast<std::uint64_t>(mantissa) << 29);
  } else if (exponent != 0) {  // normal
    bits |= (static_cast<std::uint64_t>(exponent - 127 + 1023) << 52) | (static_cast<std::uint64_t>(mantissa) << 29);
  } else if (mantissa != 0) {  // subnormal float, mantissa * 2^-149: a normal double
    const int top = static_cast<int>(std::bit_width(mantissa)) - 1;  // 0 .. 22
    const std::uint64_t fraction = (static_cast<std::uint64_t>(mantissa) << (52 - top)) & ((std::uint64_t{1} << 52) - 1);
    bits |= (static_cast<std::uint64_t>(top - 149 + 1023) << 52) | fraction;
  }
  return std::bit_cast<double>(bits);
}

const CurrentCell PackedCurrentCells::operator[](std::size_t n) const noexcept {
  const Packed& p = cells_[n];
  return CurrentCell{exact_double(p.east_mps), exact_double(p.north_mps),
                     Interval(exact_double(p.speed_lo), exact_double(p.speed_hi)),
                     Interval(exact_double(p.direction_lo), exact_double(p.direction_hi)), valid_[n]};
}

std::size_t PackedCurrentCells::memory_bytes() const noexcept {
  return cells_.capacity() * sizeof(Packed) + (valid_.capacity() + 7) / 8;
}

}  // namespace auvplan
