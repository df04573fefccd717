#include "source_grid_locator.hpp"

#include <proj.h>

#include <algorithm>
#include <cmath>

namespace auvplan::detail {

struct SourceGridLocator::Projection {
  PJ_CONTEXT* context = nullptr;
  PJ* pj = nullptr;
  bool angular_input = true;
  ~Projection() {
    if (pj != nullptr) proj_destroy(pj);
    if (context != nullptr) proj_context_destroy(context);
  }
};

SourceGridLocator::SourceGridLocator(SourceGridLocator&&) noexcept = default;
SourceGridLocator& SourceGridLocator::operator=(SourceGridLocator&&) noexcept = default;
SourceGridLocator::~SourceGridLocator() = default;

std::optional<double> axis_position(const std::vector<double>& axis, double v) {
  const std::size_t n = axis.size();
  if (n == 0 || !std::isfinite(v)) return std::nullopt;
  if (n == 1) return axis[0] == v ? std::optional<double>(0.0) : std::nullopt;
  const bool increasing = axis[n - 1] > axis[0];
  const double lo = increasing ? axis[0] : axis[n - 1];
  const double hi = increasing ? axis[n - 1] : axis[0];
  if (v < lo || v > hi) return std::nullopt;
  std::size_t k = 0;
  if (increasing) {
    k = static_cast<std::size_t>(std::upper_bound(axis.begin(), axis.end(), v) - axis.begin());
  } else {
    k = static_cast<std::size_t>(std::upper_bound(axis.begin(), axis.end(), v, std::greater<>()) - axis.begin());
  }
  if (k == 0) k = 1;
  if (k >= n) k = n - 1;
  const double a = axis[k - 1];
  const double b = axis[k];
  return static_cast<double>(k - 1) + (v - a) / (b - a);
}

Expected<SourceGridLocator> SourceGridLocator::create(const GeoHorizontalGrid& grid, const std::string& source) {
  SourceGridLocator loc;
  loc.nx_ = grid.nx;
  loc.ny_ = grid.ny;
  loc.grid_ = &grid;
  if (grid.nx < 2 || grid.ny < 2) {
    return fail(ErrorCode::invalid_data, "the data grid needs at least 2 x 2 nodes (empty data?)", source, "grid");
  }
  if (!grid.proj_definition.empty()) {
    if (grid.native_x_m.size() != grid.nx || grid.native_y_m.size() != grid.ny) {
      return fail(ErrorCode::invalid_data, "projected grid without native x/y axes of nx / ny values", source, "grid");
    }
    loc.axis_x_ = grid.native_x_m;
    loc.axis_y_ = grid.native_y_m;
    loc.projection_ = std::make_unique<Projection>();
    loc.projection_->context = proj_context_create();
    std::string definition = grid.proj_definition;
    if (const auto at = definition.find("+type=crs"); at != std::string::npos) definition.erase(at, 9);
    loc.projection_->pj = proj_create(loc.projection_->context, definition.c_str());
    if (loc.projection_->pj == nullptr) {
      return fail(ErrorCode::invalid_data, "PROJ cannot use the grid's projection '" + grid.proj_definition + "'",
                  source, "grid_mapping");
    }
    loc.projection_->angular_input = proj_angular_input(loc.projection_->pj, PJ_FWD) != 0;
    // The projection must reproduce the file's own lon/lat of a few nodes (a check of units and
    // definition): within a hundredth of a cell.
    if (grid.two_dimensional && grid.lon_deg.size() == grid.nx * grid.ny) {
      for (std::size_t j : {std::size_t{0}, grid.ny / 2, grid.ny - 1}) {
        for (std::size_t i : {std::size_t{0}, grid.nx / 2, grid.nx - 1}) {
          const auto at = loc.locate(grid.lon_deg[j * grid.nx + i], grid.lat_deg[j * grid.nx + i]);
          if (!at || std::fabs(at->first - static_cast<double>(i)) > 0.05 ||
              std::fabs(at->second - static_cast<double>(j)) > 0.05) {
            return fail(ErrorCode::invalid_data,
                        "the grid's projection does not reproduce its longitude/latitude (units of x/y must be metres)",
                        source, "grid_mapping");
          }
        }
      }
    }
    return loc;
  }
  if (grid.two_dimensional) {
    return fail(ErrorCode::invalid_data, "2-D longitude/latitude grids need a grid mapping (projection)", source,
                "grid");
  }
  if (grid.lon_deg.size() != grid.nx || grid.lat_deg.size() != grid.ny) {
    return fail(ErrorCode::invalid_data, "lon/lat axes must have nx / ny values", source, "grid");
  }
  loc.axis_x_ = grid.lon_deg;
  loc.axis_y_ = grid.lat_deg;
  return loc;
}

std::optional<std::pair<double, double>> SourceGridLocator::locate(double lon_deg, double lat_deg) const {
  if (projection_) {
    PJ_COORD c = projection_->angular_input ? proj_coord(proj_torad(lon_deg), proj_torad(lat_deg), 0, 0)
                                            : proj_coord(lon_deg, lat_deg, 0, 0);
    c = proj_trans(projection_->pj, PJ_FWD, c);
    if (!std::isfinite(c.xy.x) || !std::isfinite(c.xy.y)) return std::nullopt;
    auto fx = axis_position(axis_x_, c.xy.x);
    auto fy = axis_position(axis_y_, c.xy.y);
    if (!fx || !fy) return std::nullopt;
    return std::make_pair(*fx, *fy);
  }
  auto fy = axis_position(axis_y_, lat_deg);
  if (!fy) return std::nullopt;
  // Longitude axes may run over [0, 360) or beyond (ETOPO's 20..380): try the shifts by 360.
  for (double shift : {0.0, 360.0, -360.0, 720.0}) {
    if (auto fx = axis_position(axis_x_, lon_deg + shift)) return std::make_pair(*fx, *fy);
  }
  return std::nullopt;
}

std::pair<double, double> SourceGridLocator::node_lon_lat(std::size_t i, std::size_t j) const {
  if (grid_->two_dimensional) return {grid_->lon_deg[j * nx_ + i], grid_->lat_deg[j * nx_ + i]};
  return {grid_->lon_deg[i], grid_->lat_deg[j]};
}

}  // namespace auvplan::detail
