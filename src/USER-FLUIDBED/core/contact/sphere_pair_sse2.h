// Two sphere contacts at once with SSE2 (x86-64): evaluate_sphere_pair (sphere_pair.h) for the
// thesis' default model (Langston tangential law, contact-point levers, history advanced), the body
// of sphere_pair_simd_body.h with the SSE2 policy below: lane by lane the same IEEE operations in
// the same order, so that each lane gives the same bits as the scalar kernel
// (tests/unit/test_contact_fastpaths.cpp checks this). The square roots and divisions, which bound
// the scalar kernel, run two lanes per instruction (sqrtpd, divpd). sphere_pair_avx2.h runs the
// same body four lanes wide when the CPU has AVX2.
//
// A batch is usable when both pairs overlap (delta > 0 and |d| > 0 in both lanes) and both type
// pairs have friction > 0; the caller checks batch_usable() and falls back to the scalar kernel.
#pragma once

#include "contact/sphere_pair_lanes.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#define FLUIDBED_SPHERE_PAIR_SSE2 1

namespace fluidbed {
namespace contact {

using SpherePairBatch = SpherePairLanes<2>;
inline bool batch_usable(const SpherePairBatch &b) { return lanes_usable(b); }

namespace sse2 {
// the instruction-set policy of sphere_pair_simd_body.h
struct Policy {
  using V = __m128d;
  struct V3 {
    V x, y, z;
  };
  static constexpr int width = 2;
  static V set1(double v) { return _mm_set1_pd(v); }
  static V load(const double *p) { return _mm_load_pd(p); }
  static void store(double *p, V v) { _mm_store_pd(p, v); }
  static V add(V a, V b) { return _mm_add_pd(a, b); }
  static V sub(V a, V b) { return _mm_sub_pd(a, b); }
  static V mul(V a, V b) { return _mm_mul_pd(a, b); }
  static V div(V a, V b) { return _mm_div_pd(a, b); }
  static V sqrt(V a) { return _mm_sqrt_pd(a); }
  static V neg(V a) { return _mm_xor_pd(a, _mm_set1_pd(-0.0)); }  // exact, as -x
  static V gt(V a, V b) { return _mm_cmpgt_pd(a, b); }
  static V ge(V a, V b) { return _mm_cmpge_pd(a, b); }
  static V neq(V a, V b) { return _mm_cmpneq_pd(a, b); }
  static V band(V a, V b) { return _mm_and_pd(a, b); }
  static V select(V mask, V yes, V no) { return _mm_or_pd(_mm_and_pd(mask, yes), _mm_andnot_pd(mask, no)); }
  static int movemask(V mask) { return _mm_movemask_pd(mask); }
  static V div_or_zero(V mask, V a, V b) { return select(mask, div(a, select(mask, b, set1(1.0))), set1(0.0)); }
};
#include "contact/sphere_pair_simd_body.h"
}  // namespace sse2

// The forces of both lanes (out[0], out[1]); requires batch_usable(b) and the default options
// except the damping prefactor.
FLUIDBED_ALWAYS_INLINE void evaluate_sphere_pairs_sse2(const SpherePairBatch &b,
                                                       const ModelOptions &options, double dt,
                                                       SpherePairForces out[2]) {
  sse2::sphere_pairs_lanes<sse2::Policy>(b, options, dt, out);
}

}  // namespace contact
}  // namespace fluidbed
#endif
