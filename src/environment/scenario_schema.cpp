// The scenario JSON Schema, embedded so that installed binaries need no docs/ folder. The same text
// is docs/scenario.schema.json (a unit test checks they are equal).
#include "auvplan/environment/scenario.hpp"

namespace auvplan {

namespace {
constexpr const char* kSchemaText = R"auvplanschema(
{
  "$schema": "http://json-schema.org/draft-07/schema#",
  "$id": "https://auvplan.example/scenario.schema.json",
  "title": "auvplan scenario",
  "description": "A planning scenario: region, start and end, vehicle, uncertainty, hazards, and where the currents and the seabed come from. Geographic positions are WGS84 longitude/latitude in degrees; depths are metres, positive down. Relative file paths are resolved against the folder of the scenario file. Unknown fields are errors. See docs/scenarios.md.",
  "type": "object",
  "additionalProperties": false,
  "required": ["name", "region", "start", "end", "currents", "bathymetry"],
  "properties": {
    "$schema": {"type": "string", "description": "Optional reference to this schema, for editors. Ignored by auvplan."},
    "name": {"type": "string", "minLength": 1, "description": "Short name of the scenario (no unit)."},
    "description": {"type": "string", "description": "Free text, carried into the result's provenance."},
    "region": {
      "type": "object",
      "additionalProperties": false,
      "description": "The planning box. Routes stay inside it; all data must cover it.",
      "required": ["lon_min_deg", "lon_max_deg", "lat_min_deg", "lat_max_deg", "depth_max_m"],
      "properties": {
        "lon_min_deg": {"type": "number", "minimum": -180, "maximum": 360, "description": "Western edge, degrees east (WGS84)."},
        "lon_max_deg": {"type": "number", "minimum": -180, "maximum": 360, "description": "Eastern edge, degrees east; greater than lon_min_deg, at most 30 degrees wider."},
        "lat_min_deg": {"type": "number", "minimum": -89, "maximum": 89, "description": "Southern edge, degrees north."},
        "lat_max_deg": {"type": "number", "minimum": -89, "maximum": 89, "description": "Northern edge, degrees north; greater than lat_min_deg, at most 30 degrees taller."},
        "depth_min_m": {"type": "number", "minimum": 0, "description": "Shallowest depth a route may reach, metres positive down (default 0, the surface)."},
        "depth_max_m": {"type": "number", "exclusiveMinimum": 0, "maximum": 11000, "description": "Deepest depth a route may reach (maximum operating depth), metres positive down; greater than depth_min_m."}
      }
    },
    "frame": {
      "type": "object",
      "additionalProperties": false,
      "description": "Origin of the local metric frame (docs/frames.md). Absent: the centre of the region.",
      "required": ["origin_lon_deg", "origin_lat_deg"],
      "properties": {
        "origin_lon_deg": {"type": "number", "minimum": -180, "maximum": 360, "description": "Origin longitude, degrees east."},
        "origin_lat_deg": {"type": "number", "minimum": -89, "maximum": 89, "description": "Origin latitude, degrees north."}
      }
    },
    "start": {"$ref": "#/definitions/position", "description": "Start of the route."},
    "end": {"$ref": "#/definitions/position", "description": "End of the route."},
    "auv_speed_mps": {"type": "number", "exclusiveMinimum": 0, "maximum": 20, "description": "Water-relative speed V of the vehicle, m/s (default 0.9, the paper's)."},
    "uncertainty": {
      "type": "object",
      "additionalProperties": false,
      "description": "The interval model (paper Eq. 1-10). enabled = false is the deterministic MOSBOA baseline: phi = theta = 0 and every hazard radius 0.",
      "properties": {
        "enabled": {"type": "boolean", "description": "false switches every uncertainty off (default true)."},
        "phi_mps": {"type": "number", "minimum": 0, "maximum": 5, "description": "Half-width of the current speed interval, m/s (default 0.05)."},
        "theta_deg": {"type": "number", "minimum": 0, "maximum": 180, "description": "Half-width of the current direction interval, degrees (default 10)."},
        "hazard_radius_m": {"type": "number", "minimum": 0, "maximum": 1000000, "description": "Default radius of the ball holding each hazard's true position, metres (default 5000)."}
      }
    },
    "hazards": {
      "type": "array",
      "description": "Hazard sources (paper Eq. 8-10). Danger is 1 within l_min_m of the source, falls linearly to 0 at l_max_m.",
      "items": {
        "type": "object",
        "additionalProperties": false,
        "required": ["lon_deg", "lat_deg", "depth_m"],
        "properties": {
          "name": {"type": "string", "description": "Label (no unit)."},
          "lon_deg": {"type": "number", "minimum": -180, "maximum": 360, "description": "Nominal centre longitude, degrees east; inside the region."},
          "lat_deg": {"type": "number", "minimum": -89, "maximum": 89, "description": "Nominal centre latitude, degrees north; inside the region."},
          "depth_m": {"type": "number", "minimum": 0, "maximum": 11000, "description": "Nominal centre depth, metres positive down."},
          "uncertainty_radius_m": {"type": "number", "minimum": 0, "maximum": 1000000, "description": "Radius of the ball holding the true position, metres (default uncertainty.hazard_radius_m)."},
          "l_min_m": {"type": "number", "minimum": 0, "description": "Absolute danger distance, metres (default 2000)."},
          "l_max_m": {"type": "number", "exclusiveMinimum": 0, "description": "Safety distance, metres, greater than l_min_m (default 20000)."}
        }
      }
    },
    "currents": {
      "type": "object",
      "additionalProperties": false,
      "description": "Where the current field comes from.",
      "required": ["source"],
      "properties": {
        "source": {"type": "string", "enum": ["files", "builtin"], "description": "files: CF-NetCDF files; builtin: a synthetic field by name."},
        "files": {"type": "array", "items": {"type": "string", "minLength": 1}, "description": "NetCDF files (source files), in time order; paths relative to the scenario file's folder."},
        "variables": {
          "type": "object",
          "additionalProperties": false,
          "description": "Explicit variable names; absent: found by standard_name.",
          "properties": {
            "east": {"type": "string", "minLength": 1, "description": "Eastward (or grid x) velocity variable, m/s."},
            "north": {"type": "string", "minLength": 1, "description": "Northward (or grid y) velocity variable, m/s."}
          }
        },
        "axes": {
          "type": "object",
          "additionalProperties": false,
          "minProperties": 1,
          "description": "Coordinate variables of the current files whose axes do not say what they are: each a 1-D variable on one of the current variables' dimensions (source files).",
          "properties": {
            "lon": {"type": "string", "minLength": 1, "description": "Variable holding the longitudes, degrees east (e.g. x)."},
            "lat": {"type": "string", "minLength": 1, "description": "Variable holding the latitudes, degrees north (e.g. y)."},
            "depth": {"type": "string", "minLength": 1, "description": "Variable holding the depth levels (units and positive as docs/data.md)."},
            "time": {"type": "string", "minLength": 1, "description": "Variable holding the times ('<unit> since <date>' units)."}
          }
        },
        "time": {
          "type": "object",
          "additionalProperties": false,
          "description": "Which times make the interval current.",
          "required": ["mode"],
          "properties": {
            "mode": {"type": "string", "enum": ["index", "envelope", "varying"], "description": "index: one snapshot widened by phi/theta; envelope: the hull over every snapshot of all files (steady); varying: every snapshot kept (times strictly increasing), each widened by phi/theta, the evaluator following the vehicle's arrival time (nearest-snapshot rule)."},
            "index": {"type": "integer", "minimum": 0, "description": "Snapshot index (0-based) across the concatenated times of all files (mode index; default 0)."}
          }
        },
        "builtin": {"type": "string", "minLength": 1, "description": "Name of a built-in synthetic current field (source builtin): paper-map1, paper-map2."},
        "grid": {"$ref": "#/definitions/grid", "description": "Local grid cells (nx, ny); absent: the source resolution."}
      }
    },
    "bathymetry": {
      "type": "object",
      "additionalProperties": false,
      "description": "Where the seabed comes from.",
      "required": ["source"],
      "properties": {
        "source": {"type": "string", "enum": ["file", "from_current_fill_mask", "mesh", "builtin"], "description": "file: a gridded bathymetry, NetCDF (GEBCO, ETOPO, GMT) or MEDSLIK-II dtm.bath; from_current_fill_mask: the deepest valid level of the current files; mesh: a triangle mesh (OBJ, PLY, STL); builtin: a synthetic seabed by name."},
        "file": {"type": "string", "minLength": 1, "description": "Bathymetry or mesh file (sources file and mesh); path relative to the scenario file's folder."},
        "variable": {"type": "string", "minLength": 1, "description": "Elevation or depth variable (source file); absent: the reader's search (elevation, z, ROSE, ...)."},
        "axes": {
          "type": "object",
          "additionalProperties": false,
          "minProperties": 1,
          "description": "Coordinate variables of a NetCDF grid whose axes do not say what they are (a GMT/COARDS grid z(y, x) with x, y without units): each a 1-D variable on one of the bathymetry variable's dimensions (source file, format netcdf).",
          "properties": {
            "lon": {"type": "string", "minLength": 1, "description": "Variable holding the longitudes, degrees east (e.g. x)."},
            "lat": {"type": "string", "minLength": 1, "description": "Variable holding the latitudes, degrees north (e.g. y)."}
          }
        },
        "format": {"type": "string", "enum": ["netcdf", "medslik_bath"], "description": "Format of the bathymetry file (source file): netcdf (netCDF-3, CDF5, netCDF-4/HDF5) or medslik_bath (MEDSLIK-II ASCII dtm.bath: depths positive down, rows north to south, 9999 = land); absent: detected from the file's first bytes."},
        "builtin": {"type": "string", "minLength": 1, "description": "Name of a built-in synthetic seabed (source builtin): paper-map1, paper-map2."},
        "resample": {"type": "string", "enum": ["conservative_max", "bilinear"], "description": "Resampling onto the local grid (default conservative_max, never below the source surface)."},
        "grid": {"$ref": "#/definitions/grid", "description": "Local height-field nodes (nx, ny); absent: the source resolution."},
        "land_elevation_m": {"type": "number", "exclusiveMinimum": 0, "maximum": 10000, "description": "Elevation given to missing (land) nodes, metres positive up (default 10)."},
        "structures": {"type": "array", "items": {"type": "string", "minLength": 1}, "description": "Triangle meshes (OBJ, OFF, PLY, STL) of structures or wrecks over the seabed of any source; paths relative to the scenario file's folder. Each must be closed, reach beyond the region, or have its border buried below the gridded seabed."},
        "mesh_coordinates": {"type": "string", "enum": ["local", "geographic"], "description": "Vertex coordinates of the mesh file (source mesh) and of the structures: local (default) = metres in the local frame, x east, y north, z up, about the frame origin; geographic = x longitude deg, y latitude deg, z elevation m positive up."}
      }
    },
    "departure": {
      "type": "object",
      "additionalProperties": false,
      "description": "When the vehicle leaves, ISO 8601 UTC (YYYY-MM-DDThh:mm[:ss]Z). Absent: the first time of the current data. 'time': a fixed departure; 'earliest' and 'latest': a window in which the planner also chooses the departure.",
      "properties": {
        "time": {"type": "string", "minLength": 10, "description": "Fixed departure time, ISO 8601 UTC."},
        "earliest": {"type": "string", "minLength": 10, "description": "Start of the departure window, ISO 8601 UTC (alone: a fixed departure)."},
        "latest": {"type": "string", "minLength": 10, "description": "End of the departure window, ISO 8601 UTC, not before earliest."}
      }
    },
    "seabed_clearance_m": {"type": "number", "minimum": 0, "maximum": 10000, "description": "Required vertical clearance above the seabed along every leg, metres (default 0, the paper's)."},
    "vehicle": {
      "type": "object",
      "additionalProperties": false,
      "description": "Limits a real vehicle cannot exceed.",
      "properties": {
        "max_pitch_deg": {"type": "number", "exclusiveMinimum": 0, "maximum": 90, "description": "Maximum climb/dive angle, degrees (default 30)."},
        "min_turning_radius_m": {"type": "number", "minimum": 0, "maximum": 100000, "description": "Minimum horizontal turning radius, metres (default 100)."}
      }
    },
    "route": {
      "type": "object",
      "additionalProperties": false,
      "description": "Route model (docs/design/algorithms.md#sec-4).",
      "properties": {
        "free_control_points": {"type": "integer", "minimum": 1, "maximum": 64, "description": "Free B-spline control points between the tripled start and end (default 4)."},
        "samples": {"type": "integer", "minimum": 2, "maximum": 100000, "description": "Sample points along the route (default 100)."},
        "between_samples": {"type": "string", "enum": ["sampled", "curve"], "description": "What the vehicle limits, depth limits and seabed margin are checked on: curve (default) = also the continuous B-spline between the samples, so that a feasible route's curve meets them and can be certified; sampled = the samples and the straight legs between them, the paper's model (docs/evaluator.md, Between the samples)."}
      }
    },
    "optimiser": {
      "type": "object",
      "additionalProperties": false,
      "description": "Optional optimiser settings; the command line overrides them.",
      "properties": {
        "algorithm": {"type": "string", "enum": ["sboa", "woa", "jaya", "boa", "sswo", "mosboa"], "description": "Strategy (default sboa, i.e. IMOSBOA)."},
        "population": {"type": "integer", "minimum": 2, "maximum": 100000, "description": "Population size N (default 30)."},
        "iterations": {"type": "integer", "minimum": 1, "maximum": 10000000, "description": "Iterations T (default 600)."},
        "archive_size": {"type": "integer", "minimum": 1, "maximum": 100000, "description": "External archive size (default 7)."},
        "seed": {"type": "integer", "minimum": 0, "description": "Random seed (no unit)."},
        "threads": {"type": "integer", "minimum": 0, "maximum": 1024, "description": "Worker threads; 0 = hardware concurrency."}
      }
    }
  },
  "definitions": {
    "position": {
      "type": "object",
      "additionalProperties": false,
      "required": ["lon_deg", "lat_deg", "depth_m"],
      "properties": {
        "lon_deg": {"type": "number", "minimum": -180, "maximum": 360, "description": "Longitude, degrees east (WGS84); inside the region."},
        "lat_deg": {"type": "number", "minimum": -89, "maximum": 89, "description": "Latitude, degrees north; inside the region."},
        "depth_m": {"type": "number", "minimum": 0, "maximum": 11000, "description": "Depth, metres positive down; within the region's depth range, in the water."}
      }
    },
    "grid": {
      "type": "object",
      "additionalProperties": false,
      "required": ["nx", "ny"],
      "properties": {
        "nx": {"type": "integer", "minimum": 2, "maximum": 20000, "description": "Count along local x (east)."},
        "ny": {"type": "integer", "minimum": 2, "maximum": 20000, "description": "Count along local y (north)."}
      }
    }
  }
}
)auvplanschema";
}  // namespace

std::string_view scenario_schema_text() noexcept { return kSchemaText; }

}  // namespace auvplan
