// The sweep's folder: job files, failure records, and the gathered result set.
#include "auvplan/sweep/sweep_store.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/output/atomic_file.hpp"
#include "auvplan/output/sha256.hpp"

namespace auvplan::sweep {

namespace {

using Json = nlohmann::json;

std::optional<std::string> read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return text.str();
}

std::string job_file_stem(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "job-%06zu", index);
  return name;
}

struct Spread {
  double median = NAN, min = NAN, max = NAN;
  std::size_t count = 0;
};

Spread spread_of(std::vector<double> v) {
  Spread s;
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  s.count = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.min = v.front();
  s.max = v.back();
  const std::size_t n = v.size();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  return s;
}

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

std::string spread_text(const Spread& s, int digits, double scale = 1.0) {
  if (s.count == 0) return "–";
  std::string out = fixed(s.median * scale, digits);
  if (s.count > 1) out.append(" [").append(fixed(s.min * scale, digits)).append(", ").append(fixed(s.max * scale, digits)).append("]");
  return out;
}

}  // namespace

Expected<SweepStore> SweepStore::open(const std::filesystem::path& directory, const SweepSpec& spec) {
  if (auto made = ensure_directory(directory); !made) return Unexpected(made.error());
  if (auto made = ensure_directory(directory / "jobs"); !made) return Unexpected(made.error());
  return SweepStore(directory, spec);
}

std::filesystem::path SweepStore::job_path(std::size_t job_index) const {
  return directory_ / "jobs" / (job_file_stem(job_index) + ".json");
}

std::filesystem::path SweepStore::failure_path(std::size_t job_index) const {
  return directory_ / "jobs" / (job_file_stem(job_index) + ".failed.json");
}

std::optional<std::string> SweepStore::stored_result(std::size_t job_index) const {
  auto text = read_text(job_path(job_index));
  if (!text) return std::nullopt;
  const Json doc = Json::parse(*text, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded() || !doc.is_object() || !doc.contains("key") || !doc["key"].is_string()) return std::nullopt;
  if (doc["key"].get<std::string>() != job_key(*spec_, job_at(*spec_, job_index))) return std::nullopt;
  return text;
}

Expected<void> SweepStore::write_result(std::size_t job_index, const std::string& result_json) const {
  if (auto written = write_file_atomically(job_path(job_index), result_json + "\n"); !written) return written;
  std::error_code ec;
  std::filesystem::remove(failure_path(job_index), ec);  // a retried job that now succeeded
  return {};
}

Expected<void> SweepStore::write_failure(std::size_t job_index, const Error& error, int rank) const {
  const Json doc{{"job", Json::parse(job_description_json(*spec_, job_at(*spec_, job_index)))},
                 {"rank", rank},
                 {"error",
                  {{"code", std::string(error_code_name(error.code))},
                   {"source", error.source},
                   {"field", error.field},
                   {"message", error.message}}}};
  return write_file_atomically(failure_path(job_index), doc.dump(2) + "\n");
}

Expected<SweepStatus> SweepStore::assemble() const {
  // The kernel's FP environment for the whole gathering: the medians 0.5 (a + b) are rounded, and
  // the C library's number conversions (the JSON parser's strtod, printf's decimals) round in the
  // caller's rounding mode, so a caller in FE_UPWARD would otherwise get other numbers in both
  // files (test SweepCli.AssembledFilesDoNotDependOnTheCallersRoundingMode).
  const FpEnvironmentGuard guard;
  const SweepSpec& spec = *spec_;
  SweepStatus status;
  status.jobs = spec.job_count();
  Json jobs = Json::array();
  std::vector<Json> parsed(status.jobs);
  for (std::size_t i = 0; i < status.jobs; ++i) {
    if (auto text = stored_result(i)) {
      parsed[i] = Json::parse(*text);
      parsed[i]["status"] = "done";
      ++status.done;
      jobs.push_back(parsed[i]);
      continue;
    }
    Json entry{{"job", Json::parse(job_description_json(spec, job_at(spec, i)))}};
    if (auto failure = read_text(failure_path(i))) {
      const Json doc = Json::parse(*failure, nullptr, false);
      entry["status"] = "failed";
      entry["error"] = doc.is_object() && doc.contains("error") ? doc["error"] : Json("unreadable failure record");
      status.failed.push_back(i);
    } else {
      entry["status"] = "missing";
      status.missing.push_back(i);
    }
    jobs.push_back(entry);
  }
  Json root;
  root["format"] = "auvplan-sweep-result/1";
  root["name"] = spec.name;
  root["spec"] = Json::parse(spec.canonical_json);
  root["spec_sha256"] = sha256_hex(spec.canonical_json);
  root["job_count"] = status.jobs;
  root["done"] = status.done;
  root["failed"] = status.failed;
  root["missing"] = status.missing;
  root["complete"] = status.complete();
  root["jobs"] = jobs;
  if (auto w = write_file_atomically(directory_ / "sweep_result.json", root.dump(2) + "\n"); !w) return Unexpected(w.error());

  // Summary: per (scenario, planning level, strategy, test level), medians over the seeds.
  std::ostringstream md;
  md << "# Sweep `" << spec.name << "`\n\n"
     << status.done << " of " << status.jobs << " jobs done";
  if (!status.failed.empty()) md << ", " << status.failed.size() << " failed";
  if (!status.missing.empty()) md << ", " << status.missing.size() << " missing";
  md << ". Population " << spec.population << ", " << spec.iterations << " iterations, " << spec.samples
     << " realisations per level. Medians over the seeds, [min, max] when more than one.\n\n"
     << "| scenario | planned θ°/φ | strategy | tested θ° | tested φ m/s | infeasible frequency | chosen T⁺ (10³ s) | "
        "chosen H⁺ | realised mean T (10³ s) | inside planned | seeds |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  const std::size_t planning_levels = spec.planning.empty() ? 1 : spec.planning.size();
  for (std::size_t sc = 0; sc < spec.scenarios.size(); ++sc) {
    for (std::size_t pl = 0; pl < planning_levels; ++pl) {
      for (std::size_t st = 0; st < spec.strategies.size(); ++st) {
        // Rows by test level; each collects its seeds.
        std::map<std::size_t, std::vector<const Json*>> by_level;
        std::vector<double> t_hi, h_hi;
        std::size_t seeds_done = 0;
        for (std::size_t se = 0; se < spec.seeds.size(); ++se) {
          const std::size_t index = ((sc * planning_levels + pl) * spec.strategies.size() + st) * spec.seeds.size() + se;
          const Json& j = parsed[index];
          if (j.is_null()) continue;
          ++seeds_done;
          const Json& chosen = j["plan"]["chosen"];
          if (chosen.is_object()) {
            t_hi.push_back(chosen["time_s"][1].is_number() ? chosen["time_s"][1].get<double>() : INFINITY);
            h_hi.push_back(chosen["danger"][1].is_number() ? chosen["danger"][1].get<double>() : NAN);
          }
          for (std::size_t l = 0; l < j["robustness"].size(); ++l) by_level[l].push_back(&j["robustness"][l]);
        }
        const std::string planned =
            spec.planning.empty() ? std::string("scenario's")
                                  : fixed(spec.planning[pl].theta_deg, 0) + " / " + fixed(spec.planning[pl].phi_mps, 2);
        auto row_prefix = [&] {
          md << "| " << spec.scenarios[sc].reference << " | " << planned << " | " << spec.strategies[st] << " | ";
        };
        if (by_level.empty()) {
          row_prefix();
          md << "– | – | – | " << spread_text(spread_of(t_hi), 1, 1e-3) << " | – | – | – | " << seeds_done << " |\n";
          continue;
        }
        for (const auto& [level, rows] : by_level) {
          std::vector<double> freq, mean_t, inside;
          for (const Json* r : rows) {
            freq.push_back((*r)["infeasible_frequency"].get<double>());
            mean_t.push_back((*r)["time_mean_s"].is_number() ? (*r)["time_mean_s"].get<double>() : NAN);
            inside.push_back((*r)["inside_planned_share"].get<double>());
          }
          const Json& first = *rows.front();
          row_prefix();
          md << fixed(first["theta_deg"].get<double>(), 0) << " | " << fixed(first["phi_mps"].get<double>(), 2) << " | "
             << spread_text(spread_of(freq), 3) << " | " << spread_text(spread_of(t_hi), 1, 1e-3) << " | "
             << spread_text(spread_of(h_hi), 3) << " | " << spread_text(spread_of(mean_t), 1, 1e-3) << " | "
             << spread_text(spread_of(inside), 3) << " | " << seeds_done << " |\n";
        }
      }
    }
  }
  if (!status.failed.empty()) {
    md << "\n## Failed jobs\n\n";
    for (std::size_t i : status.failed) {
      const Json& e = jobs[i]["error"];
      md << "- job " << i << " " << jobs[i]["job"].dump() << ": "
         << (e.is_object() ? e.value("message", std::string()) : e.dump()) << "\n";
    }
  }
  if (auto w = write_file_atomically(directory_ / "sweep_summary.md", md.str()); !w) return Unexpected(w.error());
  return status;
}

}  // namespace auvplan::sweep
