// Enclosure tests of segment_mesh_distance (include/auvplan/geometry/triangle_mesh.hpp) against
// an exact oracle written independently of the implementation: the squared distance between a
// segment and a triangle is the minimum of the convex quadratic |A + s D - T0 - u E1 - v E2|^2
// over s in [0, 1], u, v >= 0, u + v <= 1. Its minimum is attained at the unique minimiser of the
// restriction to the affine hull of some face of that prism (the lowest-dimensional face holding
// a minimiser; see docs/numerics-mesh.md), so the oracle solves the normal equations on all 21
// faces in GMP rationals, keeps the solutions that lie in the prism and takes the least value.
// It uses no CGAL distance function, so a bug in CGAL's (which the implementation uses) cannot
// hide here. Degenerate triangles and zero-length segments need no special case: singular faces
// are skipped and a lower-dimensional face carries the minimum.
#include "auvplan/geometry/triangle_mesh.hpp"
#include "auvplan/geometry/fp_environment.hpp"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "support/test_seed.hpp"

namespace {

using auvplan::MeshDistance;
using auvplan::RandomStream;
using auvplan::Segment3;
using auvplan::TriangleIndices;
using auvplan::TriangleMesh;
using auvplan::Vec3;
using auvplan::Verdict;
using Q = mpq_class;

// ---- the exact oracle ---------------------------------------------------------------------------

struct QVec {
  Q x, y, z;
};
QVec to_q(const Vec3& v) { return {Q(v.x), Q(v.y), Q(v.z)}; }
QVec operator-(const QVec& a, const QVec& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
QVec operator+(const QVec& a, const QVec& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
QVec scale(const Q& s, const QVec& a) { return {s * a.x, s * a.y, s * a.z}; }
Q dotq(const QVec& a, const QVec& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

Q det2(const Q& a, const Q& b, const Q& c, const Q& d) { return a * d - b * c; }
Q det3(const std::array<std::array<Q, 3>, 3>& m) {
  return m[0][0] * det2(m[1][1], m[1][2], m[2][1], m[2][2]) - m[0][1] * det2(m[1][0], m[1][2], m[2][0], m[2][2]) +
         m[0][2] * det2(m[1][0], m[1][1], m[2][0], m[2][1]);
}

// Exact squared distance between the closed segment s and the closed triangle v.
Q oracle_squared_distance(const Segment3& s, const std::array<Vec3, 3>& v) {
  const QVec a = to_q(s.a);
  const QVec d = to_q(s.b) - a;
  const QVec t0 = to_q(v[0]);
  const QVec e1 = to_q(v[1]) - t0;
  const QVec e2 = to_q(v[2]) - t0;
  const QVec c0 = a - t0;
  // residual(w) = c0 + w0 * d - w1 * e1 - w2 * e2: columns g[k].
  const std::array<QVec, 3> g{d, scale(Q(-1), e1), scale(Q(-1), e2)};
  std::array<std::array<Q, 3>, 3> h;
  std::array<Q, 3> lin;
  for (std::size_t i = 0; i < 3; ++i) {
    lin[i] = dotq(g[i], c0);
    for (std::size_t j = 0; j < 3; ++j) h[i][j] = dotq(g[i], g[j]);
  }
  auto residual_sq = [&](const std::array<Q, 3>& w) {
    const QVec r = c0 + scale(w[0], g[0]) + scale(w[1], g[1]) + scale(w[2], g[2]);
    return dotq(r, r);
  };
  struct Face {
    std::array<Q, 3> base;
    std::vector<std::array<Q, 3>> dirs;
  };
  // Segment part: s = 0, s = 1, s free; triangle part: 3 vertices, 3 edges, the interior.
  const std::array<std::pair<Q, bool>, 3> s_parts{{{Q(0), false}, {Q(1), false}, {Q(0), true}}};
  struct TriPart {
    Q u, v;
    std::vector<std::pair<Q, Q>> dirs;
  };
  const std::array<TriPart, 7> t_parts{{{Q(0), Q(0), {}},
                                        {Q(1), Q(0), {}},
                                        {Q(0), Q(1), {}},
                                        {Q(0), Q(0), {{Q(1), Q(0)}}},
                                        {Q(0), Q(0), {{Q(0), Q(1)}}},
                                        {Q(1), Q(0), {{Q(-1), Q(1)}}},
                                        {Q(0), Q(0), {{Q(1), Q(0)}, {Q(0), Q(1)}}}}};
  std::optional<Q> best;
  for (const auto& [s_value, s_free] : s_parts) {
    for (const TriPart& tp : t_parts) {
      Face face{{s_value, tp.u, tp.v}, {}};
      if (s_free) face.dirs.push_back({Q(1), Q(0), Q(0)});
      for (const auto& [du, dv] : tp.dirs) face.dirs.push_back({Q(0), du, dv});
      const std::size_t k = face.dirs.size();
      std::array<Q, 3> w = face.base;
      if (k > 0) {
        // Reduced normal equations (M^T H M) y = -M^T (lin + H base).
        std::array<Q, 3> grad;
        for (std::size_t i = 0; i < 3; ++i) {
          grad[i] = lin[i];
          for (std::size_t j = 0; j < 3; ++j) grad[i] += h[i][j] * face.base[j];
        }
        std::array<std::array<Q, 3>, 3> m{};
        std::array<Q, 3> rhs{};
        for (std::size_t p = 0; p < 3; ++p) {
          for (std::size_t q = 0; q < 3; ++q) m[p][q] = (p == q) ? Q(1) : Q(0);
        }
        for (std::size_t p = 0; p < k; ++p) {
          rhs[p] = 0;
          for (std::size_t i = 0; i < 3; ++i) rhs[p] -= face.dirs[p][i] * grad[i];
          for (std::size_t q = 0; q < k; ++q) {
            Q value = 0;
            for (std::size_t i = 0; i < 3; ++i) {
              for (std::size_t j = 0; j < 3; ++j) {
                value += face.dirs[p][i] * h[i][j] * face.dirs[q][j];
              }
            }
            m[p][q] = value;
          }
        }
        const Q det = det3(m);  // identity-padded, so this is the k x k determinant
        if (det == 0) continue;  // not a unique minimiser: a lower-dimensional face carries it
        std::array<Q, 3> y;
        for (std::size_t p = 0; p < k; ++p) {
          auto mp = m;
          for (std::size_t r = 0; r < 3; ++r) mp[r][p] = rhs[r];
          y[p] = det3(mp) / det;
        }
        for (std::size_t p = 0; p < k; ++p) {
          for (std::size_t i = 0; i < 3; ++i) w[i] += y[p] * face.dirs[p][i];
        }
      }
      if (w[0] < 0 || w[0] > 1 || w[1] < 0 || w[2] < 0 || w[1] + w[2] > 1) continue;
      const Q value = residual_sq(w);
      if (!best || value < *best) best = value;
    }
  }
  return *best;  // the vertex-vertex faces are always feasible
}

std::array<Vec3, 3> corners(const std::vector<Vec3>& vertices, const TriangleIndices& t) {
  return {vertices[t[0]], vertices[t[1]], vertices[t[2]]};
}

// Exact squared box gap between the segment's and the triangle's bounding boxes: a lower bound of
// the squared distance, used only to skip triangles that cannot beat the current minimum.
Q box_gap_squared(const Segment3& s, const std::array<Vec3, 3>& v) {
  Q sum = 0;
  auto axis = [&](double sa, double sb, double p, double q, double r) {
    const double slo = std::min(sa, sb), shi = std::max(sa, sb);
    const double tlo = std::min({p, q, r}), thi = std::max({p, q, r});
    if (tlo > shi) {
      const Q g = Q(tlo) - Q(shi);
      sum += g * g;
    } else if (slo > thi) {
      const Q g = Q(slo) - Q(thi);
      sum += g * g;
    }
  };
  axis(s.a.x, s.b.x, v[0].x, v[1].x, v[2].x);
  axis(s.a.y, s.b.y, v[0].y, v[1].y, v[2].y);
  axis(s.a.z, s.b.z, v[0].z, v[1].z, v[2].z);
  return sum;
}

// Exact minimum over every triangle (optionally skipping those whose exact box gap already
// exceeds the best value, which does not change the minimum).
Q oracle_mesh_squared_distance(const std::vector<Vec3>& vertices, const std::vector<TriangleIndices>& triangles,
                               const Segment3& s, bool skip_by_box) {
  // Visit order only matters for speed: nearest boxes first (approximate doubles), then the exact
  // box test decides the skip.
  std::vector<std::pair<double, std::size_t>> visit;
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    visit.emplace_back(skip_by_box ? box_gap_squared(s, corners(vertices, triangles[i])).get_d() : 0.0, i);
  }
  if (skip_by_box) std::sort(visit.begin(), visit.end());
  std::optional<Q> best;
  for (const auto& [approximate_gap, index] : visit) {
    const auto v = corners(vertices, triangles[index]);
    if (skip_by_box && best && box_gap_squared(s, v) >= *best) continue;
    const Q d = oracle_squared_distance(s, v);
    if (!best || d < *best) best = d;
    if (*best == 0) break;
  }
  return *best;
}

// ---- checking one case ----------------------------------------------------------------------------

struct Tally {
  std::size_t certified = 0;
  std::size_t fallbacks = 0;
  std::size_t seeded = 0;
  std::size_t cases = 0;
  std::size_t violations = 0;
  std::size_t contacts = 0;
  std::size_t errors = 0;
  double max_relative_width = 0.0;          // over all positive distances
  double max_relative_width_clear = 0.0;    // over distances > 1e-6 * coordinate scale
  double max_absolute_width = 0.0;
  double max_width_over_scale = 0.0;        // width / max(1 m, largest |coordinate|)
};

// Returns a description of the failure, or an empty string.
std::string check_case(const TriangleMesh& mesh, const Segment3& s, const Q& exact_sq, Tally& tally) {
  ++tally.cases;
  const auto result = auvplan::segment_mesh_distance(mesh, s);
  if (!result) {
    ++tally.errors;
    return "error: " + result.error().describe();
  }
  // The comparisons with the exact value (GMP conversions of the bounds) in the default
  // environment, also when the process runs hostile (AUVPLAN_HOSTILE_FP=1, DAZ).
  const auvplan::FpEnvironmentGuard oracle_environment;
  const MeshDistance& d = *result;
  tally.certified += d.triangles_certified;
  tally.fallbacks += d.exact_fallbacks;
  tally.seeded += d.seeded_by_fcl ? 1 : 0;
  const double lo = d.distance_m.lo();
  const double hi = d.distance_m.hi();
  std::string problem;
  if (!(lo >= 0.0) || !(lo <= hi) || !std::isfinite(hi)) problem = "malformed interval";
  if (problem.empty() && !(Q(lo) * Q(lo) <= exact_sq && exact_sq <= Q(hi) * Q(hi))) problem = "enclosure misses exact value";
  if (exact_sq == 0) {
    ++tally.contacts;
    if (problem.empty() && (lo != 0.0 || d.in_contact == Verdict::Refuted)) problem = "contact not reported";
  } else if (problem.empty() && d.in_contact == Verdict::Proven) {
    problem = "contact claimed for a positive distance";
  }
  if (problem.empty() && d.nearest_triangle >= mesh.triangle_count()) problem = "nearest_triangle out of range";
  // The unseeded traversal (MeshSeed::bvh_only, the evaluator's allocation-free query) must be as
  // rigorous: same checks against the oracle (its statistics are not tallied).
  if (problem.empty()) {
    const auto unseeded = auvplan::segment_mesh_distance(auvplan::FpEnvironmentGuard(), mesh, s, auvplan::MeshSeed::bvh_only);
    if (!unseeded) {
      problem = "bvh_only: error " + unseeded.error().describe();
    } else {
      const double ulo = unseeded->distance_m.lo(), uhi = unseeded->distance_m.hi();
      if (!(ulo >= 0.0) || !(ulo <= uhi) || !std::isfinite(uhi)) problem = "bvh_only: malformed interval";
      if (problem.empty() && !(Q(ulo) * Q(ulo) <= exact_sq && exact_sq <= Q(uhi) * Q(uhi))) {
        problem = "bvh_only: enclosure misses exact value";
      }
      if (problem.empty() && (exact_sq == 0) != (unseeded->in_contact == Verdict::Proven)) {
        problem = "bvh_only: contact verdict wrong";
      }
    }
  }
  if (!problem.empty()) {
    ++tally.violations;
    char buffer[512];
    std::snprintf(buffer, sizeof buffer,
                  "%s: segment (%.17g, %.17g, %.17g)-(%.17g, %.17g, %.17g), enclosure [%.17g, %.17g], exact %.17g, "
                  "contact %s",
                  problem.c_str(), s.a.x, s.a.y, s.a.z, s.b.x, s.b.y, s.b.z, lo, hi, std::sqrt(exact_sq.get_d()),
                  std::string(auvplan::verdict_name(d.in_contact)).c_str());
    return buffer;
  }
  const double exact = std::sqrt(exact_sq.get_d());
  const double scale = std::max({1.0, std::fabs(s.a.x), std::fabs(s.a.y), std::fabs(s.a.z), std::fabs(s.b.x),
                                 std::fabs(s.b.y), std::fabs(s.b.z)});
  tally.max_absolute_width = std::max(tally.max_absolute_width, hi - lo);
  tally.max_width_over_scale = std::max(tally.max_width_over_scale, (hi - lo) / scale);
  if (exact > 0.0) tally.max_relative_width = std::max(tally.max_relative_width, (hi - lo) / exact);
  if (exact > 1e-6 * scale) tally.max_relative_width_clear = std::max(tally.max_relative_width_clear, (hi - lo) / exact);
  return {};
}

void report(const char* name, const Tally& t) {
  std::printf("[ stats    ] %s: %zu cases, %zu violations, %zu errors, %zu contacts, max width %.3g m (%.3g of the "
              "coordinate scale), max relative width %.3g (%.3g for distances > 1e-6 scale); %.2f triangles "
              "certified per query, %zu exact fallbacks, %zu FCL-seeded\n",
              name, t.cases, t.violations, t.errors, t.contacts, t.max_absolute_width, t.max_width_over_scale,
              t.max_relative_width, t.max_relative_width_clear,
              static_cast<double>(t.certified) / static_cast<double>(t.cases), t.fallbacks, t.seeded);
}

// ---- random inputs ----------------------------------------------------------------------------------

// Coordinates on a dyadic lattice (multiples of 2^-6 times a power-of-two scale) make exact
// touching, collinear and coplanar configurations common; "generic" ones use full doubles.
struct Sampler {
  RandomStream rng;
  bool lattice = true;
  double scale = 1.0;
  Vec3 offset;

  double coordinate(double half_range) {
    if (lattice) return std::round(rng.uniform(-half_range, half_range) * 64.0) / 64.0 * scale;
    return rng.uniform(-half_range, half_range) * scale;
  }
  Vec3 point(double half_range) {
    return Vec3{coordinate(half_range), coordinate(half_range), coordinate(half_range)} + offset;
  }
};

struct RandomMesh {
  std::vector<Vec3> vertices;
  std::vector<TriangleIndices> triangles;
};

RandomMesh random_mesh(Sampler& sampler) {
  RandomMesh m;
  const std::size_t nv = 3 + sampler.rng.uniform_index(8);
  for (std::size_t i = 0; i < nv; ++i) m.vertices.push_back(sampler.point(8.0));
  // Exactly collinear extra vertices (lattice coordinates keep 2p - q and (p + q) / 2 exact).
  if (sampler.rng.uniform01() < 0.3) {
    const Vec3 p = m.vertices[0], q = m.vertices[1];
    m.vertices.push_back(2.0 * p - q);
    m.vertices.push_back(0.5 * (p + q));
  }
  if (sampler.rng.uniform01() < 0.2) m.vertices.push_back(m.vertices[2]);  // duplicate vertex
  const auto n = static_cast<std::uint32_t>(m.vertices.size());
  const std::size_t nt = sampler.rng.uniform01() < 0.25 ? 1 : 1 + sampler.rng.uniform_index(12);
  for (std::size_t t = 0; t < nt; ++t) {
    TriangleIndices tri{static_cast<std::uint32_t>(sampler.rng.uniform_index(n)),
                        static_cast<std::uint32_t>(sampler.rng.uniform_index(n)),
                        static_cast<std::uint32_t>(sampler.rng.uniform_index(n))};
    if (sampler.rng.uniform01() < 0.1) tri = {0, 1, n - 1};  // often collinear or duplicate
    m.triangles.push_back(tri);
  }
  return m;
}

// Segment kinds chosen to hit the touching and degenerate configurations.
Segment3 random_segment(Sampler& sampler, const RandomMesh& m, int kind) {
  auto& rng = sampler.rng;
  const TriangleIndices& t = m.triangles[rng.uniform_index(m.triangles.size())];
  const Vec3 p = m.vertices[t[0]], q = m.vertices[t[1]], r = m.vertices[t[2]];
  const Vec3 far = sampler.point(12.0);
  switch (kind) {
    case 0: return {sampler.point(12.0), far};                         // anywhere
    case 1: return {far, far};                                          // zero length
    case 2: return {p, far};                                            // endpoint on a vertex
    case 3: return {0.5 * (p + q), far};                                // endpoint on an edge
    case 4: return {0.25 * (p + q + 2.0 * r), far};                     // endpoint in the face
    case 5: return {(-0.5) * p + 0.75 * q + 0.75 * r, 1.5 * p + (-0.25) * q + (-0.25) * r};  // in the plane
    case 6: {                                                           // through the face
      const Vec3 n = cross(q - p, r - p);
      const Vec3 c = 0.25 * (p + q + 2.0 * r);
      return {c + 0.5 * n, c - 0.25 * n};
    }
    case 7: {                                                           // near-parallel to an edge
      const double tiny = std::ldexp(1.0, -30 - static_cast<int>(rng.uniform_index(20)));
      return {p + Vec3{tiny, -tiny, tiny}, q + Vec3{-tiny, tiny, 2.0 * tiny}};
    }
    case 8: return {1.5 * p - 0.5 * q, 0.25 * p + 0.75 * q};            // along an edge, overlapping
    case 9: {                                                           // a hair above a vertex
      const double tiny = std::ldexp(1.0, -40 - static_cast<int>(rng.uniform_index(12)));
      return {p + Vec3{0, 0, tiny}, p + Vec3{tiny, 0, 2 * tiny}};
    }
    default: return {r, r};                                             // a point on a vertex
  }
}

// (a) and (b): random segments against random meshes, >= 10^4 cases, exact oracle over every
// triangle.
TEST(MeshDistanceProperty, EnclosureContainsExactDistanceForRandomSegmentsAndMeshes) {
  const std::uint64_t seed = auvplan::testing::test_seed("MeshDistanceProperty.RandomSegmentsAndMeshes");
  const std::uint64_t cases = auvplan::testing::scaled_cases(10000);
  constexpr std::uint64_t kSegmentsPerMesh = 4;
  Tally tally;
  std::vector<std::string> failures;
  for (std::uint64_t m = 0; m * kSegmentsPerMesh < cases; ++m) {
    Sampler sampler{RandomStream::derive(seed, m), true, 1.0, {}};
    sampler.lattice = sampler.rng.uniform01() < 0.7;
    sampler.scale = std::ldexp(1.0, static_cast<int>(sampler.rng.uniform_index(8)) - 3);
    if (sampler.rng.uniform01() < 0.25) sampler.offset = {1e6, -1e6, 2.5e5};  // UTM-sized
    const RandomMesh rm = random_mesh(sampler);
    auto mesh = TriangleMesh::create(rm.vertices, rm.triangles);
    ASSERT_TRUE(mesh) << mesh.error().describe();
    for (std::uint64_t k = 0; k < kSegmentsPerMesh; ++k) {
      // 40 % unconstrained segments, the rest spread over the touching/degenerate kinds.
      const int kind = sampler.rng.uniform01() < 0.4 ? 0 : static_cast<int>(sampler.rng.uniform_index(11));
      const Segment3 s = random_segment(sampler, rm, kind);
      const Q exact = oracle_mesh_squared_distance(rm.vertices, rm.triangles, s, false);
      const std::string problem = check_case(*mesh, s, exact, tally);
      if (!problem.empty() && failures.size() < 10) failures.push_back("mesh " + std::to_string(m) + " kind " +
                                                                       std::to_string(kind) + ": " + problem);
    }
  }
  report("random meshes", tally);
  for (const auto& f : failures) ADD_FAILURE() << f;
  EXPECT_EQ(tally.violations, 0u);
  EXPECT_GE(tally.cases, cases);
  EXPECT_GT(tally.contacts, tally.cases / 20);  // the generator really produces contacts
}

// (b) Named touching and degenerate configurations, at the origin and at UTM-sized offsets.
struct NamedCase {
  const char* name;
  std::vector<Vec3> vertices;
  std::vector<TriangleIndices> triangles;
  Segment3 segment;
  bool contact;
};

std::vector<NamedCase> named_cases() {
  const std::vector<Vec3> tri{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<TriangleIndices> one{{0, 1, 2}};
  return {
      {"endpoint on a vertex", tri, one, {{0, 0, 0}, {0, 0, 5}}, true},
      {"endpoint on an edge", tri, one, {{0.5, 0, 0}, {0.5, -3, 4}}, true},
      {"endpoint on the hypotenuse", tri, one, {{0.5, 0.5, 0}, {3, 3, 3}}, true},
      {"endpoint in the face", tri, one, {{0.25, 0.25, 0}, {0.25, 0.25, 3}}, true},
      {"crossing the face", tri, one, {{0.25, 0.25, -1}, {0.25, 0.25, 1}}, true},
      {"in the plane, outside", tri, one, {{2, 0, 0}, {2, 1, 0}}, false},
      {"in the plane, crossing", tri, one, {{-1, 0.25, 0}, {2, 0.25, 0}}, true},
      {"in the plane, touching a vertex", tri, one, {{1, 0, 0}, {2, 0, 0}}, true},
      {"along an edge", tri, one, {{-1, 0, 0}, {0.5, 0, 0}}, true},
      {"parallel above the face", tri, one, {{-1, 0.25, 1}, {2, 0.25, 1}}, false},
      {"near-parallel above an edge", tri, one, {{-5, -1e-9, 1e-12}, {5, -1e-9, 2e-12}}, false},
      {"zero length on the face", tri, one, {{0.25, 0.25, 0}, {0.25, 0.25, 0}}, true},
      {"zero length a subnormal above the face", tri, one, {{0.25, 0.25, 1e-310}, {0.25, 0.25, 1e-310}}, false},
      {"zero length off the triangle", tri, one, {{1, 1, 1}, {1, 1, 1}}, false},
      {"collinear triangle touched", {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, one, {{1, 0, 0}, {1, 1, 1}}, true},
      {"collinear triangle crossed", {{0, 0, 0}, {2, 0, 0}, {1, 0, 0}}, one, {{1.5, -1, 0}, {1.5, 1, 0}}, true},
      {"collinear triangle missed", {{0, 0, 0}, {2, 0, 0}, {1, 0, 0}}, one, {{1.5, -1, 1}, {1.5, 1, 1}}, false},
      {"collinear triangle, segment along it", {{0, 0, 0}, {2, 0, 0}, {1, 0, 0}}, one, {{3, 0, 0}, {1.5, 0, 0}}, true},
      {"point triangle hit by a point", {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}}, one, {{1, 1, 1}, {1, 1, 1}}, true},
      {"point triangle near a point", {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}}, one, {{1, 1, 2}, {1, 1, 2}}, false},
      {"point triangle on the segment", {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}}, one, {{0, 0, 0}, {2, 2, 2}}, true},
      {"duplicate vertices", {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}}, one, {{0.5, 1, 0}, {0.5, 2, 0}}, false},
      {"sliver triangle", {{0, 0, 0}, {1, 0, 0}, {0.5, 1e-300, 0}}, one, {{0.5, 0, 1}, {0.5, 0, -1}}, true},
      {"two faces sharing the touched edge", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}}, {{0, 1, 2}, {0, 3, 1}},
       {{0.5, 0, 0}, {0.5, 0, 1}}, true},
  };
}

TEST(MeshDistanceProperty, TouchingAndDegenerateContactsAreEnclosedWithoutAbort) {
  Tally tally;
  const std::array<Vec3, 3> offsets{{{0, 0, 0}, {1e6, -1e6, 0}, {-3e6, 5e6, -4e3}}};
  for (const NamedCase& c : named_cases()) {
    for (const Vec3& offset : offsets) {
      // The fixture's own arithmetic and its exact oracle run in the kernel's environment (round
      // to nearest, no FTZ/DAZ), whatever the process's: under AUVPLAN_HOSTILE_FP=1
      // (docs/testing.md) DAZ would read the subnormal z = 1e-310 as zero, both in `a + offset`
      // and in GMP's conversion of the double to a rational, and the case would no longer be the
      // named one. Only the library calls below see the hostile environment.
      std::vector<Vec3> vertices = c.vertices;
      Segment3 s{};
      Q exact;
      {
        const auvplan::FpEnvironmentGuard fixture_environment;
        for (Vec3& v : vertices) v = v + offset;
        s = Segment3{c.segment.a + offset, c.segment.b + offset};
        exact = oracle_mesh_squared_distance(vertices, c.triangles, s, false);
      }
      auto mesh = TriangleMesh::create(vertices, c.triangles);
      ASSERT_TRUE(mesh) << c.name << ": " << mesh.error().describe();
      // The offset may round coordinates (the subnormal case): the oracle decides what the stored
      // input means, and the named expectation applies at offset zero.
      if (offset == Vec3{0, 0, 0}) {
        EXPECT_EQ(exact == 0, c.contact) << c.name << ": fixture expectation does not match the oracle";
      }
      const std::string problem = check_case(*mesh, s, exact, tally);
      EXPECT_TRUE(problem.empty()) << c.name << " at offset " << offset.x << ": " << problem;
      auto d = auvplan::segment_mesh_distance(*mesh, s);
      ASSERT_TRUE(d);
      if (exact == 0) {
        EXPECT_EQ(d->distance_m, auvplan::Interval(0.0)) << c.name;
        EXPECT_NE(d->in_contact, Verdict::Refuted) << c.name;
      }
    }
  }
  report("named contacts", tally);
  EXPECT_EQ(tally.violations, 0u);
}

// (c) The from_grid mesh against the exact distance to the same terrain, the triangulation
// rebuilt here from the grid definition of height_field.hpp with exact rational node positions
// (grid parameters chosen so that binary64 holds them exactly).
TEST(MeshDistanceProperty, GridMeshAgreesWithExactDistanceToTheTerrain) {
  const std::uint64_t seed = auvplan::testing::test_seed("MeshDistanceProperty.GridMesh");
  const std::uint64_t segments = auvplan::testing::scaled_cases(3000);
  constexpr std::size_t nx = 12;
  constexpr std::size_t ny = 9;
  Tally tally;
  std::vector<std::string> failures;
  for (int terrain = 0; terrain < 4; ++terrain) {
    RandomStream rng = RandomStream::derive(seed, static_cast<std::uint64_t>(terrain));
    const double origin_x = terrain % 2 == 0 ? 0.0 : 512000.0;     // UTM-like easting
    const double origin_y = terrain % 2 == 0 ? -64.0 : 6400000.0;  // and northing
    const double dx = terrain < 2 ? 10.0 : 0.25;
    const double dy = terrain < 2 ? 12.5 : 0.5;
    std::vector<double> elevation(nx * ny);
    for (std::size_t j = 0; j < ny; ++j) {
      for (std::size_t i = 0; i < nx; ++i) {
        const double smooth = -100.0 + 8.0 * std::sin(0.7 * static_cast<double>(i)) * std::cos(0.5 * static_cast<double>(j));
        elevation[j * nx + i] = std::round((smooth + rng.uniform(-2.0, 2.0)) * 256.0) / 256.0;
      }
    }
    if (terrain == 3) std::fill(elevation.begin(), elevation.end(), -50.0);  // flat: coplanar cells
    auto mesh = TriangleMesh::from_grid(origin_x, origin_y, dx, dy, nx, ny, elevation);
    ASSERT_TRUE(mesh) << mesh.error().describe();
    // The same terrain rebuilt independently.
    std::vector<Vec3> nodes;
    for (std::size_t j = 0; j < ny; ++j) {
      for (std::size_t i = 0; i < nx; ++i) {
        const Q x = Q(origin_x) + Q(static_cast<double>(i)) * Q(dx);
        const Q y = Q(origin_y) + Q(static_cast<double>(j)) * Q(dy);
        ASSERT_EQ(Q(x.get_d()), x) << "grid parameters must be exact in binary64 for this test";
        nodes.push_back({x.get_d(), y.get_d(), elevation[j * nx + i]});
      }
    }
    std::vector<TriangleIndices> cells;
    for (std::size_t j = 0; j + 1 < ny; ++j) {
      for (std::size_t i = 0; i + 1 < nx; ++i) {
        const auto at = [&](std::size_t a, std::size_t b) { return static_cast<std::uint32_t>(b * nx + a); };
        cells.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
        cells.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    }
    const double width = dx * static_cast<double>(nx - 1);
    const double height = dy * static_cast<double>(ny - 1);
    for (std::uint64_t k = 0; k < segments / 4; ++k) {
      auto point = [&](double zlo, double zhi) {
        return Vec3{origin_x + std::round(rng.uniform(-0.1, 1.1) * width * 64.0) / 64.0,
                    origin_y + std::round(rng.uniform(-0.1, 1.1) * height * 64.0) / 64.0,
                    std::round(rng.uniform(zlo, zhi) * 64.0) / 64.0};
      };
      Segment3 s{point(-110.0, -60.0), point(-110.0, -60.0)};
      if (k % 4 != 0) {  // mostly path-like legs of up to about three cells, some across the map
        s.b = s.a + Vec3{std::round(rng.uniform(-3.0, 3.0) * dx * 64.0) / 64.0,
                         std::round(rng.uniform(-3.0, 3.0) * dy * 64.0) / 64.0, std::round(rng.uniform(-8.0, 8.0) * 64.0) / 64.0};
      }
      if (k % 5 == 0) s.b = s.a;                                         // a point query
      if (k % 7 == 0) s.a = nodes[rng.uniform_index(nodes.size())];       // touching a node
      const Q exact = oracle_mesh_squared_distance(nodes, cells, s, true);
      const std::string problem = check_case(*mesh, s, exact, tally);
      if (!problem.empty() && failures.size() < 10) failures.push_back("terrain " + std::to_string(terrain) + ": " + problem);
    }
  }
  report("grid terrain", tally);
  for (const auto& f : failures) ADD_FAILURE() << f;
  EXPECT_EQ(tally.violations, 0u);
}

// The per-triangle primitive on its own (a mesh of one triangle), as a neighbouring face can mask
// a primitive's bug at mesh level (CGAL PR #6359).
TEST(MeshDistanceProperty, SingleTrianglePrimitiveMatchesTheOracle) {
  const std::uint64_t seed = auvplan::testing::test_seed("MeshDistanceProperty.SingleTriangle");
  const std::uint64_t cases = auvplan::testing::scaled_cases(4000);
  Tally tally;
  std::vector<std::string> failures;
  for (std::uint64_t c = 0; c < cases; ++c) {
    Sampler sampler{RandomStream::derive(seed, c), c % 2 == 0, 1.0, {}};
    RandomMesh rm;
    rm.vertices = {sampler.point(5.0), sampler.point(5.0), sampler.point(5.0)};
    rm.triangles = {{0, 1, 2}};
    auto mesh = TriangleMesh::create(rm.vertices, rm.triangles);
    ASSERT_TRUE(mesh);
    const Segment3 s = random_segment(sampler, rm, static_cast<int>(c % 11));
    const Q exact = oracle_mesh_squared_distance(rm.vertices, rm.triangles, s, false);
    const std::string problem = check_case(*mesh, s, exact, tally);
    if (!problem.empty() && failures.size() < 10) failures.push_back(problem);
  }
  report("single triangle", tally);
  for (const auto& f : failures) ADD_FAILURE() << f;
  EXPECT_EQ(tally.violations, 0u);
}

}  // namespace

namespace {

// A fuzz of exactly constructed contacts (lattice coordinates keep every construction exact):
// endpoint on a vertex, an edge midpoint or a face point, a segment through the face, a segment
// along an edge, a point on a vertex. The design notes measured 30 libccd aborts in 289,000 such
// contacts through FCL's GJK; here every one must be answered [0, 0] with contact Proven.
TEST(MeshDistanceProperty, ConstructedContactsAreProvenWithoutAbort) {
  const std::uint64_t seed = auvplan::testing::test_seed("MeshDistanceProperty.ConstructedContacts");
  const std::uint64_t cases = auvplan::testing::scaled_cases(100000);
  constexpr std::uint64_t kSegmentsPerMesh = 25;
  constexpr std::array<int, 6> kContactKinds{2, 3, 4, 6, 8, 10};
  std::size_t checked = 0;
  std::size_t failures = 0;
  for (std::uint64_t m = 0; m * kSegmentsPerMesh < cases; ++m) {
    Sampler sampler{RandomStream::derive(seed, m), true, 1.0, {}};
    sampler.scale = std::ldexp(1.0, static_cast<int>(sampler.rng.uniform_index(8)) - 3);
    if (sampler.rng.uniform01() < 0.3) sampler.offset = {1e6, -1e6, 2.5e5};
    const RandomMesh rm = random_mesh(sampler);
    auto mesh = TriangleMesh::create(rm.vertices, rm.triangles);
    ASSERT_TRUE(mesh) << mesh.error().describe();
    for (std::uint64_t k = 0; k < kSegmentsPerMesh; ++k) {
      const int kind = kContactKinds[sampler.rng.uniform_index(kContactKinds.size())];
      const Segment3 s = random_segment(sampler, rm, kind);
      const auto d = auvplan::segment_mesh_distance(*mesh, s);
      ++checked;
      const bool ok = d && d->distance_m == auvplan::Interval(0.0) && d->in_contact == Verdict::Proven;
      if (!ok && ++failures <= 10) {
        ADD_FAILURE() << "kind " << kind << " mesh " << m << ": "
                      << (d ? "enclosure [" + std::to_string(d->distance_m.lo()) + ", " +
                                  std::to_string(d->distance_m.hi()) + "], contact " +
                                  std::string(auvplan::verdict_name(d->in_contact))
                            : d.error().describe());
      }
    }
  }
  std::printf("[ stats    ] constructed contacts: %zu cases, %zu failures\n", checked, failures);
  EXPECT_EQ(failures, 0u);
  EXPECT_GE(checked, cases);
}

}  // namespace
