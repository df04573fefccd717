// The findings lines of a certificate (certificate_findings.hpp): nothing when every property is
// Proven; a Refuted property with how far past its limit the witness point is and where; an
// Unknown one with its undecided pieces and how far the curve may go past the limit.
#include <gtest/gtest.h>

#include <string>

#include "auvplan/certification/certificate_findings.hpp"

namespace auvplan {
namespace {

RouteCertificate all_proven() {
  RouteCertificate c;
  for (PropertyCertificate& p : c.properties) {
    p.verdict = Verdict::Proven;
    p.margin_m = Interval(1.0, 2.0);
  }
  c.overall = Verdict::Proven;
  return c;
}

std::size_t lines(const std::string& text) {
  std::size_t n = 0;
  for (char ch : text) n += ch == '\n' ? 1 : 0;
  return n;
}

TEST(CertificateFindings, NothingWhenEveryPropertyIsProven) { EXPECT_EQ(certificate_findings(all_proven()), ""); }

// The numbers of the default Paria plan's chosen route at commit abb210d (docs/certification.md,
// "When a plan's curve is not proven").
TEST(CertificateFindings, ARefutedPropertySaysHowFarPastItsLimitAndWhere) {
  RouteCertificate c = all_proven();
  PropertyCertificate& seabed = c.properties[static_cast<std::size_t>(CertifiedProperty::seabed_clearance)];
  seabed.verdict = Verdict::Refuted;
  seabed.margin_m = Interval(-72.54, -0.007722);
  seabed.has_witness = true;
  seabed.witness_u = 0.6727;
  c.overall = Verdict::Refuted;
  const std::string text = certificate_findings(c);
  EXPECT_EQ(lines(text), 1u) << text;
  EXPECT_EQ(text, "  seabed_clearance refuted: the curve is at least 0.007722 m past its limit at u = 0.6727 "
                  "(margin [-72.54, -0.007722] m)\n");
}

TEST(CertificateFindings, AnUnknownPropertyGivesItsUndecidedPiecesAndHowFarTheCurveMayGo) {
  RouteCertificate c = all_proven();
  PropertyCertificate& turning = c.properties[static_cast<std::size_t>(CertifiedProperty::turning_radius)];
  turning.verdict = Verdict::Unknown;
  turning.margin_m = Interval(-0.002, 0.004);
  turning.unknown_piece_count = 3;
  PropertyCertificate& region = c.properties[static_cast<std::size_t>(CertifiedProperty::region)];
  region.verdict = Verdict::Unknown;
  region.margin_m = Interval(0.0, 5.0);  // a strict limit touched: no distance past it
  region.unknown_piece_count = 1;
  c.overall = Verdict::Unknown;
  const std::string text = certificate_findings(c);
  EXPECT_EQ(lines(text), 2u) << text;
  // Properties in their enumeration order: region (3) before turning_radius (6).
  EXPECT_EQ(text,
            "  region unknown: neither proven nor refuted on 1 undecided piece(s) of the curve; it may touch its "
            "limit (margin [0, 5] m)\n"
            "  turning_radius unknown: neither proven nor refuted on 3 undecided piece(s) of the curve; it may be up "
            "to 0.002 1/m past its limit (margin [-0.002, 0.004] 1/m)\n");
}

TEST(CertificateFindings, InfiniteMarginsArePrintedAsInfinities) {
  RouteCertificate c = all_proven();
  PropertyCertificate& passable = c.properties[static_cast<std::size_t>(CertifiedProperty::passable)];
  passable.verdict = Verdict::Unknown;
  passable.margin_m = Interval::entire();
  passable.unknown_piece_count = 2;
  const std::string text = certificate_findings(c);
  EXPECT_NE(text.find("up to +inf m/s past its limit (margin [-inf, +inf] m/s)"), std::string::npos) << text;
}

}  // namespace
}  // namespace auvplan
