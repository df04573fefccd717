#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace auvplan::cli {

struct ExportArguments {
  std::string result;       // a result.json written by auvplan plan
  std::string route_id;     // default: the chosen route (or, with none chosen, the candidate)
  std::string format;       // gpx | csv | geojson
  std::string out;          // the file to write
  double spacing_m = 1000.0;
};

void add_export_options(CLI::App& command, ExportArguments& args);
int run_export(const ExportArguments& args);

}  // namespace auvplan::cli
