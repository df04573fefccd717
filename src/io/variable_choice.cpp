#include "io/variable_choice.hpp"

#include <netcdf.h>

#include <array>
#include <string_view>

#include "io/cf_conventions.hpp"

namespace auvplan::io::detail {

namespace {

bool numeric(const NcVariable& v) { return v.type != NC_CHAR && v.type != NC_STRING; }

// The variable with this standard_name that has the most dimensions (4-D currents before 3-D
// surface or barotropic ones), first in file order among equals.
const NcVariable* by_standard_name(const NetcdfFile& file, std::string_view standard_name) {
  const NcVariable* best = nullptr;
  for (const auto& v : file.variables()) {
    if (!numeric(v) || v.dim_ids.size() < 2) continue;
    if (to_lower(trim(v.text("standard_name"))) != standard_name) continue;
    if (best == nullptr || v.dim_ids.size() > best->dim_ids.size()) best = &v;
  }
  return best;
}

}  // namespace

Expected<CurrentChoice> choose_current_variables(const NetcdfFile& file, const std::string& east_name,
                                                 const std::string& north_name) {
  CurrentChoice c;
  if (!east_name.empty() || !north_name.empty()) {
    if (east_name.empty() || north_name.empty()) {
      return fail(ErrorCode::invalid_argument, "give both current variable names or neither", file.path(),
                  east_name.empty() ? "east_variable" : "north_variable");
    }
    c.east = file.find_variable(east_name);
    if (c.east == nullptr) {
      return fail(ErrorCode::missing_variable, "no variable '" + east_name + "' (asked for as the eastward/x current)",
                  file.path(), east_name);
    }
    c.north = file.find_variable(north_name);
    if (c.north == nullptr) {
      return fail(ErrorCode::missing_variable, "no variable '" + north_name + "' (asked for as the northward/y current)",
                  file.path(), north_name);
    }
    const std::string sn = to_lower(c.east->text("standard_name"));
    c.grid_relative = sn == "sea_water_x_velocity" || sn == "x_sea_water_velocity";
    c.reason = "named by the caller";
    return c;
  }
  struct Pair {
    std::string_view east, north;
    bool grid;
  };
  static constexpr std::array<Pair, 4> pairs{{
      {"eastward_sea_water_velocity", "northward_sea_water_velocity", false},
      {"surface_eastward_sea_water_velocity", "surface_northward_sea_water_velocity", false},
      {"sea_water_x_velocity", "sea_water_y_velocity", true},
      {"x_sea_water_velocity", "y_sea_water_velocity", true},
  }};
  for (const Pair& p : pairs) {
    const NcVariable* e = by_standard_name(file, p.east);
    const NcVariable* n = by_standard_name(file, p.north);
    if (e != nullptr && n != nullptr) {
      c.east = e;
      c.north = n;
      c.grid_relative = p.grid;
      c.reason = "standard_name " + std::string(p.east) + " / " + std::string(p.north);
      return c;
    }
  }
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 3> names{{
      {"uo", "vo"}, {"water_u", "water_v"}, {"u_eastward", "v_northward"}}};
  for (const auto& [e, n] : names) {
    const NcVariable* ev = file.find_variable(std::string(e));
    const NcVariable* nv = file.find_variable(std::string(n));
    if (ev != nullptr && nv != nullptr && numeric(*ev) && numeric(*nv)) {
      c.east = ev;
      c.north = nv;
      c.reason = "conventional names " + std::string(e) + " / " + std::string(n) +
                 " (no current standard_name): taken as eastward / northward";
      return c;
    }
  }
  return fail(ErrorCode::missing_variable,
              "no current variables: expected standard_name eastward_/northward_sea_water_velocity or "
              "x_/y_sea_water_velocity, variables uo/vo, or explicit names",
              file.path(), "eastward_sea_water_velocity");
}

Expected<BathymetryChoice> choose_bathymetry_variable(const NetcdfFile& file, const std::string& name) {
  BathymetryChoice c;
  if (!name.empty()) {
    c.variable = file.find_variable(name);
    if (c.variable == nullptr) {
      return fail(ErrorCode::missing_variable, "no variable '" + name + "' (asked for as the bathymetry)", file.path(),
                  name);
    }
    c.reason = "named by the caller";
    return c;
  }
  static constexpr std::array<std::string_view, 13> standard_names{{
      "height_above_reference_ellipsoid", "height_above_mean_sea_level", "height_above_geoid",
      "sea_floor_depth_below_sea_surface", "sea_floor_depth_below_sea_level", "sea_floor_depth_below_geoid",
      "sea_floor_depth_below_mean_sea_level", "sea_floor_depth_below_reference_ellipsoid", "altitude",
      "surface_altitude", "bedrock_altitude", "sea_floor_depth", "height"}};
  for (std::string_view sn : standard_names) {
    for (const auto& v : file.variables()) {
      if (numeric(v) && v.dim_ids.size() >= 2 && to_lower(trim(v.text("standard_name"))) == sn) {
        c.variable = &v;
        c.reason = "standard_name " + std::string(sn);
        return c;
      }
    }
  }
  static constexpr std::array<std::string_view, 14> known{{"elevation", "z", "rose", "topo", "topography",
                                                            "bathymetry", "bathy", "depth", "height", "altitude",
                                                            "band1", "deptho", "dtm", "h"}};
  for (std::string_view n : known) {
    for (const auto& v : file.variables()) {
      if (numeric(v) && v.dim_ids.size() >= 2 && to_lower(v.name) == n) {
        c.variable = &v;
        c.reason = "conventional name '" + v.name + "'";
        return c;
      }
    }
  }
  return fail(ErrorCode::missing_variable,
              "no bathymetry variable: expected a height/sea-floor-depth standard_name, a variable named "
              "elevation, z, ROSE, topo, Band1, depth, ..., or an explicit name",
              file.path(), "elevation");
}

bool bathymetry_positive_up(const NcVariable& var, std::string& rule, bool& assumed) {
  assumed = false;
  const std::string positive = to_lower(trim(var.text("positive")));
  if (positive == "up" || positive == "down") {
    rule = "positive = \"" + positive + "\"";
    return positive == "up";
  }
  const std::string sn = to_lower(trim(var.text("standard_name")));
  if (!sn.empty()) {
    if (sn.find("depth") != std::string::npos) {
      rule = "standard_name " + sn + " is a depth (positive down)";
      return false;
    }
    if (sn.find("height") != std::string::npos || sn.find("altitude") != std::string::npos) {
      rule = "standard_name " + sn + " is a height (positive up)";
      return true;
    }
  }
  const std::string ln = to_lower(var.text("long_name"));
  for (const char* word : {"elevation", "relief", "topograph", "height", "altitude"}) {
    if (ln.find(word) != std::string::npos) {
      rule = "long_name mentions '" + std::string(word) + "' (positive up)";
      return true;
    }
  }
  if (ln.find("depth") != std::string::npos) {
    rule = "long_name mentions 'depth' (positive down)";
    return false;
  }
  const std::string name = to_lower(var.name);
  assumed = true;
  if (name == "depth" || name == "h" || name == "deptho" || name == "bathy_depth") {
    rule = "name '" + var.name + "' read as a depth (positive down): no positive, standard_name or long_name says";
    return false;
  }
  rule = "nothing says which way is up: assumed heights (positive up), the GMT/GEBCO/ETOPO convention";
  return true;
}

}  // namespace auvplan::io::detail
