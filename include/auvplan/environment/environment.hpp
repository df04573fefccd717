// Environment: everything a plan is made against, immutable after construction and shared by all
// threads. Built from a scenario (file or built-in) by src/environment/.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/environment/current_grid.hpp"
#include "auvplan/geometry/height_field.hpp"
#include "auvplan/geometry/triangle_mesh.hpp"
#include "auvplan/geometry/vec3.hpp"

namespace auvplan {

// A hazard (paper Eq. 8-10): a source whose true position lies anywhere in the ball of
// `uncertainty_radius_m` about `centre`; danger is 1 within l_min_m, falls linearly to 0 at
// l_max_m.
struct Hazard {
  std::string name;
  Vec3 centre;                        // local frame, metres (z up)
  double uncertainty_radius_m = 0.0;  // r in the paper (5 km)
  double l_min_m = 2000.0;            // absolute danger distance
  double l_max_m = 20000.0;           // safety distance
};

// The planning box in the local frame: routes must stay inside it.
struct RegionBox {
  double min_x_m = 0.0, max_x_m = 0.0;
  double min_y_m = 0.0, max_y_m = 0.0;
  double min_z_m = 0.0, max_z_m = 0.0;  // z up: min_z_m is the deepest allowed level (negative)
};

// Geographic origin of the local frame (WGS84) and the frame's distortion bound over the region.
struct FrameInfo {
  double origin_lon_deg = 0.0;
  double origin_lat_deg = 0.0;
  std::string method;                 // e.g. "GeographicLib LocalCartesian" or a PROJ string
  double max_distance_distortion = 0; // relative error of local distances vs geodesic, over the region
};

// The times the current data cover, seconds since 1970-01-01T00:00:00Z (first and last snapshot
// of the files). A departure or an arrival outside them would rest on currents extrapolated past
// the data (docs/scenarios.md, "Time coverage").
struct DataTimeSpan {
  double first_s = 0.0;
  double last_s = 0.0;
};

struct Environment {
  std::string name;
  FrameInfo frame;
  RegionBox region;
  Vec3 start;                          // local frame
  Vec3 end;                            // local frame
  double auv_speed_mps = 0.9;          // water-relative speed V
  std::optional<HeightField> seabed;   // gridded bathymetry (the optimiser's fast path)
  // Triangle-mesh seabed or structures (survey TIN, wreck), local frame, z up; docs/scenarios.md
  // "Mesh seabeds and structures". Solid is every point whose upward vertical ray crosses the mesh
  // an odd number of times; the builder proves the mesh is a mod-2 cycle wherever a route can go
  // and that start and end are not in the solid, so a route that never touches the mesh never
  // enters it. The evaluator's clearance to it is the certified Euclidean distance.
  std::optional<TriangleMesh> seabed_mesh;
  CurrentGrid currents;
  // File currents with a time axis: the span of their times (also in the "index" mode, which keeps
  // one snapshot). Absent for built-in currents and files without a time axis (steady data).
  std::optional<DataTimeSpan> current_data_times;
  std::vector<Hazard> hazards;
};

// What every consumer of an environment (Evaluator::create, Certifier::create) requires of it:
// finite region bounds with min < max on every axis, start and end within the input domain
// (|x| <= 1e7 m), a finite AUV speed > 0, and hazards with a finite centre, radius >= 0 and
// 0 <= l_min_m <= l_max_m. The error names the field ("region", "hazards[2]", ...).
Expected<void> validate_environment(const Environment& environment);

}  // namespace auvplan
