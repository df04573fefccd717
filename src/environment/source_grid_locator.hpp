// Internal: geographic position -> fractional node index (fi, fj) of a source grid
// (GeoHorizontalGrid), through 1-D lon/lat axes or, for projected grids, PROJ and the native axes.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "auvplan/environment/geo_data.hpp"
#include "auvplan/expected.hpp"

namespace auvplan::detail {

class SourceGridLocator {
 public:
  static Expected<SourceGridLocator> create(const GeoHorizontalGrid& grid, const std::string& source);
  SourceGridLocator(SourceGridLocator&&) noexcept;
  SourceGridLocator& operator=(SourceGridLocator&&) noexcept;
  ~SourceGridLocator();

  // Fractional index in [0, nx-1] x [0, ny-1], or nullopt outside the grid.
  [[nodiscard]] std::optional<std::pair<double, double>> locate(double lon_deg, double lat_deg) const;
  [[nodiscard]] std::size_t nx() const noexcept { return nx_; }
  [[nodiscard]] std::size_t ny() const noexcept { return ny_; }
  // Longitude / latitude of node (i, j).
  [[nodiscard]] std::pair<double, double> node_lon_lat(std::size_t i, std::size_t j) const;

 private:
  struct Projection;
  SourceGridLocator() = default;
  std::size_t nx_ = 0;
  std::size_t ny_ = 0;
  std::vector<double> axis_x_;  // lon (deg) or native x (m)
  std::vector<double> axis_y_;
  const GeoHorizontalGrid* grid_ = nullptr;
  // Node lon/lat computed by PROJ's inverse, for projected grids that carry no 2-D lon/lat.
  std::vector<double> node_lon_deg_;
  std::vector<double> node_lat_deg_;
  std::unique_ptr<Projection> projection_;
};

// Fractional position of v on a strictly monotone axis (either direction), nullopt outside.
std::optional<double> axis_position(const std::vector<double>& axis, double v);

}  // namespace auvplan::detail
