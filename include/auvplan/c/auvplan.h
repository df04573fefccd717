/* auvplan C API (docs/safety-manual.md): load a scenario, evaluate a route, certify a
 * route over its whole continuous curve, read the results, free them. Plain C99.
 *
 * Conventions:
 *  - Every function returning int returns AUVPLAN_OK (0) or one of the auvplan_error_code values,
 *    which equal the numeric values of auvplan::ErrorCode (stable, never renumbered).
 *  - Handles are opaque; each *_free accepts NULL. No exception escapes; there is no global state:
 *    separate handles may be used from separate threads concurrently. A single handle must not be
 *    used from two threads at once (it records its last error).
 *  - Routes are given by their free control points F1..Fn (n >= 1) as n triples
 *    (lon_deg, lat_deg, depth_m) in one array of 3 n doubles; start and end come from the scenario.
 *    A point outside the scenario's region or depth limits is AUVPLAN_OUT_OF_DOMAIN, with a message
 *    naming it (auvplan_scenario_last_error).
 *
 * Linking (docs/integration.md): after `cmake --install build --prefix P`,
 *    cc -std=c99 prog.c $(PKG_CONFIG_PATH=P/lib/pkgconfig pkg-config --cflags --libs auvplan)
 * links the shared library libauvplan.so.0 (its dependencies are inside it); CMake projects use
 * find_package(auvplan) and the target auvplan::auvplan (static).
 */
#ifndef AUVPLAN_C_AUVPLAN_H
#define AUVPLAN_C_AUVPLAN_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

enum auvplan_error_code {
  AUVPLAN_OK = 0,
  AUVPLAN_INVALID_ARGUMENT = 1,
  AUVPLAN_NON_FINITE_INPUT = 2,
  AUVPLAN_OUT_OF_DOMAIN = 3,
  AUVPLAN_MATH_DOMAIN = 4,
  AUVPLAN_FP_ENVIRONMENT = 5,
  AUVPLAN_DEGENERATE_GEOMETRY = 6,
  AUVPLAN_FILE_NOT_FOUND = 20,
  AUVPLAN_FILE_UNREADABLE = 21,
  AUVPLAN_FILE_FORMAT = 22,
  AUVPLAN_MISSING_VARIABLE = 23,
  AUVPLAN_UNSUPPORTED_UNITS = 24,
  AUVPLAN_INVALID_DATA = 25,
  AUVPLAN_INVALID_SCENARIO = 30,
  AUVPLAN_POSITION_OUTSIDE_DATA = 31,
  AUVPLAN_POSITION_ON_LAND = 32,
  AUVPLAN_TIME_OUTSIDE_DATA = 33,
  AUVPLAN_IO_WRITE_FAILED = 40,
  AUVPLAN_BUDGET_EXHAUSTED = 50,
  AUVPLAN_INTERNAL = 99
};

enum auvplan_verdict { AUVPLAN_PROVEN = 0, AUVPLAN_REFUTED = 1, AUVPLAN_UNKNOWN = 2 };

/* Properties of a certificate (values of auvplan::CertifiedProperty). */
enum auvplan_property {
  AUVPLAN_SEABED_CLEARANCE = 0,
  AUVPLAN_HULL_CLEARANCE = 1,
  AUVPLAN_HAZARD_STANDOFF = 2,
  AUVPLAN_REGION = 3,
  AUVPLAN_DEPTH_LIMITS = 4,
  AUVPLAN_PITCH = 5,
  AUVPLAN_TURNING_RADIUS = 6,
  AUVPLAN_PASSABLE = 7,
  AUVPLAN_PROPERTY_COUNT = 8
};

/* A closed interval [lo, hi]; bounds may be +-infinity. */
typedef struct auvplan_interval {
  double lo;
  double hi;
} auvplan_interval;

typedef struct auvplan_scenario auvplan_scenario;
typedef struct auvplan_evaluation auvplan_evaluation;
typedef struct auvplan_certificate auvplan_certificate;

/* The library's version, "0.1.0", and its three numbers (any of the pointers may be NULL). */
const char* auvplan_version_string(void);
void auvplan_version(int* major, int* minor, int* patch);

/* Static text of a code ("invalid_argument: an API argument outside its documented domain"). */
const char* auvplan_error_message(int code);

/* Loads a scenario file or a built-in ("paper-map1") and builds its environment. On failure *out is
 * NULL; the _ex form also copies the error line (truncated, NUL-terminated) into message. */
int auvplan_scenario_load(const char* path_or_builtin, auvplan_scenario** out);
int auvplan_scenario_load_ex(const char* path_or_builtin, auvplan_scenario** out, char* message, size_t capacity);
/* The last error recorded on this handle ("" if none); valid until the next call on the handle. */
const char* auvplan_scenario_last_error(const auvplan_scenario* scenario);
void auvplan_scenario_free(auvplan_scenario* scenario);

/* The sampled-route evaluator (docs/evaluator.md) on the route through the free points. */
int auvplan_evaluate_route(auvplan_scenario* scenario, size_t n_points, const double* lon_lat_depth,
                           auvplan_evaluation** out);
int auvplan_evaluation_time_s(const auvplan_evaluation* evaluation, auvplan_interval* out);
int auvplan_evaluation_danger(const auvplan_evaluation* evaluation, auvplan_interval* out);
int auvplan_evaluation_min_clearance_m(const auvplan_evaluation* evaluation, auvplan_interval* out);
int auvplan_evaluation_length_m(const auvplan_evaluation* evaluation, auvplan_interval* out);
/* *feasible = 1 if every constraint is proven satisfied on the sampled route, else 0. */
int auvplan_evaluation_feasible(const auvplan_evaluation* evaluation, int* feasible);
void auvplan_evaluation_free(auvplan_evaluation* evaluation);

/* Certificate of the continuous curve (docs/certification.md) with the scenario's limits and the
 * given hull radius (>= 0 m). */
int auvplan_certify_route(auvplan_scenario* scenario, size_t n_points, const double* lon_lat_depth,
                          double hull_radius_m, auvplan_certificate** out);
int auvplan_certificate_overall(const auvplan_certificate* certificate, int* verdict);
int auvplan_certificate_property(const auvplan_certificate* certificate, int property, int* verdict,
                                 auvplan_interval* margin);
int auvplan_certificate_time_s(const auvplan_certificate* certificate, auvplan_interval* out);
int auvplan_certificate_danger(const auvplan_certificate* certificate, auvplan_interval* out);
int auvplan_certificate_min_vertical_clearance_m(const auvplan_certificate* certificate, auvplan_interval* out);
int auvplan_certificate_length_m(const auvplan_certificate* certificate, auvplan_interval* out);
void auvplan_certificate_free(auvplan_certificate* certificate);

#ifdef __cplusplus
}
#endif

#endif /* AUVPLAN_C_AUVPLAN_H */
