// OFF and PLY mesh files through TriangleMesh::read_file: the variants CGAL 5.5 reads correctly
// are accepted and give the mesh written; what CGAL would mishandle (undefined behaviour or a
// silently misread mesh: geometry/off_file_check.hpp, geometry/ply_header_check.hpp,
// docs/fuzzing.md M1-M4) is a file_format error naming the file, the line and what was expected.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "auvplan/geometry/triangle_mesh.hpp"

namespace {

using auvplan::ErrorCode;
using auvplan::TriangleMesh;
using auvplan::Vec3;

std::string write_file(const std::string& name, const std::string& content) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  EXPECT_NE(f, nullptr);
  if (f != nullptr) {
    std::fwrite(content.data(), 1, content.size(), f);
    std::fclose(f);
  }
  return path;
}

// The unit tetrahedron's four faces, as an OFF body after the vertices.
const std::string kFaces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

struct OffVariant {
  const char* name;
  std::string text;
};

class OffVariantIsRead : public ::testing::TestWithParam<OffVariant> {};

TEST_P(OffVariantIsRead, AsTheUnitTetrahedron) {
  const std::string path = write_file(std::string(GetParam().name) + ".off", GetParam().text);
  auto mesh = TriangleMesh::read_file(path);
  ASSERT_TRUE(mesh) << GetParam().name << ": " << mesh.error().describe();
  EXPECT_EQ(mesh->triangle_count(), 4u);
  ASSERT_EQ(mesh->vertices().size(), 4u);
  EXPECT_EQ(mesh->vertices()[1], (Vec3{1, 0, 0}));
  EXPECT_EQ(mesh->vertices()[3], (Vec3{0, 0, 1}));
  EXPECT_EQ(mesh->bounds_min(), (Vec3{0, 0, 0}));
  EXPECT_EQ(mesh->bounds_max(), (Vec3{1, 1, 1}));
  EXPECT_EQ(mesh->triangles()[3], (auvplan::TriangleIndices{1, 2, 3}));
}

INSTANTIATE_TEST_SUITE_P(
    CgalReadsThem, OffVariantIsRead,
    ::testing::Values(
        OffVariant{"plain", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n" + kFaces},
        OffVariant{"comments_and_blank_lines",
                   "# made by hand\n#\nOFF # keyword\n# counts next\n4 4 6\n\n0 0 0 # origin\n1 0 0\n# between\n"
                   "0 1 0\n0 0 1\n# faces\n" + kFaces + "# trailing comment\n"},
        OffVariant{"counts_on_the_keyword_line", "OFF 4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n" + kFaces},
        // CGAL reads the first vertex from the rest of the counts' line.
        OffVariant{"first_vertex_on_the_counts_line", "OFF\n4 4 0 0 0 0\n1 0 0\n0 1 0\n0 0 1\n" + kFaces},
        OffVariant{"crlf_line_ends",
                   "OFF\r\n4 4 0\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n0 0 1\r\n3 0 2 1\r\n3 0 1 3\r\n3 0 3 2\r\n3 1 2 3\r\n"},
        OffVariant{"no_final_newline", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3"},
        // Colours: RGB whole numbers, RGBA, fractions, a colour-map index, on vertices and faces.
        OffVariant{"coff", "COFF\n4 4 0\n0 0 0 255 0 0\n1 0 0 0 255 0 255\n0 1 0 0.5 0.25 1\n0 0 1 7\n"
                           "3 0 2 1 1 0 0\n3 0 1 3 0.1 0.2 0.3 1\n3 0 3 2 7\n3 1 2 3 0 0 0\n"},
        OffVariant{"coff_without_colours", "COFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n" + kFaces},
        OffVariant{"noff", "NOFF\n4 4 0\n0 0 0 0 0 -1\n1 0 0 1 0 0\n0 1 0 0 1 0\n0 0 1 0 0 1\n" + kFaces},
        OffVariant{"cnoff", "CNOFF\n4 4 0\n0 0 0 0 0 -1 9\n1 0 0 1 0 0 9\n0 1 0 0 1 0 9\n0 0 1 0 0 1 9\n" + kFaces},
        OffVariant{"homogeneous_4off", "4OFF\n4 4 0\n0 0 0 1\n2 0 0 2\n0 0.5 0 0.5\n0 0 -3 -3\n" + kFaces},
        OffVariant{"dimension_noff", "nOFF\n3\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n" + kFaces},
        OffVariant{"extra_vertex_numbers_ignored", "OFF\n4 4 0\n0 0 0 5\n1 0 0 5 6\n0 1 0\n0 0 1\n" + kFaces}),
    [](const ::testing::TestParamInfo<OffVariant>& param_info) { return std::string(param_info.param.name); });

struct BadOff {
  const char* name;
  std::string text;
  const char* line;      // "line N:" expected at the start of the message
  const char* expected;  // a phrase of the message saying what was expected
  const char* field;
};

class OffFileIsRefused : public ::testing::TestWithParam<BadOff> {};

// The bad file, written with `extension`, is refused as file_format with the file as source, the
// line first in the message, what was expected in it, and the field.
void expect_refused(const BadOff& bad, const char* extension) {
  const std::string path = write_file(std::string(bad.name) + extension, bad.text);
  auto mesh = TriangleMesh::read_file(path);
  ASSERT_FALSE(mesh) << bad.name << " was accepted";
  EXPECT_EQ(mesh.error().code, ErrorCode::file_format) << mesh.error().describe();
  EXPECT_EQ(mesh.error().source, path);
  EXPECT_EQ(mesh.error().message.rfind(bad.line, 0), 0u) << mesh.error().describe();
  EXPECT_NE(mesh.error().message.find(bad.expected), std::string::npos) << mesh.error().describe();
  EXPECT_EQ(mesh.error().field, bad.field) << mesh.error().describe();
  std::printf("[ info     ] %s -> %s\n", bad.name, mesh.error().describe().c_str());
}

TEST_P(OffFileIsRefused, WithTheFileLineAndWhatWasExpected) { expect_refused(GetParam(), ".off"); }

const std::string kVertices = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n";

INSTANTIATE_TEST_SUITE_P(
    CgalWouldMishandleThem, OffFileIsRefused,
    ::testing::Values(
        // docs/fuzzing.md M3: a negative index was cast to std::size_t inside CGAL (UB).
        BadOff{"negative_face_index", kVertices + "3 0 2 1\n3 0 1 -10\n3 0 3 2\n3 1 2 3\n", "line 8:",
               "expected a whole number from 0 to 3", "faces[1]"},
        BadOff{"index_equal_to_the_vertex_count", kVertices + "3 0 2 4\n3 0 1 3\n3 0 3 2\n3 1 2 3\n", "line 7:",
               "expected a whole number from 0 to 3", "faces[0]"},
        BadOff{"fractional_index", kVertices + "3 0 2 1\n3 0 1 3\n3 0 3 2.5\n3 1 2 3\n", "line 9:",
               "expected a whole number from 0 to 3", "faces[2]"},
        BadOff{"huge_index", kVertices + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 1e300\n", "line 10:",
               "expected a whole number from 0 to 3", "faces[3]"},
        BadOff{"negative_face_vertex_count", kVertices + "-3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n", "line 7:",
               "whole number >= 3", "faces[0]"},
        BadOff{"two_vertex_face", kVertices + "2 0 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n", "line 7:", "whole number >= 3",
               "faces[0]"},
        BadOff{"missing_indices", kVertices + "4 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n", "line 7:",
               "declares 4 vertices but lists 3 indices", "faces[0]"},
        BadOff{"missing_faces", kVertices + "3 0 2 1\n3 0 1 3\n", "line 8:", "ends after 2 of the 4 faces", "faces[2]"},
        BadOff{"missing_vertices", "OFF\n4 4 0\n0 0 0\n1 0 0\n", "line 4:", "ends after 2 of the 4 vertices",
               "vertices[2]"},
        BadOff{"short_vertex", "OFF\n4 4 0\n0 0 0\n1 0\n0 1 0\n0 0 1\n" + kFaces, "line 4:", "needs 3 coordinates",
               "vertices[1]"},
        BadOff{"missing_normal", "NOFF\n4 4 0\n0 0 0 0 0 1\n1 0 0 1 0 0\n0 1 0\n0 0 1 0 0 1\n" + kFaces, "line 5:",
               "3 normal components", "vertices[2]"},
        BadOff{"zero_homogeneous_w", "4OFF\n4 4 0\n0 0 0 1\n1 0 0 0\n0 1 0 1\n0 0 1 1\n" + kFaces, "line 4:",
               "non-zero w", "vertices[1]"},
        BadOff{"colour_of_two_components", "COFF\n4 4 0\n0 0 0 1 1\n1 0 0\n0 1 0\n0 0 1\n" + kFaces, "line 3:",
               "1, 3 or 4 components", "vertices[0]"},
        BadOff{"colour_above_255", "COFF\n4 4 0\n0 0 0 300 0 0\n1 0 0 0 0 0\n0 1 0 0 0 0\n0 0 1 0 0 0\n" + kFaces,
               "line 3:", "from 0 to 255", "vertices[0]"},
        BadOff{"fraction_colour_above_1", "COFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1 1.5 0.5 0\n3 0 1 3\n"
                                          "3 0 3 2\n3 1 2 3\n",
               "line 7:", "fractions from 0 to 1", "faces[0]"},
        BadOff{"negative_colour_index", "COFF\n4 4 0\n0 0 0 -2\n1 0 0 1\n0 1 0 1\n0 0 1 1\n" + kFaces, "line 3:",
               "from 0 to 148", "vertices[0]"},
        // CGAL reads a colour from every line once one had a colour (past the end of this one).
        BadOff{"colour_then_none", "COFF\n4 4 0\n0 0 0 255 0 0\n1 0 0\n0 1 0 0 0 0\n0 0 1 0 0 0\n" + kFaces,
               "line 4:", "expected 1, 3 or 4 colour components on every vertex line", "vertices[1]"},
        BadOff{"face_colour_then_none", "COFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1 7\n3 0 1 3 7\n3 0 3 2\n"
                                        "3 1 2 3 7\n",
               "line 9:", "on every face line", "faces[2]"},
        BadOff{"negative_vertex_count", "nOFF\n3\n-4 4 0\n0 0 0\n" + kFaces, "line 3:", "expected counts >= 0",
               "header"},
        BadOff{"dimension_four", "nOFF\n4\n4 4 0\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n" + kFaces, "line 2:",
               "(expected 3)", "header"},
        BadOff{"textures", "STOFF\n4 4 0\n0 0 0 0 0\n1 0 0 0 0\n0 1 0 0 0\n0 0 1 0 0\n" + kFaces, "line 1:",
               "texture coordinates", "header"},
        BadOff{"skeleton", "SKEL\n4 1\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n4 0 1 2 3\n", "line 1:", "expected an OFF mesh",
               "header"},
        BadOff{"not_an_off_keyword", "PLY\n4 4 0\n", "line 1:", "not an OFF keyword", "header"},
        BadOff{"no_counts", "OFF\n# nothing else\n", "line 2:", "expected the vertex count", "header"},
        BadOff{"fractional_counts", "OFF\n4 4.5 0\n0 0 0\n", "line 2:", "expected the edge count", "header"},
        BadOff{"empty_file", "", "line 1:", "no OFF keyword", "header"}),
    [](const ::testing::TestParamInfo<BadOff>& param_info) { return std::string(param_info.param.name); });

// Binary OFF: CGAL 5.5's polygon-soup reader ignores the colour count that follows every face (the
// standard layout, which CGAL's own writer produces), so it would read faces shifted; refused.
TEST(OffFileIsRefused, BinaryOffNamingTheReason) {
  std::string text = "OFF BINARY\n";
  auto put = [&](std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) text += static_cast<char>((v >> shift) & 0xffu);
  };
  put(4);
  put(4);
  put(0);
  const std::uint32_t one = 0x3f800000u;  // 1.0f, big-endian
  for (const std::uint32_t v : {0u, 0u, 0u, one, 0u, 0u, 0u, one, 0u, 0u, 0u, one}) put(v);
  for (const std::uint32_t v : {3u, 0u, 2u, 1u, 0u, 3u, 0u, 1u, 3u, 0u, 3u, 3u, 0u, 3u, 2u, 0u, 3u, 1u, 2u, 3u, 0u})
    put(v);
  const std::string path = write_file("binary.off", text);
  auto mesh = TriangleMesh::read_file(path);
  ASSERT_FALSE(mesh);
  EXPECT_EQ(mesh.error().code, ErrorCode::file_format);
  EXPECT_EQ(mesh.error().source, path);
  EXPECT_EQ(mesh.error().field, "header");
  EXPECT_NE(mesh.error().message.find("binary OFF is not supported"), std::string::npos) << mesh.error().describe();
}

// ---- PLY -----------------------------------------------------------------------------------------

const std::string kPlyBody = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
const std::string kPlyFaces = "element face 4\nproperty list uchar int vertex_indices\nend_header\n";
const std::string kPlyFaceLines = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

std::string ascii_ply(const std::string& vertex_properties, const std::string& vertex_lines,
                      const std::string& face_header = kPlyFaces, const std::string& face_lines = kPlyFaceLines) {
  return "ply\nformat ascii 1.0\nelement vertex 4\n" + vertex_properties + face_header + vertex_lines + face_lines;
}

const std::string kXyz = "property float x\nproperty float y\nproperty float z\n";

TEST(PlyFileIsRead, WithUcharColoursOnVerticesAndFaces) {
  const std::string text =
      ascii_ply(kXyz + "property uchar red\nproperty uchar green\nproperty uchar blue\n",
                "0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 0 0 255\n0 0 1 9 9 9\n",
                "element face 4\nproperty list uchar int vertex_indices\nproperty uchar r\nproperty uchar g\n"
                "property uchar b\nend_header\n",
                "3 0 2 1 1 2 3\n3 0 1 3 1 2 3\n3 0 3 2 1 2 3\n3 1 2 3 1 2 3\n");
  auto mesh = TriangleMesh::read_file(write_file("ply_colours.ply", text));
  ASSERT_TRUE(mesh) << mesh.error().describe();
  EXPECT_EQ(mesh->triangle_count(), 4u);
  EXPECT_EQ(mesh->vertices()[3], (Vec3{0, 0, 1}));
}

// Colours of another type are not colours to CGAL (it reads them only when all three are uchar):
// such a file is read, its colours ignored.
TEST(PlyFileIsRead, WithFloatColoursThatCgalIgnores) {
  const std::string text = ascii_ply(kXyz + "property float red\nproperty float green\nproperty float blue\n",
                                     "0 0 0 1 0 0\n1 0 0 0 1 0\n0 1 0 0 0 1\n0 0 1 0.5 0.5 0.5\n");
  auto mesh = TriangleMesh::read_file(write_file("ply_float_colours.ply", text));
  ASSERT_TRUE(mesh) << mesh.error().describe();
  EXPECT_EQ(mesh->triangle_count(), 4u);
}

class PlyFileIsRefused : public ::testing::TestWithParam<BadOff> {};

TEST_P(PlyFileIsRefused, WithTheLineAndWhatWasExpected) { expect_refused(GetParam(), ".ply"); }

INSTANTIATE_TEST_SUITE_P(
    CgalWouldDereferenceANullProperty, PlyFileIsRefused,
    ::testing::Values(
        // M1: a property before any element.
        BadOff{"property_before_element", "ply\nformat ascii 1.0\nproperty float x\nelement vertex 4\n" + kXyz +
                                              kPlyFaces + kPlyBody + kPlyFaceLines,
               "line 3:", "expected an element first", "header"},
        // M2: a coordinate of an integer type.
        BadOff{"integer_coordinate",
               ascii_ply("property float x\nproperty short y\nproperty float z\n", kPlyBody), "line 5:",
               "y is 'short' (expected a float or double scalar)", "header"},
        // M4 (fuzz/regressions/triangle_mesh/ply_vertex_coordinate_list): a coordinate as a list.
        BadOff{"list_coordinate", ascii_ply("property float x\nproperty list uchar char y\nproperty float z\n",
                                            "0 1 0 0\n1 1 0 0\n0 1 1 0\n0 1 0 1\n"),
               "line 5:", "y is a list of char (expected a float or double scalar)", "header"},
        // M4: red is uchar, so CGAL reads green as uchar although green is a float (g is uchar).
        BadOff{"colour_of_mixed_types",
               ascii_ply(kXyz + "property uchar red\nproperty float green\nproperty uchar g\nproperty uchar blue\n",
                         "0 0 0 1 1 1 1\n1 0 0 1 1 1 1\n0 1 0 1 1 1 1\n0 0 1 1 1 1 1\n"),
               "line 3:", "vertex colour green is 'float' (expected uchar", "header"},
        BadOff{"face_colour_of_mixed_types",
               ascii_ply(kXyz, kPlyBody,
                         "element face 4\nproperty list uchar int vertex_indices\nproperty uchar r\n"
                         "property uchar g\nproperty uchar blue\nproperty int b\nend_header\n",
                         "3 0 2 1 1 1 1 1\n3 0 1 3 1 1 1 1\n3 0 3 2 1 1 1 1\n3 1 2 3 1 1 1 1\n"),
               "line 7:", "face colour b is 'int' (expected uchar", "header"},
        // M4: CGAL reads a halfedge's source and target as uint.
        // M6: CGAL skips a property of a type it does not know and reads the rest shifted.
        BadOff{"unknown_property_type", ascii_ply(kXyz + "property int64 id\n", "0 0 0 7\n1 0 0 7\n0 1 0 7\n0 0 1 7\n"),
               "line 7:", "has type 'int64', which CGAL 5.5 cannot read", "header"},
        BadOff{"unknown_list_count_type", ascii_ply(kXyz, kPlyBody, "element face 4\nproperty list float int "
                                                                    "vertex_indices\nend_header\n"),
               "line 8:", "has type list float int, which CGAL 5.5 cannot read", "header"},
        // M6: an element without properties and a huge count: CGAL loops over the items reading nothing.
        BadOff{"element_without_properties", "ply\nformat ascii 1.0\nelement vertex 4\n" + kXyz +
                                                 "element frame 59999999999999\n" + kPlyFaces + kPlyBody + kPlyFaceLines,
               "line 7:", "declares 59999999999999 items but no properties", "header"},
        BadOff{"no_end_header", "ply\nformat binary_little_endian 1.0\nelement vertex 4\n" + kXyz, "line 6:",
               "no end_header line", "header"},
        BadOff{"halfedge_source_not_uint",
               ascii_ply(kXyz, kPlyBody,
                         "element face 4\nproperty list uchar int vertex_indices\nelement halfedge 1\n"
                         "property float source\nproperty uint target\nend_header\n",
                         kPlyFaceLines + "0 1\n"),
               "line 9:", "halfedge source is 'float' (expected a uint scalar)", "header"}),
    [](const ::testing::TestParamInfo<BadOff>& param_info) { return std::string(param_info.param.name); });

// M5: CGAL sizes a list from its count before reading it (4 GB for a corrupt count in a 1 KB
// file); a count the rest of the file cannot hold is refused before CGAL allocates.
TEST(PlyFileIsRefused, BinaryListCountBeyondTheFile) {
  std::string text =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list int int vertex_indices\nend_header\n";
  const auto put = [&](std::uint32_t v) {
    for (int shift = 0; shift < 32; shift += 8) text += static_cast<char>((v >> shift) & 0xffu);
  };
  for (const std::uint32_t v : {0u, 0u, 0u, 0x3f800000u, 0u, 0u, 0u, 0x3f800000u, 0u}) put(v);  // 3 vertices
  put(1000000000u);  // the face's count: 4 GB of int indices
  for (const std::uint32_t v : {0u, 1u, 2u}) put(v);
  const std::string path = write_file("ply_huge_list.ply", text);
  auto mesh = TriangleMesh::read_file(path);
  ASSERT_FALSE(mesh);
  EXPECT_EQ(mesh.error().code, ErrorCode::file_format);
  EXPECT_EQ(mesh.error().field, "face[0].vertex_indices");
  EXPECT_NE(mesh.error().message.find("declares 1000000000 items, but the 12 bytes left in the file hold at most 3"),
            std::string::npos)
      << mesh.error().describe();
  // Cut inside the face's list count: CGAL would resize the list to an uninitialised count.
  const std::string cut = write_file("ply_cut_list.ply", text.substr(0, text.size() - 14));
  auto truncated = TriangleMesh::read_file(cut);
  ASSERT_FALSE(truncated);
  EXPECT_NE(truncated.error().message.find("PLY data end inside face 0, property vertex_indices"), std::string::npos)
      << truncated.error().describe();
  // The same file with the right count is read.
  text.replace(text.size() - 16, 4, std::string("\x03\0\0\0", 4));
  auto good = TriangleMesh::read_file(write_file("ply_right_list.ply", text));
  ASSERT_TRUE(good) << good.error().describe();
  EXPECT_EQ(good->triangle_count(), 1u);
  EXPECT_EQ(good->vertices()[2], (Vec3{0, 1, 0}));
}

TEST(PlyFileIsRefused, AsciiListCountBeyondTheFileAndNegativeCounts) {
  const std::string huge = ascii_ply(kXyz, kPlyBody, "element face 4\nproperty list int int vertex_indices\nend_header\n",
                                     "3 0 2 1\n3 0 1 3\n3 0 3 2\n100000 1 2 3\n");
  auto mesh = TriangleMesh::read_file(write_file("ply_ascii_huge_list.ply", huge));
  ASSERT_FALSE(mesh);
  EXPECT_EQ(mesh.error().field, "face[3].vertex_indices") << mesh.error().describe();
  EXPECT_NE(mesh.error().message.find("declares 100000 items"), std::string::npos) << mesh.error().describe();
  const std::string negative = ascii_ply(kXyz, kPlyBody, "element face 4\nproperty list char int vertex_indices\n"
                                                         "end_header\n", "3 0 2 1\n-3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  auto refused = TriangleMesh::read_file(write_file("ply_negative_list.ply", negative));
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().field, "face[1].vertex_indices") << refused.error().describe();
  EXPECT_NE(refused.error().message.find("declares -3 items"), std::string::npos) << refused.error().describe();
  // A uchar count is read through unsigned short and narrowed, as CGAL does: 300 counts as 44.
  const std::string narrowed = ascii_ply(kXyz, kPlyBody, kPlyFaces, "3 0 2 1\n300 0 1 3\n3 0 3 2\n3 1 2 3\n");
  auto narrow = TriangleMesh::read_file(write_file("ply_narrowed_list.ply", narrowed));
  ASSERT_FALSE(narrow);
  EXPECT_NE(narrow.error().message.find("declares 44 items"), std::string::npos) << narrow.error().describe();
}

}  // namespace
