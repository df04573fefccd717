// Elementary functions on intervals: rigorous enclosures of sin, cos, atan2 and friends.
// Implemented in geometry/interval_math.cpp; how each enclosure is proven and tested against MPFR
// is in docs/numerics-intervals.md.
//
// Requirement: like the Interval operators, these need the kernel environment (round-to-nearest,
// no FTZ/DAZ) that FpEnvironmentGuard establishes; glibc's sin/cos/atan2 are accurate only in
// round-to-nearest. Hold a guard around code that calls them.
#pragma once

#include "auvplan/config.hpp"
#include "auvplan/geometry/interval.hpp"

namespace auvplan {

// pi as a rigorous interval [pi-, pi+] (the two doubles around pi).
Interval interval_pi() noexcept;
// 1/(2 pi) as a rigorous interval (two doubles around it).
Interval interval_inverse_two_pi() noexcept;

// Enclosures of { sin(x) : x in X } and { cos(x) : x in X }; the whole [-1, 1] for wide or
// non-finite X. Each result is a subset of [-1, 1].
Interval sin(const Interval& x) noexcept;
Interval cos(const Interval& x) noexcept;

// Enclosure of { atan2(y, x) : y in Y, x in X } on the principal branch (-pi, pi]. When the box
// touches the branch cut (x <= 0 with y spanning 0) the result is the hull [-pi, pi].
Interval atan2(const Interval& y, const Interval& x) noexcept;

}  // namespace auvplan
