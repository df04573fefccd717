/* Certifies a route over its continuous curve through auvplan's C API, as a C99 program built
 * against an installed auvplan with pkg-config alone (docs/integration.md):
 *
 *   cc -std=c99 -Wall -Wextra -pedantic -Werror certify_route.c \
 *      $(PKG_CONFIG_PATH=PREFIX/lib/pkgconfig pkg-config --cflags --libs auvplan) -o certify_route
 *   ./certify_route
 *
 * The route's four free points are those the default plan (`auvplan plan`, seed 1) hands out on the
 * built-in Map 1, rounded to 1e-6 degree and 1 mm. Prints the library's version, the verdict and
 * margin of every property and the time and danger enclosures; exits 0 when the curve is Proven,
 * 4 when it is not and 1 on an error (its message on stderr).
 */
#include <stdio.h>

#include <auvplan/c/auvplan.h>

static const char* verdict_text(int verdict) {
  return verdict == AUVPLAN_PROVEN ? "proven" : verdict == AUVPLAN_REFUTED ? "refuted" : "unknown";
}

int main(void) {
  static const double free_points[] = {124.081695, 1.441411, 1.141, 125.115087, 2.815752, 2.359,
                                       125.617098, 3.182288, 1.043, 126.079126, 3.674083, 2.255};
  static const char* const names[AUVPLAN_PROPERTY_COUNT] = {
      "seabed_clearance", "hull_clearance", "hazard_standoff", "region",
      "depth_limits",     "pitch",          "turning_radius",  "passable"};
  int major = 0, minor = 0, patch = 0;
  auvplan_version(&major, &minor, &patch);
  printf("auvplan %s (%d.%d.%d)\n", auvplan_version_string(), major, minor, patch);

  char message[512];
  auvplan_scenario* scenario = NULL;
  if (auvplan_scenario_load_ex("paper-map1", &scenario, message, sizeof message) != AUVPLAN_OK) {
    fprintf(stderr, "certify_route: %s\n", message);
    return 1;
  }
  auvplan_certificate* certificate = NULL;
  const int rc = auvplan_certify_route(scenario, 4, free_points, 0.0, &certificate);
  if (rc != AUVPLAN_OK) {
    fprintf(stderr, "certify_route: %s (%s)\n", auvplan_scenario_last_error(scenario), auvplan_error_message(rc));
    auvplan_scenario_free(scenario);
    return 1;
  }
  int overall = AUVPLAN_UNKNOWN;
  auvplan_certificate_overall(certificate, &overall);
  printf("certificate over the continuous curve: %s\n", verdict_text(overall));
  for (int p = 0; p < AUVPLAN_PROPERTY_COUNT; ++p) {
    int verdict = AUVPLAN_UNKNOWN;
    auvplan_interval margin = {0.0, 0.0};
    auvplan_certificate_property(certificate, p, &verdict, &margin);
    printf("  %-17s %-8s margin [%g, %g]\n", names[p], verdict_text(verdict), margin.lo, margin.hi);
  }
  auvplan_interval time_s = {0.0, 0.0}, danger = {0.0, 0.0};
  auvplan_certificate_time_s(certificate, &time_s);
  auvplan_certificate_danger(certificate, &danger);
  printf("time [%.0f, %.0f] s, danger [%.4f, %.4f]\n", time_s.lo, time_s.hi, danger.lo, danger.hi);

  /* A point far outside the scenario is refused, with a message. */
  static const double far_away[] = {0.0, 0.0, 10.0};
  auvplan_certificate* none = NULL;
  const int outside = auvplan_certify_route(scenario, 1, far_away, 0.0, &none);
  printf("a free point at lon 0, lat 0: %s\n  %s\n", auvplan_error_message(outside),
         auvplan_scenario_last_error(scenario));

  auvplan_certificate_free(certificate);
  auvplan_scenario_free(scenario);
  return overall == AUVPLAN_PROVEN && outside == AUVPLAN_OUT_OF_DOMAIN ? 0 : 4;
}
