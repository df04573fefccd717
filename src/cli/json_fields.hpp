// Typed fields of the JSON files the CLI reads back (a result.json of `auvplan plan`, a route
// file): nlohmann's value() throws when a field is present with another type ({"format": 5}), which
// reached the user as "internal error" with exit code 70. These return the default when the field
// is absent and an error naming the file, the field's path and the expected type when it is
// present with another type (exit code 3, like every other bad input).
#pragma once

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

#include "auvplan/error.hpp"
#include "auvplan/expected.hpp"

namespace auvplan::cli {

// A value as the messages show it: its JSON text, cut after 40 characters.
inline std::string shown_json(const nlohmann::json& v) {
  std::string text = v.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}

// `object[key]` as a string; absent (or `object` not an object): `fallback`.
inline Expected<std::string> string_field(const nlohmann::json& object, const char* key, const std::string& fallback,
                                          const std::string& file, const std::string& path) {
  if (!object.is_object() || !object.contains(key)) return fallback;
  const nlohmann::json& v = object[key];
  if (!v.is_string()) return fail(ErrorCode::file_format, "expected a string, got " + shown_json(v), file, path);
  return v.get<std::string>();
}

// `object[key]` as true or false; absent: `fallback`.
inline Expected<bool> bool_field(const nlohmann::json& object, const char* key, bool fallback, const std::string& file,
                                 const std::string& path) {
  if (!object.is_object() || !object.contains(key)) return fallback;
  const nlohmann::json& v = object[key];
  if (!v.is_boolean()) return fail(ErrorCode::file_format, "expected true or false, got " + shown_json(v), file, path);
  return v.get<bool>();
}

// `object[key]` as a finite number >= `minimum`; absent: `fallback`.
inline Expected<double> number_field(const nlohmann::json& object, const char* key, double fallback, double minimum,
                                     const std::string& file, const std::string& path) {
  if (!object.is_object() || !object.contains(key)) return fallback;
  const nlohmann::json& v = object[key];
  if (!v.is_number() || !std::isfinite(v.get<double>()) || !(v.get<double>() >= minimum)) {
    return fail(ErrorCode::file_format, "expected a finite number >= " + nlohmann::json(minimum).dump() + ", got " + shown_json(v),
                file, path);
  }
  return v.get<double>();
}

// `object[key]` when it is a JSON object; absent: an empty object; another type: an error.
inline Expected<nlohmann::json> object_field(const nlohmann::json& object, const char* key, const std::string& file,
                                             const std::string& path) {
  if (!object.is_object() || !object.contains(key)) return nlohmann::json::object();
  const nlohmann::json& v = object[key];
  if (!v.is_object()) return fail(ErrorCode::file_format, "expected a JSON object, got " + shown_json(v), file, path);
  return v;
}

}  // namespace auvplan::cli
