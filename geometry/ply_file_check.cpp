// PLY pre-scan (ply_file_check.hpp). The header is tokenised as PLY_reader::init does (CGAL 5.5,
// IO/PLY/PLY_reader.h: line 1 the signature, line 2 the format, then keyword lines up to
// end_header), and the property look-ups of IO/PLY.h are replayed with their first-match
// semantics: CGAL finds a property by name among those it created (known types only) and casts it
// to the type it wants. The data are then walked as read_PLY reads them: every element in order,
// every item, the created properties in order, each read with its own type (PLY_read_number::read).
#include "ply_file_check.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <vector>

namespace auvplan::mesh_detail {

namespace {

struct PlyProperty {
  std::string name;
  std::string type;  // scalar type, or the item type of a list
  std::string size_type;  // a list's count type
  bool list = false;
  bool created = false;  // CGAL created it (a known type); unknown types are skipped by CGAL
};

struct PlyElement {
  std::string name;
  std::size_t line = 0;
  std::size_t count = 0;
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


enum class PlyFormat { ascii, little_endian, big_endian };

std::size_t binary_size(const std::string& t) {
  if (t == "char" || t == "int8" || t == "uchar" || t == "uint8") return 1;
  if (t == "short" || t == "int16" || t == "ushort" || t == "uint16") return 2;
  if (t == "double" || t == "float64") return 8;
  return 4;  // int, int32, uint, uint32, float, float32
}

// One number of PLY type `t` as PLY_read_number::read<Type> reads it (ASCII: operator>> into the
// C++ type, chars through short; binary: sizeof(Type) bytes). False when the read fails (CGAL then
// stops and reports the file unreadable). `value` receives the number (for list counts).
bool read_number(std::istream& in, PlyFormat format, const std::string& t, double& value) {
  if (format == PlyFormat::ascii) {
    const auto take = [&](auto v) {
      if (!(in >> v)) return false;
      value = static_cast<double>(v);
      return true;
    };
    // One-byte types go through short and are then narrowed (PLY_read_number::read_ascii): the
    // count CGAL uses is the narrowed one.
    if (t == "char" || t == "int8") {
      short v = 0;
      if (!(in >> v)) return false;
      value = static_cast<double>(static_cast<signed char>(v));
      return true;
    }
    if (t == "uchar" || t == "uint8") {
      unsigned short v = 0;
      if (!(in >> v)) return false;
      value = static_cast<double>(static_cast<unsigned char>(v));
      return true;
    }
    if (t == "short" || t == "int16") return take(short{});
    if (t == "ushort" || t == "uint16") return take(static_cast<unsigned short>(0));
    if (t == "int" || t == "int32") return take(int{});
    if (t == "uint" || t == "uint32") return take(0u);
    if (t == "float" || t == "float32") return take(0.0f);
    return take(0.0);
  }
  const std::size_t size = binary_size(t);
  unsigned char bytes[8] = {};
  if (!in.read(reinterpret_cast<char*>(bytes), static_cast<std::streamsize>(size))) return false;
  if (t == "float" || t == "float32" || t == "double" || t == "float64") return true;  // never a count
  std::uint64_t bits = 0;
  for (std::size_t i = 0; i < size; ++i) {
    const std::size_t k = format == PlyFormat::little_endian ? size - 1 - i : i;
    bits = (bits << 8) | bytes[k];
  }
  const bool is_signed = t == "char" || t == "int8" || t == "short" || t == "int16" || t == "int" || t == "int32";
  if (is_signed && size < 8 && (bits >> (8 * size - 1)) != 0) {
    value = static_cast<double>(bits) - static_cast<double>(std::uint64_t{1} << (8 * size));
  } else {
    value = static_cast<double>(bits);
  }
  return true;
}

// Walks the data; a list whose count the rest of the file cannot hold is refused before CGAL
// resizes its buffer to it (binary: count x item size bytes; ASCII: at least 2 characters per item).
std::optional<MeshFileProblem> data_problem(std::istream& in, PlyFormat format, std::streamoff file_size,
                                            const std::vector<PlyElement>& elements) {
  for (const PlyElement& e : elements) {
    for (std::size_t item = 0; item < e.count; ++item) {
      for (const PlyProperty& p : e.properties) {
        double value = 0.0;
        // A read past the end leaves CGAL's buffer uninitialised, and a list is resized to that
        // count before the failure is checked: the data must hold everything the header declares.
        const auto ended = [&] {
          return MeshFileProblem{std::string(format == PlyFormat::ascii ? "PLY data end or hold something that is "
                                                                          "not a number"
                                                                        : "PLY data end") +
                                     " inside " + e.name + " " + std::to_string(item) + ", property " +
                                     p.name + " (expected the " + std::to_string(e.count) + " " + e.name +
                                     " items the header declares)",
                                 e.name + "[" + std::to_string(item) + "]." + p.name};
        };
        if (!read_number(in, format, p.list ? p.size_type : p.type, value)) return ended();
        if (!p.list) continue;
        const std::streamoff here = in.tellg();
        const double remaining = here < 0 ? 0.0 : static_cast<double>(file_size - here);
        const double capacity =
            format == PlyFormat::ascii ? (remaining + 1.0) / 2.0 : remaining / static_cast<double>(binary_size(p.type));
        if (value < 0.0 || value > capacity) {
          return MeshFileProblem{"PLY " + e.name + " " + std::to_string(item) + ": list " + p.name + " declares " +
                                     std::to_string(static_cast<long long>(value)) + " items, but the " +
                                     std::to_string(static_cast<long long>(remaining)) +
                                     " bytes left in the file hold at most " +
                                     std::to_string(static_cast<long long>(capacity)) +
                                     " (expected a count >= 0 that fits the file)",
                                 e.name + "[" + std::to_string(item) + "]." + p.name};
        }
        for (auto n = static_cast<std::size_t>(value); n > 0; --n) {
          if (!read_number(in, format, p.type, value)) return ended();
        }
      }
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<MeshFileProblem> ply_file_problem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(0, std::ios::end);
  const std::streamoff file_size = in.tellg();
  in.seekg(0, std::ios::beg);
  std::vector<PlyElement> elements;
  std::string line;
  std::size_t number = 0;
  PlyFormat format = PlyFormat::ascii;
  bool header_complete = false;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream words(line);
    if (number == 1) continue;  // the signature: CGAL checks it
    if (number == 2) {
      std::string tag, format_name;
      words >> tag >> format_name;
      if (format_name == "binary_little_endian") format = PlyFormat::little_endian;
      if (format_name == "binary_big_endian") format = PlyFormat::big_endian;
      continue;  // any other format: CGAL refuses the file (ASCII is the only one left)
    }
    std::string keyword;
    if (!(words >> keyword)) return std::nullopt;  // CGAL rejects an empty header line
    if (keyword == "end_header") {
      header_complete = true;
      break;
    }
    if (keyword == "element") {
      PlyElement e;
      std::size_t count = 0;
      if (!(words >> e.name >> count)) return std::nullopt;  // CGAL rejects it
      e.line = number;
      e.count = count;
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
      p.size_type = p.name;
      if (!(words >> p.type >> p.name)) return std::nullopt;  // CGAL rejects it
      p.list = true;
      p.created = known_list_size(p.size_type) && known_scalar(p.type);
    } else {
      p.created = known_scalar(p.type);
    }
    if (!p.created) {
      // CGAL skips a property of a type it does not know and then reads the following data as if
      // the property were absent: every later number shifted, a silently different mesh.
      return at_line(number, "PLY property " + p.name + " has type " +
                                 (p.list ? "list " + p.size_type + " " + p.type : "'" + p.type + "'") +
                                 ", which CGAL 5.5 cannot read (expected char/int8, uchar/uint8, short/int16, "
                                 "ushort/uint16, int/int32, uint/uint32, float/float32, double/float64, or a list of "
                                 "them with an integer count)");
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
    if (e.properties.empty() && e.count > 0) {
      // CGAL loops over the items reading nothing: 6e13 empty iterations from one header line
      // (M6; an optimising compiler may or may not remove the loop).
      return at_line(e.line, "PLY element " + e.name + " declares " + std::to_string(e.count) +
                                 " items but no properties (expected property lines after the element line)");
    }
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
  if (!header_complete) {
    // CGAL's header loop then ends at the end of the file and the data are "read" from a failed
    // stream: uninitialised list counts (M5's input).
    return at_line(number, "PLY header has no end_header line (expected end_header before the data)");
  }
  return data_problem(in, format, file_size, elements);
}

}  // namespace auvplan::mesh_detail
