// OFF pre-scan (off_file_check.hpp). The stream operations below are those of CGAL 5.5's
// File_header_OFF operator>> (File_header_OFF_impl.h), File_scanner_OFF::scan_vertex / scan_facet
// (File_scanner_OFF.h) and IO::internal::read_OFF (IO/OFF.h), in the same order, so the check sees
// exactly the lines and numbers CGAL will read; it only adds the checks CGAL lacks.
#include "off_file_check.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

namespace auvplan::mesh_detail {

namespace {

// CGAL's skip_until_EOL and skip_comment_OFF (File_header_extended_OFF.h).
void skip_until_end_of_line(std::istream& in) {
  if (in.eof()) return;
  char c = 0;
  while (in.get(c) && c != '\n') {
  }
}
void skip_comment_lines(std::istream& in) {
  char c = 0;
  while ((in >> c) && c == '#') skip_until_end_of_line(in);
  in.putback(c);
}

bool is_whole(double v) { return std::floor(v) == v; }

// The shortest text that reads back as v (what the file most likely said).
std::string number_text(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

// The text and a line number for any stream position (1-based).
class OffText {
 public:
  explicit OffText(std::string text) : text_(std::move(text)) {}
  [[nodiscard]] const std::string& text() const noexcept { return text_; }
  // Position -1 (the stream failed at the end of the text): the last line.
  [[nodiscard]] std::size_t line_at(std::streamoff position) const {
    if (position < 0 || static_cast<std::size_t>(position) >= text_.size()) {
      const auto newlines = static_cast<std::size_t>(std::count(text_.begin(), text_.end(), '\n'));
      const bool unterminated = !text_.empty() && text_.back() != '\n';
      return std::max<std::size_t>(1, newlines + (unterminated ? 1 : 0));
    }
    return 1 + static_cast<std::size_t>(
                   std::count(text_.begin(), text_.begin() + static_cast<std::ptrdiff_t>(position), '\n'));
  }

 private:
  std::string text_;
};

struct OffHeader {
  bool colours = false;      // C
  bool normals = false;      // N
  bool homogeneous = false;  // 4
  bool dimensional = false;  // n
  long long vertices = 0;
  long long faces = 0;
};

// The stream's position, -1 once it has failed.
std::streamoff position_of(std::istream& in) { return in ? static_cast<std::streamoff>(in.tellg()) : -1; }

// One line as CGAL reads it: comment lines skipped, the line up to '#', its leading numbers.
struct OffLine {
  std::size_t number = 0;  // line number in the file
  bool present = false;    // false: the file ended first
  std::vector<double> entries;
};

OffLine read_line(std::istream& in, const OffText& text) {
  OffLine line;
  skip_comment_lines(in);
  line.number = text.line_at(position_of(in));
  std::string content;
  line.present = static_cast<bool>(std::getline(in, content));
  if (const std::size_t hash = content.find('#'); hash != std::string::npos) content.resize(hash);
  std::istringstream numbers(content);
  double d = 0.0;
  while (numbers >> d) line.entries.push_back(d);
  return line;
}

MeshFileProblem problem_at(std::size_t line, const std::string& what, std::string field) {
  return {"line " + std::to_string(line) + ": " + what, std::move(field)};
}

// The checks scan_color needs (File_scanner_OFF.h): 1 component is a colour-map index (cast to
// int), 3 or 4 are red, green, blue (+ alpha, ignored): whole numbers cast to unsigned char, else
// fractions multiplied by 255 and cast. Once a line of a kind (vertex or face) had a colour, CGAL
// reads a colour from every later line of that kind.
std::optional<std::string> colour_problem(const std::vector<double>& entries, std::size_t first,
                                          bool& colour_seen, const char* what) {
  const std::size_t count = entries.size() - first;
  if (count == 0) {
    if (!colour_seen) return std::nullopt;
    return std::string(what) + " has no colour, but an earlier " + what +
           " has one (expected 1, 3 or 4 colour components on every " + what + " line)";
  }
  colour_seen = true;
  if (count == 2) return std::string("a colour has 1, 3 or 4 components, found 2");
  if (count == 1) {
    const double index = entries[first];
    if (!(index >= 0.0 && index < 2147483648.0)) {
      return "colour-map index " + number_text(index) + " is not an index (expected a number from 0 to 148)";
    }
    return std::nullopt;
  }
  const double* rgb = &entries[first];
  const bool whole = is_whole(rgb[0]) && is_whole(rgb[1]) && is_whole(rgb[2]);
  for (int k = 0; k < 3; ++k) {
    const double v = rgb[k];
    if (whole ? !(v >= 0.0 && v <= 255.0) : !(v >= 0.0 && v <= 1.0)) {
      return "colour component " + number_text(v) +
             (whole ? " is out of range (expected whole numbers from 0 to 255)"
                    : " is out of range (expected fractions from 0 to 1 when a component is not a whole number)");
    }
  }
  return std::nullopt;
}

// File_header_OFF's operator>>, with the variants it would mis-handle refused. A problem is
// reported at the line where the failing read started.
std::optional<MeshFileProblem> read_header(std::istream& in, const OffText& text, OffHeader& header) {
  std::streamoff at = position_of(in);
  const auto bad = [&](const std::string& what) { return problem_at(text.line_at(at), what, "header"); };
  char c = 0;
  while ((in >> c) && c == '#') skip_until_end_of_line(in);
  if (!in) return bad("no OFF keyword (expected OFF, COFF, NOFF, 4OFF, nOFF or a combination such as CNOFF)");
  at = position_of(in) - 1;  // the keyword's first character
  std::string keyword(1, c);
  while (keyword.size() < 41 && in.get(c) && std::isalnum(static_cast<unsigned char>(c)) != 0) keyword += c;
  if (keyword.compare(0, 2, "ST") == 0) {
    return bad("texture coordinates (" + keyword +
               ") are not supported: CGAL 5.5 reads them out of bounds (expected OFF, COFF, NOFF, 4OFF or nOFF)");
  }
  // The prefixes in CGAL's order: C (colours), N (normals), 4 (homogeneous), n (dimension).
  std::size_t j = 0;
  const auto prefix = [&](char letter) {
    const bool present = j < keyword.size() && keyword[j] == letter;
    if (present) ++j;
    return present;
  };
  header.colours = prefix('C');
  header.normals = prefix('N');
  header.homogeneous = prefix('4');
  header.dimensional = prefix('n');
  const std::string base = keyword.substr(j);
  if (base == "SKEL") return bad("a SKEL file holds a skeleton, not a surface (expected an OFF mesh)");
  if (base != "OFF") {
    return bad("'" + keyword +
               "' is not an OFF keyword (expected OFF, optionally prefixed by C, N, 4 and n in that order, e.g. "
               "COFF, NOFF, CNOFF, 4OFF, nOFF)");
  }
  const std::streamoff keyword_at = at;
  at = position_of(in);
  skip_comment_lines(in);
  if (!(in >> c) || !(c >= 0 && std::isdigit(static_cast<unsigned char>(c)) != 0)) {
    std::string word(1, c);
    while (in && word.size() < 41 && in.get(c) && std::isalnum(static_cast<unsigned char>(c)) != 0) word += c;
    if (word == "BINARY") {
      at = keyword_at;
      return bad("binary OFF is not supported: CGAL 5.5's reader ignores the colour count after each face and "
                 "misreads the faces that follow (expected ASCII OFF; or use OBJ, PLY or STL)");
    }
    return bad("expected the vertex count (or BINARY) after " + keyword);
  }
  in.putback(c);
  // The counts, as ints (CGAL reads them so): [dimension] vertices faces edges.
  const auto count = [&](long long& value, const char* what) -> std::optional<MeshFileProblem> {
    at = position_of(in);
    int n = 0;
    if (!(in >> n)) return bad(std::string("expected the ") + what + " as a whole number after " + keyword);
    value = n;
    return std::nullopt;
  };
  if (header.dimensional) {
    long long dimension = 0;
    if (auto problem = count(dimension, "dimension")) return problem;
    if (dimension != 3) return bad("nOFF dimension " + std::to_string(dimension) + " is not supported (expected 3)");
  }
  if (auto problem = count(header.vertices, "vertex count")) return problem;
  if (auto problem = count(header.faces, "face count")) return problem;
  long long edges = 0;  // read and ignored, as CGAL does (its only use is a capacity hint)
  if (auto problem = count(edges, "edge count")) return problem;
  if (header.vertices < 0 || header.faces < 0) {
    return bad("negative count (vertices " + std::to_string(header.vertices) + ", faces " +
               std::to_string(header.faces) + "): expected counts >= 0");
  }
  return std::nullopt;
}

}  // namespace

std::optional<MeshFileProblem> off_file_problem(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  const OffText text{std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>())};
  std::istringstream in(text.text());
  OffHeader header;
  if (auto problem = read_header(in, text, header)) return problem;

  const std::size_t coordinates = header.homogeneous ? 4 : 3;
  const std::size_t normal_components = header.normals ? coordinates : 0;
  bool vertex_colour_seen = false;
  for (long long k = 0; k < header.vertices; ++k) {
    const std::string field = "vertices[" + std::to_string(k) + "]";
    const OffLine line = read_line(in, text);
    if (!line.present) {
      return problem_at(line.number,
                        "the file ends after " + std::to_string(k) + " of the " + std::to_string(header.vertices) +
                            " vertices its header declares",
                        field);
    }
    if (line.entries.size() < coordinates + normal_components) {
      return problem_at(line.number,
                        "a vertex needs " + std::to_string(coordinates) + " coordinates" +
                            (header.normals ? " and " + std::to_string(normal_components) + " normal components" : "") +
                            ", found " + std::to_string(line.entries.size()) + " numbers",
                        field);
    }
    if (header.homogeneous && line.entries[3] == 0.0) {
      return problem_at(line.number, "homogeneous coordinate w is 0 (expected a non-zero w)", field);
    }
    if (header.colours) {
      if (auto why = colour_problem(line.entries, coordinates + normal_components, vertex_colour_seen, "vertex")) {
        return problem_at(line.number, *why, field);
      }
    }
  }

  bool face_colour_seen = false;
  const auto vertex_count = static_cast<double>(header.vertices);
  for (long long k = 0; k < header.faces; ++k) {
    const std::string field = "faces[" + std::to_string(k) + "]";
    const OffLine line = read_line(in, text);
    if (!line.present || line.entries.empty()) {
      return problem_at(line.number,
                        line.present ? std::string("expected a face: its vertex count, then the vertex indices")
                                     : "the file ends after " + std::to_string(k) + " of the " +
                                           std::to_string(header.faces) + " faces its header declares",
                        field);
    }
    const double size = line.entries[0];
    const auto listed = static_cast<double>(line.entries.size() - 1);
    if (!(size >= 3.0 && is_whole(size))) {
      return problem_at(line.number,
                        "face vertex count " + number_text(size) + " is not a whole number >= 3 (expected a polygon)",
                        field);
    }
    if (size > listed) {
      return problem_at(line.number,
                        "the face declares " + number_text(size) + " vertices but lists " + number_text(listed) +
                            " indices",
                        field);
    }
    const auto corners = static_cast<std::size_t>(size);
    for (std::size_t i = 1; i <= corners; ++i) {
      const double index = line.entries[i];
      if (!(index >= 0.0 && index < vertex_count && is_whole(index))) {
        return problem_at(line.number,
                          "face vertex index " + number_text(index) + " is not a vertex of the file (expected a whole "
                          "number from 0 to " + std::to_string(header.vertices - 1) + ")",
                          field);
      }
    }
    if (header.colours) {
      if (auto why = colour_problem(line.entries, corners + 1, face_colour_seen, "face")) {
        return problem_at(line.number, *why, field);
      }
    }
  }
  return std::nullopt;
}

}  // namespace auvplan::mesh_detail
