// Where a subcommand writes its files, and the check that it can, made before the work so that a
// long run (planning, Monte Carlo, certification) is not lost to an unusable --out (docs/cli.md).
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>

#include "auvplan/expected.hpp"

namespace auvplan::cli {

// Creates the output directory and checks that files can be made in it; an empty path is an
// invalid argument naming --out.
Expected<void> prepare_output_directory(const std::filesystem::path& out);

// The default output directory of a command that reads one file (certify ROUTE.json, robustness
// RESULT.json): the folder holding that file, so that its outputs land beside the plan they
// belong to rather than in the current directory.
std::filesystem::path directory_of_input(const std::string& input_file);

// A CLI11 check for a --out given on the command line: an empty path is a usage error (the
// option's default, when it is not given, is decided by the command).
inline std::string reject_empty_path(const std::string& value) {
  return value.empty() ? std::string("expected a directory path, got an empty one") : std::string();
}

// The same for an input named on the command line (a file, or a scenario's built-in name): an
// empty one used to mean "not given", so `plan ''` planned the default scenario without a word.
inline std::string reject_empty_input(const std::string& value) {
  return value.empty() ? std::string("expected a file path or a built-in name, got an empty one") : std::string();
}

}  // namespace auvplan::cli
