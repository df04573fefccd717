// Fuzzes TriangleMesh::read_file (CGAL's polygon-soup readers behind our checks): the first input
// byte picks the format (OBJ, OFF, PLY, STL: read_file chooses by extension), the rest is written
// to a temporary file of that extension. The last byte also picks the caller's floating-point environment (FTZ/DAZ, rounding
// mode; fuzz_input.hpp). Invariants: no crash, no exception escaping, no hang; a
// mesh that loads has finite vertices and in-range triangle indices, and a segment-distance query
// on it returns a well-formed, non-negative enclosure.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "auvplan/geometry/triangle_mesh.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace auvplan;
  if (size == 0) return 0;
  static const char* const kExtensions[] = {".obj", ".off", ".ply", ".stl", ".OBJ", ".Off", ".PLY", ".Stl"};
  const std::string path =
      "/tmp/auvplan_fuzz_mesh_" + std::to_string(::getpid()) + kExtensions[data[0] % 8];
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  const bool written = size == 1 || std::fwrite(data + 1, 1, size - 1, f) == size - 1;
  if (std::fclose(f) != 0 || !written) return 0;
  const std::uint8_t fp_selector = fuzzing::last_byte(data, size);
  auto mesh = [&] {
    const fuzzing::HostileFpScope hostile(fp_selector);
    return TriangleMesh::read_file(path);
  }();
  std::remove(path.c_str());
  if (!mesh) {
    AUVPLAN_FUZZ_CHECK(!mesh.error().message.empty());
    return 0;
  }
  const auto& vertices = mesh->vertices();
  for (const Vec3& v : vertices) AUVPLAN_FUZZ_CHECK(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
  for (const auto& t : mesh->triangles()) {
    for (std::size_t k = 0; k < 3; ++k) AUVPLAN_FUZZ_CHECK(t[k] < vertices.size());
  }
  AUVPLAN_FUZZ_CHECK(mesh->degenerate_triangle_count() <= mesh->triangle_count());
  // A segment starting at a vertex of the first triangle touches the surface: the enclosure of the
  // distance must contain 0 (a wrong answer otherwise).
  const Vec3 corner = vertices[mesh->triangles().front()[0]];
  const Segment3 segment{corner, {corner.x + 10.0, corner.y - 5.0, corner.z + 1.0}};
  auto distance = [&] {
    const fuzzing::HostileFpScope hostile(fp_selector);
    return segment_mesh_distance(*mesh, segment);
  }();
  if (distance) {
    AUVPLAN_FUZZ_CHECK(!(distance->distance_m.lo() > distance->distance_m.hi()));
    AUVPLAN_FUZZ_CHECK(distance->distance_m.lo() == 0.0);
    AUVPLAN_FUZZ_CHECK(distance->in_contact != Verdict::Refuted);
  }
  return 0;
}
