// validate_environment(): the checks every consumer of an Environment makes before it trusts one
// built by hand (library users, the C API, fuzzers), so that a NaN hazard or region bound is an
// error rather than a certificate with a margin of [inf, inf].
#include <cmath>
#include <string>

#include "auvplan/environment/environment.hpp"

namespace auvplan {

Expected<void> validate_environment(const Environment& env) {
  const RegionBox& r = env.region;
  const double bounds[6] = {r.min_x_m, r.max_x_m, r.min_y_m, r.max_y_m, r.min_z_m, r.max_z_m};
  for (double b : bounds) {
    if (!std::isfinite(b)) {
      return fail(ErrorCode::invalid_scenario, "region bounds must be finite with min < max on every axis",
                  "Environment", "region");
    }
  }
  if (!(r.min_x_m < r.max_x_m) || !(r.min_y_m < r.max_y_m) || !(r.min_z_m < r.max_z_m)) {
    return fail(ErrorCode::invalid_scenario, "region bounds must be finite with min < max on every axis", "Environment",
                "region");
  }
  if (!in_input_domain(env.start) || !in_input_domain(env.end)) {
    return fail(ErrorCode::out_of_domain, "start and end must be finite with |x| <= 1e7 m", "Environment", "start/end");
  }
  if (!std::isfinite(env.auv_speed_mps) || env.auv_speed_mps <= 0.0) {
    return fail(ErrorCode::invalid_scenario, "the AUV speed must be finite and > 0", "Environment", "auv_speed_mps");
  }
  for (std::size_t h = 0; h < env.hazards.size(); ++h) {
    const Hazard& z = env.hazards[h];
    if (!in_input_domain(z.centre) || !std::isfinite(z.uncertainty_radius_m) || z.uncertainty_radius_m < 0.0 ||
        !std::isfinite(z.l_min_m) || !std::isfinite(z.l_max_m) || z.l_min_m < 0.0 || z.l_min_m > z.l_max_m) {
      return fail(ErrorCode::invalid_scenario, "a hazard needs a finite centre, radius >= 0 and 0 <= l_min_m <= l_max_m",
                  "Environment", "hazards[" + std::to_string(h) + "]");
    }
  }
  return {};
}

}  // namespace auvplan
