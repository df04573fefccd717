#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace auvplan::cli {

struct CertifyArguments {
  std::string route;     // route JSON or a result.json
  std::string scenario;  // empty: the embedded default
  std::string route_id;  // with a result.json: which route (default: the chosen one)
  double hull_radius_m = 0.0;
  std::string out_dir = ".";  // not the route's folder: a plan's own certificate.json is there
  unsigned max_depth = 14;
  std::size_t max_boxes = 1u << 16;
};

void add_certify_options(CLI::App& command, CertifyArguments& args);
int run_certify(const CertifyArguments& args);

}  // namespace auvplan::cli
