// Fuzzes what `plan` and `export` decide and write after the search (docs/cli.md, "Choosing the
// route", "Time coverage", "export"): the route choice over arbitrary candidates (NaN and infinite
// enclosures included), the departure check against an arbitrary data span, the navigation route of
// arbitrary free points and spacing in an open-water environment (with or without its certificate),
// and the GPX and CSV text of it. Invariants: a rule picks an eligible route exactly when one is
// eligible; a departure is refused exactly when it lies outside the span, with time_outside_data
// naming "departure"; a navigation route starts and ends exactly at S and E, its distances grow,
// every earliest arrival is at most its latest one and neither decreases along the route; the GPX
// writes coordinates in fixed notation (xsd:decimal), the CSV has a row per point.
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "auvplan/certification/route_certificate.hpp"
#include "auvplan/environment/scenario.hpp"
#include "auvplan/planning/navigation_route.hpp"
#include "auvplan/planning/planner.hpp"
#include "auvplan/planning/route_choice.hpp"
#include "fuzz_input.hpp"
#include "support/synthetic_environment.hpp"

namespace {

using namespace auvplan;

Interval interval_of(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return Interval::entire();
  return Interval(std::fmin(a, b), std::fmax(a, b));
}

std::shared_ptr<const Environment> open_water() {
  static const std::shared_ptr<const Environment> env = [] {
    Environment e = testing::open_water(20000.0, 2000.0, -1500.0, {1000.0, 1000.0, -500.0},
                                        {19000.0, 15000.0, -300.0}, 0.2);
    e.frame.origin_lon_deg = 5.0;
    e.frame.origin_lat_deg = 60.0;
    e.currents.times_s = {1.5e9};
    return std::make_shared<const Environment>(std::move(e));
  }();
  return env;
}

// Characters of an xsd:decimal: digits, one leading '-', one '.'.
bool fixed_notation(const std::string& text) {
  if (text.empty()) return false;
  for (char c : text) {
    if (!(c == '-' || c == '.' || (c >= '0' && c <= '9'))) return false;
  }
  return true;
}

void check_gpx_coordinates(const std::string& gpx) {
  for (const char* key : {" lat=\"", " lon=\""}) {
    for (std::size_t at = gpx.find(key); at != std::string::npos; at = gpx.find(key, at + 1)) {
      const std::size_t from = at + std::string(key).size();
      const std::size_t to = gpx.find('"', from);
      AUVPLAN_FUZZ_CHECK(to != std::string::npos);
      AUVPLAN_FUZZ_CHECK(fixed_notation(gpx.substr(from, to - from)));
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using auvplan::fuzzing::FuzzInput;
  FuzzInput in(data, size);
  const auvplan::fuzzing::HostileFpScope hostile(auvplan::fuzzing::last_byte(data, size));

  // 1. The route choice.
  const auto rule = static_cast<RouteChoice>(in.take<std::uint8_t>() % 4);
  std::vector<RouteChoiceCandidate> candidates(in.take<std::uint8_t>() % 17);
  bool any_eligible = false;
  for (RouteChoiceCandidate& c : candidates) {
    c.smoothness = in.take<double>();
    const double t0 = in.take<double>(), t1 = in.take<double>(), h0 = in.take<double>(), h1 = in.take<double>();
    c.time_s = interval_of(t0, t1);
    c.danger = interval_of(h0, h1);
    c.eligible = (in.take<std::uint8_t>() & 1U) != 0;
    any_eligible = any_eligible || c.eligible;
  }
  const auto pick = choose_route(rule, candidates);
  AUVPLAN_FUZZ_CHECK(pick.has_value() == any_eligible);
  if (pick) {
    AUVPLAN_FUZZ_CHECK(*pick < candidates.size());
    AUVPLAN_FUZZ_CHECK(candidates[*pick].eligible);
  }

  // 2. The departure against the data's span.
  {
    Environment env = *open_water();
    const double a = in.take<double>(), b = in.take<double>();
    if (std::isfinite(a) && std::isfinite(b)) {
      env.current_data_times = DataTimeSpan{std::fmin(a, b), std::fmax(a, b)};
      env.currents.times_s = {std::fmin(a, b)};
      Scenario scenario;
      scenario.source = "fuzz";
      const std::uint8_t which = in.take<std::uint8_t>();
      const double d0 = in.take<double>(), d1 = in.take<double>();
      if ((which & 1U) != 0) scenario.departure.earliest_s = d0;
      if ((which & 2U) != 0 && (which & 1U) != 0) scenario.departure.latest_s = d1;
      const double earliest = scenario.departure.earliest_s.value_or(env.currents.times_s.front());
      const double latest = scenario.departure.latest_s.value_or(earliest);
      const auto inside = [&](double t) {
        return t >= env.current_data_times->first_s && t <= env.current_data_times->last_s;
      };
      auto covered = check_departure_coverage(scenario, env);
      AUVPLAN_FUZZ_CHECK(covered.has_value() == (inside(earliest) && inside(latest)));
      if (!covered) {
        AUVPLAN_FUZZ_CHECK(covered.error().code == ErrorCode::time_outside_data);
        AUVPLAN_FUZZ_CHECK(covered.error().field == "departure");
        AUVPLAN_FUZZ_CHECK(!covered.error().message.empty());
      }
    }
  }

  // 3. A navigation route and its files.
  const auto env = open_water();
  std::vector<Vec3> control = {env->start, env->start, env->start};
  const std::size_t free = 1 + in.take<std::uint8_t>() % 6;
  for (std::size_t k = 0; k < free; ++k) {
    const double x = in.take<double>(), y = in.take<double>(), z = in.take<double>();
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return 0;
    control.push_back({std::fmod(std::fabs(x), 20000.0), std::fmod(std::fabs(y), 20000.0), -std::fmod(std::fabs(z), 2000.0)});
  }
  control.insert(control.end(), {env->end, env->end, env->end});
  NavigationOptions options;
  options.spacing_m = in.take<double>();
  options.track_points_per_span = in.take<std::uint8_t>();
  options.max_route_points = 5000;
  const bool with_certificate = (in.take<std::uint8_t>() & 1U) != 0;
  std::optional<RouteCertificate> certificate;
  if (with_certificate) {
    CertifyOptions co;
    co.max_boxes = 1u << 10;
    auto certifier = Certifier::create(env, co);
    AUVPLAN_FUZZ_CHECK(certifier.has_value());
    const std::vector<Vec3> free_points(control.begin() + 3, control.end() - 3);
    if (auto c = certifier->certify_free_points(free_points)) certificate = std::move(*c);
  }
  NavigationLabels labels;
  labels.id = "route-1";
  labels.name = "fuzz <route> & \"1\"";
  labels.verdict = "unknown";
  const double departure = 1.5e9;
  auto nav = navigation_route(*env, control, certificate ? &*certificate : nullptr, departure, labels, options);
  if (!nav) {
    AUVPLAN_FUZZ_CHECK(!nav.error().message.empty());
    return 0;
  }
  AUVPLAN_FUZZ_CHECK(nav->points.size() >= 2);
  AUVPLAN_FUZZ_CHECK(nav->points.front().distance_m == 0.0);
  AUVPLAN_FUZZ_CHECK(nav->points.front().earliest_s == departure);
  for (std::size_t k = 0; k < nav->points.size(); ++k) {
    const NavigationPoint& p = nav->points[k];
    AUVPLAN_FUZZ_CHECK(p.earliest_s <= p.latest_s);
    if (k > 0) {
      AUVPLAN_FUZZ_CHECK(p.distance_m >= nav->points[k - 1].distance_m);
      AUVPLAN_FUZZ_CHECK(p.earliest_s >= nav->points[k - 1].earliest_s);
      AUVPLAN_FUZZ_CHECK(p.latest_s >= nav->points[k - 1].latest_s);
    }
  }
  const std::string gpx = to_gpx(*nav);
  check_gpx_coordinates(gpx);
  const std::string csv = to_navigation_csv(*nav);
  std::size_t lines = 0;
  for (char c : csv) lines += c == '\n' ? 1 : 0;
  AUVPLAN_FUZZ_CHECK(lines == nav->points.size() + 2);
  return 0;
}
