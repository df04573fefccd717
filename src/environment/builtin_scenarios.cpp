// The built-in scenarios: the paper's Map 1 and Map 2 settings (docs/design/algorithms.md#sec-8-1) on
// synthetic, analytic, deterministic fields. Every formula and constant is documented in
// docs/scenarios.md ("Built-in maps"); keep the two in step.
#include "auvplan/environment/builtin_scenarios.hpp"

#include <array>
#include <cmath>

#include "auvplan/environment/local_frame.hpp"
#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan {

namespace {

// A seabed feature: elevation added as (peak_m + D(centre)) * exp(-rho^4), rho the normalised
// elliptical distance; the super-Gaussian has a flat top, so the feature reaches about peak_m.
struct Feature {
  double xi, eta;    // centre, normalised region coordinates
  double a, b;       // semi-axes along xi and eta (normalised)
  double peak_m;     // elevation of the top (positive: an island)
};

struct HazardPlacement {
  const char* name;
  double xi, eta, depth_m;
};

struct MapDefinition {
  const char* name;
  const char* description;
  GeoBox box;
  GeoPoint start, end;
  // Base depth D(xi, eta) parameters (see base_depth_m).
  int base_kind;
  std::array<Feature, 4> features;
  // Currents: an anticyclonic (clockwise) gyre and a straight jet (the fast corridor).
  double gyre_xi, gyre_eta, gyre_l, gyre_speed_mps;
  double jet_x0, jet_y0, jet_x1, jet_y1, jet_width, jet_speed_mps;
  std::array<HazardPlacement, 5> hazards;
};

double smooth_step(double t) { return 0.5 * (1.0 + std::tanh(t)); }

// Map 1 (Celebes-like): a shelf of 150-300 m in the south-west corner, a slope along
// r = |(xi, eta)| / sqrt(2) = 0.32 (width 0.07), an abyssal plain of about 4500 m to the north-east.
// Map 2 (south of Crete): the Libyan shelf of 150 m for eta < 0.15, a deep basin of about 3000 m,
// shoaling to about 1400 m north of Crete (eta > 0.85).
double base_depth_m(int kind, double xi, double eta) {
  if (kind == 1) {
    const double r = std::sqrt(xi * xi + eta * eta) / std::sqrt(2.0);
    return 150.0 + 300.0 * r + 4050.0 * smooth_step((r - 0.32) / 0.07);
  }
  return 150.0 + 2850.0 * smooth_step((eta - 0.15) / 0.05) * (1.0 - 0.55 * smooth_step((eta - 0.85) / 0.04));
}

const MapDefinition kMap1{
    "paper-map1",
    "Paper Map 1 setting (1-5 N, 123-127 E): synthetic shelf, slope, 3 seamounts, an island; gyre + jet + "
    "seabed counter-current; 5 hazards",
    {123.0, 127.0, 1.0, 5.0},
    {123.25, 1.25, 50.0},
    {126.11, 3.91, 100.0},
    1,
    {{{0.42, 0.40, 0.05, 0.05, -250.0},     // seamount on the straight route
      {0.62, 0.62, 0.04, 0.04, -600.0},
      {0.70, 0.30, 0.06, 0.06, -1200.0},
      {0.28, 0.55, 0.05, 0.05, 300.0}}},    // island
    0.55, 0.45, 0.18, 0.35,
    0.30, 0.18, 0.85, 0.70, 0.04, 0.45,
    {{{"H1", 0.277, 0.262, 100.0},          // on the straight route
      {"H2", 0.630, 0.490, 150.0},          // on the jet
      {"H3", 0.550, 0.620, 80.0},           // north of the route (detours meet it)
      {"H4", 0.150, 0.400, 60.0},
      {"H5", 0.500, 0.220, 200.0}}},
};

const MapDefinition kMap2{
    "paper-map2",
    "Paper Map 2 setting (32-36 N, 23-27 E): synthetic Libyan shelf, deep basin, Crete-like island grazing the "
    "straight route, 3 seamounts; gyre + jet + seabed counter-current; 5 hazards",
    {23.0, 27.0, 32.0, 36.0},
    {23.25, 35.7, 50.0},
    {25.85, 32.92, 100.0},
    2,
    {{{0.47, 0.82, 0.36, 0.05, 1500.0},     // Crete-like island; its west tip grazes the straight route
      {0.3875, 0.5775, 0.05, 0.05, -300.0}, // seamount on the straight route
      {0.55, 0.40, 0.05, 0.05, -900.0},
      {0.25, 0.35, 0.06, 0.06, -1500.0}}},
    0.55, 0.50, 0.15, 0.30,
    0.30, 0.72, 0.80, 0.28, 0.04, 0.45,
    {{{"H1", 0.2575, 0.7165, 100.0},        // on the straight route, at the head of the jet
      {"H2", 0.575, 0.478, 150.0},          // on the jet
      {"H3", 0.420, 0.330, 120.0},          // west of the route's last third
      {"H4", 0.700, 0.620, 80.0},
      {"H5", 0.150, 0.450, 200.0}}},
};

const MapDefinition* find_map(std::string_view name) {
  if (name == kMap1.name) return &kMap1;
  if (name == kMap2.name) return &kMap2;
  return nullptr;
}

double feature_weight(const Feature& f, double xi, double eta) {
  const double u = (xi - f.xi) / f.a;
  const double v = (eta - f.eta) / f.b;
  const double rho2 = u * u + v * v;
  return std::exp(-rho2 * rho2);
}

}  // namespace

const std::vector<double>& builtin_depth_levels_m() {
  static const std::vector<double> levels{0,   10,  20,  30,  50,  75,  100,  125,  150,  200,  250,  300,
                                          400, 500, 600, 700, 800, 900, 1000, 1100, 1200, 1300, 1400, 1500};
  return levels;
}

double synthetic_seabed_elevation_m(std::string_view field, double xi, double eta) {
  const FpEnvironmentGuard guard;
  const MapDefinition* map = find_map(field);
  if (map == nullptr) return std::nan("");
  double elevation = -base_depth_m(map->base_kind, xi, eta);
  for (const Feature& f : map->features) {
    elevation += (f.peak_m + base_depth_m(map->base_kind, f.xi, f.eta)) * feature_weight(f, xi, eta);
  }
  return elevation;
}

SyntheticCurrent synthetic_current(std::string_view field, double xi, double eta, double depth_m,
                                   double seabed_elevation_m) {
  const FpEnvironmentGuard guard;
  const MapDefinition* map = find_map(field);
  if (map == nullptr) return {};
  // Surface field: gyre (clockwise, peak speed gyre_speed at distance gyre_l from its centre) plus
  // jet (Gaussian cross profile of width jet_width about the line P0 -> P1, flowing towards P1).
  const double dx = xi - map->gyre_xi;
  const double dy = eta - map->gyre_eta;
  const double l = map->gyre_l;
  const double g = map->gyre_speed_mps * std::sqrt(std::exp(1.0)) * std::exp(-(dx * dx + dy * dy) / (2.0 * l * l)) / l;
  double u = g * dy;
  double v = -g * dx;
  const double jx = map->jet_x1 - map->jet_x0;
  const double jy = map->jet_y1 - map->jet_y0;
  const double jl = std::sqrt(jx * jx + jy * jy);
  const double cross = ((xi - map->jet_x0) * jy - (eta - map->jet_y0) * jx) / jl;
  const double jet = map->jet_speed_mps * std::exp(-cross * cross / (2.0 * map->jet_width * map->jet_width));
  u += jet * jx / jl;
  v += jet * jy / jl;
  // Layering: shear by depth (e-folding 300 m) and a counter-current of half the surface speed at
  // the seabed, fading with the height above it (e-folding 150 m).
  const double height_above_seabed_m = std::max(0.0, -seabed_elevation_m - depth_m);
  const double profile = std::exp(-depth_m / 300.0) - 0.5 * std::exp(-height_above_seabed_m / 150.0);
  u *= profile;
  v *= profile;
  // Cap at 0.8 m/s so that, with phi = 0.05, every cell stays passable at V = 0.9 m/s.
  const double speed = std::sqrt(u * u + v * v);
  if (speed > 0.8) {
    u *= 0.8 / speed;
    v *= 0.8 / speed;
  }
  return {u, v};
}

std::vector<BuiltinScenarioInfo> list_builtin_scenarios() {
  return {
      {kMap1.name, kMap1.description},
      {kMap2.name, kMap2.description},
      {"paper-map1-mosboa", "paper-map1 with the uncertainty off (MOSBOA baseline: phi = theta = 0, hazard radius 0)"},
      {"paper-map2-mosboa", "paper-map2 with the uncertainty off (MOSBOA baseline: phi = theta = 0, hazard radius 0)"},
  };
}

Expected<Scenario> builtin_scenario(std::string_view name) {
  const FpEnvironmentGuard guard;
  std::string_view base = name;
  bool mosboa = false;
  constexpr std::string_view suffix = "-mosboa";
  if (base.size() > suffix.size() && base.substr(base.size() - suffix.size()) == suffix) {
    base = base.substr(0, base.size() - suffix.size());
    mosboa = true;
  }
  const MapDefinition* map = find_map(base);
  if (map == nullptr) {
    std::string known;
    for (const BuiltinScenarioInfo& info : list_builtin_scenarios()) known += (known.empty() ? "" : ", ") + info.name;
    return fail(ErrorCode::invalid_argument, "unknown built-in scenario; expected one of " + known,
                "builtin_scenario", std::string(name));
  }
  Scenario sc;
  sc.name = std::string(name);
  sc.description = map->description;
  sc.source = "builtin:" + std::string(name);
  sc.region = map->box;
  sc.depth_min_m = 0.0;
  sc.depth_max_m = 1500.0;
  sc.start = map->start;
  sc.end = map->end;
  sc.auv_speed_mps = 0.9;
  sc.uncertainty = {true, 0.05, 10.0, 5000.0};
  sc.currents.kind = CurrentSourceKind::builtin;
  sc.currents.builtin = map->name;
  sc.currents.nx = 40;
  sc.currents.ny = 40;
  sc.bathymetry.kind = BathymetrySourceKind::builtin;
  sc.bathymetry.builtin = map->name;
  sc.bathymetry.nx = 41;
  sc.bathymetry.ny = 41;
  // Hazards are placed in normalised coordinates of the local region box; convert them back to
  // geographic positions through the same frame build_environment uses.
  auto frame = LocalFrame::create(0.5 * (map->box.lon_min_deg + map->box.lon_max_deg),
                                  0.5 * (map->box.lat_min_deg + map->box.lat_max_deg));
  if (!frame) return Unexpected(frame.error());
  const RegionBox region = frame->inner_region(map->box, 0.0, 1500.0);
  for (const HazardPlacement& h : map->hazards) {
    const Vec3 local{region.min_x_m + h.xi * (region.max_x_m - region.min_x_m),
                     region.min_y_m + h.eta * (region.max_y_m - region.min_y_m), -h.depth_m};
    const GeoPoint geo = frame->to_geographic(local);
    sc.hazards.push_back({h.name, geo.lon_deg, geo.lat_deg, h.depth_m, std::nullopt, 2000.0, 20000.0});
  }
  if (mosboa) sc = without_uncertainty(std::move(sc));
  sc.name = std::string(name);
  return sc;
}

}  // namespace auvplan
