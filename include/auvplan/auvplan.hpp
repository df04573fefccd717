// The front door of auvplan's C++ API (docs/integration.md): from a scenario to a flyable route,
//   load_scenario / builtin_scenario -> build_environment -> Evaluator (one route's proven
//   intervals) -> plan_routes (optimise, certify every archived route, choose a proven one) ->
//   Certifier (any curve over its whole parameter range) -> result JSON, GeoJSON, GPX and CSV.
// The foundations first: errors as values, the interval type, the FP guard, the version.
#pragma once

#include "auvplan/config.hpp"
#include "auvplan/error.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/geometry/interval.hpp"
#include "auvplan/geometry/verdict.hpp"
#include "auvplan/random/random_stream.hpp"
#include "auvplan/version.hpp"
#include "auvplan/certification/certificate_json.hpp"
#include "auvplan/certification/route_certificate.hpp"
#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/environment/environment.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/environment/scenario.hpp"
#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "auvplan/output/route_export.hpp"
#include "auvplan/planning/navigation_route.hpp"
#include "auvplan/planning/planner.hpp"
#include "auvplan/planning/result_json.hpp"
#include "auvplan/planning/route_choice.hpp"
