// Compile-time guards shared by every public auvplan header.
#pragma once

// The rigour contract (docs/numerics.md) holds only under IEEE-754 semantics: value-changing
// optimisations would silently break the enclosures, so they are refused at compile time.
#if defined(__FAST_MATH__)
#error "auvplan must not be compiled with -ffast-math or -Ofast: its interval enclosures rely on IEEE-754 semantics"
#endif
#if defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__
#error "auvplan must not be compiled with -ffinite-math-only: it tests for NaN and infinity"
#endif

// Every double operation must round to binary64 at once (no x87 80-bit intermediates).
#include <cfloat>
#if !defined(FLT_EVAL_METHOD) || FLT_EVAL_METHOD != 0
#error "auvplan requires FLT_EVAL_METHOD == 0 (binary64 evaluation, e.g. SSE2 on x86-64)"
#endif

#define AUVPLAN_VERSION_MAJOR 0
#define AUVPLAN_VERSION_MINOR 1
#define AUVPLAN_VERSION_PATCH 0
