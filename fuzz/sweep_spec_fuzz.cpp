// Fuzzes the sweep file front end (docs/sweep.md): parse_sweep_spec on arbitrary bytes never
// crashes, throws or hangs; an error carries a message; the spec parsed under a hostile FP
// environment is the spec parsed in the default one (its canonical JSON, byte for byte: the
// canonical settings are the jobs' identity, so a caller's rounding mode must not change them);
// and a spec that parses keeps its promises: job_count() is the product of its axes, every job's
// coordinates lie inside them, its description is a JSON object naming its index, its key is 64
// hex digits and differs from every other job's, and its planned scenario and test levels can be
// formed. Scenario references resolve against a folder that does not exist, so only built-in
// scenarios load and no file is read.
#include <nlohmann/json.hpp>

#include <cctype>
#include <cstdint>
#include <set>
#include <string>
#include <string_view>

#include "auvplan/sweep/sweep_spec.hpp"
#include "fuzz_input.hpp"

namespace {

constexpr const char* kNoSuchFolder = "/nonexistent/auvplan-fuzz-sweep";
// Jobs whose description, key, planned scenario and levels are formed per input: all of a small
// sweep, the first and last ones of a large one (a sweep of 10^6 jobs is valid, not a defect).
constexpr std::size_t kJobsChecked = 48;

bool is_hex_key(const std::string& key) {
  if (key.size() != 64) return false;
  for (const char c : key) {
    if (!std::isxdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace auvplan;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto spec = sweep::parse_sweep_spec(text, "fuzz-sweep.json", kNoSuchFolder);
  {
    const fuzzing::HostileFpScope hostile(fuzzing::last_byte(data, size));
    auto hostile_spec = sweep::parse_sweep_spec(text, "fuzz-sweep.json", kNoSuchFolder);
    AUVPLAN_FUZZ_CHECK(hostile_spec.has_value() == spec.has_value());
    if (spec && hostile_spec) AUVPLAN_FUZZ_CHECK(hostile_spec->canonical_json == spec->canonical_json);
  }
  if (!spec) {
    AUVPLAN_FUZZ_CHECK(!spec.error().message.empty());
    return 0;
  }
  const sweep::SweepSpec& s = *spec;
  AUVPLAN_FUZZ_CHECK(!s.scenarios.empty() && !s.strategies.empty() && !s.seeds.empty());
  const std::size_t planning_levels = s.planning.empty() ? 1 : s.planning.size();
  const std::size_t jobs = s.job_count();
  AUVPLAN_FUZZ_CHECK(jobs == s.scenarios.size() * planning_levels * s.strategies.size() * s.seeds.size());
  AUVPLAN_FUZZ_CHECK(nlohmann::json::parse(s.canonical_json, nullptr, false).is_object());
  std::set<std::string> keys;
  std::size_t checked = 0;
  for (std::size_t i = 0; i < jobs; ++i) {
    if (jobs > kJobsChecked && i == kJobsChecked / 2) i = jobs - kJobsChecked / 2;  // the last ones
    const sweep::SweepJob job = sweep::job_at(s, i);
    AUVPLAN_FUZZ_CHECK(job.index == i);
    AUVPLAN_FUZZ_CHECK(job.scenario < s.scenarios.size() && job.strategy < s.strategies.size() &&
                       job.seed < s.seeds.size());
    AUVPLAN_FUZZ_CHECK(job.planning.has_value() == !s.planning.empty());
    if (job.planning) AUVPLAN_FUZZ_CHECK(*job.planning < s.planning.size());
    const nlohmann::json description = nlohmann::json::parse(sweep::job_description_json(s, job), nullptr, false);
    AUVPLAN_FUZZ_CHECK(description.is_object() && description.contains("index") && description["index"] == i);
    const std::string key = sweep::job_key(s, job);
    AUVPLAN_FUZZ_CHECK(is_hex_key(key));
    AUVPLAN_FUZZ_CHECK(keys.insert(key).second);  // no two jobs share a key
    const Scenario planned = sweep::planned_scenario(s, job);
    AUVPLAN_FUZZ_CHECK(planned.auv_speed_mps > 0.0);
    const auto levels = sweep::test_levels(s, job);
    if (s.samples > 0) AUVPLAN_FUZZ_CHECK(!levels.empty());
    ++checked;
  }
  AUVPLAN_FUZZ_CHECK(checked == std::min(jobs, kJobsChecked));
  return 0;
}
