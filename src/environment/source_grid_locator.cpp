#include "source_grid_locator.hpp"

#include <proj.h>

#include "auvplan/geometry/fp_environment.hpp"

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
  // PROJ parses and checks its parameters in the caller's rounding mode: rounding upward, lat_0=90
  // became 90 + 1 ulp after the degree/radian round trip and was refused (found by the hostile-FP
  // suite run, docs/testing.md). Its arithmetic runs in round-to-nearest, whatever the caller left.
  const FpEnvironmentGuard fp_guard;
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
    // With 2-D lon/lat in the file, the node positions are those lon/lat: the axes are their
    // projected coordinates (mean over each column / row). The native x/y of some products are
    // offset from their own lon/lat (Arctic-20km: by about half a cell), so they only serve when
    // no lon/lat is given. The projected nodes must form a regular lattice within 5 % of a cell.
    if (grid.two_dimensional && grid.lon_deg.size() == grid.nx * grid.ny) {
      std::vector<double> px(grid.nx * grid.ny), py(grid.nx * grid.ny);
      for (std::size_t k = 0; k < px.size(); ++k) {
        PJ_COORD c = loc.projection_->angular_input
                         ? proj_coord(proj_torad(grid.lon_deg[k]), proj_torad(grid.lat_deg[k]), 0, 0)
                         : proj_coord(grid.lon_deg[k], grid.lat_deg[k], 0, 0);
        c = proj_trans(loc.projection_->pj, PJ_FWD, c);
        px[k] = c.xy.x;
        py[k] = c.xy.y;
      }
      std::vector<double> ax(grid.nx, 0.0), ay(grid.ny, 0.0);
      for (std::size_t j = 0; j < grid.ny; ++j) {
        for (std::size_t i = 0; i < grid.nx; ++i) {
          ax[i] += px[j * grid.nx + i] / static_cast<double>(grid.ny);
          ay[j] += py[j * grid.nx + i] / static_cast<double>(grid.nx);
        }
      }
      const double cell = std::min(std::fabs(ax[1] - ax[0]), std::fabs(ay[1] - ay[0]));
      double worst = 0.0;
      for (std::size_t j = 0; j < grid.ny; ++j) {
        for (std::size_t i = 0; i < grid.nx; ++i) {
          worst = std::max(worst, std::max(std::fabs(px[j * grid.nx + i] - ax[i]), std::fabs(py[j * grid.nx + i] - ay[j])));
        }
      }
      if (!std::isfinite(worst) || !(cell > 0.0) || worst > 0.05 * cell) {
        return fail(ErrorCode::invalid_data,
                    "the grid's longitude/latitude do not form a regular lattice in its projection '" +
                        grid.proj_definition + "'",
                    source, "grid_mapping");
      }
      loc.axis_x_ = std::move(ax);
      loc.axis_y_ = std::move(ay);
    } else {
      loc.node_lon_deg_.resize(grid.nx * grid.ny);
      loc.node_lat_deg_.resize(grid.nx * grid.ny);
      for (std::size_t j = 0; j < grid.ny; ++j) {
        for (std::size_t i = 0; i < grid.nx; ++i) {
          PJ_COORD c = proj_trans(loc.projection_->pj, PJ_INV, proj_coord(grid.native_x_m[i], grid.native_y_m[j], 0, 0));
          const bool radians = proj_angular_output(loc.projection_->pj, PJ_INV) != 0;
          loc.node_lon_deg_[j * grid.nx + i] = radians ? proj_todeg(c.lp.lam) : c.lp.lam;
          loc.node_lat_deg_[j * grid.nx + i] = radians ? proj_todeg(c.lp.phi) : c.lp.phi;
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
    const FpEnvironmentGuard fp_guard;  // PROJ in round-to-nearest (see create)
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
  if (!node_lon_deg_.empty()) return {node_lon_deg_[j * nx_ + i], node_lat_deg_[j * nx_ + i]};
  if (grid_->two_dimensional) return {grid_->lon_deg[j * nx_ + i], grid_->lat_deg[j * nx_ + i]};
  return {grid_->lon_deg[i], grid_->lat_deg[j]};
}

}  // namespace auvplan::detail
