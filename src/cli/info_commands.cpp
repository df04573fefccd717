#include "cli/info_commands.hpp"

#include <cstdio>

#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/io/bathymetry_file_format.hpp"
#include "auvplan/io/bathymetry_value_summary.hpp"
#include "auvplan/io/netcdf_file_summary.hpp"
#include "cli/commands.hpp"

namespace auvplan::cli {

int run_scenarios() {
  std::printf("built-in scenarios (no data files needed):\n");
  bool first = true;
  for (const BuiltinScenarioInfo& info : list_builtin_scenarios()) {
    std::printf("  %-22s %s%s\n", info.name.c_str(), info.description.c_str(), first ? "  [default]" : "");
    first = false;
  }
  std::printf("scenario files: see data/scenarios/ and docs/scenarios.md\n");
  return kExitOk;
}

int run_inspect(const std::string& path) {
  // A dtm.bath is told apart by its content, as bathymetry.file does; anything else goes to the
  // NetCDF description, which names the problem of a file that is neither.
  if (auto format = detect_bathymetry_file_format(path); format && *format == BathymetryFileFormat::medslik_bath) {
    auto text = describe_medslik_bathymetry_file(path);
    if (!text) {
      Error e = text.error();
      if (e.code == ErrorCode::file_format) {
        e.message = "not NetCDF (no CDF or HDF5 signature) and not a readable MEDSLIK-II dtm.bath: " + e.message;
      }
      return report(e);
    }
    std::printf("%s", text->c_str());
    return kExitOk;
  }
  auto summary = describe_netcdf_file(path);
  if (!summary) return report(summary.error());
  std::printf("%s", summary->to_text().c_str());
  return kExitOk;
}

}  // namespace auvplan::cli
