// CF readers for currents and bathymetry (the rules are in docs/data.md, "Reading rules").
#include "auvplan/io/netcdf_reader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "auvplan/geometry/fp_environment.hpp"
#include "io/cf_conventions.hpp"
#include "io/grid_layout.hpp"
#include "io/netcdf_file.hpp"
#include "io/readers_internal.hpp"
#include "io/variable_choice.hpp"

namespace auvplan {

namespace {

using io::detail::AxisSelection;
using io::detail::NcVariable;
using io::detail::NetcdfFile;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void add_note(std::vector<std::string>& notes, const std::string& note) {
  if (std::find(notes.begin(), notes.end(), note) == notes.end()) notes.push_back(note);
}

// Depth levels in metres positive down, in file order, from the vertical coordinate's units and
// positive attributes (or the recorded assumption of metres, positive down).
Expected<std::vector<double>> read_depth_axis(const NetcdfFile& file, int z_dim, const NcVariable* zc,
                                              std::vector<std::string>& notes) {
  if (zc == nullptr) {
    const std::size_t n = file.dimension(z_dim).length;
    if (n == 1) {
      add_note(notes, "vertical dimension '" + file.dimension(z_dim).name + "' has no coordinate: one level at 0 m assumed");
      return std::vector<double>{0.0};
    }
    return fail(ErrorCode::missing_variable, "vertical dimension has no coordinate variable with the depths",
                file.path(), file.dimension(z_dim).name);
  }
  auto values = io::detail::read_coordinate(file, *zc);
  if (!values) return values;
  const std::string units = io::detail::trim(zc->text("units"));
  double factor = 1.0;
  if (units.empty()) {
    add_note(notes, "vertical axis '" + zc->name + "' has no units attribute: assumed metres");
  } else if (const auto f = io::detail::metres_per_length_unit(units)) {
    factor = *f;
  } else {
    return fail(ErrorCode::unsupported_units,
                "vertical axis units '" + units + "' are not a length (expected m, meters, cm, km, ...)", file.path(),
                zc->name + ":units");
  }
  const std::string positive = io::detail::to_lower(io::detail::trim(zc->text("positive")));
  bool up = false;
  if (positive == "up") {
    up = true;
  } else if (positive == "down") {
    up = false;
  } else if (!positive.empty()) {
    return fail(ErrorCode::unsupported_units, "positive = '" + positive + "' (expected up or down)", file.path(),
                zc->name + ":positive");
  } else {
    const std::string sn = io::detail::to_lower(zc->text("standard_name"));
    if (sn == "height" || sn == "altitude" || sn == "height_above_mean_sea_level") {
      up = true;
      add_note(notes, "vertical axis '" + zc->name + "' has no positive attribute: standard_name " + sn + " read as positive up");
    } else if (sn == "depth" || sn == "depth_below_sea_surface") {
      add_note(notes, "vertical axis '" + zc->name + "' has no positive attribute: standard_name " + sn + " read as positive down");
    } else {
      add_note(notes, "vertical axis '" + zc->name + "' has no positive attribute: assumed positive down");
    }
  }
  for (double& v : *values) v = (up ? -v : v) * factor;
  if (auto m = io::detail::check_monotonic(*values, file.path(), zc->name); !m) return Unexpected(m.error());
  return values;
}

Expected<std::vector<double>> read_time_axis(const NetcdfFile& file, int t_dim, const NcVariable* tc) {
  if (tc == nullptr) {
    return fail(ErrorCode::missing_variable, "time dimension has no coordinate variable", file.path(),
                file.dimension(t_dim).name);
  }
  const std::string units = tc->text("units");
  if (io::detail::trim(units).empty()) {
    return fail(ErrorCode::unsupported_units, "time axis has no units (expected '<unit> since <date>')", file.path(),
                tc->name + ":units");
  }
  auto tu = io::detail::parse_time_units(units, tc->text("calendar"), file.path(), tc->name);
  if (!tu) return Unexpected(tu.error());
  auto values = io::detail::read_coordinate(file, *tc);
  if (!values) return values;
  if (values->empty()) {
    return fail(ErrorCode::invalid_data, "the time axis is empty (no records): the file holds no data", file.path(),
                tc->name);
  }
  for (double& v : *values) v = v * tu->seconds_per_unit + tu->epoch_offset_s;
  for (std::size_t i = 1; i < values->size(); ++i) {
    if (!((*values)[i] > (*values)[i - 1])) {
      return fail(ErrorCode::invalid_data,
                  "times are not strictly increasing at index " + std::to_string(i), file.path(),
                  tc->name + "[" + std::to_string(i) + "]");
    }
  }
  return values;
}

// Levels kept for a depth limit, in increasing-depth order: every level <= limit, plus the next
// deeper level when the limit falls strictly between two levels.
std::size_t levels_for_limit(const std::vector<double>& increasing_depths, std::optional<double> limit) {
  if (!limit) return increasing_depths.size();
  std::size_t keep = 0;
  while (keep < increasing_depths.size() && increasing_depths[keep] <= *limit) ++keep;
  if (keep < increasing_depths.size() && (keep == 0 || increasing_depths[keep - 1] < *limit)) ++keep;
  return keep;
}

double speed_factor(const NetcdfFile& file, const NcVariable& v, std::vector<std::string>& notes,
                    Expected<void>& status) {
  const std::string units = io::detail::trim(v.text("units"));
  if (units.empty()) {
    add_note(notes, "current variable '" + v.name + "' has no units: assumed m s-1");
    return 1.0;
  }
  if (const auto f = io::detail::mps_per_speed_unit(units)) return *f;
  status = fail(ErrorCode::unsupported_units, "current units '" + units + "' are not a speed (expected m s-1, m/s, cm/s, ...)",
                file.path(), v.name + ":units");
  return 1.0;
}

bool same_values(const std::vector<double>& a, const std::vector<double>& b, double tol) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!(std::fabs(a[i] - b[i]) <= tol)) return false;
  }
  return true;
}

std::string joined(const std::vector<std::string>& items, const char* sep) {
  std::string out;
  for (const auto& s : items) {
    if (!out.empty()) out += sep;
    out += s;
  }
  return out;
}

}  // namespace

namespace io::detail {

// Both readers convert units and scale packed values in round-to-nearest whatever the caller's
// floating-point state: rounding upward turned 1000 cm into 10.000000000000002 m (found by the
// hostile-FP suite run, docs/testing.md).
Expected<GeoCurrentData> read_currents_impl(const CurrentSource& spec, bool with_values) {
  const FpEnvironmentGuard fp_guard;
  if (spec.paths.empty()) {
    return fail(ErrorCode::invalid_argument, "no current file given (expected one or more paths)", "read_currents",
                "paths");
  }
  if (spec.max_depth_m && !(std::isfinite(*spec.max_depth_m) && *spec.max_depth_m >= 0.0)) {
    return fail(ErrorCode::invalid_argument, "max_depth_m must be finite and >= 0", "read_currents", "max_depth_m");
  }
  GeoCurrentData out;
  std::vector<std::string> notes;

  struct FilePlan {
    NetcdfFile file;
    const NcVariable* east;
    const NcVariable* north;
    io::detail::VariableAxes axes;
    std::size_t nt;
  };
  std::vector<FilePlan> plans;
  plans.reserve(spec.paths.size());

  io::detail::HorizontalLayout layout;
  io::detail::HorizontalSelection hsel;
  AxisSelection zsel;
  std::vector<double> file_depths;  // first file, in file order (positive down)
  bool grid_relative = false;
  std::string choice_reason;

  for (std::size_t f = 0; f < spec.paths.size(); ++f) {
    const std::string& path = spec.paths[f];
    auto opened = NetcdfFile::open(path);
    if (!opened) return Unexpected(opened.error());
    NetcdfFile file = std::move(*opened);
    auto choice = io::detail::choose_current_variables(
        file, f == 0 || !spec.east_variable.empty() ? spec.east_variable : plans[0].east->name,
        f == 0 || !spec.east_variable.empty() ? spec.north_variable : plans[0].north->name);
    if (!choice) return Unexpected(choice.error());
    auto axes = io::detail::map_variable_axes(file, *choice->east, spec.axes);
    if (!axes) return Unexpected(axes.error());
    if (choice->north->dim_ids != choice->east->dim_ids) {
      return fail(ErrorCode::invalid_data,
                  "'" + choice->north->name + "' does not have the dimensions of '" + choice->east->name + "'", path,
                  choice->north->name);
    }
    auto this_layout = io::detail::read_horizontal_layout(file, *choice->east, *axes);
    if (!this_layout) return Unexpected(this_layout.error());
    std::vector<double> depths{0.0};
    if (axes->z_dim >= 0) {
      auto d = read_depth_axis(file, axes->z_dim, axes->z_coord, notes);
      if (!d) return Unexpected(d.error());
      depths = std::move(*d);
    } else {
      add_note(notes, "no vertical axis in '" + choice->east->name + "': one level at 0 m assumed");
    }
    std::vector<double> times{0.0};
    if (axes->t_dim >= 0) {
      auto t = read_time_axis(file, axes->t_dim, axes->t_coord);
      if (!t) return Unexpected(t.error());
      times = std::move(*t);
    } else {
      add_note(notes, "no time axis in '" + path + "': one snapshot at time 0 (1970-01-01T00:00:00Z) assumed");
      out.has_time_axis = false;  // steady data: no time span to check a departure against
    }
    if (f == 0) {
      layout = std::move(*this_layout);
      auto s = io::detail::select_horizontal(file, layout, spec.region);
      if (!s) return Unexpected(s.error());
      hsel = std::move(*s);
      file_depths = depths;
      const bool z_rev = depths.size() > 1 && depths[1] < depths[0];
      std::vector<double> increasing = depths;
      if (z_rev) std::reverse(increasing.begin(), increasing.end());
      const std::size_t keep = levels_for_limit(increasing, spec.max_depth_m);
      // Levels [first, first + count) of the kept ones, shallowest first (CurrentSource::levels).
      std::size_t first = 0, count = keep;
      if (spec.levels) {
        first = spec.levels->first;
        count = spec.levels->count;
        if (count == 0 || first >= keep || count > keep - first) {
          return fail(ErrorCode::invalid_argument,
                      "levels " + std::to_string(first) + " .. " + std::to_string(first + count) +
                          " (exclusive) are outside the " + std::to_string(keep) + " depth levels of the data",
                      path, "levels");
        }
      }
      zsel.out_length = count;
      zsel.runs.push_back(io::detail::AxisRun{z_rev ? depths.size() - first - count : first, count, 0, z_rev});
      out.depth_m.assign(increasing.begin() + static_cast<std::ptrdiff_t>(first),
                         increasing.begin() + static_cast<std::ptrdiff_t>(first + count));
      grid_relative = spec.vector_frame == VectorFrame::grid_relative ||
                      (spec.vector_frame == VectorFrame::from_metadata && choice->grid_relative);
      choice_reason = choice->reason;
      for (const auto& n : layout.notes) add_note(notes, n);
    } else {
      // Later files must share the grid: same coordinates (to 1e-6 degree / metre) and levels.
      const bool same = same_values(this_layout->x_values, layout.x_values, 1e-6) &&
                        same_values(this_layout->y_values, layout.y_values, 1e-6) &&
                        same_values(this_layout->lon2d, layout.lon2d, 1e-6) &&
                        same_values(this_layout->lat2d, layout.lat2d, 1e-6);
      if (!same) {
        return fail(ErrorCode::invalid_data, "horizontal grid differs from that of '" + spec.paths[0] + "'", path,
                    choice->east->name);
      }
      if (!same_values(depths, file_depths, 1e-6)) {
        return fail(ErrorCode::invalid_data, "depth levels differ from those of '" + spec.paths[0] + "'", path,
                    "depth");
      }
      if (spec.files_are_ensemble_members) {
        add_note(notes, "files read as ensemble members: their times may repeat (time_s is non-decreasing)");
      } else if (!(times.front() > out.time_s.back())) {
        return fail(ErrorCode::invalid_data,
                    "first time " + io::detail::iso8601_utc(times.front()) + " is not after the last time " +
                        io::detail::iso8601_utc(out.time_s.back()) + " of the previous file (files are concatenated "
                        "along time in the order given)",
                    path, "time");
      }
    }
    out.time_s.insert(out.time_s.end(), times.begin(), times.end());
    plans.push_back(FilePlan{std::move(file), choice->east, choice->north, *axes, times.size()});
  }

  out.grid = hsel.grid;
  const std::size_t nx = out.grid.nx, ny = out.grid.ny, nz = out.depth_m.size(), nt = out.time_s.size();
  if (nx * ny * nz * nt == 0) {
    return fail(ErrorCode::invalid_data, "the current variables hold no values (an axis has length 0)",
                spec.paths[0], plans[0].east->name);
  }
  const std::size_t total = with_values ? nt * nz * ny * nx : 0;
  out.east_mps.assign(total, 0.0);
  out.north_mps.assign(total, 0.0);
  std::size_t t_offset = 0;
  for (FilePlan& plan : plans) {
    if (!with_values) {  // metadata only (describe_netcdf_file): check the units, read nothing
      for (const NcVariable* var : {plan.east, plan.north}) {
        Expected<void> units_ok;
        (void)speed_factor(plan.file, *var, notes, units_ok);
        if (!units_ok) return Unexpected(units_ok.error());
      }
      continue;
    }
    const AxisSelection tsel = io::detail::whole_axis(plan.nt, false);
    const std::size_t slice = plan.nt * nz * ny * nx;
    for (int component = 0; component < 2; ++component) {
      const NcVariable& var = component == 0 ? *plan.east : *plan.north;
      std::vector<double>& dest = component == 0 ? out.east_mps : out.north_mps;
      auto ok = io::detail::read_selected(plan.file, var, plan.axes, tsel, zsel, hsel.y, hsel.x, nt, t_offset, dest.data());
      if (!ok) return Unexpected(ok.error());
      Expected<void> units_ok;
      const double factor = speed_factor(plan.file, var, notes, units_ok);
      if (!units_ok) return Unexpected(units_ok.error());
      const io::detail::ValueDecoder decoder = io::detail::make_decoder(var);
      double* p = dest.data() + t_offset * nz * ny * nx;
      decoder.decode_in_place(p, slice);
      if (factor != 1.0) {
        for (std::size_t i = 0; i < slice; ++i) p[i] *= factor;
      }
    }
    t_offset += plan.nt;
  }

  if (grid_relative) {
    auto angles = io::detail::grid_axis_angles(plans[0].file, layout, hsel);
    if (!angles) return Unexpected(angles.error());
    add_note(notes, "grid-relative components " + plans[0].east->name + "/" + plans[0].north->name + " " + angles->how);
    const std::size_t plane = ny * nx;
    for (std::size_t s = 0; with_values && s < nt * nz; ++s) {
      double* u = out.east_mps.data() + s * plane;
      double* v = out.north_mps.data() + s * plane;
      for (std::size_t c = 0; c < plane; ++c) {
        const double ax = angles->x_rad[c], ay = angles->y_rad[c];
        const double e = u[c] * std::cos(ax) + v[c] * std::cos(ay);
        const double n = u[c] * std::sin(ax) + v[c] * std::sin(ay);
        u[c] = e;
        v[c] = n;
      }
    }
  }
  // One component missing means the vector is missing.
  for (std::size_t i = 0; i < total; ++i) {
    if (std::isnan(out.east_mps[i]) || std::isnan(out.north_mps[i])) {
      out.east_mps[i] = kNaN;
      out.north_mps[i] = kNaN;
    }
  }
  out.provenance.path = joined(spec.paths, "; ");
  out.provenance.variable = plans[0].east->name + ", " + plans[0].north->name + " (" + choice_reason + ")";
  out.provenance.assumptions = std::move(notes);
  return out;
}

namespace {

// Output rows [first, first + count) of an axis selection, as a selection of its own (output
// index o of the cut is o + first of the whole; reversed runs stay reversed).
AxisSelection rows_of(const AxisSelection& whole, std::size_t first, std::size_t count) {
  AxisSelection cut;
  cut.out_length = count;
  for (const AxisRun& run : whole.runs) {
    const std::size_t lo = std::max(first, run.out_start), hi = std::min(first + count, run.out_start + run.count);
    if (lo >= hi) continue;
    AxisRun piece;
    piece.count = hi - lo;
    piece.out_start = lo - first;
    piece.reversed = run.reversed;
    piece.source_start = run.reversed ? run.source_start + run.count - (hi - run.out_start)
                                      : run.source_start + (lo - run.out_start);
    cut.runs.push_back(piece);
  }
  return cut;
}

// The grid's y coordinates of rows [first, first + count).
GeoHorizontalGrid grid_rows(const GeoHorizontalGrid& g, std::size_t first, std::size_t count) {
  GeoHorizontalGrid out = g;
  out.ny = count;
  const auto from = static_cast<std::ptrdiff_t>(first), to = static_cast<std::ptrdiff_t>(first + count);
  if (g.two_dimensional) {
    if (g.lon_deg.size() == g.nx * g.ny) {
      const auto nx = static_cast<std::ptrdiff_t>(g.nx);
      out.lon_deg.assign(g.lon_deg.begin() + from * nx, g.lon_deg.begin() + to * nx);
      out.lat_deg.assign(g.lat_deg.begin() + from * nx, g.lat_deg.begin() + to * nx);
    }
  } else if (g.lat_deg.size() == g.ny) {
    out.lat_deg.assign(g.lat_deg.begin() + from, g.lat_deg.begin() + to);
  }
  if (g.native_y_m.size() == g.ny) out.native_y_m.assign(g.native_y_m.begin() + from, g.native_y_m.begin() + to);
  return out;
}

}  // namespace

Expected<GeoBathymetry> read_bathymetry_impl(const BathymetrySource& spec, bool with_values) {
  const FpEnvironmentGuard fp_guard;  // as read_currents_impl
  auto opened = NetcdfFile::open(spec.path);
  if (!opened) return Unexpected(opened.error());
  const NetcdfFile& file = *opened;
  auto choice = io::detail::choose_bathymetry_variable(file, spec.variable);
  if (!choice) return Unexpected(choice.error());
  const NcVariable& var = *choice->variable;
  for (const auto& [name, field] : {std::pair{&spec.axes.depth, "axes.depth"}, std::pair{&spec.axes.time, "axes.time"}}) {
    if (!name->empty()) {
      return fail(ErrorCode::invalid_argument, "a bathymetry grid has no " + std::string(field + 5) +
                                                   " axis to name (only axes.lon and axes.lat)",
                  file.path(), field);
    }
  }
  auto axes = io::detail::map_variable_axes(file, var, spec.axes);
  if (!axes) return Unexpected(axes.error());
  for (int dim : {axes->z_dim, axes->t_dim}) {
    if (dim >= 0 && file.dimension(dim).length != 1) {
      return fail(ErrorCode::invalid_data,
                  "bathymetry variable has dimension '" + file.dimension(dim).name + "' of length " +
                      std::to_string(file.dimension(dim).length) + " (expected a 2-D grid)",
                  file.path(), var.name);
    }
  }
  auto layout = io::detail::read_horizontal_layout(file, var, *axes);
  if (!layout) return Unexpected(layout.error());
  auto sel = io::detail::select_horizontal(file, *layout, spec.region);
  if (!sel) return Unexpected(sel.error());
  if (spec.rows) {
    const std::size_t first = spec.rows->first, count = spec.rows->count, ny = sel->grid.ny;
    if (count == 0 || first >= ny || count > ny - first) {
      return fail(ErrorCode::invalid_argument,
                  "rows " + std::to_string(first) + " .. " + std::to_string(first + count) +
                      " (exclusive) are outside the " + std::to_string(ny) + " rows of the grid",
                  file.path(), "rows");
    }
    sel->y = rows_of(sel->y, first, count);
    sel->grid = grid_rows(sel->grid, first, count);
  }
  GeoBathymetry out;
  std::vector<std::string> notes = layout->notes;
  out.grid = sel->grid;
  if (with_values) {
    out.elevation_m.assign(out.grid.nx * out.grid.ny, 0.0);
    const AxisSelection one = io::detail::whole_axis(1, false);
    auto ok = io::detail::read_selected(file, var, *axes, one, one, sel->y, sel->x, 1, 0, out.elevation_m.data());
    if (!ok) return Unexpected(ok.error());
    io::detail::make_decoder(var).decode_in_place(out.elevation_m.data(), out.elevation_m.size());
  }

  const std::string units = io::detail::trim(var.text("units"));
  double factor = 1.0;
  if (units.empty()) {
    notes.push_back("bathymetry variable '" + var.name + "' has no units: assumed metres");
  } else if (const auto f = io::detail::metres_per_length_unit(units)) {
    factor = *f;
  } else {
    return fail(ErrorCode::unsupported_units, "bathymetry units '" + units + "' are not a length (expected m, ...)",
                file.path(), var.name + ":units");
  }
  bool up = true;
  if (spec.values_positive_up) {
    up = *spec.values_positive_up;
    notes.push_back(std::string("sign convention given by the caller: values are ") + (up ? "heights (positive up)" : "depths (positive down)"));
  } else {
    std::string rule;
    bool assumed = false;
    up = io::detail::bathymetry_positive_up(var, rule, assumed);
    notes.push_back((assumed ? "assumed: " : "sign: ") + rule);
  }
  const double scale = up ? factor : -factor;
  if (scale != 1.0) {
    for (double& v : out.elevation_m) v *= scale;
  }
  // A land mask beside a model's bathymetry (ROMS-style files give h a value on land): applied only
  // when its meaning is stated, see docs/data.md ("Land masks").
  for (const auto& m : file.variables()) {
    if (m.dim_ids != var.dim_ids || &m == &var) continue;
    const std::string sn = io::detail::to_lower(io::detail::trim(m.text("standard_name")));
    const std::string name = io::detail::to_lower(m.name);
    double land_value = 0.0;
    std::string meaning;
    if (sn == "land_binary_mask") {
      land_value = 1.0, meaning = "standard_name land_binary_mask (1 = land)";
    } else if (sn == "sea_binary_mask") {
      land_value = 0.0, meaning = "standard_name sea_binary_mask (0 = land)";
    } else if (name == "mask_rho") {
      land_value = 0.0, meaning = "ROMS mask_rho (0 = land)";
    } else if (io::detail::to_lower(m.text("option_0")) == "land" && io::detail::to_lower(m.text("option_1")) == "water") {
      land_value = 0.0, meaning = "option_0 = land, option_1 = water";
    } else {
      continue;
    }
    if (!with_values) {
      notes.push_back("land mask '" + m.name + "' applied: " + meaning);
      break;
    }
    std::vector<double> mask(out.elevation_m.size());
    auto read = io::detail::read_selected(file, m, *axes, io::detail::whole_axis(1, false), io::detail::whole_axis(1, false),
                                          sel->y, sel->x, 1, 0, mask.data());
    if (!read) return Unexpected(read.error());
    std::size_t masked = 0;
    for (std::size_t n = 0; n < mask.size(); ++n) {
      if (mask[n] == land_value && !std::isnan(out.elevation_m[n])) {
        out.elevation_m[n] = kNaN;
        ++masked;
      }
    }
    notes.push_back("land mask '" + m.name + "' applied: " + meaning + "; " + std::to_string(masked) + " land nodes set missing");
    break;
  }
  out.provenance.path = spec.path;
  out.provenance.variable = var.name + " (" + choice->reason + ")";
  out.provenance.assumptions = std::move(notes);
  return out;
}

}  // namespace io::detail

Expected<GeoCurrentData> read_currents(const CurrentSource& spec) { return io::detail::read_currents_impl(spec, true); }
Expected<GeoBathymetry> read_bathymetry_axes(const BathymetrySource& spec) {
  return io::detail::read_bathymetry_impl(spec, false);
}
Expected<GeoCurrentData> read_current_axes(const CurrentSource& spec) {
  return io::detail::read_currents_impl(spec, false);
}

Expected<GeoBathymetry> read_bathymetry(const BathymetrySource& spec) {
  return io::detail::read_bathymetry_impl(spec, true);
}

Expected<GeoBathymetry> derive_seabed_from_fill_mask(const GeoCurrentData& currents) {
  const FpEnvironmentGuard guard;
  const std::size_t nx = currents.grid.nx, ny = currents.grid.ny, nz = currents.depth_m.size(),
                    nt = currents.time_s.size();
  const std::size_t plane = nx * ny;
  if (plane == 0 || nz == 0 || nt == 0 || currents.east_mps.size() != nt * nz * plane ||
      currents.north_mps.size() != nt * nz * plane) {
    return fail(ErrorCode::invalid_data, "current data are empty or their sizes do not match the grid",
                currents.provenance.path, "east_mps");
  }
  GeoBathymetry out;
  out.grid = currents.grid;
  out.elevation_m.assign(plane, kNaN);
  for (std::size_t c = 0; c < plane; ++c) {
    for (std::size_t k = 0; k < nz; ++k) {
      bool valid = true;
      for (std::size_t t = 0; t < nt && valid; ++t) {
        const std::size_t idx = (t * nz + k) * plane + c;
        valid = !std::isnan(currents.east_mps[idx]) && !std::isnan(currents.north_mps[idx]);
      }
      if (!valid) break;
      out.elevation_m[c] = -currents.depth_m[k];
    }
  }
  out.provenance.path = currents.provenance.path;
  out.provenance.variable = "fill mask of " + currents.provenance.variable;
  out.provenance.assumptions = currents.provenance.assumptions;
  out.provenance.assumptions.push_back(
      "seabed derived from the current fill mask: elevation = -(depth of the deepest level valid at every time, "
      "all levels above it valid too); the true seabed lies between that level and the next deeper one (deeper than "
      "the deepest level when the column is valid to the bottom); NaN = no valid level (land)");
  return out;
}

}  // namespace auvplan
