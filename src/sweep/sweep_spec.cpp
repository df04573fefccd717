// Sweep files: parsing, validation (every problem at once, each naming its field path), the job
// product and each job's identity. docs/sweep.md documents every field; docs/sweep.schema.json is
// the same contract for editors (tests/unit/sweep_spec_test.cpp checks the two agree on examples).
#include "auvplan/io/text_file.hpp"
#include "auvplan/sweep/sweep_spec.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/optimise/strategy_factory.hpp"
#include "auvplan/robustness/monte_carlo.hpp"
#include "auvplan/output/sha256.hpp"
#include "auvplan/version.hpp"
#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan::sweep {

namespace {

using Json = nlohmann::json;

// Collects validation problems as "field: message".
class Problems {
 public:
  void add(const std::string& field, const std::string& message) { items_.push_back({field, message}); }
  [[nodiscard]] bool empty() const noexcept { return items_.empty(); }
  // The error's field is the first problem's. One problem: its message alone, since describe()
  // prefixes the field (repeating it read "strategies[1]: strategies[1]: repeats ..."). Several:
  // "N problems: " and each with its field, as the scenario parser reports them.
  [[nodiscard]] Error to_error(std::string_view source) const {
    std::string text;
    if (items_.size() == 1) {
      text = items_.front().second;
    } else {
      text = std::to_string(items_.size()) + " problems: ";
      for (std::size_t n = 0; n < items_.size(); ++n) {
        if (n > 0) text.append("; ");
        text.append(items_[n].first.empty() ? std::string("(root)") : items_[n].first).append(": ").append(items_[n].second);
      }
    }
    return make_error(ErrorCode::invalid_scenario, std::move(text), std::string(source), items_.front().first);
  }

 private:
  std::vector<std::pair<std::string, std::string>> items_;
};

std::string join_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string index_path(const std::string& parent, std::size_t i) {
  std::string out = parent;
  out.append("[").append(std::to_string(i)).append("]");
  return out;
}

void reject_unknown(const Json& object, const std::string& path, std::initializer_list<std::string_view> allowed,
                    Problems& problems) {
  for (const auto& [key, value] : object.items()) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string expected = "unknown field; expected one of:";
      for (std::string_view a : allowed) expected.append(" ").append(a);
      problems.add(join_path(path, key), expected);
    }
  }
}

// A finite number in [lo, hi]; reports and returns nullopt otherwise.
std::optional<double> number_in(const Json& value, const std::string& path, double lo, double hi, Problems& problems,
                                const char* unit) {
  if (!value.is_number()) {
    problems.add(path, std::string("expected a number (") + unit + ")");
    return std::nullopt;
  }
  const double v = value.get<double>();
  if (!std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream m;
    m << "expected a number in [" << lo << ", " << hi << "] (" << unit << "), got " << value.dump();
    problems.add(path, m.str());
    return std::nullopt;
  }
  return v;
}

std::optional<std::uint64_t> integer_in(const Json& value, const std::string& path, std::uint64_t lo, std::uint64_t hi,
                                        Problems& problems) {
  if (!value.is_number_integer() || (value.is_number_integer() && !value.is_number_unsigned() && value.get<std::int64_t>() < 0)) {
    problems.add(path, "expected a non-negative integer, got " + value.dump());
    return std::nullopt;
  }
  const std::uint64_t v = value.get<std::uint64_t>();
  if (v < lo || v > hi) {
    problems.add(path, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + value.dump());
    return std::nullopt;
  }
  return v;
}

// A non-empty array of numbers in [lo, hi], without repeats.
std::vector<double> number_list(const Json& value, const std::string& path, double lo, double hi, Problems& problems,
                                const char* unit) {
  std::vector<double> out;
  if (!value.is_array() || value.empty()) {
    problems.add(path, std::string("expected a non-empty array of numbers (") + unit + ")");
    return out;
  }
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (auto v = number_in(value[i], index_path(path, i), lo, hi, problems, unit)) {
      if (std::find(out.begin(), out.end(), *v) != out.end()) {
        problems.add(index_path(path, i), "repeats an earlier value");
      } else {
        out.push_back(*v);
      }
    }
  }
  return out;
}

Json levels_json(const std::vector<UncertaintyLevel>& levels) {
  Json out = Json::array();
  for (const UncertaintyLevel& l : levels) {
    out.push_back({{"theta_deg", l.theta_deg},
                   {"phi_mps", l.phi_mps},
                   {"hazard_radius_m", l.hazard_radius_m ? Json(*l.hazard_radius_m) : Json(nullptr)}});
  }
  return out;
}

std::string resolve_reference(const std::string& reference, std::string_view base_dir) {
  const std::string prefix = "builtin:";
  if (reference.rfind(prefix, 0) == 0) return reference;
  const std::filesystem::path as_path(reference);
  if (as_path.is_absolute() || base_dir.empty()) return reference;
  const std::filesystem::path joined = std::filesystem::path(base_dir) / as_path;
  std::error_code ec;
  if (std::filesystem::exists(joined, ec)) return joined.lexically_normal().string();
  // Not a file beside the sweep: a built-in name (load_scenario falls back to those) or missing.
  return reference;
}

}  // namespace

SweepJob job_at(const SweepSpec& spec, std::size_t index) {
  SweepJob job;
  job.index = index;
  std::size_t rest = index;
  job.seed = rest % spec.seeds.size();
  rest /= spec.seeds.size();
  job.strategy = rest % spec.strategies.size();
  rest /= spec.strategies.size();
  if (!spec.planning.empty()) {
    job.planning = rest % spec.planning.size();
    rest /= spec.planning.size();
  }
  job.scenario = rest;
  return job;
}

Scenario planned_scenario(const SweepSpec& spec, const SweepJob& job) {
  Scenario scenario = spec.scenarios[job.scenario].scenario;
  if (job.planning) {
    const PlanningUncertainty& p = spec.planning[*job.planning];
    scenario.uncertainty.theta_deg = p.theta_deg;
    scenario.uncertainty.phi_mps = p.phi_mps;
    if (p.hazard_radius_m) {
      scenario.uncertainty.hazard_radius_m = *p.hazard_radius_m;
      for (HazardSpec& h : scenario.hazards) h.uncertainty_radius_m = *p.hazard_radius_m;
    }
  }
  return scenario;
}

std::vector<TestLevel> test_levels(const SweepSpec& spec, const SweepJob& job) {
  if (!spec.levels.empty()) return spec.levels;
  const Scenario scenario = planned_scenario(spec, job);
  TestLevel level;
  level.theta_deg = scenario.uncertainty.theta_deg;
  level.phi_mps = scenario.uncertainty.phi_mps;
  return {level};
}

std::string job_description_json(const SweepSpec& spec, const SweepJob& job) {
  Json d;
  d["index"] = job.index;
  d["scenario"] = spec.scenarios[job.scenario].reference;
  if (job.planning) {
    const PlanningUncertainty& p = spec.planning[*job.planning];
    Json level{{"theta_deg", p.theta_deg}, {"phi_mps", p.phi_mps}};
    if (p.hazard_radius_m) level["hazard_radius_m"] = *p.hazard_radius_m;
    d["planning"] = level;
  } else {
    d["planning"] = nullptr;
  }
  d["strategy"] = spec.strategies[job.strategy];
  d["seed"] = spec.seeds[job.seed];
  return d.dump();
}

std::string job_key(const SweepSpec& spec, const SweepJob& job) {
  // Everything the job's result depends on, and nothing else: the sweep's name and the other jobs
  // are left out, so that a sweep extended with more seeds reuses the jobs it already has.
  Json settings;
  settings["optimiser"] = {{"population", spec.population}, {"iterations", spec.iterations}};
  const Json levels = levels_json(test_levels(spec, job));
  settings["monte_carlo"] = {{"samples", spec.samples},
                             {"truncate", spec.truncate},
                             {"field", spec.global_field ? "global" : "per_cell"},
                             {"levels", levels}};
  settings["job"] = Json::parse(job_description_json(spec, job));
  settings["job"].erase("index");
  settings["scenario_sha256"] = spec.scenarios[job.scenario].content_sha256;
  settings["auvplan"] = version_string();
  return sha256_hex(settings.dump());
}

Expected<SweepSpec> parse_sweep_spec(std::string_view json_text, std::string_view source_name,
                                     std::string_view base_dir) {
  const FpEnvironmentGuard guard;
  Json doc = Json::parse(json_text.begin(), json_text.end(), nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) {
    return Unexpected(make_error(ErrorCode::invalid_scenario, "not valid JSON (a sweep file is one JSON object)",
                                 std::string(source_name)));
  }
  Problems problems;
  if (!doc.is_object()) {
    problems.add("", "expected a JSON object");
    return Unexpected(problems.to_error(source_name));
  }
  reject_unknown(doc, "", {"$schema", "name", "description", "scenarios", "strategies", "seeds", "optimiser", "planning", "monte_carlo"},
                 problems);
  SweepSpec spec;
  spec.source = std::string(source_name);

  if (!doc.contains("name") || !doc["name"].is_string() || doc["name"].get<std::string>().empty()) {
    problems.add("name", "required: a non-empty string naming the sweep");
  } else {
    spec.name = doc["name"].get<std::string>();
  }
  if (doc.contains("description") && !doc["description"].is_string()) problems.add("description", "expected a string");

  // Scenarios: parsed now, so that a typo in any of them is reported before hours of work start.
  if (!doc.contains("scenarios") || !doc["scenarios"].is_array() || doc["scenarios"].empty()) {
    problems.add("scenarios", "required: a non-empty array of scenario files or built-in names");
  } else {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < doc["scenarios"].size(); ++i) {
      const Json& item = doc["scenarios"][i];
      const std::string path = index_path("scenarios", i);
      if (!item.is_string() || item.get<std::string>().empty()) {
        problems.add(path, "expected a scenario file path or a built-in scenario name");
        continue;
      }
      SweepScenario s;
      s.reference = item.get<std::string>();
      if (!seen.insert(s.reference).second) {
        problems.add(path, "repeats an earlier scenario");
        continue;
      }
      s.resolved = resolve_reference(s.reference, base_dir);
      auto scenario = load_scenario(s.resolved);
      if (!scenario) {
        problems.add(path, "scenario '" + s.reference + "' cannot be used: " + scenario.error().describe());
        continue;
      }
      std::error_code ec;
      if (std::filesystem::is_regular_file(s.resolved, ec)) {
        auto hash = sha256_file_hex(s.resolved);
        if (!hash) {
          problems.add(path, hash.error().describe());
          continue;
        }
        s.content_sha256 = *hash;
      } else {
        s.content_sha256 = sha256_hex("builtin:" + scenario->name);
      }
      s.scenario = std::move(*scenario);
      spec.scenarios.push_back(std::move(s));
    }
  }

  if (!doc.contains("strategies") || !doc["strategies"].is_array() || doc["strategies"].empty()) {
    problems.add("strategies", "required: a non-empty array of strategy names (sboa, woa, jaya, boa, sswo, mosboa)");
  } else {
    for (std::size_t i = 0; i < doc["strategies"].size(); ++i) {
      const Json& item = doc["strategies"][i];
      const std::string path = index_path("strategies", i);
      const bool known = item.is_string() &&
                         std::find(optimise::builtin_strategy_names.begin(), optimise::builtin_strategy_names.end(),
                                   item.get<std::string>()) != optimise::builtin_strategy_names.end();
      if (!known) {
        problems.add(path, "expected one of sboa, woa, jaya, boa, sswo, mosboa; got " + item.dump());
      } else if (std::find(spec.strategies.begin(), spec.strategies.end(), item.get<std::string>()) != spec.strategies.end()) {
        problems.add(path, "repeats an earlier strategy");
      } else {
        spec.strategies.push_back(item.get<std::string>());
      }
    }
  }

  if (!doc.contains("seeds") || !doc["seeds"].is_array() || doc["seeds"].empty()) {
    problems.add("seeds", "required: a non-empty array of non-negative integer seeds");
  } else {
    for (std::size_t i = 0; i < doc["seeds"].size(); ++i) {
      if (auto v = integer_in(doc["seeds"][i], index_path("seeds", i), 0, UINT64_MAX, problems)) {
        if (std::find(spec.seeds.begin(), spec.seeds.end(), *v) != spec.seeds.end()) {
          problems.add(index_path("seeds", i), "repeats an earlier seed");
        } else {
          spec.seeds.push_back(*v);
        }
      }
    }
  }

  if (doc.contains("optimiser")) {
    const Json& o = doc["optimiser"];
    if (!o.is_object()) {
      problems.add("optimiser", "expected an object with population and iterations");
    } else {
      reject_unknown(o, "optimiser", {"population", "iterations"}, problems);
      if (o.contains("population")) {
        if (auto v = integer_in(o["population"], "optimiser.population", 4, 100000, problems)) spec.population = *v;
      }
      if (o.contains("iterations")) {
        if (auto v = integer_in(o["iterations"], "optimiser.iterations", 1, 10000000, problems)) spec.iterations = *v;
      }
    }
  }

  // A grid of (theta, phi): the product, theta-major, as the paper's Table 7.
  auto read_grid = [&](const Json& g, const std::string& path) {
    std::vector<UncertaintyLevel> levels;
    if (!g.is_object()) {
      problems.add(path, "expected an object with theta_deg and phi_mps arrays");
      return levels;
    }
    reject_unknown(g, path, {"theta_deg", "phi_mps", "hazard_radius_m"}, problems);
    std::vector<double> thetas, phis;
    if (!g.contains("theta_deg")) {
      problems.add(join_path(path, "theta_deg"), "required: an array of direction half-widths (degrees)");
    } else {
      thetas = number_list(g["theta_deg"], join_path(path, "theta_deg"), 0.0, 180.0, problems, "degrees");
    }
    if (!g.contains("phi_mps")) {
      problems.add(join_path(path, "phi_mps"), "required: an array of speed half-widths (m/s)");
    } else {
      phis = number_list(g["phi_mps"], join_path(path, "phi_mps"), 0.0, 5.0, problems, "m/s");
    }
    std::optional<double> radius;
    if (g.contains("hazard_radius_m")) {
      radius = number_in(g["hazard_radius_m"], join_path(path, "hazard_radius_m"), 0.0, 1e6, problems, "metres");
    }
    for (double t : thetas) {
      for (double p : phis) levels.push_back({t, p, radius});
    }
    return levels;
  };

  if (doc.contains("planning")) spec.planning = read_grid(doc["planning"], "planning");

  if (doc.contains("monte_carlo")) {
    const Json& mc = doc["monte_carlo"];
    if (!mc.is_object()) {
      problems.add("monte_carlo", "expected an object");
    } else {
      reject_unknown(mc, "monte_carlo", {"samples", "truncate", "field", "levels"}, problems);
      if (mc.contains("samples")) {
        if (auto v = integer_in(mc["samples"], "monte_carlo.samples", 0, robustness::MonteCarloOptions::kMaxSamples, problems)) spec.samples = *v;
      }
      if (mc.contains("truncate")) {
        if (!mc["truncate"].is_boolean()) {
          problems.add("monte_carlo.truncate", "expected true or false");
        } else {
          spec.truncate = mc["truncate"].get<bool>();
        }
      }
      if (mc.contains("field")) {
        if (mc["field"] == "per_cell") {
          spec.global_field = false;
        } else if (mc["field"] == "global") {
          spec.global_field = true;
        } else {
          problems.add("monte_carlo.field", "expected \"per_cell\" or \"global\", got " + mc["field"].dump());
        }
      }
      if (mc.contains("levels")) spec.levels = read_grid(mc["levels"], "monte_carlo.levels");
    }
  }

  if (!problems.empty()) return Unexpected(problems.to_error(source_name));
  if (spec.job_count() > 10000000) {
    return Unexpected(make_error(ErrorCode::invalid_scenario,
                                 "the sweep has " + std::to_string(spec.job_count()) + " jobs; at most 10000000 are supported",
                                 std::string(source_name), "scenarios"));
  }

  Json canonical;
  canonical["name"] = spec.name;
  Json scenarios = Json::array();
  for (const SweepScenario& s : spec.scenarios) scenarios.push_back({{"reference", s.reference}, {"sha256", s.content_sha256}});
  canonical["scenarios"] = scenarios;
  canonical["strategies"] = spec.strategies;
  canonical["seeds"] = spec.seeds;
  canonical["optimiser"] = {{"population", spec.population}, {"iterations", spec.iterations}};
  canonical["planning"] = levels_json(spec.planning);
  const Json levels = levels_json(spec.levels);
  canonical["monte_carlo"] = {{"samples", spec.samples}, {"truncate", spec.truncate},
                              {"field", spec.global_field ? "global" : "per_cell"}, {"levels", levels}};
  spec.canonical_json = canonical.dump();
  return spec;
}

Expected<SweepSpec> load_sweep_spec(const std::string& path) {
  const FpEnvironmentGuard guard;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    return Unexpected(make_error(ErrorCode::file_not_found, "sweep file not found", path));
  }
  const auto text = read_text_file(path, "sweep file");
  if (!text) return Unexpected(text.error());
  return parse_sweep_spec(*text, path, std::filesystem::path(path).parent_path().string());
}

}  // namespace auvplan::sweep
