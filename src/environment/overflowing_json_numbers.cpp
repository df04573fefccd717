#include "environment/overflowing_json_numbers.hpp"

// g++ 12 reports a false -Wrestrict inside inlined std::string concatenation (GCC bug 105329), as
// in scenario.cpp; only that diagnostic is silenced, for this file only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include <nlohmann/json.hpp>

#include <optional>
#include <utility>

namespace auvplan::detail {

namespace {

using nlohmann::json;

// A SAX consumer that only keeps track of where in the document it is, so that a parse error can
// be named by the JSON path of the value being read.
class PathTracker {
 public:
  bool null() { return value_done(); }
  bool boolean(bool) { return value_done(); }
  bool number_integer(json::number_integer_t) { return value_done(); }
  bool number_unsigned(json::number_unsigned_t) { return value_done(); }
  bool number_float(json::number_float_t, const json::string_t&) { return value_done(); }
  bool string(json::string_t&) { return value_done(); }
  bool binary(json::binary_t&) { return value_done(); }
  bool start_object(std::size_t) {
    frames_.push_back(Frame{false, 0, {}});
    return true;
  }
  bool key(json::string_t& name) {
    frames_.back().key = name;
    return true;
  }
  bool end_object() {
    frames_.pop_back();
    return value_done();
  }
  bool start_array(std::size_t) {
    frames_.push_back(Frame{true, 0, {}});
    return true;
  }
  bool end_array() {
    frames_.pop_back();
    return value_done();
  }
  bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception& e) {
    if (e.id == 406) overflow_ = Overflow{position, token, current_path()};
    return false;
  }

  struct Overflow {
    std::size_t end = 0;  // offset just after the literal
    std::string literal;
    std::string field;
  };
  [[nodiscard]] const std::optional<Overflow>& overflow() const { return overflow_; }

 private:
  struct Frame {
    bool array;
    std::size_t index;  // arrays: the element being read
    std::string key;    // objects: the member being read
  };
  bool value_done() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    return true;
  }
  [[nodiscard]] std::string current_path() const {
    std::string path;
    for (const Frame& f : frames_) {
      if (f.array) {
        path += "[" + std::to_string(f.index) + "]";
      } else {
        if (!path.empty()) path += ".";
        path += f.key;
      }
    }
    return path;
  }

  std::vector<Frame> frames_;
  std::optional<Overflow> overflow_;
};

}  // namespace

std::vector<OverflowingNumber> replace_overflowing_numbers(std::string& text, std::size_t limit) {
  std::vector<OverflowingNumber> found;
  while (found.size() < limit) {
    PathTracker tracker;
    if (json::sax_parse(text, &tracker)) break;  // no error left
    const auto& overflow = tracker.overflow();
    if (!overflow) break;  // another syntax error: the caller's parse names it
    // The literal ends at the reported offset; find where it starts (it is plain ASCII).
    const std::string& literal = overflow->literal;
    std::size_t start = overflow->end >= literal.size() ? overflow->end - literal.size() : 0;
    if (text.compare(start, literal.size(), literal) != 0) {
      start = text.rfind(literal, overflow->end);
      if (start == std::string::npos) break;
    }
    text.replace(start, literal.size(), "null");
    found.push_back(OverflowingNumber{overflow->field, literal});
  }
  return found;
}

}  // namespace auvplan::detail
