// The C API (include/auvplan/c/auvplan.h; docs/safety-manual.md). Every entry point catches all
// exceptions (allocation failures included) and turns them into AUVPLAN_INTERNAL; no state is shared
// between handles.
#include "auvplan/c/auvplan.h"
#include "auvplan/version.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "auvplan/certification/certificate_json.hpp"
#include "auvplan/certification/route_certificate.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/environment/local_frame.hpp"
#include "auvplan/environment/scenario.hpp"
#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "auvplan/geometry/fp_environment.hpp"

struct auvplan_scenario {
  auvplan::Scenario scenario;
  std::shared_ptr<const auvplan::Environment> environment;
  std::optional<auvplan::LocalFrame> frame;
  std::map<std::size_t, std::unique_ptr<auvplan::Evaluator>> evaluators;   // by free-point count
  std::map<double, std::unique_ptr<auvplan::Certifier>> certifiers;        // by hull radius
  std::string last_error;
};
// A long-lived handle used with many point counts or hull radii must not grow without bound (the
// c_api fuzz harness, which keeps one handle for its whole run and certifies with raw hull radii,
// climbed past 850 MB of resident memory; docs/fuzzing.md): each cache keeps at most this many
// entries and is emptied when a new key would exceed it. Rebuilding an evaluator or a certifier
// gives the same results, so this changes only the cost.
namespace {
constexpr std::size_t kMaxCachedPerHandle = 8;

template <class Map, class Key>
void make_room(Map& cache, const Key& key) {
  if (cache.size() >= kMaxCachedPerHandle && cache.find(key) == cache.end()) cache.clear();
}
}  // namespace

struct auvplan_evaluation {
  auvplan::EvaluationResult result;
};
struct auvplan_certificate {
  auvplan::RouteCertificate certificate;
};

namespace {

int code_of(const auvplan::Error& e) noexcept { return static_cast<int>(e.code); }

int record(auvplan_scenario* s, const auvplan::Error& e) noexcept {
  try {
    s->last_error = e.describe();
  } catch (...) {
    s->last_error.clear();
  }
  return code_of(e);
}

void copy_message(const std::string& text, char* message, std::size_t capacity) noexcept {
  if (message == nullptr || capacity == 0) return;
  const std::size_t n = std::min(capacity - 1, text.size());
  std::memcpy(message, text.data(), n);
  message[n] = '\0';
}

// The free points in the local frame; invalid_argument / non_finite_input for bad arrays.
int local_points(auvplan_scenario* s, std::size_t n, const double* lld, std::vector<auvplan::Vec3>& out) {
  if (n == 0 || lld == nullptr) {
    return record(s, auvplan::make_error(auvplan::ErrorCode::invalid_argument,
                                         "expected at least one free point (n_points >= 1, non-NULL array)",
                                         "auvplan C API", "lon_lat_depth"));
  }
  out.clear();
  for (std::size_t k = 0; k < n; ++k) {
    const double lon = lld[3 * k], lat = lld[3 * k + 1], depth = lld[3 * k + 2];
    if (!std::isfinite(lon) || !std::isfinite(lat) || !std::isfinite(depth)) {
      return record(s, auvplan::make_error(auvplan::ErrorCode::non_finite_input, "free point coordinates must be finite",
                                           "auvplan C API", "lon_lat_depth[" + std::to_string(k) + "]"));
    }
    // A point outside the scenario's region or depth limits is not a route of this scenario (a
    // route at lon 0, lat 0 against a North Sea scenario was evaluated and returned OK).
    const auvplan::Scenario& sc = s->scenario;
    if (!(lon >= sc.region.lon_min_deg && lon <= sc.region.lon_max_deg && lat >= sc.region.lat_min_deg &&
          lat <= sc.region.lat_max_deg && depth >= sc.depth_min_m && depth <= sc.depth_max_m)) {
      char text[320];
      std::snprintf(text, sizeof text,
                    "free point %zu (lon %.6g, lat %.6g, depth %.6g m) is outside the scenario '%s' (lon %.6g .. %.6g, "
                    "lat %.6g .. %.6g, depth %.6g .. %.6g m)",
                    k + 1, lon, lat, depth, sc.name.c_str(), sc.region.lon_min_deg, sc.region.lon_max_deg,
                    sc.region.lat_min_deg, sc.region.lat_max_deg, sc.depth_min_m, sc.depth_max_m);
      return record(s, auvplan::make_error(auvplan::ErrorCode::out_of_domain, text, "auvplan C API",
                                           "lon_lat_depth[" + std::to_string(k) + "]"));
    }
    out.push_back(s->frame->to_local(auvplan::GeoPoint{lon, lat, depth}));
  }
  return AUVPLAN_OK;
}

int internal(auvplan_scenario* s, const char* what) noexcept {
  if (s != nullptr) {
    try {
      s->last_error = std::string("internal error: ") + what;
    } catch (...) {
    }
  }
  return AUVPLAN_INTERNAL;
}

int put(auvplan_interval* out, const auvplan::Interval& x) noexcept {
  if (out == nullptr) return AUVPLAN_INVALID_ARGUMENT;
  out->lo = x.lo();
  out->hi = x.hi();
  return AUVPLAN_OK;
}

}  // namespace

extern "C" {

const char* auvplan_version_string(void) { return auvplan::version_string(); }

void auvplan_version(int* major, int* minor, int* patch) {
  if (major != nullptr) *major = auvplan::version_major();
  if (minor != nullptr) *minor = auvplan::version_minor();
  if (patch != nullptr) *patch = auvplan::version_patch();
}

const char* auvplan_error_message(int code) {
  switch (code) {
    case AUVPLAN_OK: return "ok";
    case AUVPLAN_INVALID_ARGUMENT: return "invalid_argument: an API argument outside its documented domain";
    case AUVPLAN_NON_FINITE_INPUT: return "non_finite_input: NaN or infinity where a finite number is required";
    case AUVPLAN_OUT_OF_DOMAIN: return "out_of_domain: finite but outside the supported input domain";
    case AUVPLAN_MATH_DOMAIN: return "math_domain: an operation outside its mathematical domain";
    case AUVPLAN_FP_ENVIRONMENT: return "fp_environment: the floating-point self-test failed; results cannot be trusted";
    case AUVPLAN_DEGENERATE_GEOMETRY: return "degenerate_geometry: geometry that cannot be used as given";
    case AUVPLAN_FILE_NOT_FOUND: return "file_not_found: a file does not exist";
    case AUVPLAN_FILE_UNREADABLE: return "file_unreadable: a file exists but cannot be read";
    case AUVPLAN_FILE_FORMAT: return "file_format: not the expected format, truncated or corrupt";
    case AUVPLAN_MISSING_VARIABLE: return "missing_variable: a required variable, attribute or dimension is absent";
    case AUVPLAN_UNSUPPORTED_UNITS: return "unsupported_units: units that cannot be converted";
    case AUVPLAN_INVALID_DATA: return "invalid_data: NaN coordinates, non-monotonic axes, empty data";
    case AUVPLAN_INVALID_SCENARIO: return "invalid_scenario: a scenario that fails validation";
    case AUVPLAN_POSITION_OUTSIDE_DATA: return "position_outside_data: a position outside the data";
    case AUVPLAN_POSITION_ON_LAND: return "position_on_land: a position on land or under the seabed";
    case AUVPLAN_TIME_OUTSIDE_DATA: return "time_outside_data: a departure or arrival outside the times of the current data";
    case AUVPLAN_IO_WRITE_FAILED: return "io_write_failed: an output could not be written";
    case AUVPLAN_BUDGET_EXHAUSTED: return "budget_exhausted: a computation budget was spent";
    case AUVPLAN_INTERNAL: return "internal: a bug in auvplan, please report it";
    default: return "unknown error code";
  }
}

int auvplan_scenario_load_ex(const char* path_or_builtin, auvplan_scenario** out, char* message, std::size_t capacity) {
  // A C caller may run with FTZ/DAZ or a directed rounding mode (-ffast-math code, interval
  // libraries): the whole call, scenario parsing and unit conversions included, runs in
  // round-to-nearest so that its answer does not depend on the caller (docs/safety-manual.md).
  const auvplan::FpEnvironmentGuard fp_guard;
  if (out == nullptr) return AUVPLAN_INVALID_ARGUMENT;
  *out = nullptr;
  try {
    if (path_or_builtin == nullptr) {
      copy_message("expected a scenario path or built-in name", message, capacity);
      return AUVPLAN_INVALID_ARGUMENT;
    }
    auto fail_with = [&](const auvplan::Error& e) {
      copy_message(e.describe(), message, capacity);
      return code_of(e);
    };
    if (auto ready = auvplan::kernel_ready(); !ready) return fail_with(ready.error());
    auto scenario = auvplan::load_scenario(path_or_builtin);
    if (!scenario) return fail_with(scenario.error());
    auto environment = auvplan::build_environment(*scenario);
    if (!environment) return fail_with(environment.error());
    auto handle = std::make_unique<auvplan_scenario>();
    handle->environment = std::make_shared<const auvplan::Environment>(std::move(*environment));
    auto frame = auvplan::LocalFrame::create(handle->environment->frame.origin_lon_deg,
                                             handle->environment->frame.origin_lat_deg);
    if (!frame) return fail_with(frame.error());
    handle->frame.emplace(std::move(*frame));
    handle->scenario = std::move(*scenario);
    copy_message("", message, capacity);
    *out = handle.release();
    return AUVPLAN_OK;
  } catch (const std::exception& e) {
    copy_message(std::string("internal error: ") + e.what(), message, capacity);
    return AUVPLAN_INTERNAL;
  } catch (...) {
    copy_message("internal error", message, capacity);
    return AUVPLAN_INTERNAL;
  }
}

int auvplan_scenario_load(const char* path_or_builtin, auvplan_scenario** out) {
  return auvplan_scenario_load_ex(path_or_builtin, out, nullptr, 0);
}

const char* auvplan_scenario_last_error(const auvplan_scenario* scenario) {
  return scenario == nullptr ? "" : scenario->last_error.c_str();
}

void auvplan_scenario_free(auvplan_scenario* scenario) { delete scenario; }

int auvplan_evaluate_route(auvplan_scenario* s, std::size_t n_points, const double* lld, auvplan_evaluation** out) {
  const auvplan::FpEnvironmentGuard fp_guard;  // as auvplan_scenario_load_ex
  if (s == nullptr || out == nullptr) return AUVPLAN_INVALID_ARGUMENT;
  *out = nullptr;
  try {
    s->last_error.clear();
    std::vector<auvplan::Vec3> free;
    if (int rc = local_points(s, n_points, lld, free); rc != AUVPLAN_OK) return rc;
    make_room(s->evaluators, n_points);
    auto& evaluator = s->evaluators[n_points];
    if (!evaluator) {
      auvplan::Scenario copy = s->scenario;
      copy.route.free_control_points = n_points;
      auto created = auvplan::Evaluator::create(s->environment, auvplan::evaluator_options_for(copy));
      if (!created) {
        s->evaluators.erase(n_points);
        return record(s, created.error());
      }
      evaluator = std::make_unique<auvplan::Evaluator>(std::move(*created));
    }
    auvplan::EvaluatorWorkspace ws = evaluator->make_workspace();
    auto result = std::make_unique<auvplan_evaluation>();
    result->result = evaluator->evaluate_free_points(free, ws);
    *out = result.release();
    return AUVPLAN_OK;
  } catch (const std::exception& e) {
    return internal(s, e.what());
  } catch (...) {
    return internal(s, "unknown exception");
  }
}

int auvplan_evaluation_time_s(const auvplan_evaluation* e, auvplan_interval* out) {
  return e == nullptr ? AUVPLAN_INVALID_ARGUMENT : put(out, e->result.time_s);
}
int auvplan_evaluation_danger(const auvplan_evaluation* e, auvplan_interval* out) {
  return e == nullptr ? AUVPLAN_INVALID_ARGUMENT : put(out, e->result.danger);
}
int auvplan_evaluation_min_clearance_m(const auvplan_evaluation* e, auvplan_interval* out) {
  return e == nullptr ? AUVPLAN_INVALID_ARGUMENT : put(out, e->result.min_clearance_m);
}
int auvplan_evaluation_length_m(const auvplan_evaluation* e, auvplan_interval* out) {
  return e == nullptr ? AUVPLAN_INVALID_ARGUMENT : put(out, e->result.length_m);
}
int auvplan_evaluation_feasible(const auvplan_evaluation* e, int* feasible) {
  if (e == nullptr || feasible == nullptr) return AUVPLAN_INVALID_ARGUMENT;
  *feasible = e->result.feasible() ? 1 : 0;
  return AUVPLAN_OK;
}
void auvplan_evaluation_free(auvplan_evaluation* evaluation) { delete evaluation; }

int auvplan_certify_route(auvplan_scenario* s, std::size_t n_points, const double* lld, double hull_radius_m,
                          auvplan_certificate** out) {
  const auvplan::FpEnvironmentGuard fp_guard;  // as auvplan_scenario_load_ex
  if (s == nullptr || out == nullptr) return AUVPLAN_INVALID_ARGUMENT;
  *out = nullptr;
  try {
    s->last_error.clear();
    if (!std::isfinite(hull_radius_m) || hull_radius_m < 0.0) {
      return record(s, auvplan::make_error(auvplan::ErrorCode::invalid_argument, "expected a finite hull radius >= 0",
                                           "auvplan_certify_route", "hull_radius_m"));
    }
    std::vector<auvplan::Vec3> free;
    if (int rc = local_points(s, n_points, lld, free); rc != AUVPLAN_OK) return rc;
    make_room(s->certifiers, hull_radius_m);
    auto& certifier = s->certifiers[hull_radius_m];
    if (!certifier) {
      auvplan::Scenario copy = s->scenario;
      copy.route.free_control_points = n_points;
      auto created = auvplan::Certifier::create(
          s->environment, auvplan::certify_options_for(auvplan::evaluator_options_for(copy), hull_radius_m));
      if (!created) {
        s->certifiers.erase(hull_radius_m);
        return record(s, created.error());
      }
      certifier = std::make_unique<auvplan::Certifier>(std::move(*created));
    }
    auto cert = certifier->certify_free_points(free);
    if (!cert) return record(s, cert.error());
    auto result = std::make_unique<auvplan_certificate>();
    result->certificate = std::move(*cert);
    *out = result.release();
    return AUVPLAN_OK;
  } catch (const std::exception& e) {
    return internal(s, e.what());
  } catch (...) {
    return internal(s, "unknown exception");
  }
}

int auvplan_certificate_overall(const auvplan_certificate* c, int* verdict) {
  if (c == nullptr || verdict == nullptr) return AUVPLAN_INVALID_ARGUMENT;
  *verdict = static_cast<int>(c->certificate.overall);
  return AUVPLAN_OK;
}
int auvplan_certificate_property(const auvplan_certificate* c, int property, int* verdict, auvplan_interval* margin) {
  if (c == nullptr || property < 0 || property >= AUVPLAN_PROPERTY_COUNT) return AUVPLAN_INVALID_ARGUMENT;
  const auvplan::PropertyCertificate& p = c->certificate.properties[static_cast<std::size_t>(property)];
  if (verdict != nullptr) *verdict = static_cast<int>(p.verdict);
  if (margin != nullptr) put(margin, p.margin_m);
  return AUVPLAN_OK;
}
int auvplan_certificate_time_s(const auvplan_certificate* c, auvplan_interval* out) {
  return c == nullptr ? AUVPLAN_INVALID_ARGUMENT : put(out, c->certificate.time_s);
}
int auvplan_certificate_danger(const auvplan_certificate* c, auvplan_interval* out) {
  return c == nullptr ? AUVPLAN_INVALID_ARGUMENT : put(out, c->certificate.danger);
}
int auvplan_certificate_min_vertical_clearance_m(const auvplan_certificate* c, auvplan_interval* out) {
  return c == nullptr ? AUVPLAN_INVALID_ARGUMENT : put(out, c->certificate.min_vertical_clearance_m);
}
int auvplan_certificate_length_m(const auvplan_certificate* c, auvplan_interval* out) {
  return c == nullptr ? AUVPLAN_INVALID_ARGUMENT : put(out, c->certificate.length_m);
}
void auvplan_certificate_free(auvplan_certificate* certificate) { delete certificate; }

}  // extern "C"
