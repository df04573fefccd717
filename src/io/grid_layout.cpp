#include "io/grid_layout.hpp"

#include <netcdf.h>
#include <proj.h>

#include "auvplan/geometry/fp_environment.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>
#include <tuple>
#include <utility>

namespace auvplan::io::detail {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegToRad = kPi / 180.0;

std::string index_text(std::size_t i) { return std::to_string(i); }

const NcVariable* coordinate_for_dimension(const NetcdfFile& file, int dim_id) {
  const NcDimension& dim = file.dimension(dim_id);
  const NcVariable* v = file.find_variable(dim.name);
  if (v != nullptr && v->dim_ids.size() == 1 && v->dim_ids[0] == dim_id) return v;
  return nullptr;
}

AxisRole role_from_dimension_name(const std::string& name) {
  NcVariable fake;
  fake.name = name;
  AxisRole role = classify_coordinate(fake);
  const std::string n = to_lower(name);
  if (role == AxisRole::unknown) {
    if (n == "x" || n == "xi_rho" || n == "ni" || n == "nx" || n == "i" || n == "columns") role = AxisRole::projection_x;
    if (n == "y" || n == "eta_rho" || n == "nj" || n == "ny" || n == "j" || n == "rows") role = AxisRole::projection_y;
  }
  return role;
}

std::vector<std::size_t> source_indices(const AxisSelection& sel) {
  std::vector<std::size_t> idx(sel.out_length, 0);
  for (const auto& run : sel.runs) {
    for (std::size_t a = 0; a < run.count; ++a) {
      const std::size_t out = run.out_start + (run.reversed ? run.count - 1 - a : a);
      idx[out] = run.source_start + a;
    }
  }
  return idx;
}

// Longitude difference wrapped to (-180, 180].
double wrap_degrees(double d) {
  d = std::fmod(d, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d <= -180.0) d += 360.0;
  return d;
}

struct ProjContextDeleter {
  void operator()(PJ_CONTEXT* c) const noexcept { proj_context_destroy(c); }
};
struct ProjDeleter {
  void operator()(PJ* p) const noexcept { proj_destroy(p); }
};

// A PROJ forward projection (lon, lat in degrees -> x, y in metres) from a proj string.
class Projection {
 public:
  static std::optional<Projection> make(std::string definition) {
    // A "+type=crs" string would make proj_create return a CRS, not an operation.
    for (const char* drop : {" +type=crs", "+type=crs", " +no_defs", "+no_defs"}) {
      for (std::size_t at = definition.find(drop); at != std::string::npos; at = definition.find(drop)) {
        definition.erase(at, std::string(drop).size());
      }
    }
    // PROJ checks its parameters in the caller's rounding mode (lat_0=90 fails rounding upward):
    // it runs in round-to-nearest (docs/testing.md, hostile-FP run).
    const FpEnvironmentGuard fp_guard;
    Projection p;
    p.ctx_.reset(proj_context_create());
    if (!p.ctx_) return std::nullopt;
    proj_log_level(p.ctx_.get(), PJ_LOG_NONE);
    p.pj_.reset(proj_create(p.ctx_.get(), definition.c_str()));
    if (!p.pj_) return std::nullopt;
    return p;
  }
  // False when PROJ cannot project the point.
  bool forward(double lon_deg, double lat_deg, double& x, double& y) const {
    const FpEnvironmentGuard fp_guard;
    PJ_COORD in = proj_coord(proj_torad(lon_deg), proj_torad(lat_deg), 0.0, 0.0);
    PJ_COORD out = proj_trans(pj_.get(), PJ_FWD, in);
    x = out.xy.x;
    y = out.xy.y;
    return std::isfinite(x) && std::isfinite(y);
  }
  bool inverse(double x, double y, double& lon_deg, double& lat_deg) const {
    const FpEnvironmentGuard fp_guard;
    PJ_COORD in = proj_coord(x, y, 0.0, 0.0);
    PJ_COORD out = proj_trans(pj_.get(), PJ_INV, in);
    lon_deg = proj_todeg(out.lp.lam);
    lat_deg = proj_todeg(out.lp.phi);
    return std::isfinite(lon_deg) && std::isfinite(lat_deg);
  }

 private:
  std::unique_ptr<PJ_CONTEXT, ProjContextDeleter> ctx_;
  std::unique_ptr<PJ, ProjDeleter> pj_;
};

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

}  // namespace

std::string proj_definition_of(const NcVariable& mapping, std::string& note) {
  for (const char* att : {"proj4_string", "proj4", "proj4text", "proj_params", "proj4_params"}) {
    const std::string text = trim(mapping.text(att));
    if (!text.empty()) {
      note = "projection from the grid mapping's '" + std::string(att) + "' attribute";
      return text;
    }
  }
  const std::string name = to_lower(trim(mapping.text("grid_mapping_name")));
  auto num = [&](const char* att) { return mapping.number(att); };
  std::string earth;
  if (const auto r = num("earth_radius")) {
    earth = " +R=" + number_text(*r);
  } else if (const auto a = num("semi_major_axis")) {
    if (const auto b = num("semi_minor_axis")) {
      earth = " +a=" + number_text(*a) + " +b=" + number_text(*b);
    } else if (const auto rf = num("inverse_flattening")) {
      earth = " +a=" + number_text(*a) + " +rf=" + number_text(*rf);
    } else {
      earth = " +R=" + number_text(*a);
    }
  } else {
    earth = " +ellps=WGS84";
  }
  const std::string offsets = " +x_0=" + number_text(num("false_easting").value_or(0.0)) +
                              " +y_0=" + number_text(num("false_northing").value_or(0.0));
  std::string def;
  if (name == "polar_stereographic") {
    const double lat0 = num("latitude_of_projection_origin").value_or(90.0);
    const double lon0 =
        num("straight_vertical_longitude_from_pole").value_or(num("longitude_of_projection_origin").value_or(0.0));
    def = "+proj=stere +lat_0=" + number_text(lat0) + " +lon_0=" + number_text(lon0);
    if (const auto ts = num("standard_parallel")) {
      def += " +lat_ts=" + number_text(*ts);
    } else if (const auto k = num("scale_factor_at_projection_origin")) {
      def += " +k_0=" + number_text(*k);
    }
  } else if (name == "stereographic") {
    def = "+proj=stere +lat_0=" + number_text(num("latitude_of_projection_origin").value_or(0.0)) +
          " +lon_0=" + number_text(num("longitude_of_projection_origin").value_or(0.0)) +
          " +k_0=" + number_text(num("scale_factor_at_projection_origin").value_or(1.0));
  } else if (name == "lambert_conformal_conic") {
    const NcAttribute* sp = mapping.attribute("standard_parallel");
    def = "+proj=lcc +lat_0=" + number_text(num("latitude_of_projection_origin").value_or(0.0)) +
          " +lon_0=" + number_text(num("longitude_of_central_meridian").value_or(0.0));
    if (sp != nullptr && !sp->numbers.empty()) {
      def += " +lat_1=" + number_text(sp->numbers[0]);
      def += " +lat_2=" + number_text(sp->numbers.size() > 1 ? sp->numbers[1] : sp->numbers[0]);
    }
  } else if (name == "transverse_mercator") {
    def = "+proj=tmerc +lat_0=" + number_text(num("latitude_of_projection_origin").value_or(0.0)) +
          " +lon_0=" + number_text(num("longitude_of_central_meridian").value_or(0.0)) +
          " +k_0=" + number_text(num("scale_factor_at_central_meridian").value_or(1.0));
  } else if (name == "mercator") {
    def = "+proj=merc +lon_0=" + number_text(num("longitude_of_projection_origin").value_or(0.0));
    if (const auto ts = num("standard_parallel")) {
      def += " +lat_ts=" + number_text(*ts);
    } else {
      def += " +k_0=" + number_text(num("scale_factor_at_projection_origin").value_or(1.0));
    }
  } else {
    note = "grid mapping '" + name + "' is not one auvplan builds a PROJ definition for";
    return {};
  }
  note = "projection built from the CF attributes of grid mapping '" + mapping.name + "'";
  return def + earth + offsets;
}

Expected<std::vector<double>> read_coordinate(const NetcdfFile& file, const NcVariable& var) {
  auto raw = file.read_all_raw(var);
  if (!raw) return Unexpected(raw.error());
  ValueDecoder decoder = make_decoder(var);
  decoder.valid_min.reset();  // valid_min/max of coordinates (e.g. CMEMS lon) describe the global
  decoder.valid_max.reset();  // product, not this cut: do not drop nodes on them
  decoder.decode_in_place(raw->data(), raw->size());
  for (std::size_t i = 0; i < raw->size(); ++i) {
    if (!std::isfinite((*raw)[i])) {
      return fail(ErrorCode::invalid_data,
                  "coordinate value at index " + index_text(i) + " is NaN, missing or infinite (coordinates must be finite)",
                  file.path(), var.name + "[" + index_text(i) + "]");
    }
  }
  return raw;
}

Expected<bool> check_monotonic(const std::vector<double>& values, const std::string& path, const std::string& name) {
  if (values.size() < 2) return true;
  const bool increasing = values[1] > values[0];
  for (std::size_t i = 1; i < values.size(); ++i) {
    const bool ok = increasing ? values[i] > values[i - 1] : values[i] < values[i - 1];
    if (!ok) {
      return fail(ErrorCode::invalid_data,
                  "axis is not strictly monotonic: value at index " + index_text(i) + " (" + number_text(values[i]) +
                      ") does not continue the " + (increasing ? "increase" : "decrease") + " from index " +
                      index_text(i - 1) + " (" + number_text(values[i - 1]) + ")",
                  path, name + "[" + index_text(i) + "]");
    }
  }
  return increasing;
}

AxisSelection whole_axis(std::size_t n, bool reversed) {
  AxisSelection s;
  s.out_length = n;
  if (n > 0) s.runs.push_back(AxisRun{0, n, 0, reversed});
  return s;
}

Expected<VariableAxes> map_variable_axes(const NetcdfFile& file, const NcVariable& var,
                                         const AxisVariableNames& names) {
  VariableAxes axes;
  std::vector<int> unassigned;
  // The axes the caller named come first: their dimensions take no other role.
  std::vector<int> named_dims;
  struct Named {
    const std::string* name;
    const char* field;
    const char* role;
    int* dim;
    const NcVariable** coord;
  };
  const Named named[] = {{&names.lon, "axes.lon", "longitude", &axes.x_dim, &axes.x_coord},
                         {&names.lat, "axes.lat", "latitude", &axes.y_dim, &axes.y_coord},
                         {&names.depth, "axes.depth", "depth", &axes.z_dim, &axes.z_coord},
                         {&names.time, "axes.time", "time", &axes.t_dim, &axes.t_coord}};
  for (const Named& n : named) {
    if (n.name->empty()) continue;
    const NcVariable* c = file.find_variable(*n.name);
    if (c == nullptr) {
      return fail(ErrorCode::missing_variable,
                  "no variable '" + *n.name + "' in the file (named as the " + n.role + " axis)", file.path(),
                  n.field);
    }
    const bool on_var = c->dim_ids.size() == 1 &&
                        std::find(var.dim_ids.begin(), var.dim_ids.end(), c->dim_ids[0]) != var.dim_ids.end();
    if (!on_var) {
      std::string dims;
      for (const std::string& d : file.dimension_names(var)) dims += (dims.empty() ? "" : ", ") + d;
      return fail(ErrorCode::invalid_data,
                  "'" + *n.name + "' (named as the " + n.role + " axis) is not a 1-D coordinate variable on one of "
                  "the dimensions of '" + var.name + "' (" + dims + ")",
                  file.path(), n.field);
    }
    const int dim = c->dim_ids[0];
    if (std::find(named_dims.begin(), named_dims.end(), dim) != named_dims.end()) {
      return fail(ErrorCode::invalid_data,
                  "'" + *n.name + "' is on dimension '" + file.dimension(dim).name +
                      "', which another named axis already takes",
                  file.path(), n.field);
    }
    named_dims.push_back(dim);
    *n.dim = dim;
    *n.coord = c;
  }
  axes.lon_named = !names.lon.empty();
  axes.lat_named = !names.lat.empty();
  auto assign = [&](AxisRole role, int dim) -> Expected<void> {
    int* slot = nullptr;
    switch (role) {
      case AxisRole::longitude:
      case AxisRole::projection_x: slot = &axes.x_dim; break;
      case AxisRole::latitude:
      case AxisRole::projection_y: slot = &axes.y_dim; break;
      case AxisRole::vertical: slot = &axes.z_dim; break;
      case AxisRole::time: slot = &axes.t_dim; break;
      case AxisRole::unknown: return {};
    }
    if (*slot >= 0) {
      return fail(ErrorCode::invalid_data,
                  "dimensions '" + file.dimension(*slot).name + "' and '" + file.dimension(dim).name +
                      "' both look like the " + axis_role_name(role) + " axis",
                  file.path(), var.name);
    }
    *slot = dim;
    return {};
  };
  for (int dim : var.dim_ids) {
    if (std::find(named_dims.begin(), named_dims.end(), dim) != named_dims.end()) continue;
    const NcVariable* coord = coordinate_for_dimension(file, dim);
    AxisRole role = coord != nullptr ? classify_coordinate(*coord) : AxisRole::unknown;
    if (role == AxisRole::unknown) role = role_from_dimension_name(file.dimension(dim).name);
    if (role == AxisRole::unknown) {
      if (file.dimension(dim).length == 1) {
        axes.singleton_dims.push_back(dim);
      } else {
        unassigned.push_back(dim);
      }
      continue;
    }
    auto ok = assign(role, dim);
    if (!ok) return Unexpected(ok.error());
  }
  // CF's recommended order (T, Z, Y, X): unnamed horizontal index dimensions are the last two.
  while (!unassigned.empty()) {
    const int dim = unassigned.back();
    unassigned.pop_back();
    if (axes.x_dim < 0) {
      axes.x_dim = dim;
    } else if (axes.y_dim < 0) {
      axes.y_dim = dim;
    } else {
      return fail(ErrorCode::invalid_data,
                  "cannot map dimension '" + file.dimension(dim).name + "' (length " +
                      std::to_string(file.dimension(dim).length) +
                      ") to an axis: expected time, depth, latitude/y and longitude/x; if a 1-D variable on it "
                      "holds depths or times, name it with axes {\"depth\": ...} or {\"time\": ...} "
                      "(currents.axes in a scenario)",
                  file.path(), var.name);
    }
  }
  if (axes.x_dim < 0 || axes.y_dim < 0) {
    return fail(ErrorCode::missing_variable, "variable does not have two horizontal dimensions", file.path(), var.name);
  }
  for (auto [dim, coord] : {std::pair{axes.x_dim, &axes.x_coord}, std::pair{axes.y_dim, &axes.y_coord},
                            std::pair{axes.z_dim, &axes.z_coord}, std::pair{axes.t_dim, &axes.t_coord}}) {
    if (dim >= 0 && *coord == nullptr) *coord = coordinate_for_dimension(file, dim);
  }
  return axes;
}

namespace {

// 2-D lon/lat for (y, x): from the variable's `coordinates` attribute, else any variable whose
// standard_name is longitude/latitude over the same two dimensions.
const NcVariable* find_2d_coordinate(const NetcdfFile& file, const NcVariable& var, const VariableAxes& axes,
                                     AxisRole wanted) {
  auto fits = [&](const NcVariable& c) {
    if (c.dim_ids.size() != 2) return false;
    const bool yx = c.dim_ids[0] == axes.y_dim && c.dim_ids[1] == axes.x_dim;
    const bool xy = c.dim_ids[0] == axes.x_dim && c.dim_ids[1] == axes.y_dim;
    return (yx || xy) && classify_coordinate(c) == wanted;
  };
  std::istringstream names(var.text("coordinates"));
  for (std::string n; names >> n;) {
    const NcVariable* c = file.find_variable(n);
    if (c != nullptr && fits(*c)) return c;
  }
  for (const auto& c : file.variables()) {
    if (fits(c)) return &c;
  }
  return nullptr;
}

Expected<std::vector<double>> read_2d_yx(const NetcdfFile& file, const NcVariable& c, const VariableAxes& axes,
                                         std::size_t ny, std::size_t nx) {
  auto values = read_coordinate(file, c);
  if (!values) return values;
  if (c.dim_ids[0] == axes.x_dim && c.dim_ids[1] == axes.y_dim) {  // stored (x, y): transpose
    std::vector<double> t(values->size());
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) t[j * nx + i] = (*values)[i * ny + j];
    return t;
  }
  return values;
}

}  // namespace

Expected<HorizontalLayout> read_horizontal_layout(const NetcdfFile& file, const NcVariable& var,
                                                  const VariableAxes& axes) {
  HorizontalLayout h;
  h.x_dim = axes.x_dim;
  h.y_dim = axes.y_dim;
  h.nx = file.dimension(axes.x_dim).length;
  h.ny = file.dimension(axes.y_dim).length;
  if (h.nx == 0 || h.ny == 0) {
    return fail(ErrorCode::invalid_data, "horizontal grid is empty", file.path(), var.name);
  }
  const NcVariable* xc = axes.x_coord;
  const NcVariable* yc = axes.y_coord;
  // A named axis is longitude (latitude) whatever its attributes say.
  const AxisRole xr = axes.lon_named ? AxisRole::longitude : xc != nullptr ? classify_coordinate(*xc) : AxisRole::unknown;
  const AxisRole yr = axes.lat_named ? AxisRole::latitude : yc != nullptr ? classify_coordinate(*yc) : AxisRole::unknown;

  h.grid_mapping = trim(var.text("grid_mapping"));
  if (!h.grid_mapping.empty()) {
    const NcVariable* gm = file.find_variable(h.grid_mapping);
    if (gm == nullptr) {
      h.notes.push_back("grid_mapping variable '" + h.grid_mapping + "' is absent: ignored");
    } else {
      std::string note;
      h.proj_definition = proj_definition_of(*gm, note);
      if (!note.empty()) h.notes.push_back(note);
    }
  }

  if (xr == AxisRole::longitude && yr == AxisRole::latitude) {
    auto xv = read_coordinate(file, *xc);
    if (!xv) return Unexpected(xv.error());
    auto yv = read_coordinate(file, *yc);
    if (!yv) return Unexpected(yv.error());
    if (auto m = check_monotonic(*xv, file.path(), xc->name); !m) return Unexpected(m.error());
    if (auto m = check_monotonic(*yv, file.path(), yc->name); !m) return Unexpected(m.error());
    for (const auto& [c, named, role, units] : {std::tuple{xc, axes.lon_named, "longitude", "degrees_east"},
                                                std::tuple{yc, axes.lat_named, "latitude", "degrees_north"}}) {
      const std::string given = trim(c->text("units"));
      if (named) {
        h.notes.push_back(std::string(role) + " from '" + c->name + "' as the caller named it (axes), read as " + units +
                          (given.empty() ? std::string(" (no units attribute)") : " (its units '" + given + "' ignored)"));
      } else if (given.empty()) {
        h.notes.push_back(std::string(role) + " '" + c->name + "' has no units: assumed " + units);
      }
    }
    for (double lat : *yv) {
      if (lat < -90.0 || lat > 90.0) {
        return fail(ErrorCode::invalid_data, "latitude outside [-90, 90]", file.path(), yc->name);
      }
    }
    h.x_name = xc->name;
    h.y_name = yc->name;
    h.x_values = std::move(*xv);
    h.y_values = std::move(*yv);
    return h;
  }

  // Curvilinear or projected: 2-D longitude/latitude.
  h.two_dimensional = true;
  h.projected = xr == AxisRole::projection_x && yr == AxisRole::projection_y;
  if (h.projected) {
    auto xv = read_coordinate(file, *xc);
    if (!xv) return Unexpected(xv.error());
    auto yv = read_coordinate(file, *yc);
    if (!yv) return Unexpected(yv.error());
    if (auto m = check_monotonic(*xv, file.path(), xc->name); !m) return Unexpected(m.error());
    if (auto m = check_monotonic(*yv, file.path(), yc->name); !m) return Unexpected(m.error());
    for (const NcVariable* c : {xc, yc}) {
      const std::string units = trim(c->text("units"));
      std::optional<double> factor = metres_per_length_unit(units);
      if (units.empty()) {
        factor = 1.0;
        h.notes.push_back("projection coordinate '" + c->name + "' has no units: assumed metres");
      } else if (!factor) {
        return fail(ErrorCode::unsupported_units, "projection coordinate units '" + units + "' are not a length",
                    file.path(), c->name + ":units");
      }
      auto& values = c == xc ? *xv : *yv;
      for (double& v : values) v *= *factor;
    }
    h.x_name = xc->name;
    h.y_name = yc->name;
    h.x_values = std::move(*xv);
    h.y_values = std::move(*yv);
  }
  const NcVariable* lon = find_2d_coordinate(file, var, axes, AxisRole::longitude);
  const NcVariable* lat = find_2d_coordinate(file, var, axes, AxisRole::latitude);
  if (lon != nullptr && lat != nullptr) {
    auto lo = read_2d_yx(file, *lon, axes, h.ny, h.nx);
    if (!lo) return Unexpected(lo.error());
    auto la = read_2d_yx(file, *lat, axes, h.ny, h.nx);
    if (!la) return Unexpected(la.error());
    h.lon_name = lon->name;
    h.lat_name = lat->name;
    h.lon2d = std::move(*lo);
    h.lat2d = std::move(*la);
  } else if (h.projected && !h.proj_definition.empty()) {
    auto projection = Projection::make(h.proj_definition);
    if (!projection) {
      return fail(ErrorCode::invalid_data, "PROJ cannot use the grid mapping '" + h.proj_definition + "'",
                  file.path(), h.grid_mapping);
    }
    h.lon2d.resize(h.nx * h.ny);
    h.lat2d.resize(h.nx * h.ny);
    for (std::size_t j = 0; j < h.ny; ++j) {
      for (std::size_t i = 0; i < h.nx; ++i) {
        if (!projection->inverse(h.x_values[i], h.y_values[j], h.lon2d[j * h.nx + i], h.lat2d[j * h.nx + i])) {
          return fail(ErrorCode::invalid_data, "PROJ cannot invert the grid node (" + index_text(j) + ", " +
                                                   index_text(i) + ")",
                      file.path(), h.grid_mapping);
        }
      }
    }
    h.notes.push_back("no 2-D longitude/latitude variables: computed from " + h.x_name + "/" + h.y_name +
                      " with the grid mapping");
  } else {
    // The commonest case is a GMT/COARDS grid whose x and y carry no units: name the option that
    // tells the reader which axis is which.
    const std::string x_name = xc != nullptr ? xc->name : file.dimension(axes.x_dim).name;
    const std::string y_name = yc != nullptr ? yc->name : file.dimension(axes.y_dim).name;
    return fail(ErrorCode::missing_variable,
                "no longitude/latitude coordinates for dimensions '" + file.dimension(axes.y_dim).name + "', '" +
                    file.dimension(axes.x_dim).name + "' (expected 1-D lon/lat axes, 2-D lon/lat variables, or "
                    "projection x/y with a grid_mapping); if '" + x_name + "' and '" + y_name +
                    "' are longitude and latitude in degrees, say so with axes {\"lon\": \"" + x_name +
                    "\", \"lat\": \"" + y_name + "\"} (bathymetry.axes or currents.axes in a scenario)",
                file.path(), var.name);
  }
  for (double v : h.lat2d) {
    if (v < -90.0 || v > 90.0) return fail(ErrorCode::invalid_data, "latitude outside [-90, 90]", file.path(), h.lat_name);
  }
  return h;
}

Expected<HorizontalSelection> select_horizontal(const NetcdfFile& file, const HorizontalLayout& layout,
                                                const std::optional<LonLatBox>& region) {
  HorizontalSelection sel;
  if (region) {
    const LonLatBox& r = *region;
    if (!(r.min_lon_deg < r.max_lon_deg) || !(r.min_lat_deg < r.max_lat_deg) || !std::isfinite(r.max_lon_deg) ||
        !std::isfinite(r.max_lat_deg)) {
      return fail(ErrorCode::invalid_argument, "region must have min < max for longitude and latitude", file.path(),
                  "region");
    }
    if (r.max_lon_deg - r.min_lon_deg > 360.0) {
      return fail(ErrorCode::invalid_argument, "region spans more than 360 degrees of longitude", file.path(), "region");
    }
  }
  constexpr double tol = 1e-9;
  if (!layout.two_dimensional) {
    const auto& lon = layout.x_values;
    const auto& lat = layout.y_values;
    const bool lon_inc = lon.size() < 2 || lon[1] > lon[0];
    const bool lat_inc = lat.size() < 2 || lat[1] > lat[0];
    // Latitude: one contiguous source range.
    std::size_t j_first = lat.size(), j_last = 0;
    for (std::size_t j = 0; j < lat.size(); ++j) {
      if (!region || (lat[j] >= region->min_lat_deg - tol && lat[j] <= region->max_lat_deg + tol)) {
        j_first = std::min(j_first, j);
        j_last = std::max(j_last, j);
      }
    }
    // Longitude: the nodes inside the box for any shift by a multiple of 360 (0..360 files read
    // with -180..180 boxes, ETOPO's 20..380 axis, boxes across the seam), sorted by shifted value.
    struct Node {
      double lon;
      std::size_t source;
      int shift;
    };
    std::vector<Node> nodes;
    if (!region) {
      for (std::size_t i = 0; i < lon.size(); ++i) nodes.push_back({lon[i], i, 0});
    } else {
      for (int k = -2; k <= 2; ++k) {
        for (std::size_t i = 0; i < lon.size(); ++i) {
          const double v = lon[i] + 360.0 * k;
          if (v >= region->min_lon_deg - tol && v <= region->max_lon_deg + tol) nodes.push_back({v, i, k});
        }
      }
    }
    std::sort(nodes.begin(), nodes.end(), [](const Node& a, const Node& b) { return a.lon < b.lon; });
    // A global axis that repeats its first meridian at the end (ETOPO20: 20.17 and 380.17) gives
    // the same meridian twice: keep the first.
    std::vector<Node> unique_nodes;
    for (const Node& n : nodes) {
      if (unique_nodes.empty() || n.lon > unique_nodes.back().lon + 1e-7) unique_nodes.push_back(n);
    }
    if (unique_nodes.empty() || j_first > j_last) {
      std::string what = "region contains no grid node";
      if (region) {
        what += " (region lon " + number_text(region->min_lon_deg) + ".." + number_text(region->max_lon_deg) +
                ", lat " + number_text(region->min_lat_deg) + ".." + number_text(region->max_lat_deg) +
                "; file lon " + number_text(std::min(lon.front(), lon.back())) + ".." +
                number_text(std::max(lon.front(), lon.back())) + ", lat " +
                number_text(std::min(lat.front(), lat.back())) + ".." + number_text(std::max(lat.front(), lat.back())) +
                ")";
      }
      return fail(ErrorCode::invalid_data, what, file.path(), layout.x_name + "/" + layout.y_name);
    }
    // Runs of consecutive source indices with one shift. In output (increasing) order the source
    // index steps by +1 on an increasing axis and by -1 on a decreasing one.
    sel.x.out_length = unique_nodes.size();
    for (std::size_t o = 0; o < unique_nodes.size();) {
      std::size_t e = o + 1;
      while (e < unique_nodes.size() && unique_nodes[e].shift == unique_nodes[o].shift &&
             unique_nodes[e].source == (lon_inc ? unique_nodes[e - 1].source + 1 : unique_nodes[e - 1].source - 1)) {
        ++e;
      }
      const std::size_t count = e - o;
      const std::size_t first_source = lon_inc ? unique_nodes[o].source : unique_nodes[e - 1].source;
      sel.x.runs.push_back(AxisRun{first_source, count, o, !lon_inc});
      o = e;
    }
    const std::size_t nj = j_last - j_first + 1;
    sel.y.out_length = nj;
    sel.y.runs.push_back(AxisRun{j_first, nj, 0, !lat_inc});
    sel.grid.nx = sel.x.out_length;
    sel.grid.ny = nj;
    sel.grid.two_dimensional = false;
    for (const Node& n : unique_nodes) sel.grid.lon_deg.push_back(n.lon);
    for (std::size_t j : source_indices(sel.y)) sel.grid.lat_deg.push_back(lat[j]);
    sel.grid.proj_definition = layout.proj_definition;
    return sel;
  }

  // 2-D lon/lat: the bounding index box of the nodes inside the region.
  std::size_t i0 = layout.nx, i1 = 0, j0 = layout.ny, j1 = 0;
  const double centre = region ? 0.5 * (region->min_lon_deg + region->max_lon_deg) : 0.0;
  for (std::size_t j = 0; j < layout.ny; ++j) {
    for (std::size_t i = 0; i < layout.nx; ++i) {
      const double lat = layout.lat2d[j * layout.nx + i];
      const double lon = centre + wrap_degrees(layout.lon2d[j * layout.nx + i] - centre);
      if (!region || (lat >= region->min_lat_deg - tol && lat <= region->max_lat_deg + tol &&
                      lon >= region->min_lon_deg - tol && lon <= region->max_lon_deg + tol)) {
        i0 = std::min(i0, i);
        i1 = std::max(i1, i);
        j0 = std::min(j0, j);
        j1 = std::max(j1, j);
      }
    }
  }
  if (i0 > i1 || j0 > j1) {
    return fail(ErrorCode::invalid_data, "region contains no grid node", file.path(),
                layout.lon_name.empty() ? std::string("longitude/latitude") : layout.lon_name + "/" + layout.lat_name);
  }
  const bool x_rev = layout.projected && layout.x_values.size() > 1 && layout.x_values[1] < layout.x_values[0];
  const bool y_rev = layout.projected && layout.y_values.size() > 1 && layout.y_values[1] < layout.y_values[0];
  sel.x.out_length = i1 - i0 + 1;
  sel.x.runs.push_back(AxisRun{i0, sel.x.out_length, 0, x_rev});
  sel.y.out_length = j1 - j0 + 1;
  sel.y.runs.push_back(AxisRun{j0, sel.y.out_length, 0, y_rev});
  sel.grid.nx = sel.x.out_length;
  sel.grid.ny = sel.y.out_length;
  sel.grid.two_dimensional = true;
  const auto xs = source_indices(sel.x);
  const auto ys = source_indices(sel.y);
  sel.grid.lon_deg.reserve(sel.grid.nx * sel.grid.ny);
  sel.grid.lat_deg.reserve(sel.grid.nx * sel.grid.ny);
  for (std::size_t j : ys) {
    for (std::size_t i : xs) {
      const double lon = layout.lon2d[j * layout.nx + i];
      sel.grid.lon_deg.push_back(region ? centre + wrap_degrees(lon - centre) : lon);
      sel.grid.lat_deg.push_back(layout.lat2d[j * layout.nx + i]);
    }
  }
  if (layout.projected) {
    sel.grid.proj_definition = layout.proj_definition;
    for (std::size_t i : xs) sel.grid.native_x_m.push_back(layout.x_values[i]);
    for (std::size_t j : ys) sel.grid.native_y_m.push_back(layout.y_values[j]);
  }
  return sel;
}

Expected<void> read_selected(const NetcdfFile& file, const NcVariable& var, const VariableAxes& axes,
                             const AxisSelection& t_sel, const AxisSelection& z_sel, const AxisSelection& y_sel,
                             const AxisSelection& x_sel, std::size_t nt_out, std::size_t t_out_offset, double* out) {
  (void)nt_out;
  const std::size_t nx = x_sel.out_length, ny = y_sel.out_length, nz = z_sel.out_length;
  const std::ptrdiff_t sx = 1;
  const auto sy = static_cast<std::ptrdiff_t>(nx);
  const auto sz = static_cast<std::ptrdiff_t>(nx * ny);
  const auto st = static_cast<std::ptrdiff_t>(nx * ny * nz);
  const std::size_t nd = var.dim_ids.size();
  std::vector<std::size_t> start(nd), count(nd);
  std::vector<std::ptrdiff_t> imap(nd);
  for (const AxisRun& tr : t_sel.runs) {
    for (const AxisRun& zr : z_sel.runs) {
      for (const AxisRun& yr : y_sel.runs) {
        for (const AxisRun& xr : x_sel.runs) {
          for (std::size_t d = 0; d < nd; ++d) {
            const int dim = var.dim_ids[d];
            const AxisRun* run = nullptr;
            std::ptrdiff_t stride = 0;
            if (dim == axes.x_dim) {
              run = &xr, stride = sx;
            } else if (dim == axes.y_dim) {
              run = &yr, stride = sy;
            } else if (dim == axes.z_dim) {
              run = &zr, stride = sz;
            } else if (dim == axes.t_dim) {
              run = &tr, stride = st;
            }
            if (run != nullptr) {
              start[d] = run->source_start;
              count[d] = run->count;
              imap[d] = stride;
            } else {
              start[d] = 0;
              count[d] = 1;
              imap[d] = 0;
            }
          }
          // The natural C order of the hyperslab needs no map (nc_get_vara is faster).
          bool natural = true;
          std::ptrdiff_t expected = 1;
          for (std::size_t d = nd; d-- > 0;) {
            if (count[d] == 1) continue;
            if (imap[d] != expected) natural = false;
            expected *= static_cast<std::ptrdiff_t>(count[d]);
          }
          double* base = out + static_cast<std::ptrdiff_t>(t_out_offset + tr.out_start) * st +
                         static_cast<std::ptrdiff_t>(zr.out_start) * sz + static_cast<std::ptrdiff_t>(yr.out_start) * sy +
                         static_cast<std::ptrdiff_t>(xr.out_start) * sx;
          auto ok = file.read_raw(var, start, count, base, natural ? std::vector<std::ptrdiff_t>{} : imap);
          if (!ok) return ok;
          // Flip reversed runs in place (they were read in source order).
          for (std::size_t t = 0; t < tr.count; ++t) {
            double* tb = base + static_cast<std::ptrdiff_t>(t) * st;
            if (zr.reversed) {
              for (std::size_t a = 0; a < zr.count / 2; ++a)
                for (std::size_t j = 0; j < yr.count; ++j)
                  for (std::size_t i = 0; i < xr.count; ++i)
                    std::swap(tb[static_cast<std::ptrdiff_t>(a) * sz + static_cast<std::ptrdiff_t>(j) * sy + static_cast<std::ptrdiff_t>(i)],
                              tb[static_cast<std::ptrdiff_t>(zr.count - 1 - a) * sz + static_cast<std::ptrdiff_t>(j) * sy + static_cast<std::ptrdiff_t>(i)]);
            }
            for (std::size_t k = 0; k < zr.count; ++k) {
              double* kb = tb + static_cast<std::ptrdiff_t>(k) * sz;
              if (yr.reversed) {
                for (std::size_t a = 0; a < yr.count / 2; ++a)
                  std::swap_ranges(kb + static_cast<std::ptrdiff_t>(a) * sy,
                                   kb + static_cast<std::ptrdiff_t>(a) * sy + static_cast<std::ptrdiff_t>(xr.count),
                                   kb + static_cast<std::ptrdiff_t>(yr.count - 1 - a) * sy);
              }
              if (xr.reversed) {
                for (std::size_t j = 0; j < yr.count; ++j) {
                  double* row = kb + static_cast<std::ptrdiff_t>(j) * sy;
                  std::reverse(row, row + static_cast<std::ptrdiff_t>(xr.count));
                }
              }
            }
          }
        }
      }
    }
  }
  return {};
}

Expected<GridAxisAngles> grid_axis_angles(const NetcdfFile& file, const HorizontalLayout& layout,
                                          const HorizontalSelection& selection) {
  GridAxisAngles angles;
  const std::size_t nx = selection.grid.nx, ny = selection.grid.ny, n = nx * ny;
  angles.x_rad.assign(n, 0.0);
  angles.y_rad.assign(n, kPi / 2);
  const auto xs = source_indices(selection.x);
  const auto ys = source_indices(selection.y);

  // 1. An explicit angle variable (ROMS `angle`: angle between the XI axis and EAST, radians).
  for (const auto& v : file.variables()) {
    const std::string sn = to_lower(v.text("standard_name"));
    const bool named = to_lower(v.name) == "angle" || sn == "angle_of_rotation_from_east_to_x";
    if (!named || v.dim_ids.size() != 2) continue;
    const bool yx = v.dim_ids[0] == layout.y_dim && v.dim_ids[1] == layout.x_dim;
    if (!yx) continue;
    auto values = file.read_all_raw(v);
    if (!values) return Unexpected(values.error());
    make_decoder(v).decode_in_place(values->data(), values->size());
    const std::string units = to_lower(trim(v.text("units")));
    double factor = 1.0;
    if (units.rfind("degree", 0) == 0) {
      factor = kDegToRad;
    } else if (!units.empty() && units != "radians" && units != "radian" && units != "rad") {
      return fail(ErrorCode::unsupported_units, "angle units '" + units + "' (expected radians or degrees)",
                  file.path(), v.name + ":units");
    }
    for (std::size_t j = 0; j < ny; ++j) {
      for (std::size_t i = 0; i < nx; ++i) {
        const double a = (*values)[ys[j] * layout.nx + xs[i]] * factor;
        if (!std::isfinite(a)) {
          return fail(ErrorCode::invalid_data, "grid angle is missing at node (" + index_text(ys[j]) + ", " +
                                                   index_text(xs[i]) + ")",
                      file.path(), v.name);
        }
        angles.x_rad[j * nx + i] = a;
        angles.y_rad[j * nx + i] = a + kPi / 2;
      }
    }
    angles.how = "rotated by the grid angle variable '" + v.name + "'" +
                 (units.empty() ? std::string(" (no units: assumed radians)") : std::string());
    return angles;
  }

  if (!layout.two_dimensional) {
    angles.how = "x/y components on a plain longitude/latitude grid without an angle variable: x taken as east, y as north";
    return angles;
  }

  // 2. The grid mapping through PROJ, when it agrees with the grid's node spacing.
  std::string projection_problem;
  if (!layout.proj_definition.empty()) {
    auto projection = Projection::make(layout.proj_definition);
    if (!projection) {
      projection_problem = "PROJ cannot use '" + layout.proj_definition + "'";
    } else {
      bool ok = true;
      // Consistency: projected spacing of neighbouring nodes against the x/y coordinate spacing.
      double worst_relative = 0.0, offset_x = 0.0, offset_y = 0.0;
      if (layout.projected && layout.nx > 1 && layout.ny > 1) {
        const std::size_t j = layout.ny / 2, i = layout.nx / 2;
        double x0, y0, x1, y1, x2, y2;
        ok = projection->forward(layout.lon2d[j * layout.nx + i], layout.lat2d[j * layout.nx + i], x0, y0) &&
             projection->forward(layout.lon2d[j * layout.nx + i + 1 - (i + 1 == layout.nx ? 2 : 0)],
                                 layout.lat2d[j * layout.nx + i + 1 - (i + 1 == layout.nx ? 2 : 0)], x1, y1) &&
             projection->forward(layout.lon2d[(j + 1 - (j + 1 == layout.ny ? 2 : 0)) * layout.nx + i],
                                 layout.lat2d[(j + 1 - (j + 1 == layout.ny ? 2 : 0)) * layout.nx + i], x2, y2);
        if (ok) {
          const double dx_file = layout.x_values[1] - layout.x_values[0];
          const double dy_file = layout.y_values[1] - layout.y_values[0];
          const double sign_i = i + 1 == layout.nx ? -1.0 : 1.0, sign_j = j + 1 == layout.ny ? -1.0 : 1.0;
          worst_relative = std::max({std::fabs(sign_i * (x1 - x0) - dx_file) / std::fabs(dx_file),
                                     std::fabs(sign_i * (y1 - y0)) / std::fabs(dx_file),
                                     std::fabs(sign_j * (y2 - y0) - dy_file) / std::fabs(dy_file),
                                     std::fabs(sign_j * (x2 - x0)) / std::fabs(dy_file)});
          offset_x = x0 - layout.x_values[i];
          offset_y = y0 - layout.y_values[j];
        }
        if (ok && worst_relative > 0.02) {
          ok = false;
          projection_problem = "the grid mapping does not match the node spacing of " + layout.x_name + "/" +
                               layout.y_name + " (relative mismatch " + number_text(worst_relative) + ")";
        }
      }
      if (ok) {
        for (std::size_t j = 0; j < ny && ok; ++j) {
          for (std::size_t i = 0; i < nx && ok; ++i) {
            const double lon = layout.lon2d[ys[j] * layout.nx + xs[i]];
            const double lat = layout.lat2d[ys[j] * layout.nx + xs[i]];
            // Direction of geographic east in projected coordinates; the projection is conformal, so
            // its x axis lies at minus that angle from east and its y axis a quarter turn further.
            constexpr double step_deg = 1e-4;
            double xa, ya, xb, yb;
            ok = projection->forward(lon - step_deg, lat, xa, ya) && projection->forward(lon + step_deg, lat, xb, yb);
            if (!ok) break;
            const double east_in_grid = std::atan2(yb - ya, xb - xa);
            angles.x_rad[j * nx + i] = -east_in_grid;
            angles.y_rad[j * nx + i] = -east_in_grid + kPi / 2;
          }
        }
        if (ok) {
          angles.how = "rotated with the grid mapping (PROJ '" + layout.proj_definition + "')";
          if (layout.projected && std::hypot(offset_x, offset_y) > 1e-3 * std::fabs(layout.x_values[1] - layout.x_values[0])) {
            angles.how += "; note: " + layout.x_name + "/" + layout.y_name + " differ from the projected 2-D " +
                          "longitude/latitude by (" + number_text(std::round(offset_x)) + ", " +
                          number_text(std::round(offset_y)) + ") m at the grid centre; the 2-D longitude/latitude "
                          "were used as node positions";
          }
          return angles;
        }
        if (projection_problem.empty()) projection_problem = "PROJ could not project a grid node";
      }
    }
  }

  // 3. Finite differences of the 2-D lon/lat along the file's x and y directions.
  auto node = [&](std::size_t j, std::size_t i) { return ys[j] * layout.nx + xs[i]; };
  auto direction = [&](std::size_t a, std::size_t b) {
    const double lat_mid = 0.5 * (layout.lat2d[a] + layout.lat2d[b]) * kDegToRad;
    const double de = wrap_degrees(layout.lon2d[b] - layout.lon2d[a]) * std::cos(lat_mid);
    const double dn = layout.lat2d[b] - layout.lat2d[a];
    return std::atan2(dn, de);
  };
  const bool x_rev = !selection.x.runs.empty() && selection.x.runs[0].reversed;
  const bool y_rev = !selection.y.runs.empty() && selection.y.runs[0].reversed;
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      double ax = 0.0, ay = kPi / 2;
      if (nx > 1) {
        const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == nx ? i : i + 1;
        ax = direction(node(j, a), node(j, b)) + (x_rev ? kPi : 0.0);
      }
      if (ny > 1) {
        const std::size_t a = j == 0 ? 0 : j - 1, b = j + 1 == ny ? j : j + 1;
        ay = direction(node(a, i), node(b, i)) + (y_rev ? kPi : 0.0);
      }
      if (nx <= 1) ax = ay - kPi / 2;
      if (ny <= 1) ay = ax + kPi / 2;
      angles.x_rad[j * nx + i] = ax;
      angles.y_rad[j * nx + i] = ay;
    }
  }
  angles.how = "rotated by grid-axis directions from finite differences of the 2-D longitude/latitude" +
               (projection_problem.empty() ? std::string() : " (" + projection_problem + ")");
  return angles;
}

}  // namespace auvplan::io::detail
