// The Hertz-Mindlin formulas of thesis Table 4-1 (equations at the top of hertz_mindlin.h), each
// written once over an arithmetic policy S, so that the scalar contact kernels (evaluate_contact,
// evaluate_sphere_pair: S = ScalarOps, V = double) and the SIMD sphere kernels
// (sphere_pair_simd_body.h: S = the SSE2 or AVX2 policy, V = 2 or 4 lanes) run the same
// expressions, operation for operation. A lane of the SIMD kernel therefore gives the scalar
// kernel's bits by construction (tests/unit/test_contact_fastpaths.cpp still checks it).
//
// A policy S provides: type V; set1(double); add, sub, mul, div, sqrt, neg; the comparisons gt,
// ge, neq returning a mask; band(mask, mask); select(mask, yes, no); div_or_zero(mask, a, b) = a/b
// where mask, else 0. Both arguments of select are evaluated (for ScalarOps as well); div_or_zero
// is the guarded division (ScalarOps divides only where the mask holds, a SIMD policy divides every
// lane by a safe denominator and selects).
//
// The formulas themselves are in contact_formulas_body.h, included here into namespace formulas
// and by the SIMD kernels into their own namespaces (compiled there for their instruction set).
#pragma once

#include <cmath>

// The contact kernels are always inlined (GCC/Clang): an out-of-line copy would pass the result
// structs through memory for every contact.
#ifndef FLUIDBED_ALWAYS_INLINE
#if defined(__GNUC__)
#define FLUIDBED_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define FLUIDBED_ALWAYS_INLINE inline
#endif
#endif

namespace fluidbed {
namespace contact {

// The scalar policy: IEEE double operations, select as a conditional.
struct ScalarOps {
  using V = double;
  using Mask = bool;
  static V set1(double v) { return v; }  // (all inline: one instruction each)
  static V add(V a, V b) { return a + b; }
  static V sub(V a, V b) { return a - b; }
  static V mul(V a, V b) { return a * b; }
  static V div(V a, V b) { return a / b; }
  static V sqrt(V a) { return std::sqrt(a); }
  static V neg(V a) { return -a; }
  static Mask gt(V a, V b) { return a > b; }
  static Mask ge(V a, V b) { return a >= b; }
  static Mask neq(V a, V b) { return a != b; }
  static Mask band(Mask a, Mask b) { return a && b; }
  static V select(Mask m, V yes, V no) { return m ? yes : no; }
  static V div_or_zero(Mask m, V a, V b) { return m ? a / b : 0.0; }  // divides only where m
};

namespace formulas {
#include "contact/contact_formulas_body.h"
}  // namespace formulas
}  // namespace contact
}  // namespace fluidbed
