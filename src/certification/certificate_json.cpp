// certificate.json writer (docs/certification.md, "certificate.json").
#include "auvplan/certification/certificate_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "auvplan/version.hpp"

namespace auvplan {

namespace {

using Json = nlohmann::ordered_json;

// Infinite bounds as the strings "+inf" / "-inf" (JSON has no infinity).
Json bound(double v) {
  if (std::isinf(v)) return v > 0 ? Json("+inf") : Json("-inf");
  return Json(v);
}
Json interval_json(const Interval& x) { return Json::array({bound(x.lo()), bound(x.hi())}); }
Json range_json(const SpanRange& r) { return Json{{"span", r.span}, {"u", Json::array({r.u_lo, r.u_hi})}}; }

}  // namespace

CertifyOptions certify_options_for(const EvaluatorOptions& e, double hull_radius_m) {
  CertifyOptions o;
  o.hull_radius_m = hull_radius_m;
  o.clearance_margin_m = e.clearance_margin_m;
  o.max_operating_depth_m = e.max_operating_depth_m;
  o.min_depth_m = e.min_depth_m;
  o.max_pitch_deg = e.max_pitch_deg;
  o.min_turning_radius_m = e.min_turning_radius_m;
  return o;
}

std::string certificate_json(const RouteCertificate& c, const CertifyOptions& o, const CertificateInputs& in) {
  Json doc;
  doc["format"] = "auvplan-certificate";
  doc["format_version"] = 1;
  doc["auvplan_version"] = std::string(version_string());
  doc["overall"] = std::string(verdict_name(c.overall));
  Json props = Json::object();
  for (std::size_t p = 0; p < kCertifiedPropertyCount; ++p) {
    const auto kind = static_cast<CertifiedProperty>(p);
    const PropertyCertificate& pc = c.properties[p];
    Json j;
    j["verdict"] = std::string(verdict_name(pc.verdict));
    const bool vacuous = std::isinf(pc.margin_m.lo()) && pc.margin_m.lo() > 0;
    j["checked"] = !vacuous;
    j["margin"] = interval_json(pc.margin_m);
    j["margin_unit"] = std::string(certified_property_unit(kind));
    if (!vacuous) j["tightest"] = range_json(pc.tightest);
    if (pc.has_witness) j["witness_u"] = pc.witness_u;
    j["unknown_piece_count"] = pc.unknown_piece_count;
    Json unknown = Json::array();
    for (const SpanRange& r : pc.unknown_pieces) unknown.push_back(range_json(r));
    j["unknown_pieces"] = unknown;
    props[std::string(certified_property_name(kind))] = j;
  }
  doc["properties"] = props;
  doc["min_vertical_clearance_m"] = interval_json(c.min_vertical_clearance_m);
  doc["min_euclidean_clearance_m"] = interval_json(c.min_euclidean_clearance_m);
  doc["danger"] = interval_json(c.danger);
  doc["time_s"] = interval_json(c.time_s);
  doc["length_m"] = interval_json(c.length_m);
  doc["subdivision"] = Json{{"boxes", c.boxes}, {"max_depth_reached", c.max_depth_reached},
                            {"budget_exhausted", c.budget_exhausted}};
  doc["options"] = Json{{"hull_radius_m", o.hull_radius_m},
                        {"clearance_margin_m", o.clearance_margin_m},
                        {"max_operating_depth_m", o.max_operating_depth_m},
                        {"min_depth_m", o.min_depth_m},
                        {"max_pitch_deg", o.max_pitch_deg},
                        {"min_turning_radius_m", o.min_turning_radius_m},
                        {"min_subdivision_depth", o.min_subdivision_depth},
                        {"max_subdivision_depth", o.max_subdivision_depth},
                        {"max_boxes", o.max_boxes},
                        {"distance_tolerance_m", o.distance_tolerance_m}};
  doc["inputs"] = Json{{"route", in.route_path},
                       {"route_sha256", in.route_sha256},
                       {"scenario", in.scenario},
                       {"scenario_sha256", in.scenario_sha256}};
  if (!in.route_id.empty()) doc["inputs"]["route_id"] = in.route_id;
  if (!in.run_id.empty()) doc["inputs"]["run_id"] = in.run_id;
  doc["time_extrapolation"] = Json{{"extrapolated", !in.time_extrapolation.empty()}, {"warnings", in.time_extrapolation}};
  return doc.dump(2) + "\n";
}

}  // namespace auvplan
