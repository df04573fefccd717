/* Uses the INSTALLED auvplan through its C API, compiled as C99 (tests/consumer). The route is the
 * chosen route (route-3) of `auvplan plan --population 20 --iterations 30 --threads 1` (seed 1) on
 * the built-in paper-map1, printed to 6 decimals. */
#include <auvplan/c/auvplan.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

static int failures = 0;
#define CHECK(cond)                                                   \
  do {                                                                \
    if (!(cond)) {                                                    \
      fprintf(stderr, "c_api_test: %s:%d: %s\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                     \
    }                                                                 \
  } while (0)

int main(void) {
  static const double route[] = {123.444137, 1.425354, 10.921,   124.043030, 2.475114, 12.607,
                                 125.186154, 3.125073, 1142.428, 124.966811, 2.915392, 1056.488};
  auvplan_scenario* scenario = NULL;
  char message[256];
  int rc = auvplan_scenario_load_ex("paper-map1", &scenario, message, sizeof message);
  CHECK(rc == AUVPLAN_OK);
  CHECK(scenario != NULL);
  if (scenario == NULL) return 1;

  auvplan_evaluation* evaluation = NULL;
  rc = auvplan_evaluate_route(scenario, 4, route, &evaluation);
  CHECK(rc == AUVPLAN_OK);
  auvplan_interval time_eval = {0, 0}, x = {0, 0};
  CHECK(auvplan_evaluation_time_s(evaluation, &time_eval) == AUVPLAN_OK);
  CHECK(time_eval.lo > 0.0 && time_eval.lo <= time_eval.hi);
  CHECK(auvplan_evaluation_danger(evaluation, &x) == AUVPLAN_OK && x.lo >= 0.0 && x.hi <= 1.0);
  int feasible = -1;
  CHECK(auvplan_evaluation_feasible(evaluation, &feasible) == AUVPLAN_OK && (feasible == 0 || feasible == 1));

  auvplan_certificate* certificate = NULL;
  rc = auvplan_certify_route(scenario, 4, route, 10.0, &certificate);
  CHECK(rc == AUVPLAN_OK);
  int overall = -1;
  CHECK(auvplan_certificate_overall(certificate, &overall) == AUVPLAN_OK);
  CHECK(overall == AUVPLAN_PROVEN || overall == AUVPLAN_REFUTED || overall == AUVPLAN_UNKNOWN);
  for (int p = 0; p < AUVPLAN_PROPERTY_COUNT; ++p) {
    int verdict = -1;
    auvplan_interval margin = {0, 0};
    CHECK(auvplan_certificate_property(certificate, p, &verdict, &margin) == AUVPLAN_OK);
    CHECK(verdict >= AUVPLAN_PROVEN && verdict <= AUVPLAN_UNKNOWN);
    CHECK(margin.lo <= margin.hi);
    if (verdict == AUVPLAN_PROVEN) CHECK(margin.lo >= 0.0);
  }
  auvplan_interval time_cert = {0, 0};
  CHECK(auvplan_certificate_time_s(certificate, &time_cert) == AUVPLAN_OK);
  CHECK(time_cert.lo > 0.0 && time_cert.lo <= time_cert.hi);
  CHECK(auvplan_certificate_property(certificate, 99, NULL, NULL) == AUVPLAN_INVALID_ARGUMENT);
  printf("c_api_test: evaluate T in [%.1f, %.1f] s, certify T in [%.1f, %.1f] s, overall verdict %d\n",
         time_eval.lo, time_eval.hi, time_cert.lo, time_cert.hi, overall);

  /* Errors: codes, messages, the handle's last error. */
  const double bad[] = {NAN, 1.0, 10.0};
  auvplan_certificate* none = NULL;
  CHECK(auvplan_certify_route(scenario, 1, bad, 0.0, &none) == AUVPLAN_NON_FINITE_INPUT);
  CHECK(none == NULL);
  CHECK(strlen(auvplan_scenario_last_error(scenario)) > 0);
  CHECK(auvplan_certify_route(scenario, 4, route, -1.0, &none) == AUVPLAN_INVALID_ARGUMENT);
  CHECK(auvplan_evaluate_route(scenario, 0, route, &evaluation) == AUVPLAN_INVALID_ARGUMENT || evaluation == NULL);
  CHECK(strstr(auvplan_error_message(AUVPLAN_INVALID_ARGUMENT), "invalid_argument") != NULL);
  CHECK(strcmp(auvplan_error_message(12345), "unknown error code") == 0);
  auvplan_scenario* missing = NULL;
  rc = auvplan_scenario_load_ex("/no/such/scenario.json", &missing, message, sizeof message);
  CHECK(rc != AUVPLAN_OK);
  CHECK(missing == NULL);
  CHECK(strlen(message) > 0);

  auvplan_certificate_free(certificate);
  auvplan_evaluation_free(evaluation);
  auvplan_scenario_free(scenario);
  auvplan_scenario_free(NULL);
  return failures == 0 ? 0 : 1;
}
