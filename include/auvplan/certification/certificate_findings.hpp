// The findings of a RouteCertificate in words, for people (the `plan` and `certify` output): one
// line per property that is not Proven, saying what the verdict means for the route and where on
// the curve it was decided. certificate.json (certificate_json.hpp) is the machine-readable form.
#pragma once

#include <string>

#include "auvplan/certification/route_certificate.hpp"

namespace auvplan {

// "" when every property is Proven; otherwise one line per Refuted or Unknown property, each
// starting with two spaces and ending in '\n', for example
//   "  seabed_clearance refuted: the curve is at least 0.0077 m past its limit at u = 0.6727
//    (margin [-72.54, -0.0077] m)\n".
std::string certificate_findings(const RouteCertificate& certificate);

}  // namespace auvplan
