// Fuzzes the MEDSLIK-II dtm.bath reader and what sits on it: the input bytes are written to a
// temporary file and read by detect_bathymetry_file_format, read_medslik_bathymetry,
// describe_medslik_bathymetry_file (`auvplan inspect`) and the scenario's bathymetry readers
// (bathymetry.format medslik_bath, whole and band by band), under a hostile FP environment picked
// by the first byte. Invariants: no crash, no exception, no hang, no allocation beyond what the
// file can hold; every error names the file and has a message; a grid that reads is
// shape-consistent, its axes finite and strictly increasing, latitudes within [-90, 90], every
// elevation finite or NaN (land), and the band-by-band reader gives the same values.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/io/bathymetry_file_format.hpp"
#include "auvplan/io/bathymetry_value_summary.hpp"
#include "auvplan/io/medslik_bathymetry.hpp"
#include "fuzz_input.hpp"

namespace {

const std::string& scratch_path() {
  static const std::string path = "/tmp/auvplan_fuzz_medslik_" + std::to_string(::getpid()) + ".bath";
  return path;
}

bool write_file(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return false;
  const bool ok = size == 0 || std::fwrite(data, 1, size, f) == size;
  return std::fclose(f) == 0 && ok;
}

bool increasing_finite(const std::vector<double>& axis) {
  for (std::size_t i = 0; i < axis.size(); ++i) {
    if (!std::isfinite(axis[i])) return false;
    if (i > 0 && !(axis[i] > axis[i - 1])) return false;
  }
  return true;
}

void check_grid(const auvplan::GeoBathymetry& b) {
  AUVPLAN_FUZZ_CHECK(b.grid.nx >= 2 && b.grid.ny >= 2);
  AUVPLAN_FUZZ_CHECK(b.grid.lon_deg.size() == b.grid.nx && b.grid.lat_deg.size() == b.grid.ny);
  AUVPLAN_FUZZ_CHECK(b.elevation_m.size() == b.grid.nx * b.grid.ny);
  AUVPLAN_FUZZ_CHECK(increasing_finite(b.grid.lon_deg) && increasing_finite(b.grid.lat_deg));
  AUVPLAN_FUZZ_CHECK(b.grid.lat_deg.front() >= -90.0 && b.grid.lat_deg.back() <= 90.0);
  for (double e : b.elevation_m) AUVPLAN_FUZZ_CHECK(std::isnan(e) || std::isfinite(e));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace auvplan;
  const std::string& path = scratch_path();
  if (!write_file(path, data, size)) return 0;
  const std::uint8_t fp_selector = size > 0 ? data[0] : 0;
  {
    const fuzzing::HostileFpScope hostile(fp_selector);
    auto format = detect_bathymetry_file_format(path);
    AUVPLAN_FUZZ_CHECK(format.has_value());
  }
  Expected<GeoBathymetry> whole = [&] {
    const fuzzing::HostileFpScope hostile(fp_selector);
    return read_medslik_bathymetry(path);
  }();
  if (!whole) {
    AUVPLAN_FUZZ_CHECK(!whole.error().message.empty());
    AUVPLAN_FUZZ_CHECK(whole.error().source == path);
  } else {
    check_grid(*whole);
    const BathymetryValueSummary s = summarise_bathymetry_values(*whole);
    AUVPLAN_FUZZ_CHECK(s.nodes == whole->elevation_m.size());
    AUVPLAN_FUZZ_CHECK(s.land_share() >= 0.0 && s.land_share() <= 1.0);
  }
  {
    const fuzzing::HostileFpScope hostile(fp_selector);
    auto text = describe_medslik_bathymetry_file(path);
    AUVPLAN_FUZZ_CHECK(text.has_value() == whole.has_value());
    if (text) AUVPLAN_FUZZ_CHECK(!text->empty() && text->back() == '\n');
  }
  // The scenario's readers, told the format and detecting it.
  const DataReaders readers = default_data_readers();
  for (const bool told : {true, false}) {
    ScenarioBathymetry source;
    source.kind = BathymetrySourceKind::file;
    source.file = path;
    if (told) source.format = BathymetryFileFormat::medslik_bath;
    Expected<GeoBathymetry> read = [&] {
      const fuzzing::HostileFpScope hostile(fp_selector);
      return readers.read_bathymetry(source);
    }();
    if (!read) {
      AUVPLAN_FUZZ_CHECK(!read.error().message.empty());
      continue;
    }
    check_grid(*read);
    if (!told) continue;
    // Told medslik_bath: exactly the reader's grid, and the bands give its rows.
    AUVPLAN_FUZZ_CHECK(whole.has_value() && read->elevation_m.size() == whole->elevation_m.size());
    auto rows = readers.open_bathymetry_by_rows(source);
    AUVPLAN_FUZZ_CHECK(rows.has_value());
    const std::size_t nx = read->grid.nx, ny = read->grid.ny;
    const std::size_t band = 1 + ny / 3;
    for (std::size_t first = 0; first < ny; first += band) {
      const std::size_t count = std::min(band, ny - first);
      auto part = rows->read_rows(first, count);
      AUVPLAN_FUZZ_CHECK(part.has_value() && part->grid.ny == count && part->elevation_m.size() == nx * count);
      for (std::size_t n = 0; n < nx * count; ++n) {
        const double a = part->elevation_m[n], b = read->elevation_m[first * nx + n];
        AUVPLAN_FUZZ_CHECK(a == b || (std::isnan(a) && std::isnan(b)));
      }
    }
    AUVPLAN_FUZZ_CHECK(!rows->read_rows(ny, 1).has_value());
  }
  std::remove(path.c_str());
  return 0;
}
