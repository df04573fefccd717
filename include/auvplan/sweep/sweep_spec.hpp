// A sweep: many independent plans and their Monte Carlo robustness, described in one JSON file
// (docs/sweep.md, docs/sweep.schema.json), split into jobs that one process or many MPI ranks run.
//
// Jobs are the cartesian product scenarios x planning uncertainty levels x strategies x seeds, in
// that row-major order; job i is the same job whoever runs it, so a sweep's results do not depend
// on how many ranks ran it or in which order the jobs finished. Each job plans once and tests the
// chosen route at every Monte Carlo level (the paper's Table 7 protocol, docs/design/algorithms.md#sec-8-6).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/environment/scenario.hpp"
#include "auvplan/expected.hpp"

namespace auvplan::sweep {

// One uncertainty level: the half-widths of the current's direction and speed intervals and the
// hazard position radius (absent: each hazard's own radius in its scenario). A sweep uses it twice:
// the uncertainty a route is planned under (overriding the scenario's), and a level at which the
// chosen route is flown through Monte Carlo realisations.
struct UncertaintyLevel {
  double theta_deg = 0.0;
  double phi_mps = 0.0;
  std::optional<double> hazard_radius_m;
};
using PlanningUncertainty = UncertaintyLevel;
using TestLevel = UncertaintyLevel;

struct SweepScenario {
  std::string reference;      // as written in the sweep file (a built-in name or a path)
  std::string resolved;       // the path relative to the sweep file's folder, or the built-in name
  std::string content_sha256; // of the scenario file, or of "builtin:<name>"
  Scenario scenario;          // parsed and validated when the sweep was loaded
};

struct SweepSpec {
  std::string name;
  std::string source;  // the sweep file's path (for messages)
  std::vector<SweepScenario> scenarios;
  std::vector<PlanningUncertainty> planning;  // empty: one level, the scenario's own uncertainty
  std::vector<std::string> strategies;        // sboa, woa, jaya, boa, sswo, mosboa
  std::vector<std::uint64_t> seeds;
  std::size_t population = 30;
  std::size_t iterations = 600;
  std::size_t samples = 1000;                 // realisations per level; 0: no Monte Carlo
  bool truncate = false;
  bool global_field = false;                  // one draw for the whole field (FieldDraw::global)
  std::vector<TestLevel> levels;              // empty: the planned level of each job (see test_levels)
  std::string canonical_json;                 // every setting above, canonical (the spec's identity)

  [[nodiscard]] std::size_t job_count() const noexcept {
    return scenarios.size() * (planning.empty() ? 1 : planning.size()) * strategies.size() * seeds.size();
  }
};

// The coordinates of job `index` in the product (row-major: scenario, planning, strategy, seed).
struct SweepJob {
  std::size_t index = 0;
  std::size_t scenario = 0;
  std::optional<std::size_t> planning;  // absent when the sweep has no planning levels
  std::size_t strategy = 0;
  std::size_t seed = 0;
};

SweepJob job_at(const SweepSpec& spec, std::size_t index);

// The scenario a job plans on: the sweep's scenario with the job's planning uncertainty applied
// (theta, phi, and the hazard radius of every hazard when given). MOSBOA then switches it off.
Scenario planned_scenario(const SweepSpec& spec, const SweepJob& job);

// The levels at which a job's chosen route is tested: the sweep's levels, or the planned level of
// the job (the uncertainty of planned_scenario, each hazard with its own radius).
std::vector<TestLevel> test_levels(const SweepSpec& spec, const SweepJob& job);

// The job's identity: sha256 over the spec's canonical settings that the job depends on, the job's
// coordinates, the scenario's content hash and the library version. A stored job result is reused
// on resume only when its key matches.
std::string job_key(const SweepSpec& spec, const SweepJob& job);

// The job's description as a JSON object (compact text): index, scenario, strategy, seed, level.
std::string job_description_json(const SweepSpec& spec, const SweepJob& job);

// Parses and validates a sweep file's text. Every problem is reported at once in one error
// (code invalid_scenario, source `source_name`, each problem naming its field path). Scenario
// references are resolved against `base_dir` (the sweep file's folder) unless they name a built-in.
Expected<SweepSpec> parse_sweep_spec(std::string_view json_text, std::string_view source_name,
                                     std::string_view base_dir);

// Reads and parses a sweep file (errors name the file).
Expected<SweepSpec> load_sweep_spec(const std::string& path);

}  // namespace auvplan::sweep
