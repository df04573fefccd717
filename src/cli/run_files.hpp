// The files of one run in an output folder: written all or none (each staged under a hidden name,
// then renamed over its target), and every file an earlier run of the same command may have left
// there that this run does not write is removed, so that the folder never mixes two runs (a
// certificate.json of seed 1 beside the result.json of seed 2).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "auvplan/expected.hpp"

namespace auvplan::cli {

using RunFiles = std::vector<std::pair<std::filesystem::path, std::string>>;

// Every file `auvplan plan` can write into its output folder (result.json first), figures and the
// robustness.json that `auvplan robustness` derives from the plan's result.json included.
const std::vector<std::string>& plan_output_names();
// The figures among them, written by tools/auvplan_plot.py.
const std::vector<std::string>& plan_figure_names();

// Writes every file or none; a failure leaves the earlier files untouched.
Expected<void> replace_all_or_none(const RunFiles& files);

// Removes, in `folder`, each of `names` that `kept` does not list (missing files are fine). A file
// that cannot be removed is an error naming it: a stale file must not pass for this run's.
Expected<void> remove_stale(const std::filesystem::path& folder, const std::vector<std::string>& names,
                            const std::vector<std::string>& kept);

// Removes `folder` if this run created it and left it empty (a data error after --out was prepared).
void remove_if_created_and_empty(const std::filesystem::path& folder, bool created) noexcept;

}  // namespace auvplan::cli
