#include "auvplan/io/bathymetry_value_summary.hpp"

#include "io/report_text.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/io/medslik_bathymetry.hpp"

namespace auvplan {

namespace {

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

std::string percent(std::size_t part, std::size_t whole) { return io::detail::percent_text(part, whole); }

}  // namespace

double BathymetryValueSummary::land_share() const noexcept {
  return nodes == 0 ? 0.0 : static_cast<double>(missing + at_or_above_sea_level) / static_cast<double>(nodes);
}

std::string BathymetryValueSummary::to_text() const {
  const FpEnvironmentGuard guard;  // decimal output rounds in the current mode (see netcdf_file_summary.cpp)
  std::ostringstream o;
  if (min_elevation_m) {
    o << "elevation " << number_text(*min_elevation_m) << " .. " << number_text(*max_elevation_m)
      << " m (positive up)";
  } else {
    o << "no elevation values";
  }
  o << "; land " << percent(missing + at_or_above_sea_level, nodes) << " of " << nodes << " nodes (elevation >= 0: "
    << percent(at_or_above_sea_level, nodes) << ", missing: " << percent(missing, nodes) << ")";
  return o.str();
}

BathymetryValueSummary summarise_bathymetry_values(const GeoBathymetry& bathymetry) {
  BathymetryValueSummary s;
  s.nodes = bathymetry.elevation_m.size();
  for (double e : bathymetry.elevation_m) {
    if (std::isnan(e)) {
      ++s.missing;
      continue;
    }
    if (e >= 0.0) ++s.at_or_above_sea_level;
    s.min_elevation_m = s.min_elevation_m ? std::min(*s.min_elevation_m, e) : e;
    s.max_elevation_m = s.max_elevation_m ? std::max(*s.max_elevation_m, e) : e;
  }
  return s;
}

Expected<std::string> describe_medslik_bathymetry_file(const std::string& path) {
  const FpEnvironmentGuard guard;
  auto b = read_medslik_bathymetry(path);
  if (!b) return Unexpected(b.error());
  const GeoHorizontalGrid& g = b->grid;
  std::ostringstream o;
  o << path << " (MEDSLIK-II dtm.bath, ASCII)\n";
  o << "  " << b->provenance.variable << "\n";
  o << "grid: " << g.nx << " x " << g.ny << " nodes, lon " << number_text(g.lon_deg.front()) << " .. "
    << number_text(g.lon_deg.back()) << " deg (step " << number_text((g.lon_deg.back() - g.lon_deg.front()) / static_cast<double>(g.nx - 1))
    << "), lat " << number_text(g.lat_deg.front()) << " .. " << number_text(g.lat_deg.back()) << " deg (step "
    << number_text((g.lat_deg.back() - g.lat_deg.front()) / static_cast<double>(g.ny - 1)) << ")\n";
  o << "region: lon " << number_text(g.lon_deg.front()) << " .. " << number_text(g.lon_deg.back()) << " deg, lat "
    << number_text(g.lat_deg.front()) << " .. " << number_text(g.lat_deg.back()) << " deg\n";
  o << "bathymetry values: " << summarise_bathymetry_values(*b).to_text() << "\n";
  o << "auvplan would read:\n";
  o << "  currents: none\n";
  o << "  bathymetry: the depth grid (bathymetry.format medslik_bath, detected from the content)\n";
  for (const auto& a : b->provenance.assumptions) o << "  assumption: bathymetry: " << a << "\n";
  return o.str();
}

}  // namespace auvplan
