#include "auvplan/io/netcdf_file_summary.hpp"

#include "io/report_text.hpp"

#include <netcdf.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "auvplan/io/netcdf_reader.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "io/cf_conventions.hpp"
#include "io/grid_layout.hpp"
#include "io/netcdf_file.hpp"
#include "io/readers_internal.hpp"
#include "io/variable_choice.hpp"

namespace auvplan {

namespace {

std::string type_name(int type) {
  switch (type) {
    case NC_BYTE: return "byte";
    case NC_CHAR: return "char";
    case NC_SHORT: return "short";
    case NC_INT: return "int";
    case NC_FLOAT: return "float";
    case NC_DOUBLE: return "double";
    case NC_UBYTE: return "ubyte";
    case NC_USHORT: return "ushort";
    case NC_UINT: return "uint";
    case NC_INT64: return "int64";
    case NC_UINT64: return "uint64";
    case NC_STRING: return "string";
    default: return "type " + std::to_string(type);
  }
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

void grid_range(const GeoHorizontalGrid& g, NetcdfFileSummary& s) {
  if (g.lon_deg.empty() || g.lat_deg.empty()) return;
  s.min_lon_deg = *std::min_element(g.lon_deg.begin(), g.lon_deg.end());
  s.max_lon_deg = *std::max_element(g.lon_deg.begin(), g.lon_deg.end());
  s.min_lat_deg = *std::min_element(g.lat_deg.begin(), g.lat_deg.end());
  s.max_lat_deg = *std::max_element(g.lat_deg.begin(), g.lat_deg.end());
}

std::string percent(std::size_t part, std::size_t whole) { return io::detail::percent_text(part, whole); }

// Labels of the depth levels of `var`'s vertical axis ("10 m"), or empty when it has none of
// length > 1; `position` is that axis's place among var's dimensions.
std::vector<std::string> level_labels(const io::detail::NetcdfFile& file, const io::detail::NcVariable& var,
                                      std::size_t& position) {
  auto axes = io::detail::map_variable_axes(file, var);
  if (!axes || axes->z_dim < 0 || file.dimension(axes->z_dim).length < 2) return {};
  const auto at = std::find(var.dim_ids.begin(), var.dim_ids.end(), axes->z_dim);
  position = static_cast<std::size_t>(at - var.dim_ids.begin());
  const std::size_t n = file.dimension(axes->z_dim).length;
  std::vector<std::string> labels(n);
  std::vector<double> depths;
  if (axes->z_coord != nullptr) {
    if (auto read = io::detail::read_coordinate(file, *axes->z_coord); read && read->size() == n) depths = *read;
  }
  const std::string units = axes->z_coord != nullptr ? io::detail::trim(axes->z_coord->text("units")) : "";
  for (std::size_t k = 0; k < n; ++k) {
    // Without units the readers assume metres (and say so among the assumptions).
    labels[k] = depths.empty() ? "level " + std::to_string(k) : num(depths[k]) + " " + (units.empty() ? "m" : units);
  }
  return labels;
}

// Reads the variable one slab of its first dimension at a time, so that memory stays at one slab.
Expected<NetcdfValueStatistics> value_statistics(const io::detail::NetcdfFile& file, const io::detail::NcVariable& var) {
  NetcdfValueStatistics st;
  const std::vector<std::size_t> shape = file.shape(var);
  std::size_t level_position = 0;
  const std::vector<std::string> labels = level_labels(file, var, level_position);
  std::vector<std::size_t> level_values(labels.size(), 0), level_missing(labels.size(), 0);
  std::size_t level_stride = 1;
  for (std::size_t d = level_position + 1; d < shape.size(); ++d) level_stride *= shape[d];
  const std::size_t slabs = shape.empty() ? 1 : shape[0];
  std::size_t slab_size = 1;
  for (std::size_t d = 1; d < shape.size(); ++d) slab_size *= shape[d];
  if (slabs == 0 || slab_size == 0) return st;
  const io::detail::ValueDecoder decoder = io::detail::make_decoder(var);
  std::vector<double> values(slab_size);
  for (std::size_t slab = 0; slab < slabs; ++slab) {
    std::vector<std::size_t> start(shape.size(), 0), count = shape;
    if (!shape.empty()) {
      start[0] = slab;
      count[0] = 1;
    }
    auto ok = file.read_raw(var, start, count, values.data());
    if (!ok) return Unexpected(ok.error());
    decoder.decode_in_place(values.data(), values.size());
    for (std::size_t e = 0; e < slab_size; ++e) {
      const double v = values[e];
      const bool missing = !std::isfinite(v);
      ++st.values;
      if (missing) {
        ++st.missing;
      } else {
        st.min = st.min ? std::min(*st.min, v) : v;
        st.max = st.max ? std::max(*st.max, v) : v;
      }
      if (!labels.empty()) {
        const std::size_t flat = slab * slab_size + e;
        const std::size_t k = (flat / level_stride) % labels.size();
        ++level_values[k];
        if (missing) ++level_missing[k];
      }
    }
  }
  for (std::size_t k = 0; k < labels.size(); ++k) st.levels.push_back({labels[k], level_values[k], level_missing[k]});
  return st;
}

}  // namespace

Expected<NetcdfFileSummary> describe_netcdf_file(const std::string& path) {
  const FpEnvironmentGuard guard;
  auto opened = io::detail::NetcdfFile::open(path);
  if (!opened) return Unexpected(opened.error());
  const io::detail::NetcdfFile& file = *opened;
  NetcdfFileSummary s;
  s.path = path;
  s.format = file.format_name();
  for (const auto& d : file.dimensions()) s.dimensions.push_back({d.name, d.length, d.unlimited});
  for (const auto& a : file.global_attributes()) {
    static const char* keep[] = {"title", "source", "institution", "Conventions", "history", "comment", "references"};
    if (std::find(std::begin(keep), std::end(keep), a.name) == std::end(keep)) continue;
    std::string value = a.text;
    if (value.size() > 160) value = value.substr(0, 157) + "...";
    for (char& c : value) {
      if (c == '\n') c = ' ';
    }
    s.global_attributes.push_back(a.name + " = " + value);
  }
  for (const auto& v : file.variables()) {
    NetcdfVariableSummary vs;
    vs.name = v.name;
    vs.type = type_name(v.type);
    vs.dimensions = file.dimension_names(v);
    vs.standard_name = v.text("standard_name");
    vs.long_name = v.text("long_name");
    vs.units = v.text("units");
    vs.fill_value = v.number("_FillValue");
    vs.missing_value = v.number("missing_value");
    const io::detail::ValueDecoder dec = io::detail::make_decoder(v);
    vs.packed = dec.packed;
    vs.scale_factor = dec.scale_factor;
    vs.add_offset = dec.add_offset;
    const bool coordinate = (v.dim_ids.size() == 1 && file.dimension(v.dim_ids[0]).name == v.name) ||
                            (v.dim_ids.size() == 2 && (io::detail::to_lower(v.text("standard_name")) == "longitude" ||
                                                       io::detail::to_lower(v.text("standard_name")) == "latitude"));
    if (coordinate) {
      std::string reason;
      const auto role = io::detail::classify_coordinate(v, &reason);
      vs.axis_role = io::detail::axis_role_name(role);
      vs.axis_reason = reason;
      if (role == io::detail::AxisRole::time) {
        auto units = io::detail::parse_time_units(v.text("units"), v.text("calendar"), path, v.name);
        auto times = io::detail::read_coordinate(file, v);
        if (units && times && !times->empty()) {
          const auto [lo, hi] = std::minmax_element(times->begin(), times->end());
          vs.first_time_s = *lo * units->seconds_per_unit + units->epoch_offset_s;
          vs.last_time_s = *hi * units->seconds_per_unit + units->epoch_offset_s;
        }
      }
    } else if (v.type == NC_CHAR || v.type == NC_STRING || v.dim_ids.empty()) {
      vs.values_note = v.dim_ids.empty() ? "a scalar (not scanned)" : "text (not scanned)";
    } else {
      std::size_t count = 1;
      for (std::size_t n : file.shape(v)) count = n != 0 && count > kMaxInspectedValues / n ? kMaxInspectedValues + 1 : count * n;
      if (count > kMaxInspectedValues) {
        vs.values_note = "more than " + std::to_string(kMaxInspectedValues) + " values (not scanned)";
      } else if (auto st = value_statistics(file, v)) {
        vs.values = std::move(*st);
      } else {
        vs.values_note = "values unreadable: " + st.error().message;
      }
    }
    s.variables.push_back(std::move(vs));
  }

  // How the readers would take it: run them and report what they chose or why they refuse.
  auto current_choice = io::detail::choose_current_variables(file, "", "");
  if (current_choice) {
    CurrentSource spec;
    spec.paths = {path};
    auto currents = io::detail::read_currents_impl(spec, false);
    if (currents) {
      s.current_variables = current_choice->east->name + ", " + current_choice->north->name;
      s.current_reason = current_choice->reason + (current_choice->grid_relative ? " (grid-relative: rotated to east/north)" : "");
      grid_range(currents->grid, s);
      s.time_count = currents->time_s.size();
      if (!currents->time_s.empty()) {
        s.first_time_s = currents->time_s.front();
        s.last_time_s = currents->time_s.back();
      }
      s.depths_m = currents->depth_m;
      for (const auto& a : currents->provenance.assumptions) s.assumptions.push_back("currents: " + a);
    } else {
      s.problems.push_back("currents: " + currents.error().describe());
    }
  }
  auto bathy_choice = io::detail::choose_bathymetry_variable(file, "");
  if (bathy_choice) {
    BathymetrySource spec;
    spec.path = path;
    spec.variable = bathy_choice->variable->name;
    auto bathy = io::detail::read_bathymetry_impl(spec, false);
    if (bathy) {
      s.bathymetry_variable = bathy_choice->variable->name;
      s.bathymetry_reason = bathy_choice->reason;
      if (!s.min_lon_deg) grid_range(bathy->grid, s);
      for (const auto& a : bathy->provenance.assumptions) s.assumptions.push_back("bathymetry: " + a);
      // The elevation as the planner gets it (sign rule, land mask applied), when not too large.
      if (bathy->grid.nx * bathy->grid.ny <= kMaxInspectedValues) {
        if (auto values = io::detail::read_bathymetry_impl(spec, true)) {
          s.bathymetry_values = summarise_bathymetry_values(*values);
        } else {
          s.problems.push_back("bathymetry values: " + values.error().describe());
        }
      }
    } else {
      s.problems.push_back("bathymetry: " + bathy.error().describe());
    }
  }
  return s;
}

std::string NetcdfFileSummary::to_text() const {
  // The streams round decimals in the current rounding mode: a caller in FE_UPWARD printed other
  // ranges (the hostile-FP run). The text is the kernel's environment's.
  const FpEnvironmentGuard guard;
  std::ostringstream o;
  o << path << " (" << format << ")\n";
  for (const auto& g : global_attributes) o << "  " << g << "\n";
  o << "dimensions:\n";
  for (const auto& d : dimensions) o << "  " << d.name << " = " << d.length << (d.unlimited ? " (unlimited)" : "") << "\n";
  o << "variables:\n";
  for (const auto& v : variables) {
    o << "  " << v.type << " " << v.name << "(";
    for (std::size_t i = 0; i < v.dimensions.size(); ++i) o << (i ? ", " : "") << v.dimensions[i];
    o << ")";
    if (!v.units.empty()) o << " [" << v.units << "]";
    if (!v.standard_name.empty()) o << " standard_name=" << v.standard_name;
    if (v.packed) o << " packed: scale_factor=" << num(v.scale_factor) << " add_offset=" << num(v.add_offset);
    if (v.fill_value) o << " _FillValue=" << num(*v.fill_value);
    if (v.missing_value) o << " missing_value=" << num(*v.missing_value);
    if (!v.axis_role.empty()) o << "\n      axis: " << v.axis_role << " (" << v.axis_reason << ")";
    if (v.first_time_s) {
      o << "\n      time span (UTC): " << io::detail::iso8601_utc(*v.first_time_s) << " .. "
        << io::detail::iso8601_utc(*v.last_time_s);
    }
    if (v.values) {
      const NetcdfValueStatistics& st = *v.values;
      o << "\n      valid values: ";
      if (st.min) {
        o << num(*st.min) << " .. " << num(*st.max) << (v.units.empty() ? "" : " " + v.units);
      } else {
        o << "none";
      }
      o << "; missing (fill, missing_value, out of valid range): " << percent(st.missing, st.values) << " of "
        << st.values;
      if (!st.levels.empty()) {
        o << "\n      missing per depth level:";
        for (std::size_t k = 0; k < st.levels.size(); ++k) {
          o << (k ? "," : "") << " " << st.levels[k].level << ": " << percent(st.levels[k].missing, st.levels[k].values);
        }
      }
    } else if (!v.values_note.empty()) {
      o << "\n      values: " << v.values_note;
    }
    o << "\n";
  }
  if (min_lon_deg) {
    o << "region: lon " << num(*min_lon_deg) << " .. " << num(*max_lon_deg) << " deg, lat " << num(*min_lat_deg)
      << " .. " << num(*max_lat_deg) << " deg\n";
  }
  if (first_time_s) {
    o << "time: " << time_count << " step(s), " << io::detail::iso8601_utc(*first_time_s) << " .. "
      << io::detail::iso8601_utc(*last_time_s) << "\n";
  }
  if (!depths_m.empty()) {
    o << "depths (m, positive down):";
    for (double d : depths_m) o << " " << num(d);
    o << "\n";
  }
  if (bathymetry_values) o << "bathymetry values: " << bathymetry_values->to_text() << "\n";
  o << "auvplan would read:\n";
  o << "  currents: " << (current_variables.empty() ? std::string("none") : current_variables + " (" + current_reason + ")")
    << "\n";
  o << "  bathymetry: "
    << (bathymetry_variable.empty() ? std::string("none") : bathymetry_variable + " (" + bathymetry_reason + ")") << "\n";
  for (const auto& a : assumptions) o << "  assumption: " << a << "\n";
  for (const auto& p : problems) o << "  problem: " << p << "\n";
  return o.str();
}

}  // namespace auvplan
