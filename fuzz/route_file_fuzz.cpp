// Fuzzes the route files that `auvplan certify` and `auvplan evaluate` read (src/cli/route_file.cpp,
// docs/cli.md): {"control_points": [...]}, {"free_points": [...]} or a result.json of `auvplan
// plan`. The input's bytes are written to a temporary file and read back, once with no route id and
// once with the id "route-1". The reader never crashes or lets an exception out (a mistyped field
// used to throw nlohmann's type_error); an error carries a message and names the file; a route that
// reads has at least one free point, each with finite coordinates, and converts into a local frame
// either completely (every point in the input domain) or with an error naming the file. The look-ups
// of what a result.json records beside its routes (planned_scenario_of, planned_time_mode_of,
// planned_departure_of, used by evaluate and certify) never throw and name the file in an error.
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
  static const LocalFrame frame = *LocalFrame::create(125.0, 3.0);
  const nlohmann::json doc = cli::result_document(path);
  AUVPLAN_FUZZ_CHECK(doc.is_object());
  auto expect_named = [&](const Error& e) {
    AUVPLAN_FUZZ_CHECK(!e.message.empty());
    AUVPLAN_FUZZ_CHECK(e.source == path);
  };
  if (auto scenario = cli::planned_scenario_of(doc, path); !scenario) expect_named(scenario.error());
  if (auto mode = cli::planned_time_mode_of(doc, path); !mode) expect_named(mode.error());
  for (const char* id : {"", "route-1"}) {
    if (auto departure = cli::planned_departure_of(doc, path, id); !departure) {
      expect_named(departure.error());
    } else if (*departure) {
      AUVPLAN_FUZZ_CHECK(std::isfinite(**departure));
    }
    auto points = cli::read_route_free_points(path, id);
    if (!points) {
      expect_named(points.error());
      continue;
    }
    AUVPLAN_FUZZ_CHECK(!points->empty());
    for (const GeoPoint& g : *points) {
      AUVPLAN_FUZZ_CHECK(std::isfinite(g.lon_deg) && std::isfinite(g.lat_deg) && std::isfinite(g.depth_m));
    }
    auto local = cli::route_in_frame(*points, frame, path, "fuzz", "");
    if (!local) {
      expect_named(local.error());
      AUVPLAN_FUZZ_CHECK(local.error().code == ErrorCode::out_of_domain);
    } else {
      AUVPLAN_FUZZ_CHECK(local->size() == points->size());
      for (const Vec3& p : *local) AUVPLAN_FUZZ_CHECK(in_input_domain(p));
    }
  }
  return 0;
}
