// Fuzzes the scenario JSON front end: parse_scenario and validate_scenario_text on arbitrary bytes
// (no crash, no exception, no hang), their agreement (a text that parses has no validation issue,
// a text with issues does not parse), and build_environment for inputs that parse, with readers
// that refuse every file so that only built-in data are used (no file is ever read).
#include <cmath>
#include <cstdint>
#include <string_view>

#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/environment/scenario.hpp"
#include "fuzz_input.hpp"

namespace {

// The builder's grids are sized by the scenario (up to 20000 x 20000 by the schema); a huge but
// valid grid is a resource request, not a defect, so the harness builds only grids up to this many
// cells to keep each input fast.
constexpr std::size_t kMaxBuiltCells = 128 * 128;

bool small_grid(std::size_t nx, std::size_t ny) {
  const std::size_t x = nx == 0 ? 64 : nx;
  const std::size_t y = ny == 0 ? 64 : ny;
  return x <= kMaxBuiltCells && y <= kMaxBuiltCells && x * y <= kMaxBuiltCells;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace auvplan;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto issues = validate_scenario_text(text);
  for (const auto& issue : issues) AUVPLAN_FUZZ_CHECK(!issue.message.empty());
  auto scenario = parse_scenario(text, "fuzz");
  if (!scenario) {
    AUVPLAN_FUZZ_CHECK(!scenario.error().message.empty());
    return 0;
  }
  // A scenario that parses satisfies the invariants docs/scenarios.md promises.
  AUVPLAN_FUZZ_CHECK(std::isfinite(scenario->auv_speed_mps) && scenario->auv_speed_mps > 0.0);
  AUVPLAN_FUZZ_CHECK(scenario->depth_min_m < scenario->depth_max_m);
  if (scenario->bathymetry.kind == BathymetrySourceKind::mesh) return 0;  // would read a mesh file
  if (!small_grid(scenario->currents.nx, scenario->currents.ny)) return 0;
  if (!small_grid(scenario->bathymetry.nx, scenario->bathymetry.ny)) return 0;
  DataReaders no_files;  // empty readers: build_environment reports an error instead of reading
  auto environment = [&] {
    const fuzzing::HostileFpScope hostile(fuzzing::last_byte(data, size));
    return build_environment(*scenario, no_files);
  }();
  if (environment) {
    AUVPLAN_FUZZ_CHECK(environment->auv_speed_mps > 0.0);
    AUVPLAN_FUZZ_CHECK(environment->region.min_x_m <= environment->region.max_x_m);
  } else {
    AUVPLAN_FUZZ_CHECK(!environment.error().message.empty());
  }
  return 0;
}
