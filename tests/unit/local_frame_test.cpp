// LocalFrame: round trips, the distortion bound over the paper's regions, the convergence sign.
#include "auvplan/environment/local_frame.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/hostile_fp.hpp"
#include "support/test_seed.hpp"

namespace auvplan {
namespace {

const GeoBox kMap1{123.0, 127.0, 1.0, 5.0};
const GeoBox kMap2{23.0, 27.0, 32.0, 36.0};

TEST(LocalFrame, OriginMapsToZeroAndDepthToMinusZ) {
  auto frame = LocalFrame::create(125.0, 3.0);
  ASSERT_TRUE(frame);
  const Vec3 p = frame->to_local({125.0, 3.0, 250.0});
  EXPECT_NEAR(p.x, 0.0, 1e-9);
  EXPECT_NEAR(p.y, 0.0, 1e-9);
  EXPECT_EQ(p.z, -250.0);
}

TEST(LocalFrame, RoundTripsWithinMicrometresOverRandomPointsOfBothMaps) {
  RandomStream rng(testing::test_seed("LocalFrame.RoundTrips"));
  for (const GeoBox& box : {kMap1, kMap2}) {
    auto frame = LocalFrame::create(0.5 * (box.lon_min_deg + box.lon_max_deg), 0.5 * (box.lat_min_deg + box.lat_max_deg));
    ASSERT_TRUE(frame);
    for (std::uint64_t n = 0; n < testing::scaled_cases(20000); ++n) {
      const GeoPoint g{box.lon_min_deg + 4.0 * rng.uniform01(), box.lat_min_deg + 4.0 * rng.uniform01(),
                       3000.0 * rng.uniform01()};
      const GeoPoint back = frame->to_geographic(frame->to_local(g));
      // 1e-10 degrees is about 11 micrometres.
      ASSERT_NEAR(back.lon_deg, g.lon_deg, 1e-10);
      ASSERT_NEAR(back.lat_deg, g.lat_deg, 1e-10);
      ASSERT_EQ(back.depth_m, g.depth_m);
      const Vec3 local = frame->to_local(g);
      const Vec3 again = frame->to_local(frame->to_geographic(local));
      ASSERT_NEAR(again.x, local.x, 1e-6);
      ASSERT_NEAR(again.y, local.y, 1e-6);
    }
  }
}

TEST(LocalFrame, MeasuredDistortionStaysWithinTheScaleBoundOnBothPaperMaps) {
  for (const GeoBox& box : {kMap1, kMap2}) {
    auto frame = LocalFrame::create(0.5 * (box.lon_min_deg + box.lon_max_deg), 0.5 * (box.lat_min_deg + box.lat_max_deg));
    ASSERT_TRUE(frame);
    const FrameDistortion d = frame->distortion(box, 9);
    std::printf("[ frame    ] box %.0f-%.0f E %.0f-%.0f N: k in [%.9f, %.9f], bound %.3e, measured %.3e over %zu pairs, "
                "max convergence %.4f deg\n",
                box.lon_min_deg, box.lon_max_deg, box.lat_min_deg, box.lat_max_deg, d.scale_min, d.scale_max,
                d.scale_bound, d.measured_max_relative_error, d.pairs, d.max_convergence_deg);
    EXPECT_EQ(d.pairs, 81u * 80u / 2u);
    EXPECT_GE(d.scale_min, 1.0 - 1e-12);  // k0 = 1 on the central meridian, k >= 1 elsewhere
    EXPECT_LE(d.measured_max_relative_error, d.scale_bound * (1.0 + 1e-6) + 1e-12);
    EXPECT_LT(d.scale_bound, 1e-3);
    const FrameInfo info = frame->info(box);
    EXPECT_LT(info.max_distance_distortion, 1e-3);
    EXPECT_FALSE(info.method.empty());
  }
}

TEST(LocalFrame, ConvergenceRotatesGeographicEastIntoTheLocalDirection) {
  auto frame = LocalFrame::create(25.0, 34.0);
  ASSERT_TRUE(frame);
  // At the NE corner of Map 2, step 100 m due east along the parallel direction (tiny step, so the
  // local direction of the step is the local direction of geographic east there).
  const double lon = 27.0, lat = 36.0;
  const double dlon = 100.0 / (111320.0 * std::cos(lat * M_PI / 180.0));
  const Vec3 a = frame->to_local({lon, lat, 0.0});
  const Vec3 b = frame->to_local({lon + dlon, lat, 0.0});
  const double local_dir_deg = std::atan2(b.y - a.y, b.x - a.x) * 180.0 / M_PI;
  const double gamma = frame->convergence_deg(lon, lat);
  EXPECT_GT(std::fabs(gamma), 1.0);  // about 2 sin(36 deg) = 1.18 degrees
  EXPECT_NEAR(local_dir_deg, 0.0 + gamma, 1e-3);
}

TEST(LocalFrame, InnerRegionLiesInsideTheGeographicBox) {
  auto frame = LocalFrame::create(25.0, 34.0);
  ASSERT_TRUE(frame);
  const RegionBox r = frame->inner_region(kMap2, 0.0, 1500.0);
  EXPECT_EQ(r.min_z_m, -1500.0);
  EXPECT_EQ(r.max_z_m, -0.0);
  for (int s = 0; s <= 200; ++s) {
    const double f = s / 200.0;
    for (const Vec3& p : {Vec3{r.min_x_m + f * (r.max_x_m - r.min_x_m), r.min_y_m, 0.0},
                          Vec3{r.min_x_m + f * (r.max_x_m - r.min_x_m), r.max_y_m, 0.0},
                          Vec3{r.min_x_m, r.min_y_m + f * (r.max_y_m - r.min_y_m), 0.0},
                          Vec3{r.max_x_m, r.min_y_m + f * (r.max_y_m - r.min_y_m), 0.0}}) {
      const GeoPoint g = frame->to_geographic(p);
      ASSERT_GE(g.lon_deg, kMap2.lon_min_deg);
      ASSERT_LE(g.lon_deg, kMap2.lon_max_deg);
      ASSERT_GE(g.lat_deg, kMap2.lat_min_deg);
      ASSERT_LE(g.lat_deg, kMap2.lat_max_deg);
    }
  }
  // The box loses little: Map 2 is about 370 x 445 km.
  EXPECT_GT(r.max_x_m - r.min_x_m, 350e3);
  EXPECT_GT(r.max_y_m - r.min_y_m, 440e3);
}

// Every public function of the frame holds an FpEnvironmentGuard: a caller in a directed rounding
// mode, with or without FTZ/DAZ, gets the very doubles of the default environment (without the
// guards, the origin's northing and every projected point moved by ulps, which changed a mesh
// vertex of MeshSeabed.GeographicVerticesArePutIntoTheLocalFrame in the hostile-FP run).
TEST(LocalFrame, ConversionsDoNotDependOnTheCallersFpEnvironment) {
  RandomStream rng(testing::test_seed("LocalFrame.CallerFpEnvironment"));
  for (const GeoBox& box : {kMap1, kMap2}) {
    const double lon0 = 0.5 * (box.lon_min_deg + box.lon_max_deg);
    const double lat0 = 0.5 * (box.lat_min_deg + box.lat_max_deg) + 0.123456789;
    auto frame = LocalFrame::create(lon0, lat0);
    ASSERT_TRUE(frame);
    const RegionBox region = frame->inner_region(box, 0.0, 1500.0);
    const FrameDistortion distortion = frame->distortion(box, 4);
    for (int n = 0; n < 50; ++n) {
      const GeoPoint g{rng.uniform(box.lon_min_deg, box.lon_max_deg), rng.uniform(box.lat_min_deg, box.lat_max_deg),
                       rng.uniform(0.0, 1500.0)};
      const Vec3 local = frame->to_local(g);
      const GeoPoint back = frame->to_geographic(local);
      const double gamma = frame->convergence_deg(g.lon_deg, g.lat_deg);
      const double k = frame->point_scale(g.lon_deg, g.lat_deg);
      for (const testing::HostileFpEnvironment& e : testing::kHostileFpEnvironments) {
        struct Results {
          Expected<LocalFrame> frame;
          Vec3 local;
          GeoPoint back;
          double gamma, k;
          RegionBox region;
          FrameDistortion distortion;
        };
        const Results r = testing::in_fp_environment(e, [&] {
          auto f = LocalFrame::create(lon0, lat0);
          const Vec3 l = f ? f->to_local(g) : Vec3{};
          return Results{f, l, f ? f->to_geographic(local) : GeoPoint{},
                         f ? f->convergence_deg(g.lon_deg, g.lat_deg) : 0.0, f ? f->point_scale(g.lon_deg, g.lat_deg) : 0.0,
                         f && n == 0 ? f->inner_region(box, 0.0, 1500.0) : region,
                         f && n == 0 ? f->distortion(box, 4) : distortion};
        });
        ASSERT_TRUE(r.frame) << e.name;
        EXPECT_EQ(r.local.x, local.x) << e.name << " case " << n;
        EXPECT_EQ(r.local.y, local.y) << e.name << " case " << n;
        EXPECT_EQ(r.local.z, local.z) << e.name << " case " << n;
        EXPECT_EQ(r.back.lon_deg, back.lon_deg) << e.name << " case " << n;
        EXPECT_EQ(r.back.lat_deg, back.lat_deg) << e.name << " case " << n;
        EXPECT_EQ(r.gamma, gamma) << e.name << " case " << n;
        EXPECT_EQ(r.k, k) << e.name << " case " << n;
        EXPECT_EQ(r.region.min_x_m, region.min_x_m) << e.name;
        EXPECT_EQ(r.region.max_y_m, region.max_y_m) << e.name;
        EXPECT_EQ(r.distortion.measured_max_relative_error, distortion.measured_max_relative_error) << e.name;
        EXPECT_EQ(r.distortion.scale_max, distortion.scale_max) << e.name;
      }
    }
  }
}

TEST(LocalFrame, RejectsNonFiniteAndPolarOrigins) {
  EXPECT_EQ(LocalFrame::create(std::nan(""), 0.0).error().code, ErrorCode::non_finite_input);
  EXPECT_EQ(LocalFrame::create(0.0, 89.9).error().code, ErrorCode::out_of_domain);
}

}  // namespace
}  // namespace auvplan
