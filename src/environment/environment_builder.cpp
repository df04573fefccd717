// Scenario -> Environment (environment_builder.hpp; docs/scenarios.md "From data to the model").
#include "auvplan/environment/environment_builder.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>

#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/environment/current_envelope.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "direction_hull.hpp"
#include "environment_readers.hpp"
#include "seabed_mesh.hpp"
#include "source_grid_locator.hpp"

namespace auvplan {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// Pad (in source index units) of a footprint's bounding box: the image of a local cell edge bends
// away from the chord between its end nodes by far less than this (docs/scenarios.md).
constexpr double kFootprintPad = 0.01;

std::string source_of(const DataProvenance& p) { return p.path.empty() ? std::string("data") : p.path; }

// Local node coordinates over the region: nodes at min + i * (max - min) / (n - 1).
double node_coordinate(double lo, double hi, std::size_t i, std::size_t n) {
  if (i + 1 == n) return hi;
  return lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n - 1);
}

// Fractional source indices of every point of an (nx x ny) lattice of local positions.
struct IndexLattice {
  std::size_t nx = 0, ny = 0;
  std::vector<double> fi, fj;
};

Expected<IndexLattice> locate_lattice(const detail::SourceGridLocator& locator, const LocalFrame& frame,
                                      double x0, double x1, double y0, double y1, std::size_t nx, std::size_t ny,
                                      const std::string& source) {
  IndexLattice lat;
  lat.nx = nx;
  lat.ny = ny;
  lat.fi.resize(nx * ny);
  lat.fj.resize(nx * ny);
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      const Vec3 p{node_coordinate(x0, x1, i, nx), node_coordinate(y0, y1, j, ny), 0.0};
      const GeoPoint g = frame.to_geographic(p);
      const auto at = locator.locate(g.lon_deg, g.lat_deg);
      if (!at) {
        return fail(ErrorCode::position_outside_data,
                    "the region reaches outside the data (lon " + std::to_string(g.lon_deg) + ", lat " +
                        std::to_string(g.lat_deg) + " is not covered); shrink the region or use data covering it",
                    source, "region");
      }
      lat.fi[j * nx + i] = at->first;
      lat.fj[j * nx + i] = at->second;
    }
  }
  return lat;
}

// Default local resolution: about one local step per source step at the region's centre.
std::size_t default_count(const detail::SourceGridLocator& locator, const LocalFrame& frame, const RegionBox& region,
                          bool along_x) {
  const double cx = 0.5 * (region.min_x_m + region.max_x_m);
  const double cy = 0.5 * (region.min_y_m + region.max_y_m);
  const double step = 1000.0;
  const GeoPoint a = frame.to_geographic({cx, cy, 0.0});
  const GeoPoint b = frame.to_geographic({cx + (along_x ? step : 0.0), cy + (along_x ? 0.0 : step), 0.0});
  const auto ia = locator.locate(a.lon_deg, a.lat_deg);
  const auto ib = locator.locate(b.lon_deg, b.lat_deg);
  if (!ia || !ib) return 2;
  const double d = std::hypot(ib->first - ia->first, ib->second - ia->second);  // source steps per km
  const double extent = along_x ? region.max_x_m - region.min_x_m : region.max_y_m - region.min_y_m;
  const double count = d * extent / step;
  return std::max<std::size_t>(2, static_cast<std::size_t>(std::lround(count)));
}

// `at(i, j)` is the source value at node (i, j).
template <class At>
double bilinear(const At& at_node, std::size_t nx, std::size_t ny, double fi, double fj, double missing_value) {
  const std::size_t i0 = std::min(static_cast<std::size_t>(std::floor(fi)), nx - 2);
  const std::size_t j0 = std::min(static_cast<std::size_t>(std::floor(fj)), ny - 2);
  const double s = fi - static_cast<double>(i0);
  const double t = fj - static_cast<double>(j0);
  auto at = [&](std::size_t i, std::size_t j) {
    const double x = at_node(i, j);
    return std::isnan(x) ? missing_value : x;
  };
  return (1 - s) * (1 - t) * at(i0, j0) + s * (1 - t) * at(i0 + 1, j0) + (1 - s) * t * at(i0, j0 + 1) +
         s * t * at(i0 + 1, j0 + 1);
}

std::string short_number(double x) {
  std::ostringstream out;
  out.precision(8);
  out << x;
  return out.str();
}

// Seabed elevation under (x, y) on the height field's triangles (validation only, not rigorous).
double height_field_elevation(const HeightField& hf, double x, double y) {
  const double fi = (x - hf.origin_x_m()) / hf.spacing_x_m();
  const double fj = (y - hf.origin_y_m()) / hf.spacing_y_m();
  const std::size_t i = std::min(static_cast<std::size_t>(std::max(0.0, std::floor(fi))), hf.nx() - 2);
  const std::size_t j = std::min(static_cast<std::size_t>(std::max(0.0, std::floor(fj))), hf.ny() - 2);
  const double s = fi - static_cast<double>(i);
  const double t = fj - static_cast<double>(j);
  const double z00 = hf.node_elevation_m(i, j), z10 = hf.node_elevation_m(i + 1, j);
  const double z01 = hf.node_elevation_m(i, j + 1), z11 = hf.node_elevation_m(i + 1, j + 1);
  // Diagonal from (i, j) to (i+1, j+1): the lower-right triangle when s >= t.
  if (s >= t) return z00 + s * (z10 - z00) + t * (z11 - z10);
  return z00 + t * (z01 - z00) + s * (z11 - z01);
}

// z edges (local, increasing, deepest first) from depth levels (positive down, increasing).
std::vector<double> z_edges_from_levels(const std::vector<double>& levels) {
  const std::size_t n = levels.size();
  std::vector<double> depth_edges(n + 1);
  depth_edges[0] = 0.0;
  for (std::size_t k = 1; k < n; ++k) depth_edges[k] = 0.5 * (levels[k - 1] + levels[k]);
  const double last_gap = n >= 2 ? levels[n - 1] - levels[n - 2] : std::max(1.0, 2.0 * levels[0]);
  depth_edges[n] = levels[n - 1] + 0.5 * last_gap;
  std::vector<double> z(n + 1);
  for (std::size_t k = 0; k <= n; ++k) z[k] = -depth_edges[n - k];
  z[n] = 0.0;
  return z;
}

// The box of one source node: [max(0, s - phi), s + phi] x [d - theta, d + theta] (paper Eq. 1-4).
struct NodeBox {
  bool valid = false;
  double speed_lo = 0, speed_hi = 0, dir_lo = 0, dir_hi = 0;
  double mean_x = 0, mean_y = 0;  // nominal local vector
};

}  // namespace

// ---- bathymetry ------------------------------------------------------------------------------

namespace {

// The source rows a resampling can see: all of an in-memory grid, or a window of rows read band by
// band (each band at most band_rows rows) and dropped once no later local row needs them.
class SourceRows {
 public:
  using Reader = std::function<Expected<std::vector<double>>(std::size_t first, std::size_t count)>;
  // The whole grid in memory.
  SourceRows(const std::vector<double>& all, std::size_t nx) : nx_(nx), base_(all.data()), rows_(all.size() / nx) {}
  // Rows read on demand.
  SourceRows(Reader read, std::size_t nx, std::size_t ny, std::size_t band_rows)
      : nx_(nx), ny_(ny), band_rows_(std::max<std::size_t>(1, band_rows)), read_(std::move(read)) {}

  // Makes rows lo .. hi (inclusive, hi < ny) available. The window follows the local rows in
  // either direction (north-first sources are walked backwards): rows beyond the side it moves
  // away from are dropped, bands are read on the side it moves towards.
  Expected<void> ensure(std::size_t lo, std::size_t hi) {
    if (!read_) return {};
    const std::size_t end = first_ + held_rows();
    if (held_rows() == 0 || hi < first_ || lo >= end) {  // no overlap: a new window
      const bool backwards = held_rows() != 0 && hi < first_;
      window_.clear();
      first_ = backwards ? (hi + 1 > band_rows_ ? std::min(lo, hi + 1 - band_rows_) : 0) : lo;
      return append_until(hi);
    }
    if (hi >= end) {
      if (lo > first_) drop_front(lo - first_);
      if (auto ok = append_until(hi); !ok) return ok;
    }
    if (lo < first_) {
      if (hi + 1 < first_ + held_rows()) drop_back(first_ + held_rows() - (hi + 1));
      while (first_ > lo) {
        const std::size_t from = first_ > band_rows_ ? first_ - band_rows_ : 0;
        auto band = read_band(from, first_ - from);
        if (!band) return Unexpected(band.error());
        window_.insert(window_.begin(), band->begin(), band->end());
        first_ = from;
      }
    }
    base_ = window_.data();
    return {};
  }
  [[nodiscard]] double at(std::size_t i, std::size_t j) const { return base_[(j - first_) * nx_ + i]; }
  // Finite values among the rows read (a streamed source); an in-memory one is counted whole.
  [[nodiscard]] std::size_t finite_read() const { return finite_; }
  [[nodiscard]] bool streamed() const { return static_cast<bool>(read_); }

 private:
  [[nodiscard]] std::size_t held_rows() const { return window_.size() / nx_; }
  Expected<std::vector<double>> read_band(std::size_t from, std::size_t count) {
    auto band = read_(from, count);
    if (band) {
      for (double e : *band) finite_ += std::isfinite(e) ? 1 : 0;
    }
    return band;
  }
  // Reads bands after the window until it holds row hi.
  Expected<void> append_until(std::size_t hi) {
    while (first_ + held_rows() <= hi) {
      const std::size_t from = first_ + held_rows();
      auto band = read_band(from, std::min(band_rows_, ny_ - from));
      if (!band) return Unexpected(band.error());
      window_.insert(window_.end(), band->begin(), band->end());
    }
    base_ = window_.data();
    return {};
  }
  void drop_front(std::size_t rows) {
    window_.erase(window_.begin(), window_.begin() + static_cast<std::ptrdiff_t>(rows * nx_));
    first_ += rows;
  }
  void drop_back(std::size_t rows) { window_.resize(window_.size() - rows * nx_); }
  std::size_t nx_ = 0, ny_ = 0, band_rows_ = 1;
  const double* base_ = nullptr;
  std::size_t rows_ = 0;
  std::size_t first_ = 0;
  std::vector<double> window_;
  Reader read_;
  std::size_t finite_ = 0;
};

Expected<std::vector<double>> resample_rows(const GeoBathymetry& bathymetry, SourceRows& rows,
                                            const LocalFrame& frame, const RegionBox& region, std::size_t nx,
                                            std::size_t ny, ResampleMode mode, double land_elevation_m) {
  const std::string source = source_of(bathymetry.provenance);
  if (nx < 2 || ny < 2) return fail(ErrorCode::invalid_argument, "the height field needs nx, ny >= 2", source, "grid");
  auto locator = detail::SourceGridLocator::create(bathymetry.grid, source);
  if (!locator) return Unexpected(locator.error());
  const std::size_t snx = bathymetry.grid.nx;
  const std::size_t sny = bathymetry.grid.ny;
  std::vector<double> out(nx * ny);
  // Source indices of the local nodes, three rows at a time (rows j-1, j, j+1 of the node being
  // resampled): the whole lattice would be two doubles per node, twice the output
  // (docs/performance-data.md). Rows are located in order, so the first node outside the data is
  // the one a whole-lattice pass would report.
  constexpr std::size_t kRows = 3;
  std::vector<double> row_fi(kRows * nx), row_fj(kRows * nx);
  std::size_t rows_located = 0;  // rows 0 .. rows_located - 1 have been located
  auto locate_row = [&](std::size_t b) -> Expected<void> {
    auto row = locate_lattice(*locator, frame, region.min_x_m, region.max_x_m,
                              node_coordinate(region.min_y_m, region.max_y_m, b, ny),
                              node_coordinate(region.min_y_m, region.max_y_m, b, ny), nx, 1, source);
    if (!row) return Unexpected(row.error());
    std::copy(row->fi.begin(), row->fi.end(), row_fi.begin() + static_cast<std::ptrdiff_t>((b % kRows) * nx));
    std::copy(row->fj.begin(), row->fj.end(), row_fj.begin() + static_cast<std::ptrdiff_t>((b % kRows) * nx));
    return {};
  };
  auto fi_at = [&](std::size_t b, std::size_t a) { return row_fi[(b % kRows) * nx + a]; };
  auto fj_at = [&](std::size_t b, std::size_t a) { return row_fj[(b % kRows) * nx + a]; };
  const auto clampi = [](double v, std::size_t n) {
    return static_cast<std::size_t>(std::clamp(v, 0.0, static_cast<double>(n - 1)));
  };
  // The source cells of node (i, j) of this row (conservative_max): its footprint box.
  struct Footprint {
    std::size_t i0, i1, j0, j1;
  };
  std::vector<Footprint> footprints(nx);
  const auto at_node = [&](std::size_t a, std::size_t b) { return rows.at(a, b); };
  for (std::size_t j = 0; j < ny; ++j) {
    while (rows_located < std::min(j + 2, ny)) {
      if (auto ok = locate_row(rows_located); !ok) return Unexpected(ok.error());
      ++rows_located;
    }
    // The source rows this local row needs, made available before it is resampled.
    std::size_t need_lo = sny, need_hi = 0;
    for (std::size_t i = 0; i < nx; ++i) {
      if (mode == ResampleMode::bilinear) {
        const std::size_t j0 = std::min(static_cast<std::size_t>(std::floor(fj_at(j, i))), sny - 2);
        need_lo = std::min(need_lo, j0);
        need_hi = std::max(need_hi, j0 + 1);
        continue;
      }
      // conservative_max: the local cells touching node (i, j) are covered by the lattice nodes
      // i-1..i+1, j-1..j+1; the source cells meeting them lie within the padded bounding box of
      // those nodes' images; take the maximum over those cells' corner nodes.
      double fi_lo = std::numeric_limits<double>::infinity(), fi_hi = -fi_lo;
      double fj_lo = fi_lo, fj_hi = -fi_lo;
      for (std::size_t b = (j == 0 ? 0 : j - 1); b <= std::min(j + 1, ny - 1); ++b) {
        for (std::size_t a = (i == 0 ? 0 : i - 1); a <= std::min(i + 1, nx - 1); ++a) {
          fi_lo = std::min(fi_lo, fi_at(b, a));
          fi_hi = std::max(fi_hi, fi_at(b, a));
          fj_lo = std::min(fj_lo, fj_at(b, a));
          fj_hi = std::max(fj_hi, fj_at(b, a));
        }
      }
      Footprint& f = footprints[i];
      f.i0 = clampi(std::floor(fi_lo - kFootprintPad), snx);
      f.i1 = clampi(std::ceil(fi_hi + kFootprintPad), snx);
      f.j0 = clampi(std::floor(fj_lo - kFootprintPad), sny);
      f.j1 = clampi(std::ceil(fj_hi + kFootprintPad), sny);
      need_lo = std::min(need_lo, f.j0);
      need_hi = std::max(need_hi, f.j1);
    }
    if (auto ok = rows.ensure(need_lo, need_hi); !ok) return Unexpected(ok.error());
    for (std::size_t i = 0; i < nx; ++i) {
      if (mode == ResampleMode::bilinear) {
        out[j * nx + i] = bilinear(at_node, snx, sny, fi_at(j, i), fj_at(j, i), land_elevation_m);
        continue;
      }
      const Footprint& f = footprints[i];
      double m = -std::numeric_limits<double>::infinity();
      for (std::size_t b = f.j0; b <= f.j1; ++b) {
        for (std::size_t a = f.i0; a <= f.i1; ++a) {
          const double e = rows.at(a, b);
          m = std::max(m, std::isnan(e) ? land_elevation_m : e);
        }
      }
      out[j * nx + i] = m;
    }
  }
  if (rows.streamed() && rows.finite_read() == 0) {
    return fail(ErrorCode::invalid_data, "bathymetry holds no valid value in the rows that cover the region", source,
                bathymetry.provenance.variable);
  }
  return out;
}

}  // namespace

Expected<std::vector<double>> resample_bathymetry(const GeoBathymetry& bathymetry, const LocalFrame& frame,
                                                  const RegionBox& region, std::size_t nx, std::size_t ny,
                                                  ResampleMode mode, double land_elevation_m) {
  const FpEnvironmentGuard guard;
  const std::string source = source_of(bathymetry.provenance);
  if (nx < 2 || ny < 2) return fail(ErrorCode::invalid_argument, "the height field needs nx, ny >= 2", source, "grid");
  if (bathymetry.elevation_m.size() != bathymetry.grid.nx * bathymetry.grid.ny || bathymetry.elevation_m.empty()) {
    return fail(ErrorCode::invalid_data, "bathymetry is empty or its size does not match its grid", source,
                bathymetry.provenance.variable);
  }
  SourceRows rows(bathymetry.elevation_m, bathymetry.grid.nx);
  auto out = resample_rows(bathymetry, rows, frame, region, nx, ny, mode, land_elevation_m);
  if (!out) return out;
  std::size_t finite = 0;
  for (double e : bathymetry.elevation_m) finite += std::isfinite(e) ? 1 : 0;
  if (finite == 0) return fail(ErrorCode::invalid_data, "bathymetry holds no valid value", source, bathymetry.provenance.variable);
  return out;
}

Expected<HeightField> height_field_from_rows(const BathymetryRowSource& source, const LocalFrame& frame,
                                             const RegionBox& region, std::size_t nx, std::size_t ny,
                                             ResampleMode mode, double land_elevation_m) {
  const FpEnvironmentGuard guard;
  const GeoBathymetry& axes = source.axes;
  const std::string name = source_of(axes.provenance);
  const std::size_t snx = axes.grid.nx, sny = axes.grid.ny;
  if (snx < 2 || sny < 2 || !source.read_rows) {
    return fail(ErrorCode::invalid_data, "bathymetry is empty or its size does not match its grid", name,
                axes.provenance.variable);
  }
  SourceRows::Reader read = [&](std::size_t first, std::size_t count) -> Expected<std::vector<double>> {
    auto band = source.read_rows(first, count);
    if (!band) return Unexpected(band.error());
    if (band->grid.nx != snx || band->grid.ny != count || band->elevation_m.size() != snx * count) {
      return fail(ErrorCode::invalid_data,
                  "rows " + std::to_string(first) + " .. " + std::to_string(first + count) +
                      " (exclusive) of the bathymetry do not match its grid",
                  name, axes.provenance.variable);
    }
    return std::move(band->elevation_m);
  };
  SourceRows rows(std::move(read), snx, sny, source.band_bytes / (sizeof(double) * snx));
  auto values = resample_rows(axes, rows, frame, region, nx, ny, mode, land_elevation_m);
  if (!values) return Unexpected(values.error());
  return HeightField::create(region.min_x_m, region.min_y_m, (region.max_x_m - region.min_x_m) / static_cast<double>(nx - 1),
                             (region.max_y_m - region.min_y_m) / static_cast<double>(ny - 1), nx, ny, std::move(*values));
}

Expected<HeightField> height_field_from_geo(const GeoBathymetry& bathymetry, const LocalFrame& frame,
                                            const RegionBox& region, std::size_t nx, std::size_t ny,
                                            ResampleMode mode, double land_elevation_m) {
  const FpEnvironmentGuard guard;
  auto values = resample_bathymetry(bathymetry, frame, region, nx, ny, mode, land_elevation_m);
  if (!values) return Unexpected(values.error());
  return HeightField::create(region.min_x_m, region.min_y_m, (region.max_x_m - region.min_x_m) / static_cast<double>(nx - 1),
                             (region.max_y_m - region.min_y_m) / static_cast<double>(ny - 1), nx, ny, std::move(*values));
}

namespace {

// The fill-mask seabed rule, fed slab by slab in increasing level order, so that the level-by-level
// build (build_environment) and bathymetry_from_fill_mask share one implementation. Per column:
// `deepest` is the deepest level so far that is valid at every time with every level above it.
class FillMaskSeabed {
 public:
  FillMaskSeabed(std::size_t nx, std::size_t ny, std::size_t nz, std::size_t nt)
      : nx_(nx), ny_(ny), nz_(nz), nt_(nt), deepest_(nx * ny, kNone), open_(nx * ny, true) {}

  // Levels [first, first + count) at every time, laid out as GeoCurrentData with nz = count.
  void add_levels(const std::vector<double>& east, const std::vector<double>& north, std::size_t first,
                  std::size_t count) {
    const std::size_t plane = nx_ * ny_;
    for (std::size_t k = 0; k < count; ++k) {
      for (std::size_t c = 0; c < plane; ++c) {
        if (!open_[c]) continue;
        bool valid = true;
        for (std::size_t t = 0; t < nt_ && valid; ++t) {
          const std::size_t idx = (t * count + k) * plane + c;
          valid = std::isfinite(east[idx]) && std::isfinite(north[idx]);
        }
        if (valid) {
          deepest_[c] = first + k;
        } else {
          open_[c] = false;
        }
      }
    }
    levels_seen_ = first + count;
  }

  Expected<GeoBathymetry> result(const GeoCurrentData& axes) const {
    const std::string source = source_of(axes.provenance);
    if (levels_seen_ != nz_) {
      return fail(ErrorCode::internal, "the fill mask did not see every depth level", source, "currents");
    }
    GeoBathymetry out;
    out.grid = axes.grid;
    out.provenance = axes.provenance;
    out.provenance.assumptions.push_back(
        "seabed from the current fill mask: depth of the deepest level valid at every snapshot with all levels above "
        "it (the shallowest seabed the mask allows)");
    out.elevation_m.assign(nx_ * ny_, std::nan(""));
    std::size_t water = 0;
    for (std::size_t c = 0; c < nx_ * ny_; ++c) {
      if (deepest_[c] == kNone) continue;
      out.elevation_m[c] = -axes.depth_m[deepest_[c]];
      ++water;
    }
    if (water == 0) return fail(ErrorCode::invalid_data, "the current data has no valid (water) column", source, "");
    return out;
  }

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::size_t nx_, ny_, nz_, nt_;
  std::size_t levels_seen_ = 0;
  std::vector<std::size_t> deepest_;
  std::vector<bool> open_;
};

}  // namespace

Expected<GeoBathymetry> bathymetry_from_fill_mask(const GeoCurrentData& currents) {
  const FpEnvironmentGuard guard;
  const std::size_t nx = currents.grid.nx, ny = currents.grid.ny, nz = currents.depth_m.size();
  const std::size_t nt = currents.time_s.size();
  if (nx == 0 || ny == 0 || nz == 0 || nt == 0 || currents.east_mps.size() != nt * nz * ny * nx ||
      currents.north_mps.size() != currents.east_mps.size()) {
    return fail(ErrorCode::invalid_data, "current data is empty or its size does not match its axes",
                source_of(currents.provenance), currents.provenance.variable);
  }
  FillMaskSeabed mask(nx, ny, nz, nt);
  mask.add_levels(currents.east_mps, currents.north_mps, 0, nz);
  return mask.result(currents);
}

// ---- currents ----------------------------------------------------------------------------------

namespace {

// The index window of a source grid that holds the region: the bounding box of the image of the
// region's boundary (sampled 64 times per side; the image of a closed curve encloses the image of
// its interior), widened by 2 nodes for the sampling and the footprints' half-cells.
struct IndexWindow {
  std::size_t i0 = 0, i1 = 0, j0 = 0, j1 = 0;
};

std::optional<IndexWindow> region_window(const detail::SourceGridLocator& locator, const LocalFrame& frame,
                                         const RegionBox& region) {
  double fi_lo = std::numeric_limits<double>::infinity(), fi_hi = -fi_lo, fj_lo = fi_lo, fj_hi = -fi_lo;
  constexpr int samples = 64;
  for (int s = 0; s <= samples; ++s) {
    const double f = static_cast<double>(s) / samples;
    const double x = region.min_x_m + f * (region.max_x_m - region.min_x_m);
    const double y = region.min_y_m + f * (region.max_y_m - region.min_y_m);
    for (const Vec3& p : {Vec3{x, region.min_y_m, 0.0}, Vec3{x, region.max_y_m, 0.0}, Vec3{region.min_x_m, y, 0.0},
                          Vec3{region.max_x_m, y, 0.0}}) {
      const GeoPoint g = frame.to_geographic(p);
      const auto at = locator.locate(g.lon_deg, g.lat_deg);
      if (!at) return std::nullopt;  // reported with its position by the full build
      fi_lo = std::min(fi_lo, at->first);
      fi_hi = std::max(fi_hi, at->first);
      fj_lo = std::min(fj_lo, at->second);
      fj_hi = std::max(fj_hi, at->second);
    }
  }
  const auto clampi = [](double v, std::size_t n) {
    return static_cast<std::size_t>(std::clamp(v, 0.0, static_cast<double>(n - 1)));
  };
  return IndexWindow{clampi(std::floor(fi_lo) - 2.0, locator.nx()), clampi(std::ceil(fi_hi) + 2.0, locator.nx()),
                     clampi(std::floor(fj_lo) - 2.0, locator.ny()), clampi(std::ceil(fj_hi) + 2.0, locator.ny())};
}

// The axes of `d` (grid, depths, times, provenance; no values) cut to the index window.
GeoCurrentData cut_axes(const GeoCurrentData& d, const IndexWindow& w) {
  GeoCurrentData out;
  const std::size_t nx = d.grid.nx, ny = d.grid.ny;
  const std::size_t cx = w.i1 - w.i0 + 1, cy = w.j1 - w.j0 + 1;
  out.grid = d.grid;
  out.grid.nx = cx;
  out.grid.ny = cy;
  if (d.grid.two_dimensional) {
    out.grid.lon_deg.clear();
    out.grid.lat_deg.clear();
    if (d.grid.lon_deg.size() == nx * ny) {
      for (std::size_t j = w.j0; j <= w.j1; ++j) {
        for (std::size_t i = w.i0; i <= w.i1; ++i) {
          out.grid.lon_deg.push_back(d.grid.lon_deg[j * nx + i]);
          out.grid.lat_deg.push_back(d.grid.lat_deg[j * nx + i]);
        }
      }
    }
  } else if (d.grid.lon_deg.size() == nx && d.grid.lat_deg.size() == ny) {
    out.grid.lon_deg.assign(d.grid.lon_deg.begin() + static_cast<std::ptrdiff_t>(w.i0),
                            d.grid.lon_deg.begin() + static_cast<std::ptrdiff_t>(w.i1 + 1));
    out.grid.lat_deg.assign(d.grid.lat_deg.begin() + static_cast<std::ptrdiff_t>(w.j0),
                            d.grid.lat_deg.begin() + static_cast<std::ptrdiff_t>(w.j1 + 1));
  }
  if (d.grid.native_x_m.size() == nx) {
    out.grid.native_x_m.assign(d.grid.native_x_m.begin() + static_cast<std::ptrdiff_t>(w.i0),
                               d.grid.native_x_m.begin() + static_cast<std::ptrdiff_t>(w.i1 + 1));
  }
  if (d.grid.native_y_m.size() == ny) {
    out.grid.native_y_m.assign(d.grid.native_y_m.begin() + static_cast<std::ptrdiff_t>(w.j0),
                               d.grid.native_y_m.begin() + static_cast<std::ptrdiff_t>(w.j1 + 1));
  }
  out.depth_m = d.depth_m;
  out.time_s = d.time_s;
  out.provenance = d.provenance;
  return out;
}

// Values of levels [first, first + count) at every time (layout of GeoCurrentData with nz = count)
// inside the index window, from `values` laid out on the whole (nx, ny) grid with `nz` levels, of
// which `values` holds levels [values_first, values_first + values_levels).
void cut_level_values(const std::vector<double>& values, std::size_t nx, std::size_t ny, std::size_t nt,
                      std::size_t values_first, std::size_t values_levels, std::size_t first, std::size_t count,
                      const IndexWindow& w, std::vector<double>& out) {
  const std::size_t cx = w.i1 - w.i0 + 1, cy = w.j1 - w.j0 + 1;
  out.clear();
  out.reserve(nt * count * cy * cx);
  for (std::size_t t = 0; t < nt; ++t)
    for (std::size_t k = first; k < first + count; ++k)
      for (std::size_t j = w.j0; j <= w.j1; ++j) {
        const std::size_t row = ((t * values_levels + (k - values_first)) * ny + j) * nx;
        out.insert(out.end(), values.begin() + static_cast<std::ptrdiff_t>(row + w.i0),
                   values.begin() + static_cast<std::ptrdiff_t>(row + w.i1 + 1));
      }
}

// Levels [first, first + count) at every time, in the layout of GeoCurrentData with nz = count.
struct LevelValues {
  std::vector<double> east_mps, north_mps;
};
using LevelReader = std::function<Expected<LevelValues>(std::size_t first, std::size_t count)>;

// Levels per slab of at most slab_bytes of source values (both components, every time), at least one.
std::size_t levels_per_slab(std::size_t slab_bytes, std::size_t nodes_per_level_all_times, std::size_t nz) {
  const std::size_t level_bytes = std::max<std::size_t>(1, 2 * sizeof(double) * nodes_per_level_all_times);
  return std::clamp<std::size_t>(slab_bytes / level_bytes, 1, std::max<std::size_t>(1, nz));
}

Expected<CurrentGrid> current_grid_in_window(const FpEnvironmentGuard& guard, const GeoCurrentData& axes,
                                             const LevelReader& read_levels, std::size_t slab_levels,
                                             const LocalFrame& frame, const RegionBox& region, std::size_t nx,
                                             std::size_t ny, const CurrentUncertainty& unc);

// The window of the source that holds the region (the whole grid if none is smaller).
IndexWindow source_window(const GeoCurrentData& axes, const LocalFrame& frame, const RegionBox& region) {
  IndexWindow whole{0, axes.grid.nx == 0 ? 0 : axes.grid.nx - 1, 0, axes.grid.ny == 0 ? 0 : axes.grid.ny - 1};
  auto locator = detail::SourceGridLocator::create(axes.grid, source_of(axes.provenance));
  if (!locator) return whole;  // reported by the build
  if (auto w = region_window(*locator, frame, region)) {
    if (w->i1 > w->i0 && w->j1 > w->j0 && (w->i1 - w->i0 + 1 < axes.grid.nx || w->j1 - w->j0 + 1 < axes.grid.ny)) {
      return *w;
    }
  }
  return whole;
}

bool axes_are_usable(const GeoCurrentData& axes) {
  return axes.grid.nx > 0 && axes.grid.ny > 0 && !axes.depth_m.empty() && !axes.time_s.empty();
}

}  // namespace

Expected<CurrentGrid> current_grid_from_geo(const GeoCurrentData& currents, const LocalFrame& frame,
                                            const RegionBox& region, std::size_t nx, std::size_t ny,
                                            const CurrentUncertainty& unc) {
  const FpEnvironmentGuard guard;
  const std::size_t snx = currents.grid.nx, sny = currents.grid.ny, snz = currents.depth_m.size();
  const std::size_t snt = currents.time_s.size();
  if (snx == 0 || sny == 0 || snz == 0 || snt == 0 || currents.east_mps.size() != snt * snz * sny * snx ||
      currents.north_mps.size() != currents.east_mps.size()) {
    return fail(ErrorCode::invalid_data, "current data is empty or its size does not match its axes",
                source_of(currents.provenance), currents.provenance.variable);
  }
  // Work on the part of the source that holds the region (less time and memory for big files),
  // copied one slab of levels at a time: the window is never copied whole.
  const IndexWindow w = source_window(currents, frame, region);
  const GeoCurrentData axes = cut_axes(currents, w);
  const LevelReader read = [&](std::size_t first, std::size_t count) -> Expected<LevelValues> {
    LevelValues v;
    cut_level_values(currents.east_mps, snx, sny, snt, 0, snz, first, count, w, v.east_mps);
    cut_level_values(currents.north_mps, snx, sny, snt, 0, snz, first, count, w, v.north_mps);
    return v;
  };
  return current_grid_in_window(guard, axes, read,
                                levels_per_slab(CurrentLevelSource{}.slab_bytes, axes.grid.nx * axes.grid.ny * snt, snz),
                                frame, region, nx, ny, unc);
}

Expected<CurrentGrid> current_grid_from_levels(const CurrentLevelSource& source, const LocalFrame& frame,
                                               const RegionBox& region, std::size_t nx, std::size_t ny,
                                               const CurrentUncertainty& unc) {
  const FpEnvironmentGuard guard;
  const GeoCurrentData& whole = source.axes;
  const std::string name = source_of(whole.provenance);
  if (!axes_are_usable(whole) || !source.read_levels) {
    return fail(ErrorCode::invalid_data, "current data is empty or its size does not match its axes", name,
                whole.provenance.variable);
  }
  const std::size_t snx = whole.grid.nx, sny = whole.grid.ny, snz = whole.depth_m.size(), snt = whole.time_s.size();
  const IndexWindow w = source_window(whole, frame, region);
  const GeoCurrentData axes = cut_axes(whole, w);
  const LevelReader read = [&](std::size_t first, std::size_t count) -> Expected<LevelValues> {
    auto slab = source.read_levels(first, count);
    if (!slab) return Unexpected(slab.error());
    const std::size_t n = snt * count * sny * snx;
    if (slab->grid.nx != snx || slab->grid.ny != sny || slab->time_s.size() != snt ||
        slab->depth_m.size() != count || slab->east_mps.size() != n || slab->north_mps.size() != n) {
      return fail(ErrorCode::invalid_data,
                  "levels " + std::to_string(first) + " .. " + std::to_string(first + count) +
                      " (exclusive) of the currents do not match the grid, levels and times of the data",
                  name, whole.provenance.variable);
    }
    LevelValues v;
    if (w.i0 == 0 && w.j0 == 0 && w.i1 + 1 == snx && w.j1 + 1 == sny) {  // the whole grid: no copy
      v.east_mps = std::move(slab->east_mps);
      v.north_mps = std::move(slab->north_mps);
      return v;
    }
    cut_level_values(slab->east_mps, snx, sny, snt, first, count, first, count, w, v.east_mps);
    cut_level_values(slab->north_mps, snx, sny, snt, first, count, first, count, w, v.north_mps);
    return v;
  };
  // Slabs sized on the source's whole level: that is what each read holds.
  return current_grid_in_window(guard, axes, read, levels_per_slab(source.slab_bytes, snx * sny * snt, snz), frame,
                                region, nx, ny, unc);
}

namespace {

// `currents` holds the axes (no values) of the source window; read_levels gives its values, slab by
// slab (every level once, in increasing order, `slab_levels` at a time).
Expected<CurrentGrid> current_grid_in_window(const FpEnvironmentGuard& guard, const GeoCurrentData& currents,
                                             const LevelReader& read_levels, std::size_t slab_levels,
                                             const LocalFrame& frame, const RegionBox& region, std::size_t nx,
                                             std::size_t ny, const CurrentUncertainty& unc) {
  const std::string source = source_of(currents.provenance);
  const std::size_t snx = currents.grid.nx, sny = currents.grid.ny, snz = currents.depth_m.size();
  const std::size_t snt = currents.time_s.size();
  for (std::size_t k = 0; k < snz; ++k) {
    if (!std::isfinite(currents.depth_m[k]) || currents.depth_m[k] < 0.0 ||
        (k > 0 && !(currents.depth_m[k] > currents.depth_m[k - 1]))) {
      return fail(ErrorCode::invalid_data, "depth levels must be finite, >= 0 and strictly increasing", source, "depth");
    }
  }
  if (unc.mode == CurrentTimeMode::index && unc.time_index >= snt) {
    return fail(ErrorCode::invalid_scenario,
                "time index " + std::to_string(unc.time_index) + " is beyond the " + std::to_string(snt) +
                    " snapshots of the data",
                source, "currents.time.index");
  }
  if (nx < 1 || ny < 1) return fail(ErrorCode::invalid_argument, "the current grid needs nx, ny >= 1", source, "grid");
  auto locator = detail::SourceGridLocator::create(currents.grid, source);
  if (!locator) return Unexpected(locator.error());
  // Cell corners and centres in source index space.
  auto corners = locate_lattice(*locator, frame, region.min_x_m, region.max_x_m, region.min_y_m, region.max_y_m, nx + 1,
                                ny + 1, source);
  if (!corners) return Unexpected(corners.error());
  const double hx = 0.5 * (region.max_x_m - region.min_x_m) / static_cast<double>(nx);
  const double hy = 0.5 * (region.max_y_m - region.min_y_m) / static_cast<double>(ny);
  auto centres = locate_lattice(*locator, frame, region.min_x_m + hx, region.max_x_m - hx, region.min_y_m + hy,
                                region.max_y_m - hy, nx, ny, source);
  if (!centres) return Unexpected(centres.error());

  // Per source column: meridian convergence (rotation from geographic east to local x).
  std::vector<double> gamma_rad(snx * sny);
  for (std::size_t j = 0; j < sny; ++j) {
    for (std::size_t i = 0; i < snx; ++i) {
      const auto [lon, lat] = locator->node_lon_lat(i, j);
      gamma_rad[j * snx + i] = frame.convergence_deg(lon, lat) * kDegToRad;
    }
  }
  // Per source node: the paper's box at one snapshot, or the envelope over every snapshot, both
  // from current_envelope.hpp (rigorous speed and direction of each data vector, calm rule), then
  // rotated by the node's meridian convergence into the local frame. Computed one depth level at a
  // time (the boxes of every node at once are 56 B per node, 3.5x the source's doubles; each box
  // depends on its own node only, so the result is the same; docs/performance-data.md).
  const double theta_rad = unc.theta_deg * kDegToRad;
  const std::size_t level_size = snx * sny;
  GeoCurrentData level;  // one depth level of the source, every snapshot
  level.grid = currents.grid;
  level.time_s = currents.time_s;
  level.provenance = currents.provenance;
  level.depth_m.resize(1);
  level.east_mps.resize(snt * level_size);
  level.north_mps.resize(snt * level_size);
  // Time axis of the output (docs/scenarios.md "Currents"): index and envelope give one snapshot
  // (at the chosen time, or the first time of the envelope); varying keeps every snapshot of the
  // data, each with the paper's box at its own time.
  const bool varying = unc.mode == CurrentTimeMode::varying;
  if (varying) {
    for (std::size_t t = 1; t < snt; ++t) {
      if (!(currents.time_s[t] > currents.time_s[t - 1])) {
        return fail(ErrorCode::invalid_data,
                    "time-varying currents need strictly increasing times (time " + std::to_string(t) +
                        " repeats or goes back; ensemble members cannot be a time axis: use mode envelope)",
                    source, "currents.time.mode");
      }
    }
  }
  const std::size_t out_nt = varying ? snt : 1;
  // The boxes of the level in `level`; in mode varying those of output snapshot `snapshot` (the
  // paper's box at that time).
  // Copies level k (index `in_slab` of the slab) into `level`.
  auto load_level = [&](const LevelValues& slab, std::size_t slab_count, std::size_t in_slab, std::size_t k) {
    level.depth_m[0] = currents.depth_m[k];
    for (std::size_t t = 0; t < snt; ++t) {
      const std::size_t from = (t * slab_count + in_slab) * level_size;
      std::copy_n(slab.east_mps.begin() + static_cast<std::ptrdiff_t>(from), level_size,
                  level.east_mps.begin() + static_cast<std::ptrdiff_t>(t * level_size));
      std::copy_n(slab.north_mps.begin() + static_cast<std::ptrdiff_t>(from), level_size,
                  level.north_mps.begin() + static_cast<std::ptrdiff_t>(t * level_size));
    }
  };
  auto level_boxes = [&](std::size_t snapshot) -> Expected<GeoCurrentEnvelope> {
    if (varying) {
      return current_box_at_time(level, snapshot, CurrentBoxOptions{unc.phi_mps, theta_rad, unc.calm_speed_mps});
    }
    return unc.mode == CurrentTimeMode::index
               ? current_box_at_time(level, unc.time_index,
                                     CurrentBoxOptions{unc.phi_mps, theta_rad, unc.calm_speed_mps})
               : current_envelope_over_times(level, CurrentEnvelopeOptions{0, std::nullopt, unc.phi_mps, theta_rad,
                                                                            unc.calm_speed_mps});
  };
  // Rotation of each source column, applied when a node is used (no per-node copy of the boxes).
  std::vector<double> cos_gamma(snx * sny), sin_gamma(snx * sny);
  for (std::size_t c = 0; c < snx * sny; ++c) {
    cos_gamma[c] = std::cos(gamma_rad[c]);
    sin_gamma[c] = std::sin(gamma_rad[c]);
  }
  const GeoCurrentEnvelope* source_boxes = nullptr;  // the current level's boxes
  auto node_box = [&](std::size_t j, std::size_t i) {
    NodeBox b;
    const CurrentCell& c = source_boxes->cell(0, j, i);
    if (!c.valid) return b;
    const std::size_t col = j * snx + i;
    b.valid = true;
    b.speed_lo = c.speed_mps.lo();
    b.speed_hi = c.speed_mps.hi();
    if (c.direction_rad.width() >= 2.0 * std::numbers::pi) {
      b.dir_lo = -std::numbers::pi;
      b.dir_hi = 3.0 * std::numbers::pi;  // full circle (DirectionHull::add sees width >= 2 pi)
    } else {
      b.dir_lo = round_down(c.direction_rad.lo() + gamma_rad[col]);
      b.dir_hi = round_up(c.direction_rad.hi() + gamma_rad[col]);
    }
    b.mean_x = cos_gamma[col] * c.east_mps - sin_gamma[col] * c.north_mps;
    b.mean_y = sin_gamma[col] * c.east_mps + cos_gamma[col] * c.north_mps;
    return b;
  };

  // Footprint of each local column: source nodes whose (Voronoi) cells [n - 1/2, n + 1/2] meet the
  // padded bounding box of the local cell's corner images, and the source node nearest its centre.
  struct Footprint {
    std::size_t i0 = 0, i1 = 0, j0 = 0, j1 = 0, ni = 0, nj = 0;
  };
  std::vector<Footprint> footprints(nx * ny);
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      double fi_lo = std::numeric_limits<double>::infinity(), fi_hi = -fi_lo, fj_lo = fi_lo, fj_hi = -fi_lo;
      for (std::size_t b = j; b <= j + 1; ++b) {
        for (std::size_t a = i; a <= i + 1; ++a) {
          fi_lo = std::min(fi_lo, corners->fi[b * (nx + 1) + a]);
          fi_hi = std::max(fi_hi, corners->fi[b * (nx + 1) + a]);
          fj_lo = std::min(fj_lo, corners->fj[b * (nx + 1) + a]);
          fj_hi = std::max(fj_hi, corners->fj[b * (nx + 1) + a]);
        }
      }
      const auto clampi = [](double v, std::size_t n) {
        return static_cast<std::size_t>(std::clamp(v, 0.0, static_cast<double>(n - 1)));
      };
      Footprint& f = footprints[j * nx + i];
      f.i0 = clampi(std::ceil(fi_lo - 0.5 - kFootprintPad), snx);
      f.i1 = clampi(std::floor(fi_hi + 0.5 + kFootprintPad), snx);
      f.j0 = clampi(std::ceil(fj_lo - 0.5 - kFootprintPad), sny);
      f.j1 = clampi(std::floor(fj_hi + 0.5 + kFootprintPad), sny);
      f.ni = clampi(std::round(centres->fi[j * nx + i]), snx);
      f.nj = clampi(std::round(centres->fj[j * nx + i]), sny);
    }
  }

  CurrentGrid grid;
  grid.x_edges_m.resize(nx + 1);
  grid.y_edges_m.resize(ny + 1);
  for (std::size_t i = 0; i <= nx; ++i) grid.x_edges_m[i] = node_coordinate(region.min_x_m, region.max_x_m, i, nx + 1);
  for (std::size_t j = 0; j <= ny; ++j) grid.y_edges_m[j] = node_coordinate(region.min_y_m, region.max_y_m, j, ny + 1);
  grid.z_edges_m = z_edges_from_levels(currents.depth_m);
  if (varying) {
    grid.times_s = currents.time_s;
  } else {
    grid.times_s = {currents.time_s[unc.mode == CurrentTimeMode::index ? unc.time_index : 0]};
  }
  grid.cells.resize(out_nt * snz * ny * nx);  // exactly: one allocation of 24 B and a bit per cell
  std::size_t valid_cells = 0;
  detail::DirectionHull dirs;
  // The local cells of level k at output snapshot t, from the boxes of that level in `level`.
  auto build_level = [&](std::size_t k, std::size_t t) -> Expected<void> {
    Expected<GeoCurrentEnvelope> boxes = level_boxes(t);
    if (!boxes) return Unexpected(boxes.error());
    source_boxes = &*boxes;
    for (std::size_t j = 0; j < ny; ++j) {
      for (std::size_t i = 0; i < nx; ++i) {
        const Footprint& f = footprints[j * nx + i];
        CurrentCell cell;
        const bool nearest_valid = source_boxes->cell(0, f.nj, f.ni).valid;
        if (nearest_valid) {
          dirs.clear();
          double lo = std::numeric_limits<double>::infinity(), hi = 0.0, mx = 0.0, my = 0.0;
          std::size_t count = 0;
          for (std::size_t b = f.j0; b <= f.j1; ++b) {
            for (std::size_t a = f.i0; a <= f.i1; ++a) {
              const NodeBox nb = node_box(b, a);
              if (!nb.valid) continue;
              lo = std::min(lo, nb.speed_lo);
              hi = std::max(hi, nb.speed_hi);
              dirs.add(nb.dir_lo, nb.dir_hi);
              mx += nb.mean_x;
              my += nb.mean_y;
              ++count;
            }
          }
          if (count > 0) {
            cell.valid = true;
            cell.speed_mps = Interval(lo, hi);
            cell.direction_rad = dirs.hull();
            cell.east_mps = mx / static_cast<double>(count);
            cell.north_mps = my / static_cast<double>(count);
            ++valid_cells;
          }
        }
        // Local layer index runs from the deepest (0) to the surface.
        grid.cells.set(guard, grid.index(t, snz - 1 - k, j, i), cell);
      }
    }
    return {};
  };
  // Slab by slab, level by level: the source's values are held one slab at a time (read_levels may
  // read them from the file), the boxes of its nodes one level at a time.
  for (std::size_t k0 = 0; k0 < snz; k0 += slab_levels) {
    const std::size_t slab_count = std::min(slab_levels, snz - k0);
    const Expected<LevelValues> slab = read_levels(k0, slab_count);
    if (!slab) return Unexpected(slab.error());
    for (std::size_t k = k0; k < k0 + slab_count; ++k) {
      load_level(*slab, slab_count, k - k0, k);
      for (std::size_t t = 0; t < out_nt; ++t) {
        if (auto ok = build_level(k, t); !ok) return Unexpected(ok.error());
      }
    }
  }
  if (valid_cells == 0) {
    return fail(ErrorCode::invalid_data, "the current data has no valid (water) value in the region", source, "region");
  }
  return grid;
}

}  // namespace

// ---- scenario -> environment -----------------------------------------------------------------

namespace {

Expected<HeightField> builtin_seabed(const std::string& name, const RegionBox& region, std::size_t nx, std::size_t ny) {
  std::vector<double> elevation(nx * ny);
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      elevation[j * nx + i] = synthetic_seabed_elevation_m(name, static_cast<double>(i) / static_cast<double>(nx - 1),
                                                           static_cast<double>(j) / static_cast<double>(ny - 1));
    }
  }
  return HeightField::create(region.min_x_m, region.min_y_m, (region.max_x_m - region.min_x_m) / static_cast<double>(nx - 1),
                             (region.max_y_m - region.min_y_m) / static_cast<double>(ny - 1), nx, ny, std::move(elevation));
}

// seabed(xi, eta): elevation under a cell centre; the analytic field when the seabed is the same
// built-in, else the environment's height field (so real bathymetry masks the synthetic flow).
CurrentGrid builtin_currents(const FpEnvironmentGuard& guard, const std::string& name, const RegionBox& region,
                             std::size_t nx, std::size_t ny, double phi_mps, double theta_rad,
                             const std::function<double(double, double)>& seabed_at) {
  const std::vector<double>& levels = builtin_depth_levels_m();
  const std::size_t nz = levels.size();
  CurrentGrid grid;
  grid.x_edges_m.resize(nx + 1);
  grid.y_edges_m.resize(ny + 1);
  for (std::size_t i = 0; i <= nx; ++i) grid.x_edges_m[i] = node_coordinate(region.min_x_m, region.max_x_m, i, nx + 1);
  for (std::size_t j = 0; j <= ny; ++j) grid.y_edges_m[j] = node_coordinate(region.min_y_m, region.max_y_m, j, ny + 1);
  grid.z_edges_m = z_edges_from_levels(levels);
  grid.times_s = {0.0};
  grid.cells.resize(nz * ny * nx);
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      const double xi = (static_cast<double>(i) + 0.5) / static_cast<double>(nx);
      const double eta = (static_cast<double>(j) + 0.5) / static_cast<double>(ny);
      const double seabed = seabed_at(xi, eta);
      for (std::size_t k = 0; k < nz; ++k) {
        CurrentCell cell;
        const double depth = levels[k];
        // The node is water when it lies above the seabed (the reanalysis' NaN masking).
        if (-depth > seabed) {
          const SyntheticCurrent c = synthetic_current(name, xi, eta, depth, seabed);
          // The box is built around the nominal as the grid stores it (binary32, nearest), so that
          // the Monte Carlo sampler's perturbations of the stored nominal by at most phi and theta
          // stay inside the (outward-rounded) stored box (robustness/monte_carlo.cpp). Through
          // float_nearest, not a cast: g++ 12.2 -O2 drops a pair of double -> float -> double
          // casts here (its SLP vectorizer; reduced case in packed_current_cells.hpp).
          cell.east_mps = float_nearest(guard, c.east_mps);
          cell.north_mps = float_nearest(guard, c.north_mps);
          const double s = std::hypot(cell.east_mps, cell.north_mps);
          const double d = std::atan2(cell.north_mps, cell.east_mps);
          cell.valid = true;
          cell.speed_mps = Interval(std::max(0.0, round_down(s - phi_mps)), round_up(s + phi_mps));
          cell.direction_rad = Interval(round_down(d - theta_rad), round_up(d + theta_rad));
        }
        grid.cells.set(guard, grid.index(0, nz - 1 - k, j, i), cell);
      }
    }
  }
  return grid;
}

// The cell of the current grid containing p, or nothing outside.
std::optional<CurrentCell> cell_at(const CurrentGrid& g, const Vec3& p) {
  auto find = [](const std::vector<double>& e, double v) -> std::optional<std::size_t> {
    if (e.size() < 2 || v < e.front() || v > e.back()) return std::nullopt;
    auto it = std::upper_bound(e.begin(), e.end(), v);
    std::size_t k = static_cast<std::size_t>(it - e.begin());
    if (k == 0) k = 1;
    if (k >= e.size()) k = e.size() - 1;
    return k - 1;
  };
  const auto i = find(g.x_edges_m, p.x), j = find(g.y_edges_m, p.y), k = find(g.z_edges_m, p.z);
  if (!i || !j || !k) return std::nullopt;
  return g.cell(0, *k, *j, *i);
}

// Checks of one endpoint; returns an error description or nothing.
std::optional<Error> check_endpoint(const Environment& env, const Vec3& p, const GeoPoint& geo, const char* field) {
  const std::string where = std::string(field) + " (lon " + short_number(geo.lon_deg) + ", lat " +
                            short_number(geo.lat_deg) + ", depth " + short_number(geo.depth_m) + " m)";
  const RegionBox& r = env.region;
  if (p.x < r.min_x_m || p.x > r.max_x_m || p.y < r.min_y_m || p.y > r.max_y_m || p.z < r.min_z_m || p.z > r.max_z_m) {
    return make_error(ErrorCode::position_outside_data,
                      where + " is outside the planning box (the largest local rectangle inside the region)", "scenario",
                      field);
  }
  const std::optional<CurrentCell> cell = cell_at(env.currents, p);
  if (!cell) {
    return make_error(ErrorCode::position_outside_data, where + " is outside the current data", "scenario", field);
  }
  if (env.seabed) {
    const double seabed = height_field_elevation(*env.seabed, p.x, p.y);
    if (seabed >= 0.0) {
      return make_error(ErrorCode::position_on_land,
                        where + " is on land (seabed elevation " + short_number(seabed) + " m)", "scenario", field);
    }
    if (seabed >= p.z) {
      return make_error(ErrorCode::position_on_land,
                        where + " is under the seabed (seabed at depth " + short_number(-seabed) + " m)", "scenario",
                        field);
    }
  }
  if (env.seabed_mesh) {
    if (auto problem = detail::mesh_endpoint_problem(*env.seabed_mesh, p, where, field)) return problem;
  }
  if (!cell->valid) {
    const std::optional<CurrentCell> top = cell_at(env.currents, {p.x, p.y, 0.0});
    const bool land = !top || !top->valid;
    return make_error(ErrorCode::position_on_land,
                      where + (land ? " is on land in the current data (no valid current at the surface)"
                                    : " is in a cell the current data marks as under the seabed"),
                      "scenario", field);
  }
  return std::nullopt;
}

}  // namespace

Expected<Environment> build_environment(const Scenario& scenario) {
  return build_environment(scenario, default_data_readers());
}

Expected<Environment> build_environment(const Scenario& sc, const DataReaders& readers) {
  // The environment must not depend on the caller's rounding mode or FTZ/DAZ (docs/numerics.md):
  // frames, resampling and unit conversions all run in the default environment.
  const FpEnvironmentGuard guard;
  const double origin_lon = sc.origin_lon_deg.value_or(0.5 * (sc.region.lon_min_deg + sc.region.lon_max_deg));
  const double origin_lat = sc.origin_lat_deg.value_or(0.5 * (sc.region.lat_min_deg + sc.region.lat_max_deg));
  auto frame = LocalFrame::create(origin_lon, origin_lat);
  if (!frame) return Unexpected(frame.error());
  Environment env;
  env.name = sc.name;
  env.frame = frame->info(sc.region);
  env.region = frame->inner_region(sc.region, sc.depth_min_m, sc.depth_max_m);
  env.auv_speed_mps = sc.auv_speed_mps;
  const bool uncertain = sc.uncertainty.enabled;
  const double phi = uncertain ? sc.uncertainty.phi_mps : 0.0;
  const double theta_deg = uncertain ? sc.uncertainty.theta_deg : 0.0;

  // Currents. With a level-by-level reader (the NetCDF default) the source is read one slab of
  // depth levels at a time and never held whole, and a fill-mask seabed is taken from the same
  // slabs; otherwise it is read once, whole (the fill-mask seabed then reuses it), and released as
  // soon as it is consumed (docs/performance-data.md).
  std::optional<GeoCurrentData> geo_currents;
  std::optional<GeoBathymetry> fill_mask_seabed;
  if (sc.currents.kind == CurrentSourceKind::builtin) {
    // Built after the seabed (below), which masks it.
  } else {
    const bool by_level = static_cast<bool>(readers.open_currents_by_level);
    if (!by_level && !readers.read_currents) {
      return fail(ErrorCode::internal, "no current reader configured", sc.source, "currents");
    }
    std::optional<CurrentLevelSource> levels;
    if (by_level) {
      auto opened = readers.open_currents_by_level(sc.currents);
      if (!opened) return Unexpected(opened.error());
      levels = std::move(*opened);
    } else {
      auto data = readers.read_currents(sc.currents);
      if (!data) return Unexpected(data.error());
      geo_currents = std::move(*data);
    }
    const GeoCurrentData& axes = by_level ? levels->axes : *geo_currents;
    auto locator = detail::SourceGridLocator::create(axes.grid, source_of(axes.provenance));
    if (!locator) return Unexpected(locator.error());
    const std::size_t nx = sc.currents.nx ? sc.currents.nx : default_count(*locator, *frame, env.region, true);
    const std::size_t ny = sc.currents.ny ? sc.currents.ny : default_count(*locator, *frame, env.region, false);
    // Uncertainty off (MOSBOA) means a point current: one snapshot, no widening, no calm rule
    // beyond an exactly zero vector.
    CurrentUncertainty unc{phi, theta_deg, sc.currents.time_mode, sc.currents.time_index, uncertain ? 1e-3 : 0.0};
    if (!uncertain && unc.mode == CurrentTimeMode::envelope) unc.mode = CurrentTimeMode::index;
    Expected<CurrentGrid> grid = Unexpected(make_error(ErrorCode::internal, "not built", sc.source, "currents"));
    if (by_level) {
      const bool fill_mask = sc.bathymetry.kind == BathymetrySourceKind::from_current_fill_mask;
      std::optional<FillMaskSeabed> mask;
      if (fill_mask) mask.emplace(axes.grid.nx, axes.grid.ny, axes.depth_m.size(), axes.time_s.size());
      CurrentLevelSource observed{axes, nullptr, levels->slab_bytes};
      observed.read_levels = [&](std::size_t first, std::size_t count) -> Expected<GeoCurrentData> {
        auto slab = levels->read_levels(first, count);
        if (slab && mask && slab->east_mps.size() == slab->north_mps.size() &&
            slab->east_mps.size() == axes.grid.nx * axes.grid.ny * count * axes.time_s.size()) {
          mask->add_levels(slab->east_mps, slab->north_mps, first, count);
        }
        return slab;
      };
      grid = current_grid_from_levels(observed, *frame, env.region, nx, ny, unc);
      if (grid && mask) {
        auto seabed = mask->result(axes);
        if (!seabed) return Unexpected(seabed.error());
        fill_mask_seabed = std::move(*seabed);
      }
    } else {
      grid = current_grid_from_geo(*geo_currents, *frame, env.region, nx, ny, unc);
    }
    if (!grid) return Unexpected(grid.error());
    env.currents = std::move(*grid);
    if (axes.has_time_axis && !axes.time_s.empty()) {
      env.current_data_times = DataTimeSpan{axes.time_s.front(), axes.time_s.back()};
    }
    // The source is consumed: release it before the bathymetry is read, unless the seabed comes from
    // its fill mask.
    if (sc.bathymetry.kind != BathymetrySourceKind::from_current_fill_mask) geo_currents.reset();
  }
  if (sc.currents.kind == CurrentSourceKind::files && env.region.min_z_m < env.currents.z_edges_m.front()) {
    return fail(ErrorCode::position_outside_data,
                "region.depth_max_m (" + std::to_string(sc.depth_max_m) + " m) is deeper than the current data (" +
                    std::to_string(-env.currents.z_edges_m.front()) + " m)",
                sc.source, "region.depth_max_m");
  }

  // Seabed.
  switch (sc.bathymetry.kind) {
    case BathymetrySourceKind::builtin: {
      auto hf = builtin_seabed(sc.bathymetry.builtin, env.region, sc.bathymetry.nx ? sc.bathymetry.nx : 41,
                               sc.bathymetry.ny ? sc.bathymetry.ny : 41);
      if (!hf) return Unexpected(hf.error());
      env.seabed = std::move(*hf);
      break;
    }
    case BathymetrySourceKind::file:
    case BathymetrySourceKind::from_current_fill_mask: {
      GeoBathymetry bathymetry;
      std::optional<BathymetryRowSource> bands;  // a file read band by band (the NetCDF default)
      if (sc.bathymetry.kind == BathymetrySourceKind::file && readers.open_bathymetry_by_rows) {
        auto opened = readers.open_bathymetry_by_rows(sc.bathymetry);
        if (!opened) return Unexpected(opened.error());
        bands = std::move(*opened);
      } else if (sc.bathymetry.kind == BathymetrySourceKind::file) {
        if (!readers.read_bathymetry) return fail(ErrorCode::internal, "no bathymetry reader configured", sc.source, "bathymetry");
        auto data = readers.read_bathymetry(sc.bathymetry);
        if (!data) return Unexpected(data.error());
        bathymetry = std::move(*data);
      } else {
        if (fill_mask_seabed) {
          bathymetry = std::move(*fill_mask_seabed);
          fill_mask_seabed.reset();
        } else {
          if (!geo_currents) {
            return fail(ErrorCode::invalid_scenario, "from_current_fill_mask needs currents from files", sc.source,
                        "bathymetry.source");
          }
          auto data = bathymetry_from_fill_mask(*geo_currents);
          if (!data) return Unexpected(data.error());
          bathymetry = std::move(*data);
          geo_currents.reset();
        }
      }
      const GeoBathymetry& axes = bands ? bands->axes : bathymetry;
      auto locator = detail::SourceGridLocator::create(axes.grid, source_of(axes.provenance));
      if (!locator) return Unexpected(locator.error());
      const std::size_t nx = sc.bathymetry.nx ? sc.bathymetry.nx : default_count(*locator, *frame, env.region, true) + 1;
      const std::size_t ny = sc.bathymetry.ny ? sc.bathymetry.ny : default_count(*locator, *frame, env.region, false) + 1;
      auto hf = bands ? height_field_from_rows(*bands, *frame, env.region, nx, ny, sc.bathymetry.resample,
                                               sc.bathymetry.land_elevation_m)
                      : height_field_from_geo(bathymetry, *frame, env.region, nx, ny, sc.bathymetry.resample,
                                              sc.bathymetry.land_elevation_m);
      if (!hf) return Unexpected(hf.error());
      env.seabed = std::move(*hf);
      break;
    }
    case BathymetrySourceKind::mesh:
      break;  // the mesh alone is the seabed (below)
  }
  // Triangle meshes: the mesh seabed and the structures over any seabed, merged into one mesh
  // (seabed_mesh.hpp; docs/scenarios.md "Mesh seabeds and structures").
  {
    std::vector<std::string> mesh_files;
    if (sc.bathymetry.kind == BathymetrySourceKind::mesh) mesh_files.push_back(sc.bathymetry.file);
    mesh_files.insert(mesh_files.end(), sc.bathymetry.structure_files.begin(), sc.bathymetry.structure_files.end());
    if (!mesh_files.empty()) {
      const std::string field = sc.bathymetry.kind == BathymetrySourceKind::mesh
                                    ? (sc.bathymetry.structure_files.empty() ? "bathymetry.file" : "bathymetry.file/structures")
                                    : "bathymetry.structures";
      auto mesh = detail::assemble_seabed_mesh(mesh_files, sc.bathymetry.mesh_coordinates, *frame, env.region,
                                               env.seabed, field);
      if (!mesh) return Unexpected(mesh.error());
      env.seabed_mesh = std::move(*mesh);
    }
  }

  if (sc.currents.kind == CurrentSourceKind::builtin) {
    std::function<double(double, double)> seabed_at;
    if (sc.bathymetry.kind == BathymetrySourceKind::builtin && sc.bathymetry.builtin == sc.currents.builtin) {
      seabed_at = [&](double xi, double eta) { return synthetic_seabed_elevation_m(sc.currents.builtin, xi, eta); };
    } else if (!env.seabed) {
      // A mesh seabed only: the flow is not masked by a seabed (the mesh is the obstacle).
      seabed_at = [](double, double) { return -std::numeric_limits<double>::infinity(); };
    } else {
      seabed_at = [&](double xi, double eta) {
        return height_field_elevation(*env.seabed, env.region.min_x_m + xi * (env.region.max_x_m - env.region.min_x_m),
                                      env.region.min_y_m + eta * (env.region.max_y_m - env.region.min_y_m));
      };
    }
    env.currents = builtin_currents(guard, sc.currents.builtin, env.region, sc.currents.nx ? sc.currents.nx : 40,
                                    sc.currents.ny ? sc.currents.ny : 40, phi, theta_deg * kDegToRad, seabed_at);
    if (env.region.min_z_m < env.currents.z_edges_m.front()) {
      return fail(ErrorCode::position_outside_data,
                  "region.depth_max_m is deeper than the built-in current grid (1550 m)", sc.source, "region.depth_max_m");
    }
  }

  // Hazards.
  for (const HazardSpec& h : sc.hazards) {
    Hazard hz;
    hz.name = h.name;
    hz.centre = frame->to_local({h.lon_deg, h.lat_deg, h.depth_m});
    hz.uncertainty_radius_m = uncertain ? h.uncertainty_radius_m.value_or(sc.uncertainty.hazard_radius_m) : 0.0;
    hz.l_min_m = h.l_min_m;
    hz.l_max_m = h.l_max_m;
    env.hazards.push_back(hz);
  }

  // Start and end, both checked, reported together.
  env.start = frame->to_local(sc.start);
  env.end = frame->to_local(sc.end);
  const auto start_problem = check_endpoint(env, env.start, sc.start, "start");
  const auto end_problem = check_endpoint(env, env.end, sc.end, "end");
  if (start_problem || end_problem) {
    Error e = start_problem ? *start_problem : *end_problem;
    if (start_problem && end_problem) e.message = start_problem->message + "; " + end_problem->message;
    e.source = sc.source;
    return Unexpected(e);
  }
  return env;
}

}  // namespace auvplan
