// PackedCurrentCells: the cells of a CurrentGrid in 24 bytes and one bit each, against the 56
// bytes of a CurrentCell (docs/data.md "What the current grid stores"; docs/performance-data.md).
//
// Storage: the nominal east/north and the four box bounds in binary32, validity in a bit vector.
// Rounding: a lower bound (speed_mps.lo, direction_rad.lo) becomes the largest float at or below
// it, an upper bound the smallest float at or above it, so the stored box CONTAINS the box that was
// set and is wider by less than one float ulp at each end (2^-24 relative, ~6e-8): every enclosure
// built on the decoded cell stays rigorous. Infinities stay infinite; a finite bound beyond the
// float range becomes +-FLT_MAX or +-inf, outwards; NaN stays NaN (so CurrentModel::create still
// rejects a valid cell with a NaN bound). Directions follow the same rule: [lo, hi] keeps its turn
// (an arc past +-pi stays past it), and an arc whose width reaches 2 pi by the rounding is read as
// every direction, which contains it. The nominal vector is no bound: it is rounded to nearest
// (|v| > FLT_MAX becomes inf). Built-in fields build their box around the rounded nominal, so the
// Monte Carlo sampler's perturbations of it stay inside (environment_builder.cpp).
//
// The conversion to float assumes the kernel's floating-point environment (round to nearest, no
// FTZ/DAZ): set() takes an FpEnvironmentGuard as proof, or opens one (the overloads without a
// guard). Reading a cell back is exact in any environment (exact_double).
#pragma once

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/environment/current_cell.hpp"
#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan {

// The largest binary32 value at or below x (NaN stays NaN), and the smallest at or above it.
[[nodiscard]] float float_at_or_below(const FpEnvironmentGuard& guard, double x) noexcept;
[[nodiscard]] float float_at_or_above(const FpEnvironmentGuard& guard, double x) noexcept;
// The binary32 value nearest x (ties to even; beyond the float range: infinity). Out of line on
// purpose: g++ 12.2 at -O2 deletes two adjacent `d = static_cast<float>(x)` round trips to double
// (struct S { double e, n; }; c.e = static_cast<float>(s.e); c.n = static_cast<float>(s.n); is
// compiled as a plain copy; -fno-tree-slp-vectorize keeps the casts), which an opaque call cannot.
[[nodiscard]] float float_nearest(const FpEnvironmentGuard& guard, double x) noexcept;
// The double equal to f, in any floating-point environment: built from f's bits, not by the
// hardware conversion, which a caller's DAZ would make read a subnormal f as zero (an upper bound
// 2^-149 would become 0). Used by every read of a packed cell.
[[nodiscard]] double exact_double(float f) noexcept;

class PackedCurrentCells {
 public:
  struct Packed {
    float east_mps, north_mps, speed_lo, speed_hi, direction_lo, direction_hi;
  };
  static constexpr std::size_t bytes_per_cell = sizeof(Packed);  // plus one bit of validity

  PackedCurrentCells() = default;
  explicit PackedCurrentCells(std::size_t count) { resize(count); }

  [[nodiscard]] std::size_t size() const noexcept { return cells_.size(); }
  [[nodiscard]] bool empty() const noexcept { return cells_.empty(); }
  // New cells are CurrentCell{} (invalid, zero). Growing from empty allocates exactly `count`.
  void resize(std::size_t count);
  void reserve(std::size_t count);
  void clear() noexcept;
  void pop_back() noexcept;

  // Stores `cell` at index n (< size()), rounding as described above.
  void set(const FpEnvironmentGuard& guard, std::size_t n, const CurrentCell& cell) noexcept;
  void set(std::size_t n, const CurrentCell& cell) noexcept;
  void push_back(const FpEnvironmentGuard& guard, const CurrentCell& cell);
  void push_back(const CurrentCell& cell);

  // The decoded cell (exact: every float is a double; exact_double, so in any FP environment).
  // Returned const, so that `cells[n] = cell` (which would change a temporary, not the grid) does
  // not compile: write with set().
  [[nodiscard]] const CurrentCell operator[](std::size_t n) const noexcept;
  [[nodiscard]] bool valid(std::size_t n) const noexcept { return valid_[n]; }
  [[nodiscard]] const Packed& packed(std::size_t n) const noexcept { return cells_[n]; }

  // Bytes held (capacities of both vectors).
  [[nodiscard]] std::size_t memory_bytes() const noexcept;

  // Iteration yields decoded cells by value.
  class const_iterator {
   public:
    using iterator_category = std::input_iterator_tag;
    using value_type = CurrentCell;
    using difference_type = std::ptrdiff_t;
    using pointer = void;
    using reference = CurrentCell;
    const_iterator() = default;
    const_iterator(const PackedCurrentCells* cells, std::size_t n) noexcept : cells_(cells), n_(n) {}
    const CurrentCell operator*() const noexcept { return (*cells_)[n_]; }
    const_iterator& operator++() noexcept {
      ++n_;
      return *this;
    }
    const_iterator operator++(int) noexcept {
      const_iterator before = *this;
      ++n_;
      return before;
    }
    bool operator==(const const_iterator& other) const noexcept { return n_ == other.n_; }
    bool operator!=(const const_iterator& other) const noexcept { return n_ != other.n_; }

   private:
    const PackedCurrentCells* cells_ = nullptr;
    std::size_t n_ = 0;
  };
  [[nodiscard]] const_iterator begin() const noexcept { return {this, 0}; }
  [[nodiscard]] const_iterator end() const noexcept { return {this, cells_.size()}; }

 private:
  std::vector<Packed> cells_;
  std::vector<bool> valid_;
};

}  // namespace auvplan
