// PLY header pre-scan (ply_header_check.hpp). The header is tokenised as PLY_reader::init does
// (CGAL 5.5, IO/PLY/PLY_reader.h: line 1 the signature, line 2 the format, then keyword lines up
// to end_header), and the property look-ups of IO/PLY.h are replayed with their first-match
// semantics: CGAL finds a property by name among those it created (known types only) and casts it
// to the type it wants.
#include "ply_header_check.hpp"

#include <array>
#include <cstddef>
#include <fstream>
#include <sstream>
#include <vector>

namespace auvplan::mesh_detail {

namespace {

struct PlyProperty {
  std::string name;
  std::string type;  // scalar type, or the item type of a list
  bool list = false;
  bool created = false;  // CGAL created it (a known type); unknown types are skipped by CGAL
};

struct PlyElement {
  std::string name;
  std::size_t line = 0;
  std::vector<PlyProperty> properties;
};

bool known_scalar(const std::string& t) {
  static const std::array<const char*, 16> kTypes{"char",  "int8",   "uchar", "uint8",  "short", "int16",
                                                  "ushort", "uint16", "int",   "int32",  "uint",  "uint32",
                                                  "float", "float32", "double", "float64"};
  for (const char* k : kTypes) {
    if (t == k) return true;
  }
  return false;
}
bool known_list_size(const std::string& t) {
  return t == "uchar" || t == "uint8" || t == "char" || t == "int8" || t == "ushort" || t == "uint16" ||
         t == "short" || t == "int16" || t == "uint" || t == "uint32" || t == "int" || t == "int32";
}
bool is_floating(const std::string& t) { return t == "float" || t == "float32" || t == "double" || t == "float64"; }
bool is_uchar(const std::string& t) { return t == "uchar" || t == "uint8"; }
bool is_uint(const std::string& t) { return t == "uint" || t == "uint32"; }

// The property CGAL's PLY_element::has_property / assign would find for `name`.
const PlyProperty* first_created(const PlyElement& e, const std::string& name) {
  for (const PlyProperty& p : e.properties) {
    if (p.created && p.name == name) return &p;
  }
  return nullptr;
}

std::string describe(const PlyProperty& p) { return p.list ? "a list of " + p.type : "'" + p.type + "'"; }

MeshFileProblem at_line(std::size_t line, const std::string& what) {
  return {"line " + std::to_string(line) + ": " + what, "header"};
}

// read_PLY and read_PLY_faces read a colour when red/r, green/g and blue/b each have a uchar
// property; the tags are then red/green/blue if red is uchar, else r/g/b, and each is assigned as
// uchar: a property of that name with another type is dereferenced as a null pointer.
std::optional<MeshFileProblem> colour_problem(const PlyElement& e) {
  const auto uchar_property = [&](const char* name) {
    const PlyProperty* p = first_created(e, name);
    return p != nullptr && !p->list && is_uchar(p->type);
  };
  const bool colours = (uchar_property("red") || uchar_property("r")) &&
                       (uchar_property("green") || uchar_property("g")) &&
                       (uchar_property("blue") || uchar_property("b"));
  if (!colours) return std::nullopt;
  const bool long_names = uchar_property("red");
  for (const char* tag : long_names ? std::array<const char*, 3>{"red", "green", "blue"}
                                    : std::array<const char*, 3>{"r", "g", "b"}) {
    const PlyProperty* p = first_created(e, tag);
    if (p != nullptr && (p->list || !is_uchar(p->type))) {
      return at_line(e.line, "PLY " + e.name + " colour " + std::string(tag) + " is " + describe(*p) +
                                 " (expected uchar like the other colour components)");
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<MeshFileProblem> ply_header_problem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<PlyElement> elements;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (number <= 2) continue;  // signature and format: CGAL checks them itself
    std::istringstream words(line);
    std::string keyword;
    if (!(words >> keyword)) return std::nullopt;  // CGAL rejects an empty header line
    if (keyword == "end_header") break;
    if (keyword == "element") {
      PlyElement e;
      std::size_t count = 0;
      if (!(words >> e.name >> count)) return std::nullopt;  // CGAL rejects it
      e.line = number;
      elements.push_back(e);
      continue;
    }
    if (keyword != "property") continue;
    PlyProperty p;
    if (!(words >> p.type >> p.name)) return std::nullopt;  // CGAL rejects it
    if (elements.empty()) {
      // CGAL adds the property to the last element of an empty list (M1).
      return at_line(number, "PLY header has a property line before any element line (expected an element first)");
    }
    if (p.type == "list") {
      const std::string size_type = p.name;
      if (!(words >> p.type >> p.name)) return std::nullopt;  // CGAL rejects it
      p.list = true;
      p.created = known_list_size(size_type) && known_scalar(p.type);
    } else {
      p.created = known_scalar(p.type);
    }
    PlyElement& e = elements.back();
    // Vertex coordinates are read as double or float (M2); any other declaration of x, y or z on a
    // vertex element is refused, lists (M4) and unknown types included.
    if ((e.name == "vertex" || e.name == "vertices") && (p.name == "x" || p.name == "y" || p.name == "z") &&
        (p.list || !is_floating(p.type))) {
      return at_line(number, "PLY vertex coordinate " + p.name + " is " + describe(p) +
                                 " (expected a float or double scalar)");
    }
    e.properties.push_back(p);
  }
  for (const PlyElement& e : elements) {
    if (e.name == "vertex" || e.name == "vertices" || e.name == "face" || e.name == "faces") {
      if (auto problem = colour_problem(e)) return problem;
    }
    if (e.name == "halfedge") {
      for (const char* tag : {"source", "target"}) {
        const PlyProperty* p = first_created(e, tag);
        if (p != nullptr && (p->list || !is_uint(p->type))) {
          return at_line(e.line, "PLY halfedge " + std::string(tag) + " is " + describe(*p) +
                                     " (expected a uint scalar)");
        }
      }
    }
  }
  return std::nullopt;
}

}  // namespace auvplan::mesh_detail
