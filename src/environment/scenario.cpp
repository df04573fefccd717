// Scenario parsing and validation (scenario.hpp, docs/scenarios.md): JSON syntax, then the JSON
// Schema (valijson), then the semantic rules, every problem collected before anything fails.
#include "auvplan/environment/scenario.hpp"
#include "auvplan/environment/utc_time.hpp"

// g++ 12 reports a false -Wrestrict inside valijson's json_pointer string handling (inlined
// std::string::replace, GCC bug 105329); only that diagnostic is silenced, for this file only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include <nlohmann/json.hpp>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>

#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/io/text_file.hpp"
#include "environment/overflowing_json_numbers.hpp"

namespace auvplan {

namespace {

using nlohmann::json;

// valijson context ["<root>", "[hazards]", "[2]", "[l_max_m]"] -> "hazards[2].l_max_m".
std::string path_from_context(const std::vector<std::string>& context) {
  std::string path;
  for (const std::string& element : context) {
    if (element == "<root>") continue;
    std::string name = element;
    if (name.size() >= 2 && name.front() == '[' && name.back() == ']') name = name.substr(1, name.size() - 2);
    const bool index = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (index) {
      path += "[" + name + "]";
    } else {
      if (!path.empty()) path += ".";
      path += name;
    }
  }
  return path;
}

std::string join_path(const std::string& parent, const std::string& child) {
  return parent.empty() ? child : parent + "." + child;
}

const valijson::Schema& compiled_schema() {
  static const std::unique_ptr<valijson::Schema> schema = [] {
    auto s = std::make_unique<valijson::Schema>();
    const json doc = json::parse(scenario_schema_text());
    valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
    valijson::adapters::NlohmannJsonAdapter adapter(doc);
    parser.populateSchema(adapter, *s);
    return s;
  }();
  return *schema;
}

// The sub-schema at a valijson context (["<root>", "[hazards]", "[2]", "[depth_m]"]), or null.
const json* schema_at(const json& root, const std::vector<std::string>& context) {
  const json* s = &root;
  auto resolve = [&](const json* x) -> const json* {
    if (x == nullptr) return nullptr;
    if (auto ref = x->find("$ref"); ref != x->end() && ref->is_string()) {
      const std::string target = ref->get<std::string>();
      const std::string prefix = "#/definitions/";
      if (target.rfind(prefix, 0) != 0) return nullptr;
      auto defs = root.find("definitions");
      if (defs == root.end()) return nullptr;
      auto d = defs->find(target.substr(prefix.size()));
      return d == defs->end() ? nullptr : &*d;
    }
    return x;
  };
  for (const std::string& element : context) {
    if (element == "<root>") continue;
    std::string name = element;
    if (name.size() >= 2 && name.front() == '[' && name.back() == ']') name = name.substr(1, name.size() - 2);
    const bool index = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) { return c >= '0' && c <= '9'; });
    s = resolve(s);
    if (s == nullptr) return nullptr;
    if (index) {
      auto items = s->find("items");
      if (items == s->end()) return nullptr;
      s = &*items;
    } else {
      auto props = s->find("properties");
      if (props == s->end() || !props->contains(name)) return nullptr;
      s = &(*props)[name];
    }
  }
  return resolve(s);
}

// Every field not in the schema, at any depth (valijson stops at the first per object).
void unknown_fields(const json& root_schema, const json& schema_in, const json& doc, const std::string& path,
                    std::vector<ScenarioIssue>& issues) {
  const json* schema = &schema_in;
  if (auto ref = schema->find("$ref"); ref != schema->end() && ref->is_string()) {
    const std::string target = ref->get<std::string>();
    const std::string prefix = "#/definitions/";
    if (target.rfind(prefix, 0) != 0) return;
    schema = &root_schema.at("definitions").at(target.substr(prefix.size()));
  }
  if (doc.is_object()) {
    auto props = schema->find("properties");
    auto additional = schema->find("additionalProperties");
    const bool closed = additional != schema->end() && additional->is_boolean() && !additional->get<bool>();
    for (auto it = doc.begin(); it != doc.end(); ++it) {
      const std::string child = join_path(path, it.key());
      if (props != schema->end() && props->contains(it.key())) {
        unknown_fields(root_schema, (*props)[it.key()], it.value(), child, issues);
      } else if (closed) {
        issues.push_back({child, "unknown field (not in the scenario schema; see docs/scenarios.md)"});
      }
    }
  } else if (doc.is_array()) {
    auto items = schema->find("items");
    if (items == schema->end() || !items->is_object()) return;
    for (std::size_t i = 0; i < doc.size(); ++i) {
      unknown_fields(root_schema, *items, doc[i], path + "[" + std::to_string(i) + "]", issues);
    }
  }
}

// The schema step. valijson reports, besides each leaf violation, one summary line per enclosing
// object ("Failed to validate against schema associated with property name ..."); only the leaves
// name what was expected, so the summaries are dropped.
void schema_issues(const json& doc, std::vector<ScenarioIssue>& issues) {
  static const json schema_doc = json::parse(scenario_schema_text());
  valijson::Validator validator(valijson::Validator::kStrongTypes);
  valijson::ValidationResults results;
  valijson::adapters::NlohmannJsonAdapter adapter(doc);
  try {
    validator.validate(compiled_schema(), adapter, &results);
  } catch (const std::exception& e) {
    issues.push_back({"", std::string("schema validation failed internally: ") + e.what()});
    return;
  }
  valijson::ValidationResults::Error error;
  while (results.popError(error)) {
    const std::string& d = error.description;
    if (d.rfind("Failed to validate against schema associated with property", 0) == 0) continue;
    if (d.rfind("Failed to validate item #", 0) == 0) continue;
    if (d.rfind("Failed to validate against child schema", 0) == 0) continue;
    std::string field = path_from_context(error.context);
    std::string message = d;
    // valijson names only the first unknown property of an object; unknown_fields() reports all.
    if (d.rfind("Object contains a property that could not be validated", 0) == 0) continue;
    const std::string missing_prefix = "Missing required property '";
    if (d.rfind(missing_prefix, 0) == 0) {
      const std::string name = d.substr(missing_prefix.size(), d.size() - missing_prefix.size() - 2);
      field = join_path(field, name);
      message = "required field is missing";
    }
    if (d.rfind("Value type not permitted by 'type' constraint", 0) == 0) {
      if (const json* sub = schema_at(schema_doc, error.context); sub != nullptr && sub->contains("type")) {
        message = "wrong type: expected " + sub->at("type").get<std::string>();
        if (auto desc = sub->find("description"); desc != sub->end()) message += " (" + desc->get<std::string>() + ")";
      }
    }
    issues.push_back({field, message});
  }
  unknown_fields(schema_doc, schema_doc, doc, "", issues);
}

// ---- semantic rules (only on values of the right type; the schema reports the rest) ----------

const json* member(const json& object, const char* key) {
  if (!object.is_object()) return nullptr;
  auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}
std::optional<double> number_at(const json& object, const char* key) {
  const json* v = member(object, key);
  if (v == nullptr || !v->is_number()) return std::nullopt;
  return v->get<double>();
}
std::optional<std::string> string_at(const json& object, const char* key) {
  const json* v = member(object, key);
  if (v == nullptr || !v->is_string()) return std::nullopt;
  return v->get<std::string>();
}

std::string format_number(double x) {
  std::ostringstream out;
  out.precision(10);
  out << x;
  return out.str();
}

std::string resolve_path(std::string_view base_dir, const std::string& path) {
  std::filesystem::path p(path);
  if (p.is_relative() && !base_dir.empty()) p = std::filesystem::path(std::string(base_dir)) / p;
  return p.lexically_normal().string();
}

struct RegionValues {
  std::optional<double> lon_min, lon_max, lat_min, lat_max, depth_min, depth_max;
};

void check_position(const json& doc, const char* key, const RegionValues& r, std::vector<ScenarioIssue>& issues) {
  const json* p = member(doc, key);
  if (p == nullptr || !p->is_object()) return;
  const std::string base = key;
  if (auto lon = number_at(*p, "lon_deg"); lon && r.lon_min && r.lon_max && (*lon < *r.lon_min || *lon > *r.lon_max)) {
    issues.push_back({base + ".lon_deg", "longitude " + format_number(*lon) + " is outside the region [" +
                                             format_number(*r.lon_min) + ", " + format_number(*r.lon_max) + "] deg"});
  }
  if (auto lat = number_at(*p, "lat_deg"); lat && r.lat_min && r.lat_max && (*lat < *r.lat_min || *lat > *r.lat_max)) {
    issues.push_back({base + ".lat_deg", "latitude " + format_number(*lat) + " is outside the region [" +
                                             format_number(*r.lat_min) + ", " + format_number(*r.lat_max) + "] deg"});
  }
  const double depth_min = r.depth_min.value_or(0.0);
  if (auto depth = number_at(*p, "depth_m"); depth && r.depth_max && (*depth < depth_min || *depth > *r.depth_max)) {
    issues.push_back({base + ".depth_m", "depth " + format_number(*depth) + " m is outside the region's depth range [" +
                                             format_number(depth_min) + ", " + format_number(*r.depth_max) + "] m"});
  }
}

void semantic_issues(const json& doc, std::string_view base_dir, std::vector<ScenarioIssue>& issues) {
  if (!doc.is_object()) return;
  RegionValues r;
  if (const json* region = member(doc, "region"); region != nullptr && region->is_object()) {
    r.lon_min = number_at(*region, "lon_min_deg");
    r.lon_max = number_at(*region, "lon_max_deg");
    r.lat_min = number_at(*region, "lat_min_deg");
    r.lat_max = number_at(*region, "lat_max_deg");
    r.depth_min = number_at(*region, "depth_min_m");
    r.depth_max = number_at(*region, "depth_max_m");
    if (r.lon_min && r.lon_max) {
      if (*r.lon_max <= *r.lon_min) {
        issues.push_back({"region.lon_max_deg", "must be greater than region.lon_min_deg (" + format_number(*r.lon_min) + ")"});
      } else if (*r.lon_max - *r.lon_min > 30.0) {
        issues.push_back({"region.lon_max_deg", "region is wider than 30 degrees of longitude (the local frame's limit, docs/frames.md)"});
      }
    }
    if (r.lat_min && r.lat_max) {
      if (*r.lat_max <= *r.lat_min) {
        issues.push_back({"region.lat_max_deg", "must be greater than region.lat_min_deg (" + format_number(*r.lat_min) + ")"});
      } else if (*r.lat_max - *r.lat_min > 30.0) {
        issues.push_back({"region.lat_max_deg", "region is taller than 30 degrees of latitude (the local frame's limit, docs/frames.md)"});
      }
    }
    if (r.depth_max && *r.depth_max <= r.depth_min.value_or(0.0)) {
      issues.push_back({"region.depth_max_m", "must be greater than region.depth_min_m (" + format_number(r.depth_min.value_or(0.0)) + ")"});
    }
  }
  const bool region_ok = r.lon_min && r.lon_max && r.lat_min && r.lat_max && r.depth_max && *r.lon_max > *r.lon_min &&
                         *r.lat_max > *r.lat_min;
  if (region_ok) {
    check_position(doc, "start", r, issues);
    check_position(doc, "end", r, issues);
  }
  const json* s = member(doc, "start");
  const json* e = member(doc, "end");
  if (s != nullptr && e != nullptr && s->is_object() && e->is_object()) {
    auto slon = number_at(*s, "lon_deg"), slat = number_at(*s, "lat_deg"), sd = number_at(*s, "depth_m");
    auto elon = number_at(*e, "lon_deg"), elat = number_at(*e, "lat_deg"), ed = number_at(*e, "depth_m");
    if (slon && slat && sd && elon && elat && ed && *slon == *elon && *slat == *elat && *sd == *ed) {
      issues.push_back({"end", "end coincides with start; expected a distinct position"});
    }
  }
  if (const json* frame = member(doc, "frame"); frame != nullptr && region_ok) {
    auto lon = number_at(*frame, "origin_lon_deg");
    auto lat = number_at(*frame, "origin_lat_deg");
    if (lon && (*lon < *r.lon_min - 5.0 || *lon > *r.lon_max + 5.0)) {
      issues.push_back({"frame.origin_lon_deg", "origin must be within 5 degrees of the region (the frame's accuracy holds near its origin)"});
    }
    if (lat && (*lat < *r.lat_min - 5.0 || *lat > *r.lat_max + 5.0)) {
      issues.push_back({"frame.origin_lat_deg", "origin must be within 5 degrees of the region (the frame's accuracy holds near its origin)"});
    }
  }
  if (const json* hazards = member(doc, "hazards"); hazards != nullptr && hazards->is_array()) {
    for (std::size_t i = 0; i < hazards->size(); ++i) {
      const json& h = (*hazards)[i];
      const std::string base = "hazards[" + std::to_string(i) + "]";
      const double l_min = number_at(h, "l_min_m").value_or(2000.0);
      if (auto l_max = number_at(h, "l_max_m"); l_max ? *l_max <= l_min : l_min >= 20000.0) {
        issues.push_back({base + ".l_max_m", "must be greater than l_min_m (" + format_number(l_min) + " m)"});
      }
      if (region_ok) {
        if (auto lon = number_at(h, "lon_deg"); lon && (*lon < *r.lon_min || *lon > *r.lon_max)) {
          issues.push_back({base + ".lon_deg", "hazard longitude " + format_number(*lon) + " is outside the region"});
        }
        if (auto lat = number_at(h, "lat_deg"); lat && (*lat < *r.lat_min || *lat > *r.lat_max)) {
          issues.push_back({base + ".lat_deg", "hazard latitude " + format_number(*lat) + " is outside the region"});
        }
      }
    }
  }
  auto check_file = [&](const std::string& field, const std::string& path) {
    const std::string resolved = resolve_path(base_dir, path);
    std::error_code ec;
    const auto status = std::filesystem::status(resolved, ec);
    if (std::filesystem::is_directory(status)) {
      issues.push_back({field, "is a directory, not a data file: " + resolved});
    } else if (!std::filesystem::is_regular_file(status)) {
      issues.push_back({field, "file not found: " + resolved});
    }
  };
  auto check_builtin = [&](const std::string& field, const std::string& name) {
    if (std::isnan(synthetic_seabed_elevation_m(name, 0.5, 0.5))) {
      issues.push_back({field, "unknown built-in field '" + name + "'; expected paper-map1 or paper-map2"});
    }
  };
  std::optional<std::string> current_source;
  if (const json* c = member(doc, "currents"); c != nullptr && c->is_object()) {
    current_source = string_at(*c, "source");
    if (current_source == "files") {
      const json* files = member(*c, "files");
      if (files == nullptr || (files->is_array() && files->empty())) {
        issues.push_back({"currents.files", "source 'files' needs at least one file"});
      } else if (files->is_array()) {
        for (std::size_t i = 0; i < files->size(); ++i) {
          if ((*files)[i].is_string() && !(*files)[i].get<std::string>().empty()) {
            check_file("currents.files[" + std::to_string(i) + "]", (*files)[i].get<std::string>());
          }
        }
      }
      if (member(*c, "builtin") != nullptr) issues.push_back({"currents.builtin", "only allowed with source 'builtin'"});
    } else if (current_source == "builtin") {
      if (auto name = string_at(*c, "builtin")) {
        check_builtin("currents.builtin", *name);
      } else if (member(*c, "builtin") == nullptr) {
        issues.push_back({"currents.builtin", "source 'builtin' needs the name of a built-in field"});
      }
      for (const char* key : {"files", "variables", "time", "axes"}) {
        if (member(*c, key) != nullptr) issues.push_back({std::string("currents.") + key, "only allowed with source 'files'"});
      }
    }
    if (const json* t = member(*c, "time"); t != nullptr && t->is_object()) {
      const auto mode = string_at(*t, "mode");
      if ((mode == "envelope" || mode == "varying") && member(*t, "index") != nullptr) {
        issues.push_back({"currents.time.index", "only allowed with mode 'index'"});
      }
    }
  }
  // Departure: ISO 8601 UTC times, 'time' (fixed) or 'earliest' [+ 'latest'] (a window).
  if (const json* d = member(doc, "departure"); d != nullptr && d->is_object()) {
    std::optional<double> parsed[3];
    const char* keys[3] = {"time", "earliest", "latest"};
    for (int n = 0; n < 3; ++n) {
      if (auto text = string_at(*d, keys[n])) {
        const std::string field = std::string("departure.") + keys[n];
        auto t = parse_utc_time(*text, field);
        if (t) {
          parsed[n] = *t;
        } else {
          issues.push_back({field, t.error().message});
        }
      }
    }
    const bool has_time = member(*d, "time") != nullptr;
    const bool has_earliest = member(*d, "earliest") != nullptr;
    const bool has_latest = member(*d, "latest") != nullptr;
    if (has_time && (has_earliest || has_latest)) {
      issues.push_back(
          {"departure.time", "give either 'time' (a fixed departure) or 'earliest'/'latest' (a window)"});
    }
    if (has_latest && !has_earliest) issues.push_back({"departure.latest", "needs 'earliest'"});
    if (!has_time && !has_earliest && !has_latest) {
      issues.push_back({"departure", "expected 'time' or 'earliest' (and 'latest'), ISO 8601 UTC"});
    }
    if (parsed[1] && parsed[2] && !(*parsed[2] >= *parsed[1])) {
      issues.push_back({"departure.latest", "must not be before departure.earliest"});
    }
  }
  if (const json* b = member(doc, "bathymetry"); b != nullptr && b->is_object()) {
    const auto source = string_at(*b, "source");
    const bool needs_file = source == "file" || source == "mesh";
    if (needs_file) {
      if (auto file = string_at(*b, "file")) {
        if (!file->empty()) check_file("bathymetry.file", *file);
      } else if (member(*b, "file") == nullptr) {
        issues.push_back({"bathymetry.file", "source '" + *source + "' needs a file"});
      }
    } else if (source && member(*b, "file") != nullptr) {
      issues.push_back({"bathymetry.file", "only allowed with source 'file' or 'mesh'"});
    }
    if (source == "builtin") {
      if (auto name = string_at(*b, "builtin")) {
        check_builtin("bathymetry.builtin", *name);
      } else if (member(*b, "builtin") == nullptr) {
        issues.push_back({"bathymetry.builtin", "source 'builtin' needs the name of a built-in seabed"});
      }
    } else if (source && member(*b, "builtin") != nullptr) {
      issues.push_back({"bathymetry.builtin", "only allowed with source 'builtin'"});
    }
    if (const json* st = member(*b, "structures"); st != nullptr && st->is_array()) {
      for (std::size_t i = 0; i < st->size(); ++i) {
        if ((*st)[i].is_string() && !(*st)[i].get<std::string>().empty()) {
          check_file("bathymetry.structures[" + std::to_string(i) + "]", (*st)[i].get<std::string>());
        }
      }
    }
    if (source && *source != "mesh" && member(*b, "structures") == nullptr && member(*b, "mesh_coordinates") != nullptr) {
      issues.push_back({"bathymetry.mesh_coordinates", "only allowed with source 'mesh' or with structures"});
    }
    for (const char* key : {"variable", "format", "axes"}) {
      if (source && *source != "file" && member(*b, key) != nullptr) {
        issues.push_back({std::string("bathymetry.") + key, "only allowed with source 'file'"});
      }
    }
    if (string_at(*b, "format") == "medslik_bath" && member(*b, "variable") != nullptr) {
      issues.push_back({"bathymetry.variable", "not allowed with format 'medslik_bath' (a dtm.bath holds one grid)"});
    }
    if (string_at(*b, "format") == "medslik_bath" && member(*b, "axes") != nullptr) {
      issues.push_back({"bathymetry.axes", "not allowed with format 'medslik_bath' (a dtm.bath states its own grid)"});
    }
    if (source == "from_current_fill_mask" && current_source && *current_source != "files") {
      issues.push_back({"bathymetry.source", "from_current_fill_mask needs currents.source 'files'"});
    }
  }
}

AxisVariableNames axis_names_at(const json& axes) {
  AxisVariableNames names;
  names.lon = string_at(axes, "lon").value_or("");
  names.lat = string_at(axes, "lat").value_or("");
  names.depth = string_at(axes, "depth").value_or("");
  names.time = string_at(axes, "time").value_or("");
  return names;
}

std::size_t size_at(const json& object, const char* key, std::size_t fallback) {
  const json* v = member(object, key);
  return v != nullptr && v->is_number_integer() ? v->get<std::size_t>() : fallback;
}

Scenario to_scenario(const json& doc, std::string_view source_name, std::string_view base_dir) {
  Scenario sc;
  sc.source = std::string(source_name);
  sc.name = doc.at("name").get<std::string>();
  sc.description = string_at(doc, "description").value_or("");
  const json& region = doc.at("region");
  sc.region = {region.at("lon_min_deg").get<double>(), region.at("lon_max_deg").get<double>(),
               region.at("lat_min_deg").get<double>(), region.at("lat_max_deg").get<double>()};
  sc.depth_min_m = number_at(region, "depth_min_m").value_or(0.0);
  sc.depth_max_m = region.at("depth_max_m").get<double>();
  if (const json* f = member(doc, "frame")) {
    sc.origin_lon_deg = f->at("origin_lon_deg").get<double>();
    sc.origin_lat_deg = f->at("origin_lat_deg").get<double>();
  }
  auto position = [](const json& p) {
    return GeoPoint{p.at("lon_deg").get<double>(), p.at("lat_deg").get<double>(), p.at("depth_m").get<double>()};
  };
  sc.start = position(doc.at("start"));
  sc.end = position(doc.at("end"));
  sc.auv_speed_mps = number_at(doc, "auv_speed_mps").value_or(0.9);
  if (const json* u = member(doc, "uncertainty")) {
    if (const json* en = member(*u, "enabled")) sc.uncertainty.enabled = en->get<bool>();
    sc.uncertainty.phi_mps = number_at(*u, "phi_mps").value_or(sc.uncertainty.phi_mps);
    sc.uncertainty.theta_deg = number_at(*u, "theta_deg").value_or(sc.uncertainty.theta_deg);
    sc.uncertainty.hazard_radius_m = number_at(*u, "hazard_radius_m").value_or(sc.uncertainty.hazard_radius_m);
  }
  if (const json* hs = member(doc, "hazards")) {
    for (std::size_t i = 0; i < hs->size(); ++i) {
      const json& h = (*hs)[i];
      HazardSpec spec;
      spec.name = string_at(h, "name").value_or("hazard " + std::to_string(i + 1));
      spec.lon_deg = h.at("lon_deg").get<double>();
      spec.lat_deg = h.at("lat_deg").get<double>();
      spec.depth_m = h.at("depth_m").get<double>();
      spec.uncertainty_radius_m = number_at(h, "uncertainty_radius_m");
      spec.l_min_m = number_at(h, "l_min_m").value_or(2000.0);
      spec.l_max_m = number_at(h, "l_max_m").value_or(20000.0);
      sc.hazards.push_back(spec);
    }
  }
  const json& c = doc.at("currents");
  if (string_at(c, "source") == "files") {
    sc.currents.kind = CurrentSourceKind::files;
    for (const json& f : c.at("files")) sc.currents.files.push_back(resolve_path(base_dir, f.get<std::string>()));
    if (const json* v = member(c, "variables")) {
      sc.currents.east_variable = string_at(*v, "east").value_or("");
      sc.currents.north_variable = string_at(*v, "north").value_or("");
    }
    if (const json* a = member(c, "axes")) sc.currents.axes = axis_names_at(*a);
    if (const json* t = member(c, "time")) {
      const auto mode = string_at(*t, "mode");
      sc.currents.time_mode = mode == "envelope"  ? CurrentTimeMode::envelope
                              : mode == "varying" ? CurrentTimeMode::varying
                                                  : CurrentTimeMode::index;
      sc.currents.time_index = size_at(*t, "index", 0);
    }
  } else {
    sc.currents.kind = CurrentSourceKind::builtin;
    sc.currents.builtin = c.at("builtin").get<std::string>();
  }
  if (const json* g = member(c, "grid")) {
    sc.currents.nx = size_at(*g, "nx", 0);
    sc.currents.ny = size_at(*g, "ny", 0);
  }
  const json& b = doc.at("bathymetry");
  const std::string bsource = b.at("source").get<std::string>();
  if (bsource == "file") sc.bathymetry.kind = BathymetrySourceKind::file;
  if (bsource == "from_current_fill_mask") sc.bathymetry.kind = BathymetrySourceKind::from_current_fill_mask;
  if (bsource == "mesh") sc.bathymetry.kind = BathymetrySourceKind::mesh;
  if (bsource == "builtin") sc.bathymetry.kind = BathymetrySourceKind::builtin;
  if (auto file = string_at(b, "file")) sc.bathymetry.file = resolve_path(base_dir, *file);
  sc.bathymetry.variable = string_at(b, "variable").value_or("");
  if (auto format = string_at(b, "format")) sc.bathymetry.format = bathymetry_file_format_from_name(*format);
  if (const json* a = member(b, "axes")) sc.bathymetry.axes = axis_names_at(*a);
  sc.bathymetry.builtin = string_at(b, "builtin").value_or("");
  sc.bathymetry.resample = string_at(b, "resample") == "bilinear" ? ResampleMode::bilinear : ResampleMode::conservative_max;
  if (const json* g = member(b, "grid")) {
    sc.bathymetry.nx = size_at(*g, "nx", 0);
    sc.bathymetry.ny = size_at(*g, "ny", 0);
  }
  sc.bathymetry.land_elevation_m = number_at(b, "land_elevation_m").value_or(10.0);
  if (const json* st = member(b, "structures")) {
    for (const json& f : *st) sc.bathymetry.structure_files.push_back(resolve_path(base_dir, f.get<std::string>()));
  }
  sc.bathymetry.mesh_coordinates =
      string_at(b, "mesh_coordinates") == "geographic" ? MeshCoordinates::geographic : MeshCoordinates::local;
  sc.seabed_clearance_m = number_at(doc, "seabed_clearance_m").value_or(0.0);
  if (const json* v = member(doc, "vehicle")) {
    sc.vehicle.max_pitch_deg = number_at(*v, "max_pitch_deg").value_or(sc.vehicle.max_pitch_deg);
    sc.vehicle.min_turning_radius_m = number_at(*v, "min_turning_radius_m").value_or(sc.vehicle.min_turning_radius_m);
  }
  if (const json* r = member(doc, "route")) {
    sc.route.free_control_points = size_at(*r, "free_control_points", sc.route.free_control_points);
    sc.route.samples = size_at(*r, "samples", sc.route.samples);
    sc.route.check_curve_between_samples = string_at(*r, "between_samples").value_or("curve") == "curve";
  }
  if (const json* d = member(doc, "departure")) {
    // Validated above: parse errors cannot reach here.
    if (auto t = string_at(*d, "time")) sc.departure.earliest_s = parse_utc_time(*t).value_or(0.0);
    if (auto t = string_at(*d, "earliest")) sc.departure.earliest_s = parse_utc_time(*t).value_or(0.0);
    if (auto t = string_at(*d, "latest")) sc.departure.latest_s = parse_utc_time(*t).value_or(0.0);
  }
  if (const json* o = member(doc, "optimiser")) sc.optimiser_json = o->dump();
  return sc;
}

std::vector<ScenarioIssue> issues_of(const json& doc, std::string_view base_dir) {
  std::vector<ScenarioIssue> issues;
  if (!doc.is_object()) {
    issues.push_back({"", "a scenario must be a JSON object"});
    return issues;
  }
  schema_issues(doc, issues);
  semantic_issues(doc, base_dir, issues);
  return issues;
}

// The document and the problems found while reading it. A number a double cannot hold (1e999)
// is reported by its field, as every other problem, and read as null so that the rest of the
// document is still checked (the null's own "wrong type" is not reported again).
struct ParsedDocument {
  std::optional<json> doc;
  std::vector<ScenarioIssue> issues;
  std::vector<std::string> overflowed_fields;
};

ParsedDocument parse_json(std::string_view text) {
  ParsedDocument parsed;
  std::string readable(text);
  for (const detail::OverflowingNumber& n : detail::replace_overflowing_numbers(readable)) {
    parsed.issues.push_back({n.field, "number " + n.literal +
                                          " is beyond the range of a double (magnitude up to about 1.8e308); expected "
                                          "a finite number"});
    parsed.overflowed_fields.push_back(n.field);
  }
  try {
    parsed.doc = json::parse(readable.begin(), readable.end());
  } catch (const json::exception& e) {
    // parse_error, and out_of_range for a number literal beyond binary64 (e.g. 2e308: found by
    // fuzz/scenario_fuzz.cpp, regression fuzz/regressions/scenario/number_out_of_range.json) that
    // replace_overflowing_numbers could not place (more than its limit).
    parsed.issues.push_back({"", std::string("not valid JSON: ") + e.what()});
  }
  return parsed;
}

// The issues of a parsed document after those of its reading.
std::vector<ScenarioIssue> all_issues(const ParsedDocument& parsed, std::string_view base_dir) {
  std::vector<ScenarioIssue> issues = parsed.issues;
  if (!parsed.doc) return issues;
  for (ScenarioIssue& issue : issues_of(*parsed.doc, base_dir)) {
    const bool overflowed =
        std::find(parsed.overflowed_fields.begin(), parsed.overflowed_fields.end(), issue.field) !=
        parsed.overflowed_fields.end();
    if (!overflowed) issues.push_back(std::move(issue));
  }
  return issues;
}

}  // namespace

std::vector<ScenarioIssue> validate_scenario_text(std::string_view json_text, std::string_view base_dir) {
  const FpEnvironmentGuard guard;
  return all_issues(parse_json(json_text), base_dir);
}

Expected<Scenario> parse_scenario(std::string_view json_text, std::string_view source_name, std::string_view base_dir) {
  // Decimal parsing and unit conversions in the default environment, whatever the caller's mode.
  const FpEnvironmentGuard guard;
  const ParsedDocument parsed = parse_json(json_text);
  const std::vector<ScenarioIssue> issues = all_issues(parsed, base_dir);
  const std::optional<json>& doc = parsed.doc;
  if (!issues.empty()) {
    // One problem: its field and message ("file: route.samples: wrong type ..."; it read
    // "route.samples: 1 problem: route.samples: wrong type ..."). Several: the count and each with
    // its field; the error's field is the first one's (for callers of the API).
    if (issues.size() == 1) {
      return fail(ErrorCode::invalid_scenario, issues.front().message, std::string(source_name), issues.front().field);
    }
    std::string message = std::to_string(issues.size()) + " problems: ";
    for (std::size_t i = 0; i < issues.size(); ++i) {
      if (i > 0) message += "; ";
      message += (issues[i].field.empty() ? std::string("(root)") : issues[i].field) + ": " + issues[i].message;
    }
    return fail(ErrorCode::invalid_scenario, message, std::string(source_name), issues.front().field);
  }
  try {
    return to_scenario(*doc, source_name, base_dir);
  } catch (const std::exception& e) {
    return fail(ErrorCode::internal, std::string("validated scenario could not be read: ") + e.what(),
                std::string(source_name));
  }
}

Expected<Scenario> load_scenario(const std::string& path_or_builtin) {
  const std::string prefix = "builtin:";
  if (path_or_builtin.rfind(prefix, 0) == 0) return builtin_scenario(path_or_builtin.substr(prefix.size()));
  std::error_code ec;
  if (!std::filesystem::exists(path_or_builtin, ec)) {
    if (auto builtin = builtin_scenario(path_or_builtin)) return builtin;
    return fail(ErrorCode::file_not_found, "scenario file not found (nor a built-in scenario name)", path_or_builtin);
  }
  const auto text = read_text_file(path_or_builtin, "scenario file");
  if (!text) return Unexpected(text.error());
  const std::string base_dir = std::filesystem::path(path_or_builtin).parent_path().string();
  return parse_scenario(*text, path_or_builtin, base_dir);
}

Scenario without_uncertainty(Scenario scenario) {
  scenario.uncertainty.enabled = false;
  scenario.uncertainty.phi_mps = 0.0;
  scenario.uncertainty.theta_deg = 0.0;
  scenario.uncertainty.hazard_radius_m = 0.0;
  for (HazardSpec& h : scenario.hazards) h.uncertainty_radius_m = 0.0;
  return scenario;
}

}  // namespace auvplan
