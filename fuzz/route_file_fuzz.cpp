// Fuzzes the route files that `auvplan certify` and `auvplan evaluate` read (src/cli/route_file.cpp,
// docs/cli.md): {"control_points": [...]}, {"free_points": [...]} or a result.json of `auvplan
// plan`. The input's bytes are written to a temporary file and read back, once with no route id and
// once with the id "route-1". The reader never crashes or lets an exception out (a mistyped field
// used to throw nlohmann's type_error); an error carries a message and names the file; a route that
// reads has at least one free point, each with finite coordinates.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "cli/route_file.hpp"
#include "fuzz_input.hpp"

namespace {

// One temporary file per process, rewritten for every input.
const std::string& route_path() {
  static const std::string path = "/tmp/auvplan-fuzz-route-" + std::to_string(::getpid()) + ".json";
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace auvplan;
  const std::string& path = route_path();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  const bool written = std::fwrite(data, 1, size, f) == size;
  std::fclose(f);
  if (!written) return 0;
  for (const char* id : {"", "route-1"}) {
    auto points = cli::read_route_free_points(path, id);
    if (!points) {
      AUVPLAN_FUZZ_CHECK(!points.error().message.empty());
      AUVPLAN_FUZZ_CHECK(points.error().source == path);
      continue;
    }
    AUVPLAN_FUZZ_CHECK(!points->empty());
    for (const GeoPoint& g : *points) {
      AUVPLAN_FUZZ_CHECK(std::isfinite(g.lon_deg) && std::isfinite(g.lat_deg) && std::isfinite(g.depth_m));
    }
  }
  return 0;
}
