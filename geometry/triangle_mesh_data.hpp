// Internal to geometry/: the data behind auvplan::TriangleMesh (no CGAL or FCL type here, so
// that only the two mesh translation units pay for those headers).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "auvplan/geometry/triangle_mesh.hpp"
#include "auvplan/geometry/vec3.hpp"

namespace auvplan::mesh_detail {

// One node of the bounding-volume tree used for the rigorous pruning pass. The box is exact (min
// and max of stored doubles); centre and radius_up_m describe a ball containing the box
// (radius rounded up), for the second lower bound dist(S, x) >= dist(S, centre) - radius.
struct BvhNode {
  Vec3 box_min;
  Vec3 box_max;
  Vec3 centre;
  double radius_up_m = 0.0;
  std::uint32_t first = 0;  // leaf: first position in TriangleMeshData::order; inner: left child
  std::uint32_t count = 0;  // leaf: number of triangles (> 0); inner: 0
  std::uint32_t right = 0;  // inner: right child
};

struct FclSeedModel;  // defined in triangle_mesh_distance.cpp

struct TriangleMeshData {
  std::vector<Vec3> vertices;
  std::vector<TriangleIndices> triangles;
  std::vector<std::uint8_t> degenerate;  // 1 if exactly collinear
  std::size_t degenerate_count = 0;
  std::vector<Vec3> triangle_min;  // exact per-triangle boxes
  std::vector<Vec3> triangle_max;
  std::vector<std::uint32_t> order;  // triangle indices, grouped by leaf
  std::vector<BvhNode> nodes;        // nodes[0] is the root
  Vec3 bounds_min;
  Vec3 bounds_max;
  std::shared_ptr<const FclSeedModel> fcl_seed;  // may be null (no usable triangle, FCL failed)
};

// Maximum depth of the tree (median splits halve the range, so log2 of 2^32 triangles plus
// slack); the traversal's fixed stack relies on it.
inline constexpr std::size_t kMaxBvhDepth = 96;

// Builds FCL's BVHModel<OBBRSS> over the triangles that are safe to hand to FCL (not degenerate,
// not nearly so). Returns null when there is none or FCL throws. Defined in
// triangle_mesh_distance.cpp.
std::shared_ptr<const FclSeedModel> build_fcl_seed_model(const TriangleMeshData& data) noexcept;

}  // namespace auvplan::mesh_detail
