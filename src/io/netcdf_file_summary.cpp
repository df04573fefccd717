#include "auvplan/io/netcdf_file_summary.hpp"

#include <netcdf.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "auvplan/io/netcdf_reader.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "io/cf_conventions.hpp"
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
    } else {
      s.problems.push_back("bathymetry: " + bathy.error().describe());
    }
  }
  return s;
}

std::string NetcdfFileSummary::to_text() const {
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
