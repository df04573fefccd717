// Triangle-mesh seabeds and structures, end to end below the CLI: scenario -> Environment ->
// Evaluator (docs/scenarios.md "Mesh seabeds and structures", docs/evaluator.md "Seabed clearance").
// Fixtures (tests/data/meshes/, generated for these tests, described in their headers):
//   ridge_tin.obj  flat seabed at -1000 m with a sharp ridge along x = 10 km, crest at -50 m,
//                  spanning x, y in [-300 km, 300 km] (beyond the Map 1 box's +-222 km);
//   wreck_box.stl  a closed box x in [-30.1, -29.9] km, y in [-2, 2] km, z in [-1100, -150] m;
//   open_plate.ply an open square plate at -300 m, x, y in [-5, 5] km (its border is in the box).
// The scenario is the Map 1 box (1-5 N, 123-127 E, frame origin at its centre 125 E, 3 N) with the
// built-in paper-map1 currents, start 124 E and end 126 E on the 3 N parallel.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <limits>
#include <span>
#include <memory>
#include <string>
#include <vector>

#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/certification/certificate_json.hpp"
#include "auvplan/certification/route_certificate.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/environment/scenario.hpp"
#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "auvplan/random/random_stream.hpp"
#include "support/test_seed.hpp"

namespace auvplan {
namespace {

const std::string kMeshDir = std::string(AUVPLAN_SOURCE_DIR) + "/tests/data/meshes";

struct MeshScenarioSpec {
  double depth_m = 100.0;                  // start and end depth
  std::string bathymetry = R"("source": "mesh", "file": "ridge_tin.obj")";
  std::string extra_bathymetry;            // appended inside "bathymetry"
  double clearance_m = 0.0;
};

std::string scenario_text(const MeshScenarioSpec& s) {
  std::string text = R"({"name": "mesh-test",
    "region": {"lon_min_deg": 123, "lon_max_deg": 127, "lat_min_deg": 1, "lat_max_deg": 5, "depth_max_m": 1400},
    "start": {"lon_deg": 124.0, "lat_deg": 3.0, "depth_m": )";
  text.append(std::to_string(s.depth_m));
  text.append(R"(}, "end": {"lon_deg": 126.0, "lat_deg": 3.0, "depth_m": )");
  text.append(std::to_string(s.depth_m));
  text.append(R"(}, "currents": {"source": "builtin", "builtin": "paper-map1"},
    "bathymetry": {)");
  text.append(s.bathymetry);
  text.append(s.extra_bathymetry);
  text.append(R"(}, "seabed_clearance_m": )");
  text.append(std::to_string(s.clearance_m));
  text.append("}");
  return text;
}

Expected<Scenario> mesh_scenario(const MeshScenarioSpec& s) { return parse_scenario(scenario_text(s), "mesh-test.json", kMeshDir); }

struct Evaluated {
  std::shared_ptr<const Environment> env;
  EvaluationResult result;
  std::vector<Vec3> points;
};

// The route whose free control points lie evenly on the straight segment start-end, with the
// middle ones moved to `free_depth_m` (nullopt: on the segment, so the curve is the segment).
Evaluated evaluate_route(const Scenario& sc, std::optional<double> free_depth_m = std::nullopt) {
  auto env = build_environment(sc);
  EXPECT_TRUE(env) << env.error().describe();
  Evaluated out;
  out.env = std::make_shared<const Environment>(std::move(*env));
  auto ev = Evaluator::create(out.env, evaluator_options_for(sc));
  EXPECT_TRUE(ev) << ev.error().describe();
  auto ws = ev->make_workspace();
  const std::size_t n = ev->route().free_point_count();
  std::vector<Vec3> free(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k + 1) / static_cast<double>(n + 1);
    free[k] = out.env->start + t * (out.env->end - out.env->start);
    if (free_depth_m) free[k].z = -*free_depth_m;
  }
  out.result = ev->evaluate_free_points(free, ws);
  out.points.assign(ws.points().begin(), ws.points().end());
  return out;
}

bool has_violation(const EvaluationResult& r, ConstraintKind kind, std::size_t* leg = nullptr) {
  for (const ConstraintViolation& v : r.violations) {
    if (v.kind == kind) {
      if (leg != nullptr) *leg = v.leg;
      return true;
    }
  }
  return false;
}

TEST(MeshSeabed, ScenarioWithAMeshSeabedAndAStructureBuildsOneMesh) {
  MeshScenarioSpec spec;
  spec.extra_bathymetry = R"(, "structures": ["wreck_box.stl"], "mesh_coordinates": "local")";
  auto sc = mesh_scenario(spec);
  ASSERT_TRUE(sc) << sc.error().describe();
  EXPECT_EQ(sc->bathymetry.kind, BathymetrySourceKind::mesh);
  ASSERT_EQ(sc->bathymetry.structure_files.size(), 1u);
  auto env = build_environment(*sc);
  ASSERT_TRUE(env) << env.error().describe();
  EXPECT_FALSE(env->seabed.has_value()) << "the mesh alone is the seabed";
  ASSERT_TRUE(env->seabed_mesh.has_value());
  EXPECT_EQ(env->seabed_mesh->triangle_count(), 8u + 12u);
  EXPECT_EQ(env->seabed_mesh->bounds_min().z, -1100.0);
  EXPECT_EQ(env->seabed_mesh->bounds_max().z, -50.0);
  // The flow is not masked by the mesh: the current cells under the start are valid.
  EXPECT_GT(env->currents.nz(), 0u);
}

TEST(MeshSeabed, LegCrossingTheRidgeBetweenTwoSamplesIsInfeasibleWithTheReason) {
  auto sc = mesh_scenario({});
  ASSERT_TRUE(sc) << sc.error().describe();
  const Evaluated e = evaluate_route(*sc);
  // Every sample is far above the seabed: the ridge is crossed strictly between two samples.
  // At 100 m depth the ridge is 2 * 500 * 50 / 950 = 52.6 m wide; no sample lies within 100 m of it.
  std::size_t crossing_leg = e.points.size();
  for (std::size_t s = 0; s < e.points.size(); ++s) {
    EXPECT_GT(std::fabs(e.points[s].x - 10000.0), 100.0) << "sample " << s << " is on the ridge";
    EXPECT_NEAR(e.points[s].z, -100.0, 1e-6);
    if (s + 1 < e.points.size() && e.points[s].x < 10000.0 && e.points[s + 1].x > 10000.0) crossing_leg = s;
  }
  ASSERT_LT(crossing_leg, e.points.size());
  EXPECT_FALSE(e.result.feasible());
  std::size_t leg = 0;
  ASSERT_TRUE(has_violation(e.result, ConstraintKind::seabed_clearance, &leg));
  EXPECT_EQ(leg, crossing_leg);
  EXPECT_EQ(e.result.min_clearance_m.lo(), 0.0);
  EXPECT_EQ(e.result.min_clearance_m.hi(), 0.0) << "the leg touches the mesh: distance exactly [0, 0]";
  EXPECT_EQ(e.result.violation_count, 1u) << "only the crossing leg violates";
}

TEST(MeshSeabed, RouteAboveTheCrestIsFeasibleWithTheCertifiedClearance) {
  MeshScenarioSpec spec;
  spec.depth_m = 30.0;
  spec.clearance_m = 10.0;
  auto sc = mesh_scenario(spec);
  ASSERT_TRUE(sc) << sc.error().describe();
  const Evaluated e = evaluate_route(*sc);
  EXPECT_TRUE(e.result.feasible()) << e.result.violation_count << " violations, first kind "
                                   << (e.result.violations.empty() ? -1 : static_cast<int>(e.result.violations[0].kind));
  // The nearest seabed is the crest line at -50 m, 20 m below the horizontal route at -30 m
  // (the crest runs along y, the route along x, so the distance is the vertical gap).
  EXPECT_LE(e.result.min_clearance_m.lo(), 20.0);
  EXPECT_GE(e.result.min_clearance_m.hi(), 20.0 - 1e-6);
  EXPECT_GT(e.result.min_clearance_m.lo(), 19.99);
  EXPECT_LT(e.result.min_clearance_m.hi(), 20.01);
}

TEST(MeshSeabed, ClearanceMarginAboveTheDistanceIsAViolationOfTheShortfall) {
  MeshScenarioSpec spec;
  spec.depth_m = 30.0;
  spec.clearance_m = 25.0;
  auto sc = mesh_scenario(spec);
  ASSERT_TRUE(sc);
  const Evaluated e = evaluate_route(*sc);
  EXPECT_FALSE(e.result.feasible());
  ASSERT_FALSE(e.result.violations.empty());
  EXPECT_EQ(e.result.violations[0].kind, ConstraintKind::seabed_clearance);
  EXPECT_NEAR(e.result.violations[0].amount, 5.0, 1e-3) << "25 m required, 20 m available";
}

TEST(MeshSeabed, RouteDivingThroughTheMeshSeabedIsInfeasible) {
  auto sc = mesh_scenario({});
  ASSERT_TRUE(sc);
  // Free points at 1200 m, under the flat part of the TIN (-1000 m): the route goes through it.
  const Evaluated e = evaluate_route(*sc, 1200.0);
  EXPECT_FALSE(e.result.feasible());
  EXPECT_TRUE(has_violation(e.result, ConstraintKind::seabed_clearance));
  EXPECT_EQ(e.result.min_clearance_m.hi(), 0.0);
}

TEST(MeshSeabed, WreckOnTheRouteIsHitAndOneBesideItIsCleared) {
  // The wreck's top is at -150 m: a route at 200 m goes through it, one at 100 m passes 50 m above.
  MeshScenarioSpec spec;
  spec.depth_m = 200.0;
  spec.bathymetry = R"("source": "mesh", "file": "ridge_tin.obj", "structures": ["wreck_box.stl"])";
  auto deep = mesh_scenario(spec);
  ASSERT_TRUE(deep) << deep.error().describe();
  // Free points at 200 m but start/end at 200 m: the ridge (crest -50) is crossed too, so look
  // for the violation on the leg over the wreck (x in [-30.1, -29.9] km).
  const Evaluated e = evaluate_route(*deep);
  bool wreck_leg = false;
  for (const ConstraintViolation& v : e.result.violations) {
    if (v.kind != ConstraintKind::seabed_clearance) continue;
    const Vec3& p = e.points[v.leg];
    const Vec3& q = e.points[v.leg + 1];
    if (std::min(p.x, q.x) <= -29900.0 && std::max(p.x, q.x) >= -30100.0) wreck_leg = true;
  }
  EXPECT_TRUE(wreck_leg) << "the leg through the wreck must be reported";

  // At 100 m the wreck is 50 m below; margin 40 m: the wreck is cleared (the ridge is not, so
  // check the wreck's leg has no violation).
  spec.depth_m = 100.0;
  spec.clearance_m = 40.0;
  auto shallow = mesh_scenario(spec);
  ASSERT_TRUE(shallow);
  const Evaluated f = evaluate_route(*shallow);
  for (const ConstraintViolation& v : f.result.violations) {
    const Vec3& p = f.points[v.leg];
    EXPECT_GT(p.x, -25000.0) << "no violation near the wreck at 100 m with a 40 m margin";
  }
}

TEST(MeshSeabed, StartUnderTheMeshSeabedIsAClearError) {
  MeshScenarioSpec spec;
  spec.depth_m = 1200.0;  // under the TIN's flat part
  auto sc = mesh_scenario(spec);
  ASSERT_TRUE(sc) << sc.error().describe();
  auto env = build_environment(*sc);
  ASSERT_FALSE(env);
  EXPECT_EQ(env.error().code, ErrorCode::position_on_land);
  EXPECT_NE(env.error().message.find("start"), std::string::npos) << env.error().message;
  EXPECT_NE(env.error().message.find("end"), std::string::npos) << "both endpoints reported: " << env.error().message;
  EXPECT_NE(env.error().message.find("under or inside the mesh seabed"), std::string::npos) << env.error().message;
}

TEST(MeshSeabed, MeshWithABorderInsideThePlanningBoxIsRejectedNamingFileAndTriangle) {
  MeshScenarioSpec spec;
  spec.bathymetry = R"("source": "mesh", "file": "open_plate.ply")";
  auto sc = mesh_scenario(spec);
  ASSERT_TRUE(sc) << sc.error().describe();
  auto env = build_environment(*sc);
  ASSERT_FALSE(env);
  EXPECT_EQ(env.error().code, ErrorCode::invalid_data);
  EXPECT_NE(env.error().source.find("open_plate.ply"), std::string::npos) << env.error().describe();
  EXPECT_EQ(env.error().field.rfind("triangles[", 0), 0u) << env.error().describe();
  EXPECT_NE(env.error().message.find("bathymetry.file"), std::string::npos) << env.error().describe();
  EXPECT_NE(env.error().message.find("border inside the planning box"), std::string::npos) << env.error().describe();
  // The same plate as a structure over the ridge TIN (its border is above the seabed): rejected too.
  spec.bathymetry = R"("source": "mesh", "file": "ridge_tin.obj", "structures": ["open_plate.ply"])";
  auto sc2 = mesh_scenario(spec);
  ASSERT_TRUE(sc2);
  auto env2 = build_environment(*sc2);
  ASSERT_FALSE(env2);
  EXPECT_NE(env2.error().source.find("open_plate.ply"), std::string::npos) << env2.error().describe();
}

TEST(MeshSeabed, BadMeshFilesGiveErrorsNamingFileAndField) {
  // Not a mesh (the reader's format error names the file).
  MeshScenarioSpec spec;
  spec.bathymetry = R"("source": "mesh", "file": "garbage.obj")";
  auto sc = mesh_scenario(spec);
  ASSERT_TRUE(sc) << sc.error().describe();
  auto env = build_environment(*sc);
  ASSERT_FALSE(env);
  EXPECT_NE(env.error().source.find("garbage.obj"), std::string::npos) << env.error().describe();
  EXPECT_NE(env.error().message.find("bathymetry.file"), std::string::npos) << env.error().describe();
  // A NaN vertex (binary-free ASCII PLY; CGAL's OBJ reader already refuses "nan"): the field names the vertex.
  spec.bathymetry = R"("source": "mesh", "file": "nan_vertex.ply")";
  auto nan_sc = mesh_scenario(spec);
  ASSERT_TRUE(nan_sc);
  auto nan_env = build_environment(*nan_sc);
  ASSERT_FALSE(nan_env);
  EXPECT_EQ(nan_env.error().code, ErrorCode::non_finite_input);
  EXPECT_EQ(nan_env.error().field.rfind("vertices[", 0), 0u) << nan_env.error().describe();
  // Missing structure file: a validation issue naming the field.
  spec.bathymetry = R"("source": "mesh", "file": "ridge_tin.obj", "structures": ["no_such_wreck.stl"])";
  auto missing = mesh_scenario(spec);
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().field, "bathymetry.structures[0]") << missing.error().describe();
  EXPECT_NE(missing.error().describe().find("bathymetry.structures[0]: file not found"), std::string::npos)
      << missing.error().describe();
  // Metres read as geographic coordinates: the vertex is named and the expectation stated.
  spec.bathymetry = R"("source": "mesh", "file": "ridge_tin.obj", "mesh_coordinates": "geographic")";
  auto geo = mesh_scenario(spec);
  ASSERT_TRUE(geo) << geo.error().describe();
  auto geo_env = build_environment(*geo);
  ASSERT_FALSE(geo_env);
  EXPECT_EQ(geo_env.error().field, "vertices[0]") << geo_env.error().describe();
  EXPECT_NE(geo_env.error().message.find("longitude/latitude"), std::string::npos) << geo_env.error().describe();
  // A wrong type and an unknown value are schema issues.
  spec.bathymetry = R"("source": "mesh", "file": "ridge_tin.obj", "structures": "wreck_box.stl", "mesh_coordinates": "utm")";
  auto typed = mesh_scenario(spec);
  ASSERT_FALSE(typed);
  EXPECT_NE(typed.error().message.find("bathymetry.structures"), std::string::npos) << typed.error().describe();
  EXPECT_NE(typed.error().message.find("bathymetry.mesh_coordinates"), std::string::npos) << typed.error().describe();
}

TEST(MeshSeabed, GeographicVerticesArePutIntoTheLocalFrame) {
  // A closed tetrahedron given in lon/lat/elevation around 125.1 E, 3.0 N; built as a structure
  // over the ridge TIN, its vertices must land where the frame puts those points.
  const std::string path = ::testing::TempDir() + "/geo_tetrahedron.obj";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("v 125.1 3.0 -400\nv 125.11 3.0 -400\nv 125.1 3.01 -400\nv 125.1 3.0 -300\n"
               "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n",
               f);
    std::fclose(f);
  }
  MeshScenarioSpec spec;
  spec.bathymetry = std::string(R"("source": "mesh", "file": "ridge_tin.obj", "structures": [")") + path +
                    R"("], "mesh_coordinates": "geographic")";
  // The TIN is in local metres, so geographic coordinates apply to both: expect the TIN's error.
  auto sc = mesh_scenario(spec);
  ASSERT_TRUE(sc) << sc.error().describe();
  auto env = build_environment(*sc);
  ASSERT_FALSE(env);
  // With a gridded seabed instead (Map 1's built-in), only the tetrahedron is a mesh.
  spec.bathymetry = std::string(R"("source": "builtin", "builtin": "paper-map1", "structures": [")") + path +
                    R"("], "mesh_coordinates": "geographic")";
  auto sc2 = mesh_scenario(spec);
  ASSERT_TRUE(sc2) << sc2.error().describe();
  auto env2 = build_environment(*sc2);
  ASSERT_TRUE(env2) << env2.error().describe();
  ASSERT_TRUE(env2->seabed_mesh);
  auto frame = LocalFrame::create(125.0, 3.0);
  ASSERT_TRUE(frame);
  Vec3 expected;
  {
    const FpEnvironmentGuard fixture_guard;  // the builder converts in the default environment
    expected = frame->to_local({125.11, 3.0, 400.0});
  }
  EXPECT_EQ(env2->seabed_mesh->vertices()[1].x, expected.x);
  EXPECT_EQ(env2->seabed_mesh->vertices()[1].y, expected.y);
  EXPECT_EQ(env2->seabed_mesh->vertices()[1].z, -400.0);
}

// The certifier checks the continuous curve against the mesh: the straight route at 100 m through
// the ridge is never proven clear; the one at 30 m (20 m over the crest, margin 10 m) is proven,
// with a clearance enclosure around the 20 m distance.
TEST(MeshSeabed, CertifierNeverProvesACurveThroughTheRidgeAndProvesOneAboveIt) {
  for (const double depth : {100.0, 30.0}) {
    MeshScenarioSpec spec;
    spec.depth_m = depth;
    spec.clearance_m = 10.0;
    auto sc = mesh_scenario(spec);
    ASSERT_TRUE(sc) << sc.error().describe();
    auto built = build_environment(*sc);
    ASSERT_TRUE(built) << built.error().describe();
    auto env = std::make_shared<const Environment>(std::move(*built));
    auto certifier = Certifier::create(env, certify_options_for(evaluator_options_for(*sc), 0.0));
    ASSERT_TRUE(certifier) << certifier.error().describe();
    std::vector<Vec3> free(4);
    for (std::size_t k = 0; k < free.size(); ++k) {
      free[k] = env->start + (static_cast<double>(k + 1) / 5.0) * (env->end - env->start);
    }
    auto cert = certifier->certify_free_points(free);
    ASSERT_TRUE(cert) << cert.error().describe();
    const PropertyCertificate& clearance = cert->at(CertifiedProperty::seabed_clearance);
    if (depth == 100.0) {
      EXPECT_NE(clearance.verdict, Verdict::Proven) << "a curve through the ridge must not be certified";
      EXPECT_LE(cert->min_vertical_clearance_m.lo(), 0.0);
    } else {
      EXPECT_EQ(clearance.verdict, Verdict::Proven);
      EXPECT_GT(cert->min_vertical_clearance_m.lo(), 10.0);
      EXPECT_LE(cert->min_vertical_clearance_m.lo(), 20.0);
      EXPECT_GE(cert->min_vertical_clearance_m.hi(), 20.0 - 1e-6);
    }
  }
}

// The evaluator skips the mesh query of legs that can neither violate nor be the closest. Over random
// routes of the example scenario (TIN, wreck, 10 m margin), the route's enclosure must equal the
// minimum over every leg queried directly, and the violations must be exactly the legs that touch
// the mesh or whose lower bound is below the margin.
TEST(MeshSeabed, SkippingFarLegsGivesTheSameEnclosureAndViolationsAsQueryingEveryLeg) {
  auto sc = load_scenario(std::string(AUVPLAN_SOURCE_DIR) + "/data/scenarios/mesh-ridge.json");
  ASSERT_TRUE(sc) << sc.error().describe();
  auto built = build_environment(*sc);
  ASSERT_TRUE(built) << built.error().describe();
  auto env = std::make_shared<const Environment>(std::move(*built));
  EvaluatorOptions options = evaluator_options_for(*sc);
  options.max_recorded_violations = 200;  // record every leg's violation
  auto ev = Evaluator::create(env, options);
  ASSERT_TRUE(ev);
  auto ws = ev->make_workspace();
  RandomStream rs(testing::test_seed("MeshSeabed.SkippingFarLegs"));
  // Not scaled below 60: the test also checks that the random routes include both kinds (hitting
  // and clearing the meshes), which a tenth of the cases (sanitizer runs) does not guarantee.
  const std::uint64_t cases = std::max<std::uint64_t>(testing::scaled_cases(60), 60);
  std::size_t with_contact = 0, without = 0;
  const RegionBox& box = env->region;
  std::vector<Vec3> free(ev->route().free_point_count());
  for (std::uint64_t n = 0; n < cases; ++n) {
    // Free points anywhere in the box; every other route keeps them 5-40 m deep, which lets it
    // pass over the ridge's crest (50 m) or not, depending on how the curve meets it.
    for (Vec3& f : free) {
      f = {rs.uniform(box.min_x_m, box.max_x_m), rs.uniform(box.min_y_m, box.max_y_m),
           n % 2 == 0 ? rs.uniform(-40.0, -5.0) : rs.uniform(box.min_z_m, box.max_z_m)};
    }
    const EvaluationResult& r = ev->evaluate_free_points(free, ws);
    const std::span<const Vec3> pts = ws.points();
    double lo = std::numeric_limits<double>::infinity(), hi = lo;
    std::vector<std::size_t> expected_legs;
    ASSERT_EQ(pts.front(), env->start);
    for (std::size_t leg = 0; leg + 1 < pts.size(); ++leg) {
      auto m = segment_mesh_distance(FpEnvironmentGuard(), *env->seabed_mesh, Segment3{pts[leg], pts[leg + 1]},
                                     MeshSeed::bvh_only);
      ASSERT_TRUE(m);
      lo = std::min(lo, m->distance_m.lo());
      hi = std::min(hi, m->distance_m.hi());
      if (m->in_contact == Verdict::Proven || m->distance_m.lo() < options.clearance_margin_m) expected_legs.push_back(leg);
    }
    EXPECT_EQ(r.min_clearance_m.lo(), lo) << "case " << n;
    EXPECT_EQ(r.min_clearance_m.hi(), hi) << "case " << n;
    std::vector<std::size_t> reported;
    for (const ConstraintViolation& v : r.violations) {
      if (v.kind == ConstraintKind::seabed_clearance) reported.push_back(v.leg);
    }
    EXPECT_EQ(reported, expected_legs) << "case " << n;
    (hi == 0.0 ? with_contact : without) += 1;
  }
  EXPECT_GT(with_contact, 0u) << "some random routes must hit the ridge or the wreck";
  EXPECT_GT(without, 0u) << "some random routes must clear the meshes";
}

}  // namespace
}  // namespace auvplan
