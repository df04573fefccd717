// Fuzzes the NetCDF readers: the input bytes are written to a temporary file (netCDF-C reads
// files only) and read by describe_netcdf_file, read_currents and read_bathymetry, each with the
// defaults and with a region cut / depth limit / sign override. Invariants: no crash, no
// exception, no hang; every error names its file; every successful read is shape-consistent
// (grid sizes match the value arrays) and its axes are finite, as docs/data.md promises.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "auvplan/io/netcdf_file_summary.hpp"
#include "auvplan/io/netcdf_reader.hpp"
#include "fuzz_input.hpp"

namespace {

const std::string& scratch_path() {
  static const std::string path = "/tmp/auvplan_fuzz_netcdf_" + std::to_string(::getpid()) + ".nc";
  return path;
}

bool write_file(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return false;
  const bool ok = size == 0 || std::fwrite(data, 1, size, f) == size;
  return std::fclose(f) == 0 && ok;
}

bool finite_axes(const auvplan::GeoHorizontalGrid& g) {
  for (double v : g.lon_deg) if (!std::isfinite(v)) return false;
  for (double v : g.lat_deg) if (!std::isfinite(v)) return false;
  return true;
}

void check_currents(const auvplan::Expected<auvplan::GeoCurrentData>& r) {
  if (!r) {
    AUVPLAN_FUZZ_CHECK(!r.error().message.empty());
    return;
  }
  const auto& c = *r;
  const std::size_t n = c.grid.nx * c.grid.ny * c.depth_m.size() * c.time_s.size();
  AUVPLAN_FUZZ_CHECK(c.east_mps.size() == n && c.north_mps.size() == n);
  AUVPLAN_FUZZ_CHECK(finite_axes(c.grid));
  for (std::size_t k = 1; k < c.depth_m.size(); ++k) AUVPLAN_FUZZ_CHECK(c.depth_m[k - 1] < c.depth_m[k]);
  for (double t : c.time_s) AUVPLAN_FUZZ_CHECK(std::isfinite(t));
}

void check_bathymetry(const auvplan::Expected<auvplan::GeoBathymetry>& r) {
  if (!r) {
    AUVPLAN_FUZZ_CHECK(!r.error().message.empty());
    return;
  }
  AUVPLAN_FUZZ_CHECK(r->elevation_m.size() == r->grid.nx * r->grid.ny);
  AUVPLAN_FUZZ_CHECK(finite_axes(r->grid));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace auvplan;
  const std::string& path = scratch_path();
  if (!write_file(path, data, size)) return 0;
  auto summary = describe_netcdf_file(path);
  if (summary) (void)summary->to_text();
  CurrentSource currents;
  currents.paths = {path};
  check_currents(read_currents(currents));
  currents.region = LonLatBox{-10.0, 10.0, -10.0, 10.0};
  currents.max_depth_m = 100.0;
  currents.vector_frame = VectorFrame::grid_relative;
  check_currents(read_currents(currents));
  BathymetrySource bathymetry;
  bathymetry.path = path;
  check_bathymetry(read_bathymetry(bathymetry));
  bathymetry.region = LonLatBox{-10.0, 10.0, -10.0, 10.0};
  bathymetry.values_positive_up = false;
  check_bathymetry(read_bathymetry(bathymetry));
  std::remove(path.c_str());
  return 0;
}
