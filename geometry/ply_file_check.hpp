// Pre-scan of PLY files before CGAL 5.5's polygon-soup reader sees them (internal to the kernel;
// used by TriangleMesh::read_file, docs/numerics-mesh.md "Mesh files").
//
// Why: CGAL 5.5's PLY reader (IO/PLY/PLY_reader.h, IO/PLY.h) looks a property up by name and
// dynamic_casts it to the type it expects without checking the result, so a header that names a
// property with another type makes it dereference a null pointer (found by
// fuzz/triangle_mesh_fuzz.cpp, docs/fuzzing.md M1, M2, M4-M6): a property before any element, a
// vertex coordinate x, y or z that is not a float/double scalar (a list included), a colour that
// CGAL decides to read (red/green/blue or r/g/b) declared with a type other than uchar, and a
// halfedge source/target that is not a uint. A property of a type it does not know is skipped,
// so the data after it are read shifted, and an element without properties is looped over item by
// item (M6: 6e13 items). And it sizes a list from its count before reading
// the items (PLY_read_typed_list_with_typed_size::get: resize(count)), so a corrupt count in a
// small file makes it allocate gigabytes (M5: 4 GB from a 1 KB file); the data section is walked
// as CGAL reads it, and a list longer than the rest of the file could hold is refused.
#pragma once

#include <optional>
#include <string>

#include "off_file_check.hpp"  // MeshFileProblem

namespace auvplan::mesh_detail {

// The first problem of the file, or nothing (also nothing for a file CGAL will reject cleanly
// anyway, such as a missing "ply" line or data that end early: CGAL reports it).
std::optional<MeshFileProblem> ply_file_problem(const std::string& path);

}  // namespace auvplan::mesh_detail
