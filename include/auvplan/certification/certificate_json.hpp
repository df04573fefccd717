// certificate.json (docs/certification.md, "certificate.json"): the verdicts, margins, tightest
// spans, subdivision depth, effective options and input hashes of a RouteCertificate.
#pragma once

#include <string>
#include <vector>

#include "auvplan/certification/route_certificate.hpp"
#include "auvplan/config.hpp"
#include "auvplan/evaluation/evaluator.hpp"

namespace auvplan {

// The certifier's limits taken from the evaluator's (same margin, depths, pitch, turning radius).
CertifyOptions certify_options_for(const EvaluatorOptions& evaluator_options, double hull_radius_m);

struct CertificateInputs {
  std::string route_path;
  std::string route_sha256;     // of the route file's bytes
  std::string scenario;         // file path or built-in name
  std::string scenario_sha256;  // of the scenario file, or of the built-in's name for built-ins
  std::string route_id;         // the route of a result.json ("route-3"), when it is one
  std::string run_id;           // a plan's run identifier (result.json's run_id), when written by plan
  // Departures or arrivals outside the times of the current data that were allowed
  // (--allow-time-extrapolation): the certificate's times rest on extrapolated currents there.
  std::vector<std::string> time_extrapolation;
};

// The JSON document (format "auvplan-certificate", version 1), pretty-printed, ending in '\n'.
std::string certificate_json(const RouteCertificate& certificate, const CertifyOptions& options,
                             const CertificateInputs& inputs);

}  // namespace auvplan
