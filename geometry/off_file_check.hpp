// Pre-scan of OFF mesh files before CGAL 5.5's polygon-soup reader sees them (internal to the
// kernel; used by TriangleMesh::read_file, docs/numerics-mesh.md "Mesh files").
//
// Why: CGAL 5.5's OFF scanner (File_scanner_OFF.h) reads every number of a face line as a double
// and casts the vertex count and the indices to std::size_t unchecked, so a negative or huge index
// is undefined behaviour (float-cast-overflow, found by fuzz/triangle_mesh_fuzz.cpp, docs/fuzzing.md
// M3); colour components are cast to unsigned char and colour-map indices to int the same way,
// and once one line has a colour every later line is read as if it had one (out-of-bounds reads);
// texture coordinates (STOFF) are read at an unset index; and binary OFF is misread: the reader
// ignores the colour count that follows every face, so faces after the first are shifted (a
// standard binary file gives empty or wrong faces). The check walks the file with the very stream
// operations CGAL uses, so it sees the same lines and numbers, and rejects what CGAL would
// mishandle, naming the line and what was expected; every file it accepts is read by CGAL
// without undefined behaviour and as written.
#pragma once

#include <optional>
#include <string>

namespace auvplan::mesh_detail {

struct MeshFileProblem {
  std::string message;  // "line 7: ..." with what was expected
  std::string field;    // "header", "vertices[3]", "faces[12]"
};

// Accepted: ASCII OFF with the prefixes C (colours), N (normals), 4 (homogeneous coordinates)
// and n (dimension, which must be 3) in CGAL's order ([C][N][4][n]OFF), comments ('#' to the end
// of a line) anywhere CGAL skips them, and counts on the keyword's line or the next ones.
// Rejected with a reason: binary OFF, STOFF (textures), SKEL, a dimension other than 3, negative
// counts, fewer vertex or face lines than the counts, short vertex lines, missing normals, face
// counts or indices that are not whole numbers in range, faces of fewer than 3 vertices, colours
// with 2 components or values outside [0, 255] (whole numbers) / [0, 1] (fractions), and a line
// without a colour after a line with one.
std::optional<MeshFileProblem> off_file_problem(const std::string& path);

}  // namespace auvplan::mesh_detail
