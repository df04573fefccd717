// Plans on a built-in scenario through the C++ API and prints the route handed out with its
// certificate, as a program built against an installed auvplan with CMake's find_package alone
// (examples/cpp/CMakeLists.txt, docs/integration.md):
//
//   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-example
//   ./build-example/plan_and_certify [scenario] [iterations]
//
// Exits 0 when the plan hands out a proven route, 4 when no archived route is proven, 1 on an error.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "auvplan/auvplan.hpp"

int main(int argc, char** argv) {
  const std::string name = argc > 1 ? argv[1] : "paper-map1";
  const std::size_t iterations = argc > 2 ? static_cast<std::size_t>(std::strtoul(argv[2], nullptr, 10)) : 100;
  std::printf("auvplan %s\n", auvplan::version_string());
  auto scenario = auvplan::builtin_scenario(name);
  if (!scenario) {
    std::fprintf(stderr, "plan_and_certify: %s\n", scenario.error().describe().c_str());
    return 1;
  }
  auvplan::PlanRequest request;
  request.optimiser.seed = 1;
  request.optimiser.budget.max_iterations = iterations;
  request.optimiser.threads = 2;
  auto plan = auvplan::plan_routes(*scenario, request);
  if (!plan) {
    std::fprintf(stderr, "plan_and_certify: %s\n", plan.error().describe().c_str());
    return 1;
  }
  const auvplan::PlannedRoute& route = plan->routes[plan->chosen_index];
  std::printf("%zu archived routes; route-%zu is %s (%s rule)\n", plan->routes.size(), plan->chosen_index + 1,
              plan->choice.certified ? "proven and handed out" : "the best candidate, NOT proven",
              std::string(auvplan::route_choice_name(plan->choice.rule)).c_str());
  if (route.certificate) {
    const auvplan::RouteCertificate& c = *route.certificate;
    std::printf("curve: time [%.0f, %.0f] s, danger [%.4f, %.4f], certificate %s\n", c.time_s.lo(), c.time_s.hi(),
                c.danger.lo(), c.danger.hi(), std::string(auvplan::verdict_name(c.overall)).c_str());
  }
  if (!plan->choice.certified) std::printf("%s", plan->choice.reason.c_str());
  return plan->choice.certified ? 0 : 4;
}
