// Fuzzes the C API (include/auvplan/c/auvplan.h, docs/safety-manual.md) as a C caller would use
// it: one scenario handle for the built-in paper-map1 (loaded once), then a sequence of calls
// decoded from the input, each made under the caller's FP environment of the last byte.
//
// Operations (one byte each, up to 8 per input): evaluate or certify a route of 0-7 free points
// (lon, lat, depth: raw doubles 1 in 8 - NaN, +-Inf, huge, subnormal -, else 16-bit fractions of
// the scenario's box widened by 5 % on each side; n_points may disagree with the array: NULL array,
// zero points), with a hull radius from the input (NaN, negative, huge); read every result through
// every getter, also with NULL outputs and out-of-range property indices; load a scenario by a
// name from the input (only built-in names or paths inside a directory that does not exist, so
// nothing on the disk is read), with a message buffer of 0-255 bytes or NULL; free NULL handles;
// error texts of arbitrary codes.
//
// Checks (the header's conventions): every return code is one of the documented codes; on error
// the output handle is NULL and the handle's last error is a non-empty message; on success every
// getter returns OK with well-formed intervals (danger in [0, 1], time, length >= 0; feasible
// 0 or 1, feasible => finite time); overall verdict and property verdicts are valid enum values
// and overall is the Kleene conjunction of the properties; NULL handles or outputs give
// AUVPLAN_INVALID_ARGUMENT; message buffers are NUL-terminated within their capacity and never
// written beyond it (ASan sees the buffer's exact size). The handle lives for the whole run, so
// unbounded growth of its caches would show as libFuzzer's rss limit (fuzz/run.sh: 2048 MB).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "auvplan/c/auvplan.h"
#include "auvplan/environment/builtin_scenarios.hpp"
#include "fuzz_input.hpp"

namespace {

using auvplan::fuzzing::FuzzInput;

bool documented_code(int code) {
  switch (code) {
    case AUVPLAN_OK: case AUVPLAN_INVALID_ARGUMENT: case AUVPLAN_NON_FINITE_INPUT: case AUVPLAN_OUT_OF_DOMAIN:
    case AUVPLAN_MATH_DOMAIN: case AUVPLAN_FP_ENVIRONMENT: case AUVPLAN_DEGENERATE_GEOMETRY:
    case AUVPLAN_FILE_NOT_FOUND: case AUVPLAN_FILE_UNREADABLE: case AUVPLAN_FILE_FORMAT:
    case AUVPLAN_MISSING_VARIABLE: case AUVPLAN_UNSUPPORTED_UNITS: case AUVPLAN_INVALID_DATA:
    case AUVPLAN_INVALID_SCENARIO: case AUVPLAN_POSITION_OUTSIDE_DATA: case AUVPLAN_POSITION_ON_LAND: case AUVPLAN_TIME_OUTSIDE_DATA:
    case AUVPLAN_IO_WRITE_FAILED: case AUVPLAN_BUDGET_EXHAUSTED:
      return true;
    default:
      return false;  // AUVPLAN_INTERNAL is a bug: never expected
  }
}

bool well_formed(const auvplan_interval& x) { return !std::isnan(x.lo) && !std::isnan(x.hi) && x.lo <= x.hi; }

struct ScenarioBox {
  double lon_lo, lon_hi, lat_lo, lat_hi, depth_lo, depth_hi;
};

const ScenarioBox& scenario_box() {
  static const ScenarioBox box = [] {
    auto sc = auvplan::builtin_scenario("paper-map1");
    if (!sc) std::abort();
    return ScenarioBox{sc->region.lon_min_deg, sc->region.lon_max_deg, sc->region.lat_min_deg,
                       sc->region.lat_max_deg, sc->depth_min_m, sc->depth_max_m};
  }();
  return box;
}

auvplan_scenario* shared_handle() {
  static auvplan_scenario* handle = [] {
    auvplan_scenario* s = nullptr;
    if (auvplan_scenario_load("paper-map1", &s) != AUVPLAN_OK || s == nullptr) std::abort();
    return s;
  }();
  return handle;
}

double take_value(FuzzInput& in, double lo, double hi) {
  const auto mode = in.take<std::uint8_t>();
  if (mode % 8U == 7U) return in.take<double>();
  const double fraction = static_cast<double>(in.take<std::uint16_t>()) / 65535.0;
  return lo - 0.05 * (hi - lo) + 1.1 * (hi - lo) * fraction;
}

std::vector<double> take_route(FuzzInput& in, std::size_t n) {
  const ScenarioBox& b = scenario_box();
  std::vector<double> lld;
  for (std::size_t k = 0; k < n; ++k) {
    lld.push_back(take_value(in, b.lon_lo, b.lon_hi));
    lld.push_back(take_value(in, b.lat_lo, b.lat_hi));
    lld.push_back(take_value(in, b.depth_lo, b.depth_hi));
  }
  return lld;
}

// The handle's error after a failed call: non-empty text.
void check_failure(auvplan_scenario* s, int rc) {
  AUVPLAN_FUZZ_CHECK(documented_code(rc) && rc != AUVPLAN_OK);
  AUVPLAN_FUZZ_CHECK(std::strlen(auvplan_scenario_last_error(s)) > 0);
  AUVPLAN_FUZZ_CHECK(std::strcmp(auvplan_error_message(rc), "unknown error code") != 0);
}

void check_evaluation(const auvplan_evaluation* e) {
  auvplan_interval time{}, danger{}, clearance{}, length{};
  AUVPLAN_FUZZ_CHECK(auvplan_evaluation_time_s(e, &time) == AUVPLAN_OK && well_formed(time) && time.lo >= 0.0);
  AUVPLAN_FUZZ_CHECK(auvplan_evaluation_danger(e, &danger) == AUVPLAN_OK && well_formed(danger) && danger.lo >= 0.0 &&
                     danger.hi <= 1.0);
  AUVPLAN_FUZZ_CHECK(auvplan_evaluation_min_clearance_m(e, &clearance) == AUVPLAN_OK && !std::isnan(clearance.lo) &&
                     !std::isnan(clearance.hi));
  AUVPLAN_FUZZ_CHECK(auvplan_evaluation_length_m(e, &length) == AUVPLAN_OK && well_formed(length) && length.lo >= 0.0);
  int feasible = -1;
  AUVPLAN_FUZZ_CHECK(auvplan_evaluation_feasible(e, &feasible) == AUVPLAN_OK && (feasible == 0 || feasible == 1));
  if (feasible == 1) AUVPLAN_FUZZ_CHECK(std::isfinite(time.hi));
  // NULL outputs are refused, not written through.
  AUVPLAN_FUZZ_CHECK(auvplan_evaluation_time_s(e, nullptr) == AUVPLAN_INVALID_ARGUMENT);
  AUVPLAN_FUZZ_CHECK(auvplan_evaluation_feasible(e, nullptr) == AUVPLAN_INVALID_ARGUMENT);
}

bool valid_verdict(int v) { return v == AUVPLAN_PROVEN || v == AUVPLAN_REFUTED || v == AUVPLAN_UNKNOWN; }

// Kleene conjunction on the C enum: Refuted dominates, then Unknown.
int verdict_and(int a, int b) {
  if (a == AUVPLAN_REFUTED || b == AUVPLAN_REFUTED) return AUVPLAN_REFUTED;
  if (a == AUVPLAN_UNKNOWN || b == AUVPLAN_UNKNOWN) return AUVPLAN_UNKNOWN;
  return AUVPLAN_PROVEN;
}

void check_certificate(const auvplan_certificate* c, int extra_property) {
  int overall = -1;
  AUVPLAN_FUZZ_CHECK(auvplan_certificate_overall(c, &overall) == AUVPLAN_OK && valid_verdict(overall));
  int conjunction = AUVPLAN_PROVEN;
  for (int p = 0; p < AUVPLAN_PROPERTY_COUNT; ++p) {
    int verdict = -1;
    auvplan_interval margin{};
    AUVPLAN_FUZZ_CHECK(auvplan_certificate_property(c, p, &verdict, &margin) == AUVPLAN_OK && valid_verdict(verdict));
    AUVPLAN_FUZZ_CHECK(well_formed(margin));
    if (verdict == AUVPLAN_PROVEN) AUVPLAN_FUZZ_CHECK(margin.lo >= 0.0);
    if (verdict == AUVPLAN_REFUTED) AUVPLAN_FUZZ_CHECK(margin.hi <= 0.0);
    conjunction = verdict_and(conjunction, verdict);
    AUVPLAN_FUZZ_CHECK(auvplan_certificate_property(c, p, nullptr, nullptr) == AUVPLAN_OK);
  }
  AUVPLAN_FUZZ_CHECK(overall == conjunction);
  if (extra_property < 0 || extra_property >= AUVPLAN_PROPERTY_COUNT) {
    int verdict = 12345;
    AUVPLAN_FUZZ_CHECK(auvplan_certificate_property(c, extra_property, &verdict, nullptr) == AUVPLAN_INVALID_ARGUMENT);
    AUVPLAN_FUZZ_CHECK(verdict == 12345);
  }
  auvplan_interval x{};
  AUVPLAN_FUZZ_CHECK(auvplan_certificate_time_s(c, &x) == AUVPLAN_OK && well_formed(x) && x.lo >= 0.0);
  AUVPLAN_FUZZ_CHECK(auvplan_certificate_danger(c, &x) == AUVPLAN_OK && well_formed(x) && x.lo >= 0.0 && x.hi <= 1.0);
  AUVPLAN_FUZZ_CHECK(auvplan_certificate_min_vertical_clearance_m(c, &x) == AUVPLAN_OK && well_formed(x));
  AUVPLAN_FUZZ_CHECK(auvplan_certificate_length_m(c, &x) == AUVPLAN_OK && well_formed(x) && x.lo >= 0.0);
  AUVPLAN_FUZZ_CHECK(auvplan_certificate_length_m(c, nullptr) == AUVPLAN_INVALID_ARGUMENT);
}

// A scenario name that reads nothing from the disk: a built-in name (possibly with a mutated
// suffix), or any text made a path inside a directory that does not exist ('/' removed).
std::string take_name(FuzzInput& in) {
  static const char* const kBuiltins[] = {"paper-map1", "paper-map2", "paper-map1-mosboa", "paper-map2-mosboa"};
  const auto kind = in.take<std::uint8_t>();
  const std::size_t length = in.take<std::uint8_t>() % 48U;
  std::string text;
  for (std::size_t i = 0; i < length; ++i) {
    const char c = static_cast<char>(in.take<std::uint8_t>());
    text.push_back(c == '\0' || c == '/' ? '_' : c);
  }
  if (kind % 4U == 0U) return kBuiltins[kind / 4U % 4U];
  if (kind % 4U == 1U) return std::string(kBuiltins[kind / 4U % 4U]) + text;
  return "/nonexistent-auvplan-fuzz-directory/" + text;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput in(data, size);
  auvplan_scenario* s = shared_handle();
  // The version calls: any pointer may be NULL; the numbers agree with the string.
  {
    int major = -1, minor = -1, patch = -1;
    auvplan_version(&major, (data != nullptr && size > 0 && (data[0] & 1U)) ? nullptr : &minor, &patch);
    auvplan_version(nullptr, nullptr, nullptr);
    const char* text = auvplan_version_string();
    AUVPLAN_FUZZ_CHECK(text != nullptr && major >= 0 && patch >= 0);
    AUVPLAN_FUZZ_CHECK(std::string(text).rfind(std::to_string(major) + ".", 0) == 0);
  }
  const std::uint8_t hostile = auvplan::fuzzing::last_byte(data, size);
  int certifications = 0;
  for (int op = 0; op < 8 && !in.exhausted(); ++op) {
    auto kind = in.take<std::uint8_t>();
    // At most two certifications per input: one at the default budget (65 536 boxes) takes up to
    // 3 s under ASan on this machine, and eight made a 22 s unit (docs/fuzzing.md, c_api run 1).
    if (kind % 6U == 2U || kind % 6U == 3U) {
      if (++certifications > 2) kind = static_cast<std::uint8_t>(kind - 2U);  // an evaluation instead
    }
    switch (kind % 6U) {
      case 0:
      case 1: {  // evaluate
        const std::size_t n = in.take<std::uint8_t>() % 8U;
        const std::vector<double> lld = take_route(in, n);
        const bool null_array = (kind & 0x40U) != 0;
        auvplan_evaluation* e = reinterpret_cast<auvplan_evaluation*>(&s);  // must be reset to NULL on error
        int rc = 0;
        {
          const auvplan::fuzzing::HostileFpScope scope(hostile);
          rc = auvplan_evaluate_route(s, n, null_array ? nullptr : lld.data(), &e);
        }
        if (rc == AUVPLAN_OK) {
          AUVPLAN_FUZZ_CHECK(e != nullptr && n > 0 && !null_array);
          check_evaluation(e);
        } else {
          AUVPLAN_FUZZ_CHECK(e == nullptr);
          check_failure(s, rc);
        }
        auvplan_evaluation_free(e);
        break;
      }
      case 2:
      case 3: {  // certify
        const std::size_t n = in.take<std::uint8_t>() % 8U;
        const std::vector<double> lld = take_route(in, n);
        const auto radius_mode = in.take<std::uint8_t>();
        const double hull_radius_m = radius_mode % 8U == 7U ? in.take<double>() : static_cast<double>(radius_mode % 4U) * 10.0;
        const int extra_property = in.take<std::int8_t>();
        auvplan_certificate* c = reinterpret_cast<auvplan_certificate*>(&s);
        int rc = 0;
        {
          const auvplan::fuzzing::HostileFpScope scope(hostile);
          rc = auvplan_certify_route(s, n, lld.data(), hull_radius_m, &c);
        }
        if (rc == AUVPLAN_OK) {
          AUVPLAN_FUZZ_CHECK(c != nullptr && n > 0 && std::isfinite(hull_radius_m) && hull_radius_m >= 0.0);
          check_certificate(c, extra_property);
        } else {
          AUVPLAN_FUZZ_CHECK(c == nullptr);
          check_failure(s, rc);
        }
        auvplan_certificate_free(c);
        break;
      }
      case 4: {  // load by name, message buffer of the input's size (heap: ASan sees overruns)
        const std::string name = take_name(in);
        const std::size_t capacity = in.take<std::uint8_t>();
        const bool null_message = capacity == 255;
        std::unique_ptr<char[]> message(capacity > 0 ? new char[capacity] : nullptr);
        if (capacity > 0) std::memset(message.get(), 'x', capacity);
        auvplan_scenario* loaded = nullptr;
        const int rc = auvplan_scenario_load_ex(name.c_str(), &loaded, null_message ? nullptr : message.get(),
                                                null_message ? 0 : capacity);
        AUVPLAN_FUZZ_CHECK(documented_code(rc));
        AUVPLAN_FUZZ_CHECK((rc == AUVPLAN_OK) == (loaded != nullptr));
        if (!null_message && capacity > 0) {
          AUVPLAN_FUZZ_CHECK(std::memchr(message.get(), '\0', capacity) != nullptr);
          if (rc != AUVPLAN_OK && capacity > 1) AUVPLAN_FUZZ_CHECK(message[0] != '\0');  // capacity 1: only the NUL fits
        }
        if (loaded != nullptr) {
          AUVPLAN_FUZZ_CHECK(std::strlen(auvplan_scenario_last_error(loaded)) == 0);
        }
        auvplan_scenario_free(loaded);
        break;
      }
      default: {  // NULL handles and arguments, error texts
        const int code = in.take<std::int32_t>();
        AUVPLAN_FUZZ_CHECK(auvplan_error_message(code) != nullptr);
        auvplan_evaluation* e = nullptr;
        const double point[3] = {0.0, 0.0, 0.0};
        AUVPLAN_FUZZ_CHECK(auvplan_evaluate_route(nullptr, 1, point, &e) == AUVPLAN_INVALID_ARGUMENT && e == nullptr);
        AUVPLAN_FUZZ_CHECK(auvplan_evaluate_route(s, 1, point, nullptr) == AUVPLAN_INVALID_ARGUMENT);
        auvplan_certificate* c = nullptr;
        AUVPLAN_FUZZ_CHECK(auvplan_certify_route(nullptr, 1, point, 0.0, &c) == AUVPLAN_INVALID_ARGUMENT && c == nullptr);
        AUVPLAN_FUZZ_CHECK(auvplan_scenario_load_ex("paper-map1", nullptr, nullptr, 0) == AUVPLAN_INVALID_ARGUMENT);
        auvplan_scenario* loaded = nullptr;
        AUVPLAN_FUZZ_CHECK(auvplan_scenario_load(nullptr, &loaded) == AUVPLAN_INVALID_ARGUMENT && loaded == nullptr);
        auvplan_interval x{};
        int v = 0;
        AUVPLAN_FUZZ_CHECK(auvplan_evaluation_time_s(nullptr, &x) == AUVPLAN_INVALID_ARGUMENT);
        AUVPLAN_FUZZ_CHECK(auvplan_evaluation_feasible(nullptr, &v) == AUVPLAN_INVALID_ARGUMENT);
        AUVPLAN_FUZZ_CHECK(auvplan_certificate_overall(nullptr, &v) == AUVPLAN_INVALID_ARGUMENT);
        AUVPLAN_FUZZ_CHECK(auvplan_certificate_property(nullptr, 0, &v, &x) == AUVPLAN_INVALID_ARGUMENT);
        AUVPLAN_FUZZ_CHECK(std::strlen(auvplan_scenario_last_error(nullptr)) == 0);
        auvplan_scenario_free(nullptr);
        auvplan_evaluation_free(nullptr);
        auvplan_certificate_free(nullptr);
        break;
      }
    }
  }
  return 0;
}
