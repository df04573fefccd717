#include "auvplan/certification/certificate_findings.hpp"

#include <cmath>
#include <cstdio>

#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan {
namespace {

std::string number(double v) {
  if (std::isinf(v)) return v > 0 ? "+inf" : "-inf";
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

}  // namespace

std::string certificate_findings(const RouteCertificate& certificate) {
  // glibc's printf rounds decimal output in the current rounding mode: the caller's mode must not
  // change the text (a caller in FE_UPWARD got "0.004001" for 0.004).
  const FpEnvironmentGuard guard;
  std::string out;
  for (std::size_t p = 0; p < kCertifiedPropertyCount; ++p) {
    const auto kind = static_cast<CertifiedProperty>(p);
    const PropertyCertificate& pc = certificate.properties[p];
    if (pc.verdict == Verdict::Proven) continue;
    const std::string name(certified_property_name(kind));
    const std::string unit(certified_property_unit(kind));
    const std::string margin = "(margin [" + number(pc.margin_m.lo()) + ", " + number(pc.margin_m.hi()) + "] " + unit + ")";
    if (pc.verdict == Verdict::Refuted) {
      // margin.hi <= 0 comes from an exactly enclosed curve point: the curve is past the limit there
      // by at least -margin.hi.
      std::string where = pc.has_witness ? " at u = " + number(pc.witness_u) : "";
      out += "  " + name + " refuted: the curve is at least " + number(-pc.margin_m.hi()) + " " + unit +
             " past its limit" + where + " " + margin + "\n";
    } else {
      const std::string reach = pc.margin_m.lo() < 0.0
                                    ? "it may be up to " + number(-pc.margin_m.lo()) + " " + unit + " past its limit"
                                    : "it may touch its limit";
      out += "  " + name + " unknown: neither proven nor refuted on " + std::to_string(pc.unknown_piece_count) +
             " undecided piece(s) of the curve; " + reach + " " + margin + "\n";
    }
  }
  return out;
}

}  // namespace auvplan
